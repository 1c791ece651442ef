// The exact reference: its building blocks, hand-known answers, and an
// independent check of correct rounding on random cases. The independent
// check does not use exact.ts's conversion, square root or rounding: inputs
// on a 2⁻²⁶ grid become integers by one multiplication, and a double t is the
// nearest double to the root iff the polynomial changes sign between the two
// midpoints t ± ulp/2 (for a triangle: |t·det − tN| ≤ ulp·|det|/2).
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { decompose, isqrt, ratToDouble, traceSphere, traceTriangle } from '../../src/math';
import {
  bitLength,
  sphereExact,
  sphereRootWithin,
  triangleDegenerateExact,
  triangleExact,
  triangleTWithin,
} from '../../src/math/exact';
import { show } from './helpers';

describe('ratToDouble', () => {
  test('equals IEEE division for integers below 2⁵³ (division is correctly rounded)', () => {
    fc.assert(
      fc.property(fc.integer({ min: -(2 ** 52), max: 2 ** 52 }), fc.integer({ min: 1, max: 2 ** 52 }), (a, b) => {
        expect(ratToDouble(BigInt(a), BigInt(b))).toBe(a / b);
        expect(ratToDouble(BigInt(a), BigInt(-b))).toBe(a / -b || 0);
      }),
      { seed: 31, numRuns: 2000 },
    );
  });
  test.each([
    ['2⁵³ + 1: a tie, to even 2⁵³', (1n << 53n) + 1n, 1n, 2 ** 53],
    ['2⁵³ + 3: a tie, to even 2⁵³ + 4', (1n << 53n) + 3n, 1n, 2 ** 53 + 4],
    ['2⁻¹⁰⁷⁴, the least subnormal', 1n, 1n << 1074n, 5e-324],
    ['2⁻¹⁰⁷⁵: a tie with 0, to even 0', 1n, 1n << 1075n, 0],
    ['3·2⁻¹⁰⁷⁶ rounds up to 2⁻¹⁰⁷⁴', 3n, 1n << 1076n, 5e-324],
    ['2⁻¹⁰²², the least normal', 1n, 1n << 1022n, 2 ** -1022],
    ['the largest double', ((1n << 53n) - 1n) << 971n, 1n, Number.MAX_VALUE],
    ['halfway above the largest double: to even, overflows', ((1n << 54n) - 1n) << 970n, 1n, Infinity],
    ['2¹⁰²⁴ overflows', 1n << 1024n, 1n, Infinity],
    ['1/3', 1n, 3n, 1 / 3],
    ['−1/10', -1n, 10n, -0.1],
  ])('%s', (_name, n, d, expected) => {
    expect(ratToDouble(n, d)).toBe(expected);
  });
});

describe('decompose, isqrt, bitLength', () => {
  test('decompose is exact: m·2^k rebuilds x', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        const [m, k] = decompose(x);
        expect(ratToDouble(k >= 0 ? m << BigInt(k) : m, k >= 0 ? 1n : 1n << BigInt(-k))).toBe(x === 0 ? 0 : x);
      }),
      { seed: 32, numRuns: 2000 },
    );
  });
  test('isqrt(n)² ≤ n < (isqrt(n) + 1)²', () => {
    fc.assert(
      fc.property(fc.bigInt({ min: 0n, max: 1n << 600n }), (n) => {
        const r = isqrt(n);
        expect(r * r <= n && n < (r + 1n) * (r + 1n)).toBe(true);
      }),
      { seed: 33, numRuns: 2000 },
    );
    expect(isqrt(1n << 200n)).toBe(1n << 100n);
  });
  test('bitLength', () => {
    expect([0n, 1n, 2n, 255n, 256n, 1n << 1000n].map(bitLength)).toEqual([0, 1, 2, 8, 9, 1001]);
  });
});

/** The exact method's trace of the ray e + t·d against the sphere (c, R). */
const exactTrace = (e: number[], d: number[], c: number[], R: number, tMin?: number) =>
  traceSphere(
    { origin: { x: e[0], y: e[1], z: e[2] }, direction: { x: d[0], y: d[1], z: d[2] } },
    { center: { x: c[0], y: c[1], z: c[2] }, radius: R },
    { method: 'exact', tMin },
  );

describe('exact sphere, hand-known', () => {
  const tr = exactTrace;
  test('from the centre of a unit sphere along (1,1,0): t = ±√2/2, correctly rounded', () => {
    // A = 2, h = 0, C = −1, h² − AC = 2: t = ±√2/2 = ±Math.SQRT1_2 (a correctly rounded constant)
    const x = tr([0, 0, 0], [1, 1, 0], [0, 0, 0], 1);
    expect([x.t0, x.t1, x.t]).toEqual([-Math.SQRT1_2, Math.SQRT1_2, Math.SQRT1_2]);
  });
  test('tangent in binary (three.js’s case): disc = 0 exactly, a hit', () => {
    const x = tr([0, 0, 0], [0, 0, -1], [2, 0, -1], 2);
    expect([x.discriminant, x.t0, x.t1, x.hit]).toEqual([0, 1, 1, true]);
  });
  test('0.1 + 0.2 ≠ 0.3: the sphere at x = 0.3 with R = 0.2 is not tangent to a ray at y = 0.1 + 0.2 − 0.3', () => {
    // In doubles (0.1 + 0.2) − 0.3 = 2⁻⁵⁴ ≠ 0 and 0.2 is not 1/5; exact works on the doubles as given.
    const y = 0.1 + 0.2 - 0.3;
    const x = tr([-1, y, 0], [1, 0, 0], [0, 0, 0], 0.2);
    expect(x.hit).toBe(true);
    expect(x.t0).toBeCloseTo(0.8, 15);
  });
  test('a root exactly at tMin counts; one below it does not', () => {
    // e on the unit sphere going in: roots 0 and 2 (hand-worked in sphere.hand.test.ts)
    expect(tr([0, 0, 1], [0, 0, -1], [0, 0, 0], 1, 0).t).toBe(0);
    expect(tr([0, 0, 1], [0, 0, -1], [0, 0, 0], 1, 5e-324).t).toBe(2);
    expect(tr([0, 0, 1], [0, 0, -1], [0, 0, 0], 1, 2).t).toBe(2);
    expect(tr([0, 0, 1], [0, 0, -1], [0, 0, 0], 1, 2 + 2 ** -51).hit).toBe(false);
  });
  test('a root whose rounded value equals tMin but which lies below it is decided exactly', () => {
    // t1 = √2/2 = 0.70710678118654752440…, rounded up to Math.SQRT1_2 = 0.70710678118654757274…:
    // with tMin = Math.SQRT1_2 the exact root is just below tMin, a miss; with tMax = it, a hit.
    expect(tr([0, 0, 0], [1, 1, 0], [0, 0, 0], 1, Math.SQRT1_2).hit).toBe(false);
    const x = traceSphere(
      { origin: { x: 0, y: 0, z: 0 }, direction: { x: 1, y: 1, z: 0 } },
      { center: { x: 0, y: 0, z: 0 }, radius: 1 },
      { method: 'exact', tMax: Math.SQRT1_2 },
    );
    expect([x.hit, x.t]).toEqual([true, Math.SQRT1_2]);
  });
});

// ---- the independent check -------------------------------------------------

const G = 26; // grid 2⁻²⁶
const grid = fc.integer({ min: -(2 ** 30), max: 2 ** 30 }).map((k) => k / 2 ** G);
const gvec = fc.tuple(grid, grid, grid);
const I = (x: number) => BigInt(x * 2 ** 32); // exact: every value here is k·2⁻²⁹ or coarser

/** A double as n/2^k, by doubling (each doubling is exact). */
function dyadicOf(x: number): [bigint, number] {
  let k = 0;
  while (!Number.isInteger(x)) {
    x *= 2;
    k++;
  }
  return [BigInt(x), k];
}
function ulpOf(x: number): number {
  const a = Math.abs(x);
  if (a < 2 ** -1022) return 2 ** -1074;
  return 2 ** (Math.floor(Math.log2(a)) - 52) * (2 ** Math.floor(Math.log2(a)) > a ? 0.5 : 1);
}

/**
 * The midpoint between t and its neighbour below (side −1) or above (+1), as
 * an exact n/2^k (it is not a double). Below a power of two the spacing halves.
 */
function midpoint(t: number, side: -1 | 1): [bigint, number] {
  const a = Math.abs(t);
  const towardZero = (t > 0 && side === -1) || (t < 0 && side === 1);
  const isPow2 = a >= 2 ** -1022 && 2 ** Math.round(Math.log2(a)) === a;
  const gap = towardZero && isPow2 ? ulpOf(t) / 2 : ulpOf(t);
  const [tn, tk] = dyadicOf(t);
  const [gn, gk] = dyadicOf(gap);
  const K = Math.max(tk, gk + 1);
  return [tn * (1n << BigInt(K - tk)) + BigInt(side) * gn * (1n << BigInt(K - gk - 1)), K];
}

/** sign of A τ² + 2hτ + C at τ = n/2^k (all scaled integers). */
function polySign(A: bigint, h: bigint, C: bigint, n: bigint, k: number): number {
  const s = 1n << BigInt(k);
  const v = A * n * n + 2n * h * n * s + C * s * s;
  return v > 0n ? 1 : v < 0n ? -1 : 0;
}

describe('exact against an independent computation', () => {
  test('sphere: each root is the nearest double (sign change between its midpoints)', () => {
    let checked = 0;
    fc.assert(
      fc.property(gvec, gvec, gvec, fc.integer({ min: 1, max: 2 ** 28 }), (e, w, c, r) => {
        const R = r / 2 ** G;
        // aim at c + w/8: every sum here is exact on the grid
        const d = [0, 1, 2].map((i) => c[i] + w[i] / 8 - e[i]);
        if (d[0] === 0 && d[1] === 0 && d[2] === 0) return;
        const x = traceSphere(
          { origin: { x: e[0], y: e[1], z: e[2] }, direction: { x: d[0], y: d[1], z: d[2] } },
          { center: { x: c[0], y: c[1], z: c[2] }, radius: R },
          { method: 'exact', tMin: -Infinity },
        );
        const [Dx, Dy, Dz] = d.map(I),
          f = [0, 1, 2].map((i) => I(e[i]) - I(c[i]));
        const A = Dx * Dx + Dy * Dy + Dz * Dz;
        const h = Dx * f[0] + Dy * f[1] + Dz * f[2];
        const C = f[0] * f[0] + f[1] * f[1] + f[2] * f[2] - I(R) * I(R);
        const disc = h * h - A * C;
        expect(x.hit, show({ e, d, c, R })).toBe(disc >= 0n);
        if (disc <= 0n) return;
        for (const t of [x.t0, x.t1]) {
          const [ln, lk] = midpoint(t, -1);
          const [hn, hk] = midpoint(t, 1);
          const sl = polySign(A, h, C, ln, lk),
            sh = polySign(A, h, C, hn, hk);
          expect(sl * sh <= 0, show({ e, d, c, R, t })).toBe(true);
          checked++;
        }
      }),
      { seed: 34, numRuns: 1500 },
    );
    expect(checked).toBeGreaterThan(200);
  });

  test('triangle: t, β, γ within half an ulp of the rational Cramer solution (Shirley’s entries)', () => {
    fc.assert(
      fc.property(gvec, gvec, gvec, gvec, gvec, (e, d, a, b, c) => {
        const x = traceTriangle(
          { origin: { x: e[0], y: e[1], z: e[2] }, direction: { x: d[0], y: d[1], z: d[2] } },
          { a: { x: a[0], y: a[1], z: a[2] }, b: { x: b[0], y: b[1], z: b[2] }, c: { x: c[0], y: c[1], z: c[2] } },
          { method: 'exact', tMin: -Infinity },
        );
        if (x.invalid !== undefined) return;
        // Shirley's entries in integers
        const [xa, ya, za] = a.map(I),
          [xb, yb, zb] = b.map(I),
          [xc, yc, zc] = c.map(I);
        const [xe, ye, ze] = e.map(I),
          [g, hh, i] = d.map(I);
        const A_ = xa - xb,
          B_ = ya - yb,
          C_ = za - zb,
          D_ = xa - xc,
          E_ = ya - yc,
          F_ = za - zc;
        const j = xa - xe,
          k = ya - ye,
          l = za - ze;
        const M = A_ * (E_ * i - hh * F_) + B_ * (g * F_ - D_ * i) + C_ * (D_ * hh - E_ * g);
        if (M === 0n) {
          expect(x.hit).toBe(false);
          expect(x.tPlane).toBeNaN();
          return;
        }
        const betaN = j * (E_ * i - hh * F_) + k * (g * F_ - D_ * i) + l * (D_ * hh - E_ * g);
        const gammaN = i * (A_ * k - j * B_) + hh * (j * C_ - A_ * l) + g * (B_ * l - k * C_);
        const tN = -(F_ * (A_ * k - j * B_) + E_ * (j * C_ - A_ * l) + D_ * (B_ * l - k * C_));
        const within = (v: number, num: bigint) => {
          // |v − num/M| ≤ ulp(v)/2  ⇔  |2·v·M − 2·num| ≤ ulp·|M|, all as dyadic integers
          const [vn, vk] = dyadicOf(v);
          const [un, uk] = dyadicOf(ulpOf(v));
          const K = Math.max(vk, uk);
          const lhs = 2n * vn * (1n << BigInt(K - vk)) * M - 2n * num * (1n << BigInt(K));
          const rhs = un * (1n << BigInt(K - uk)) * (M < 0n ? -M : M);
          return (lhs < 0n ? -lhs : lhs) <= rhs;
        };
        const msg = show({ e, d, a, b, c });
        expect(within(x.tPlane, tN), msg).toBe(true);
        expect(within(x.beta, betaN), msg).toBe(true);
        expect(within(x.gamma, gammaN), msg).toBe(true);
        // verdict: inside iff β, γ, 1 − β − γ ≥ 0 as rationals (sign by M)
        const sM = M > 0n ? 1n : -1n;
        const inside = betaN * sM >= 0n && gammaN * sM >= 0n && (M - betaN - gammaN) * sM >= 0n;
        expect(x.hit, msg).toBe(inside);
      }),
      { seed: 35, numRuns: 1500 },
    );
  });

  test('triangle: rays through grid points exactly on an edge hit; one grid step outside misses', () => {
    fc.assert(
      fc.property(gvec, gvec, gvec, gvec, (a, b, c, w) => {
        // p, the midpoint of a–b, is exact on the grid (one bit finer); e = p + w, d = −w.
        const p = [0, 1, 2].map((i) => (a[i] + b[i]) / 2);
        const e = [0, 1, 2].map((i) => p[i] + w[i]);
        if (e.some((x, i) => x - w[i] !== p[i]) || w.every((x) => x === 0)) return;
        const x = traceTriangle(
          { origin: { x: e[0], y: e[1], z: e[2] }, direction: { x: -w[0], y: -w[1], z: -w[2] } },
          { a: { x: a[0], y: a[1], z: a[2] }, b: { x: b[0], y: b[1], z: b[2] }, c: { x: c[0], y: c[1], z: c[2] } },
          { method: 'exact' },
        );
        if (x.invalid !== undefined || Number.isNaN(x.tPlane)) return;
        const msg = show({ a, b, c, w });
        expect(x.gamma, msg).toBe(0);
        expect(x.beta, msg).toBe(0.5);
        expect(x.hit, msg).toBe(true);
        expect(x.t, msg).toBe(1);
      }),
      { seed: 36, numRuns: 1000 },
    );
  });
});

// The judges of robust's certificates (robust-certificates.test.ts and the
// fuzz tests assert they say true): here they must also say false, at the
// margin, or every certificate test would pass against a judge that always
// agrees.
describe('sphereRootWithin and triangleTWithin decide |t − t*| ≤ E exactly', () => {
  const ray = (e: number[], d: number[]) => new Float64Array([...e, ...d]);
  const ball = (c: number[], R: number) => new Float64Array([...c, R]);
  // e = (0, 0, 5), d = (0, 0, −1), the unit sphere: roots 4 (σ = −1) and 6 (σ = +1).
  const r = ray([0, 0, 5], [0, 0, -1]),
    unit = ball([0, 0, 0], 1);
  const within = (sigma: 1 | -1, t: number, E: number) => sphereRootWithin(r, 0, unit, 0, sigma, t, E);
  test('sphere, dyadic roots: at the root, on the margin, just past it, the other root', () => {
    expect(within(-1, 4, 0)).toBe(true);
    expect(within(1, 6, 0)).toBe(true);
    expect(within(1, 4, 0)).toBe(false);
    expect(within(-1, 6, 1)).toBe(false);
    expect(within(-1, 6, 2)).toBe(true); // |6 − 4| = 2 = E: on the margin, within
    const j = 2 ** -50;
    for (const side of [-1, 1]) {
      expect(within(-1, 4 + side * j, j), `4 ${side > 0 ? '+' : '−'} 2⁻⁵⁰, E = 2⁻⁵⁰`).toBe(true);
      expect(within(-1, 4 + side * j, j / 2), `4 ${side > 0 ? '+' : '−'} 2⁻⁵⁰, E = 2⁻⁵¹`).toBe(false);
      expect(within(1, 6 + side * j, j), `6 ${side > 0 ? '+' : '−'} 2⁻⁵⁰, E = 2⁻⁵⁰`).toBe(true);
      expect(within(1, 6 + side * j, j / 2), `6 ${side > 0 ? '+' : '−'} 2⁻⁵⁰, E = 2⁻⁵¹`).toBe(false);
    }
  });
  test('sphere, an irrational root: √2/2 lies 4.8·10⁻¹⁷ below Math.SQRT1_2', () => {
    // From the centre along (1, 1, 0), R = 1: t = ±√2/2 = ±0.70710678118654752440…;
    // Math.SQRT1_2 = 0.70710678118654757274… is 4.83·10⁻¹⁷ above it.
    const rr = ray([0, 0, 0], [1, 1, 0]);
    const w = (sigma: 1 | -1, t: number, E: number) => sphereRootWithin(rr, 0, unit, 0, sigma, t, E);
    expect(w(1, Math.SQRT1_2, 0)).toBe(false);
    expect(w(1, Math.SQRT1_2, 2 ** -55)).toBe(false); // 2.8·10⁻¹⁷
    expect(w(1, Math.SQRT1_2, 2 ** -54)).toBe(true); // 5.6·10⁻¹⁷
    expect(w(-1, -Math.SQRT1_2, 2 ** -55)).toBe(false);
    expect(w(-1, -Math.SQRT1_2, 2 ** -54)).toBe(true);
    expect(w(-1, Math.SQRT1_2, 2 ** -54)).toBe(false);
  });
  test('sphere: no real roots, invalid input, or a t or E that is not a finite non-negative number: false', () => {
    expect(sphereRootWithin(ray([0, 5, 5], [0, 0, -1]), 0, unit, 0, -1, 5, 100)).toBe(false);
    expect(sphereRootWithin(ray([0, 0, 5], [0, 0, 0]), 0, unit, 0, -1, 4, 100)).toBe(false);
    expect(sphereRootWithin(r, 0, ball([0, 0, 0], -1), 0, -1, 4, 1)).toBe(false);
    expect(sphereRootWithin(r, 0, ball([0, 0, NaN], 1), 0, -1, 4, 1)).toBe(false);
    for (const [t, E] of [
      [4, -1],
      [4, NaN],
      [4, Infinity],
      [NaN, 1],
      [Infinity, 1],
    ])
      expect(within(-1, t, E), `t = ${t}, E = ${E}`).toBe(false);
  });

  test('sphere and triangle: t = ∞ is not a root at 2¹⁰²⁴ (∞’s bits read as a number are 2¹⁰²⁴)', () => {
    // e = 0, d = (0, 0, ½), c = (0, 0, 1.5·2¹⁰²²), R = 2¹⁰²¹: roots 2¹⁰²³ and 2¹⁰²⁴ exactly.
    const far = ray([0, 0, 0], [0, 0, 0.5]),
      big = ball([0, 0, 1.5 * 2 ** 1022], 2 ** 1021);
    expect(sphereRootWithin(far, 0, big, 0, -1, 2 ** 1023, 0)).toBe(true);
    expect(sphereRootWithin(far, 0, big, 0, 1, Number.MAX_VALUE, 2 ** 971)).toBe(true);
    expect(sphereRootWithin(far, 0, big, 0, 1, Infinity, 0)).toBe(false);
    // the plane z = 2¹⁰²³, met at t* = 2¹⁰²⁴
    const high = new Float64Array([-1, -1, 2 ** 1023, 2, -1, 2 ** 1023, -1, 2, 2 ** 1023]);
    expect(triangleTWithin(far, 0, high, 0, Number.MAX_VALUE, 2 ** 971)).toBe(true);
    expect(triangleTWithin(far, 0, high, 0, Infinity, 0)).toBe(false);
  });

  test('the exact triangle trace: front face only for det > 0 (a parallel ray, det = 0, is neither front nor a hit)', () => {
    const tr = (d: number[]) =>
      traceTriangle(
        { origin: { x: 0.25, y: 0.25, z: 1 }, direction: { x: d[0], y: d[1], z: d[2] } },
        { a: { x: 0, y: 0, z: 0 }, b: { x: 1, y: 0, z: 0 }, c: { x: 0, y: 1, z: 0 } },
        { method: 'exact' },
      );
    const parallel = tr([1, 0, 0]);
    expect([parallel.det, parallel.frontFace, parallel.hit]).toEqual([0, false, false]);
    expect([tr([0, 0, -1]).frontFace, tr([0, 0, 1]).frontFace]).toEqual([true, false]);
  });

  // T = (0, 0, 0), (1, 0, 0), (0, 1, 0) in z = 0, met from (¼, ¼, 1).
  const T = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  const tw = (e: number[], d: number[], t: number, E: number) => triangleTWithin(ray(e, d), 0, T, 0, t, E);
  test('triangle, from above and from below: at t*, on the margin, just past it', () => {
    for (const [e, d] of [
      [
        [0.25, 0.25, 1],
        [0, 0, -1],
      ],
      [
        [0.25, 0.25, -1],
        [0, 0, 1],
      ],
    ]) {
      const j = 2 ** -52;
      expect(tw(e, d, 1, 0)).toBe(true);
      expect(tw(e, d, 1 + j, j)).toBe(true);
      expect(tw(e, d, 1 + j, j / 2)).toBe(false);
      expect(tw(e, d, 1 - j / 2, j / 2)).toBe(true);
      expect(tw(e, d, 1 - j / 2, j / 4)).toBe(false);
    }
  });
  test('triangle, t* = 1/3, not a double: fl(1/3) lies 1.9·10⁻¹⁷ below it', () => {
    for (const [e, d] of [
      [
        [0.25, 0.25, 1],
        [0, 0, -3],
      ],
      [
        [0.25, 0.25, -1],
        [0, 0, 3],
      ],
    ]) {
      expect(tw(e, d, 1 / 3, 0)).toBe(false);
      expect(tw(e, d, 1 / 3, 2 ** -56)).toBe(false); // 1.4·10⁻¹⁷
      expect(tw(e, d, 1 / 3, 2 ** -55)).toBe(true); // 2.8·10⁻¹⁷
    }
  });
  test('triangle: parallel to the plane (above it or in it), a non-finite input, or a bad t or E: false', () => {
    expect(tw([0.25, 0.25, 1], [1, 0, 0], 1, 100)).toBe(false);
    expect(tw([0.25, 0.25, 0], [1, 0, 0], 1, 100), 'in the plane: n·(a − e) = 0 = n·d').toBe(false);
    expect(tw([0.25, 0.25, NaN], [0, 0, -1], 1, 100)).toBe(false);
    // ∞ read as a number would be 2¹⁰²⁴, and t* = 2¹⁰²⁴ lies within MAX_VALUE of MAX_VALUE
    expect(tw([0.25, 0.25, Infinity], [0, 0, -1], Number.MAX_VALUE, Number.MAX_VALUE)).toBe(false);
    for (const [t, E] of [
      [1, -1],
      [1, NaN],
      [1, Infinity],
      [NaN, 1],
      [-Infinity, 1],
    ])
      expect(tw([0.25, 0.25, 1], [0, 0, -1], t, E), `t = ${t}, E = ${E}`).toBe(false);
  });
});

// Cases the mutation run of exact.ts (docs/mutation.md) found no test for.
describe('exact.ts, the rest of its contract', () => {
  /** The sign of n/d − m·2^k (d > 0), exactly. */
  const cmp = (n: bigint, d: bigint, x: number, half: boolean) => {
    const [m, k] = decompose(x);
    // x (or, with half, x + ulp/2 as 2m + 1 over 2^(1 − k)): compare n·2^K with M·d.
    const M = half ? 2n * m + 1n : m,
      K = half ? k - 1 : k;
    const l = K >= 0 ? n : n << BigInt(-K),
      r = K >= 0 ? (M * d) << BigInt(K) : M * d;
    return l > r ? 1 : l < r ? -1 : 0;
  };
  test('ratToDouble is the nearest double, ties to even: 80-bit fractions scaled by 2⁻¹¹³⁰ … 2¹⁰²⁰ (underflow to 0, the subnormals and their edge, overflow to ∞)', () => {
    fc.assert(
      fc.property(
        fc.bigInt({ min: 1n, max: (1n << 80n) - 1n }),
        fc.bigInt({ min: 1n, max: (1n << 80n) - 1n }),
        fc.constantFrom(-1130, -1100, -1075, -1074, -1050, -1022, -1020, -1000, 0, 1000, 1020),
        fc.boolean(),
        (a, b, scale, tie) => {
          // n/d = a/b·2^scale, or, with tie, exactly halfway between two doubles near it.
          let n = scale >= 0 ? a << BigInt(scale) : a,
            d = scale >= 0 ? b : b << BigInt(-scale);
          if (tie) {
            const x0 = ratToDouble(n, d);
            if (!Number.isFinite(x0) || x0 === 0) return;
            const [m, k] = decompose(x0);
            // (2m + 1)·2^(k − 1): the midpoint above x0.
            n = k - 1 >= 0 ? (2n * m + 1n) << BigInt(k - 1) : 2n * m + 1n;
            d = k - 1 >= 0 ? 1n : 1n << BigInt(1 - k);
          }
          const x = ratToDouble(n, d);
          const msg = `${n}/${d}`;
          if (x === Infinity) {
            // overflow: n/d at least halfway past the largest double
            expect(cmp(n, d, Number.MAX_VALUE, true), msg).toBeGreaterThanOrEqual(0);
            return;
          }
          // n/d lies between the midpoints below and above x: x's lower midpoint is
          // the one above the double before x, so check against x's own halves.
          expect(cmp(n, d, x, true), msg).toBeLessThanOrEqual(0);
          if (x > 0) {
            const down = new Float64Array([x]);
            new BigUint64Array(down.buffer)[0] -= 1n;
            expect(cmp(n, d, down[0], true), msg).toBeGreaterThanOrEqual(0);
            // On a tie the even one: the last bit of x's significand is 0.
            if (cmp(n, d, down[0], true) === 0 || cmp(n, d, x, true) === 0)
              expect(decompose(x)[0] % 2n, `${msg}: a tie goes to even`).toBe(0n);
          }
        },
      ),
      { seed: 37, numRuns: 3000 },
    );
  });
  test('ratToDouble: d = 0 is NaN; a negative overflow is −∞', () => {
    expect(ratToDouble(1n, 0n)).toBeNaN();
    expect(ratToDouble(-(1n << 1024n), 1n)).toBe(-Infinity);
    expect(ratToDouble(1n << 1024n, -1n)).toBe(-Infinity);
  });
  test('isqrt of a negative number throws a RangeError that says so', () => {
    expect(() => isqrt(-1n)).toThrow(new RangeError('isqrt of a negative number'));
  });
  test('sphere steps, inputs whose common scale is a positive power of two (2⁵) and fractions (2⁻⁵⁴)', () => {
    const tr = (e: number[], d: number[], R: number) => exactTrace(e, d, [0, 0, 0], R);
    // e = (0, 2⁵⁷, 2⁶⁰), d = (0, 0, −2⁶⁰), R = 2⁵⁸: A = 2¹²⁰, B = −2¹²¹,
    // C = 2¹²⁰ + 2¹¹⁴ − 2¹¹⁶, B² − 4AC = 3·2²³⁶, |l| = 2⁵⁷; all exact in double.
    const big = tr([0, 2 ** 57, 2 ** 60], [0, 0, -(2 ** 60)], 2 ** 58);
    expect([big.A, big.B, big.C, big.discriminant, big.perpDistance, big.hit]).toEqual([
      2 ** 120,
      -(2 ** 121),
      2 ** 120 + 2 ** 114 - 2 ** 116,
      3 * 2 ** 236,
      2 ** 57,
      true,
    ]);
    // e = (0, 0.5, 2.5), d = (0, 0, −1), R = 1: A = 1, B = −5, C = 5.5, B² − 4AC = 3, |l| = 0.5.
    const small = tr([0, 0.5, 2.5], [0, 0, -1], 1);
    expect([small.A, small.B, small.C, small.discriminant, small.perpDistance]).toEqual([1, -5, 5.5, 3, 0.5]);
  });
  test('|l| where the integers’ common scale drops or needs bits: a direction of 2⁻⁶⁰, a significand of 53 ones at 2⁶⁰', () => {
    const tr = (e: number[], d: number[], R: number) => exactTrace(e, d, [0, 0, 0], R);
    // Scale 2⁻⁶⁰ (d = (0, 0, −2⁻⁶⁰), e's x = 2⁻⁶⁰ the smallest inputs): A·ff − h² is
    // the integer 1, which a right shift by 120 would turn into 0. |l| = 2⁻⁶⁰.
    expect(tr([2 ** -60, 0, 2.5], [0, 0, -(2 ** -60)], 1).perpDistance).toBe(2 ** -60);
    // Scale 2⁶⁰ (d's z = −(2⁵³ − 1)·2⁶⁰ the smallest exponent): A is (2⁵³ − 1)², which
    // a right shift by 120 would turn into 0 (and |l| into NaN). |l| = 2¹²⁰.
    const wide = tr([2 ** 120, 0, 2 ** 125], [0, 0, -(2 ** 53 - 1) * 2 ** 60], 2 ** 123);
    expect([wide.perpDistance, wide.hit]).toEqual([2 ** 120, true]);
  });
  test('a root 2⁻⁴⁰⁷ from a rounding midpoint takes Ziv’s second step (the first bracket, 2⁻³³⁷ wide, straddles the midpoint)', () => {
    // d = (0, 0, −1), c = (0, 0, −1), e = (x, 0, z): t = f_z ∓ √(R² − x²) with f_z = z + 1.
    // √(R² − x²) = R − x²/(2R) − x⁴/(8R³) − …, so with x = 2¹²⁴ and R = 2³⁰⁰ the front
    // root is t0 = 1 + 2⁻⁵³ + 2⁻⁴⁰⁷ + …: just above the midpoint of 1 and 1 + 2⁻⁵², so it
    // rounds up. The first bracket (k = 128 + bitLength(A) = 233 bits, A = 2¹⁰⁴) is
    // 2⁻³³⁷ wide and holds the midpoint: its ends round apart, and only k = 466 decides.
    const tr = (z: number, R: number) => exactTrace([2 ** 124, 0, z], [0, 0, -1], [0, 0, -1], R);
    const front = tr(2 ** 300, 2 ** 300);
    expect([front.t0, front.t]).toEqual([1 + 2 ** -52, 1 + 2 ** -52]);
    // From inside (z = −2³⁰¹, R = 2³⁰¹): the back root t1 = 1 − 2⁻⁵⁴ − 2⁻⁴¹⁰ − … lies just
    // below the midpoint of 1 − 2⁻⁵³ and 1, and rounds down.
    const back = tr(-(2 ** 301), 2 ** 301);
    expect([back.t1, back.t]).toEqual([1 - 2 ** -53, 1 - 2 ** -53]);
  }, 10_000);
  test('the judge at a tangent: σ = −1 and σ = +1 both name the one root', () => {
    // e = (0, 1, 5), d = (0, 0, −1) grazes the unit sphere at t = 5 (B² − 4AC = 0).
    const r = new Float64Array([0, 1, 5, 0, 0, -1]),
      unit = new Float64Array([0, 0, 0, 1]);
    for (const sigma of [-1, 1] as const) {
      expect(sphereRootWithin(r, 0, unit, 0, sigma, 5, 0), `σ = ${sigma}`).toBe(true);
      expect(sphereRootWithin(r, 0, unit, 0, sigma, 5 + 2 ** -50, 2 ** -51), `σ = ${sigma}`).toBe(false);
    }
  });
  test('sphereExact and triangleExact count the hits of a batch', () => {
    const rays = new Float64Array([0, 0, 5, 0, 0, -1, 0, 5, 5, 0, 0, -1, 0, 0.5, 5, 0, 0, -1]);
    const spheres = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const out = new Float64Array(3);
    expect(sphereExact(rays, spheres, out, 3, 0, Infinity)).toBe(2);
    expect(out[1]).toBe(Infinity);
    const down = new Float64Array([0.25, 0.25, 1, 0, 0, -1, 2, 2, 1, 0, 0, -1, 0.5, 0.25, 1, 0, 0, -1]);
    const tris = new Float64Array(27);
    for (let k = 0; k < 3; k++) tris.set([0, 0, 0, 1, 0, 0, 0, 1, 0], 9 * k);
    expect(triangleExact(down, tris, out, 3, 0, Infinity, false)).toBe(2);
    expect([...out]).toEqual([1, Infinity, 1]);
  });
  test('triangleDegenerateExact: collinear or repeated vertices; a normal along one axis is not degenerate', () => {
    const deg = (v: number[]) => triangleDegenerateExact(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    expect(deg([1, 1, 1, 2, 2, 2, 3, 3, 3])).toBe(true);
    expect(deg([1, 2, 3, 1, 2, 3, 0, 5, -1])).toBe(true);
    expect(deg([0.1, 0.2, 0.3, 0.1, 0.2, 0.3, 0.1, 0.2, 0.3])).toBe(true);
    // all three at the origin: every coordinate 0, so no common scale to take from them
    expect(deg([0, 0, 0, 0, 0, 0, 0, 0, 0])).toBe(true);
    // normals (1, 0, 0), (0, 1, 0), (0, 0, 1): the triangle in a coordinate plane
    expect(deg([5, 0, 0, 5, 1, 0, 5, 0, 1])).toBe(false);
    expect(deg([0, 5, 0, 0, 5, 1, 1, 5, 0])).toBe(false);
    expect(deg([0, 0, 5, 1, 0, 5, 0, 1, 5])).toBe(false);
    // the doubles of COLLINEAR in lanes.test.ts: parallel in float64 arithmetic, not exactly
    expect(deg([2, 1, 0.1, 1.25, 1.75, -0.9, 0.5, 2.5, -1.9])).toBe(false);
  });
});
