// The common slips (src/math/slips.ts), each worked by hand: the slip's wrong
// value beside the right one, on rays where the numbers are exact.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { computeSlips, createSlips, createTriangleTrace, traceSphere, traceTriangle } from '../../src/math';
import type { Ray, Sphere, Triangle, TriangleTrace } from '../../src/math';
import { triangleCase, toRay, toTriangle } from './generators';
import { ray, sphere, tri, v } from './helpers';

// The triangle of every case here: the unit right triangle in z = 0, front face towards +z.
const T: Triangle = tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0));
const S: Sphere = sphere(v(0, 0, 0), 1);

function slips(r: Ray, s: Sphere, t: Triangle, opts: { tMin?: number; cull?: boolean } = {}) {
  const tMin = opts.tMin ?? 0;
  const st = traceSphere(r, s, { method: 'stable', tMin });
  const cramer = traceTriangle(r, t, { method: 'cramer', tMin, cullBackfaces: opts.cull ?? false });
  return { out: computeSlips(r, s, t, st, cramer, tMin, createSlips()), st, cramer };
}

test('a fresh Slips holds NaN and false until computed', () => {
  const s = createSlips();
  for (const x of [
    s.inwardNormal.x,
    s.inwardNormal.y,
    s.inwardNormal.z,
    s.rootArgWithoutR2,
    s.tWithoutR2,
    s.tWrongSign,
  ])
    expect(x).toBeNaN();
  expect([s.insideWithAlpha, s.insideRight, s.unguardedHit]).toEqual([false, false, false]);
});

describe('the inward normal', () => {
  test('c = (1, 1, 1), R = 3, e = (3, 5, 5), d = −(1, 2, 2): hit (2, 3, 3) at t = 1; the slip is the right normal negated', () => {
    // f = (2, 4, 4), A = 9, h = −18, C = 27, l = 0: roots C/q = 27/27 = 1 and q/A = 3, all exact
    const { out, st } = slips(ray(v(3, 5, 5), v(-1, -2, -2)), sphere(v(1, 1, 1), 3), T);
    expect(st.t).toBe(1);
    expect(st.point).toEqual({ x: 2, y: 3, z: 3 });
    expect(st.normal).toEqual({ x: 1 / 3, y: 2 / 3, z: 2 / 3 });
    expect(out.inwardNormal).toEqual({ x: -1 / 3, y: -2 / 3, z: -2 / 3 });
  });
  test('e = (0, 0, −5), d = +z, unit sphere: hit at (0, 0, −1), right normal (0, 0, −1), slip (0, 0, 1)', () => {
    const { out, st } = slips(ray(v(0, 0, -5), v(0, 0, 1)), S, T);
    expect(st.t).toBe(4);
    expect(st.normal).toEqual({ x: 0, y: 0, z: -1 });
    expect(out.inwardNormal).toEqual({ x: 0, y: 0, z: 1 });
  });
  test('a miss has no normal: NaN', () => {
    const { out } = slips(ray(v(0, 2, -5), v(0, 0, 1)), S, T);
    expect(out.inwardNormal.x).toBeNaN();
    expect(out.inwardNormal.y).toBeNaN();
    expect(out.inwardNormal.z).toBeNaN();
  });
  test('the radius divides: R = 2 at (3, 0, 0), e = (3, 0, −5): hit (3, 0, −2), slip (0, 0, 1)', () => {
    const { out, st } = slips(ray(v(3, 0, -5), v(0, 0, 1)), sphere(v(3, 0, 0), 2), T);
    expect(st.t).toBe(3);
    expect(out.inwardNormal).toEqual({ x: 0, y: 0, z: 1 });
  });
});

describe('−R² pulled out of the root', () => {
  test('through the centre: e = c + (0, 0, −5), d = +z, R = 1: the slip’s root argument is 0 and t = 6, not 4', () => {
    // f = (0, 0, −5), d·f = −5, (d·f)² − (d·d)(f·f) = 25 − 25 = 0; t = (5 − √0 + 1)/1
    const { out, st } = slips(ray(v(1, 2, -2), v(0, 0, 1)), sphere(v(1, 2, 3), 1), T);
    expect(out.rootArgWithoutR2).toBe(0);
    expect(out.tWithoutR2).toBe(6);
    expect(st.t).toBe(4);
  });
  test('off the centre: e = (0.5, 0, −5): argument 25 − 25.25 = −0.25, no root; the right t is 5 − √0.75', () => {
    const { out, st } = slips(ray(v(0.5, 0, -5), v(0, 0, 1)), S, T);
    expect(out.rootArgWithoutR2).toBe(-0.25);
    expect(out.tWithoutR2).toBeNaN();
    expect(st.t).toBeCloseTo(5 - Math.sqrt(0.75), 15);
  });
  test('d = (3, 4, 0), f = (−6, −8, 0), R = 5: d·f = −50, argument 2500 − 25·100 = 0, t = (50 + 25)/25 = 3, not 1', () => {
    const { out, st } = slips(ray(v(-5, -6, 2), v(3, 4, 0)), sphere(v(1, 2, 2), 5), T);
    expect(out.rootArgWithoutR2).toBe(0);
    expect(out.tWithoutR2).toBe(3);
    expect(st.t).toBe(1);
  });
  test('d not unit: d = (0, 0, 2), R = 2: argument 100 − 4·25 = 0, t = (10 + 4)/4 = 3.5, not 1.5', () => {
    const { out, st } = slips(ray(v(0, 0, -5), v(0, 0, 2)), sphere(v(0, 0, 0), 2), T);
    expect(out.rootArgWithoutR2).toBe(0);
    expect(out.tWithoutR2).toBe(3.5);
    expect(st.t).toBe(1.5);
  });
  test('Cauchy–Schwarz: the argument is never positive (beyond rounding) on the generator’s rays', () => {
    fc.assert(
      fc.property(triangleCase, ({ e, d }) => {
        const r = toRay(e, d);
        const { out } = slips(r, S, T);
        const f2 = e[0] ** 2 + e[1] ** 2 + e[2] ** 2,
          d2 = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
        // (d·f)² ≤ (d·d)(f·f): the computed difference is within a few roundings of ≤ 0
        expect(out.rootArgWithoutR2).toBeLessThanOrEqual(8 * 2 ** -53 * d2 * f2);
      }),
      { seed: 31, numRuns: 200 },
    );
  });
});

describe('Cramer’s t without its minus sign', () => {
  test('e = (¼, ¼, 2), d = −z: M = −1 and t = 2 by hand; the slip says −2', () => {
    // a = −1, b = c = 0; d = 0, e = −1, f = 0; g, h, i = 0, 0, −1; j = k = −¼, l = −2.
    // M = a(ei − hf) = −1·1 = −1; t = −[e(jc − al)]/M = −[(−1)(−2)]/(−1) = 2.
    const { out, cramer } = slips(ray(v(0.25, 0.25, 2), v(0, 0, -1)), S, T);
    expect(cramer.M).toBe(-1);
    expect(cramer.t).toBe(2);
    expect(cramer.beta).toBe(0.25);
    expect(cramer.gamma).toBe(0.25);
    expect(out.tWrongSign).toBe(-2);
  });
  test('always the right t negated, bit for bit, where M ≠ 0', () => {
    fc.assert(
      fc.property(triangleCase, (k) => {
        const { out, cramer } = slips(toRay(k.e, k.d), S, toTriangle(k.a, k.b, k.c));
        if (cramer.M !== 0) expect(out.tWrongSign).toBe(-cramer.tPlane);
      }),
      { seed: 32, numRuns: 300 },
    );
  });
});

/** A cramer trace with the given barycentrics (the inside tests read only these). */
function bary(beta: number, gamma: number, alpha: number): TriangleTrace {
  const t = createTriangleTrace();
  t.beta = beta;
  t.gamma = gamma;
  t.alpha = alpha;
  return t;
}

describe('the inside test with α for γ', () => {
  const r = ray(v(0, 0, -5), v(0, 0, 1));
  const st = traceSphere(r, S);
  const inside = (b: number, g: number, a = 1 - b - g) => {
    const o = computeSlips(r, S, T, st, bary(b, g, a), 0, createSlips());
    return [o.insideWithAlpha, o.insideRight];
  };
  test('clearly inside (¼, ¼) and clearly outside (γ = −¼, β = 2): both tests agree', () => {
    expect(inside(0.25, 0.25)).toEqual([true, true]);
    expect(inside(0.5, -0.25)).toEqual([false, false]);
    expect(inside(2, 0.25)).toEqual([false, false]);
    expect(inside(-0.25, 0.5)).toEqual([false, false]);
  });
  test('on the edges themselves (β = 0, γ = 0, β + γ = 1, α = 0): inside for both, a closed triangle', () => {
    expect(inside(0, 0.5)).toEqual([true, true]);
    expect(inside(0.5, 0)).toEqual([true, true]);
    expect(inside(0.25, 0.75)).toEqual([true, true]);
    expect(inside(0, 0)).toEqual([true, true]);
  });
  test('β + γ = 1.25 with α = −¼: outside for both (the sum, not the difference, is tested)', () => {
    expect(inside(0.75, 0.5)).toEqual([false, false]);
  });
  test('at an edge only the rounding differs: β = ½, γ = −10⁻¹⁷, α = ½ as rounded — the slip says inside', () => {
    // β + α = 1 ≤ 1 although γ < 0: the slip tests γ ≥ 0 through 1 − β − γ, which rounded
    expect(inside(0.5, -1e-17, 0.5)).toEqual([true, false]);
  });
});

describe('M = 0 without a guard', () => {
  test('a ray in the triangle’s plane: every quotient 0/0 = NaN, the unguarded test says hit, the guarded miss', () => {
    // e = (¼, ¼, 0), d = +x: ei − hf = gf − di = 0, dh − eg = 1, M = c·1 = 0; l = 0, so every numerator is 0
    const { out, cramer } = slips(ray(v(0.25, 0.25, 0), v(1, 0, 0)), S, T);
    expect(cramer.M).toBe(0);
    expect(cramer.hit).toBe(false);
    expect(out.unguardedHit).toBe(true);
  });
  test('parallel above the plane: β = −1/0 = −∞ fails β ≥ 0 even unguarded: both miss', () => {
    const { out, cramer } = slips(ray(v(0.25, 0.25, 1), v(1, 0, 0)), S, T);
    expect(cramer.M).toBe(0);
    expect(out.unguardedHit).toBe(false);
    expect(cramer.hit).toBe(false);
  });
  test('a culled back face (M = 1 > 0): both miss — culling, not the guard, rejects it', () => {
    const { out, cramer } = slips(ray(v(0.25, 0.25, -2), v(0, 0, 1)), S, T, { cull: true });
    expect(cramer.M).toBe(1);
    expect(cramer.culled).toBe(true);
    expect(cramer.hit).toBe(false);
    expect(out.unguardedHit).toBe(false);
    // without culling, the same back face is a hit either way
    const open = slips(ray(v(0.25, 0.25, -2), v(0, 0, 1)), S, T);
    expect(open.cramer.hit).toBe(true);
    expect(open.out.unguardedHit).toBe(true);
  });
  test('beyond tMax or before tMin: both miss', () => {
    const r = ray(v(0.25, 0.25, 2), v(0, 0, -1)); // t = 2
    const st = traceSphere(r, S);
    const far = traceTriangle(r, T, { method: 'cramer', tMax: 1 });
    expect(far.hit).toBe(false);
    expect(computeSlips(r, S, T, st, far, 0, createSlips(), 1).unguardedHit).toBe(false);
    expect(slips(r, S, T, { tMin: 3 }).out.unguardedHit).toBe(false);
  });
  test('wherever M ≠ 0 (either culling), the unguarded verdict is the guarded one', () => {
    fc.assert(
      fc.property(triangleCase, fc.boolean(), (k, cull) => {
        const { out, cramer } = slips(toRay(k.e, k.d), S, toTriangle(k.a, k.b, k.c), { cull });
        if (cramer.M !== 0) expect(out.unguardedHit).toBe(cramer.hit);
      }),
      { seed: 33, numRuns: 300 },
    );
  });
  test('M = 0 on integer triangles and rays: the unguarded verdict from quotients ±∞ or NaN, numerators by triple products', () => {
    // Cramer's system [a − b, a − c, d](β, γ, t) = a − e: β = det(a − e, a − c, d)/M,
    // γ = det(a − b, a − e, d)/M, t = det(a − b, a − c, a − e)/M, M = det(a − b, a − c, d).
    // Small integers: every product and sum is exact, and d = n × w makes M = 0 exactly.
    const det = (p: number[], q: number[], r: number[]) =>
      p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
    const int = fc.integer({ min: -3, max: 3 });
    const vec = fc.tuple(int, int, int);
    const seen = new Set<string>();
    fc.assert(
      fc.property(
        vec,
        vec,
        vec,
        vec,
        vec,
        fc.constantFrom(0, 1),
        fc.constantFrom(Number.MAX_VALUE, 2),
        (a, b, c, w, e, tMin, tMax) => {
          const sub = (p: number[], q: number[]) => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
          const cr = (p: number[], q: number[]) => [
            p[1] * q[2] - p[2] * q[1],
            p[2] * q[0] - p[0] * q[2],
            p[0] * q[1] - p[1] * q[0],
          ];
          const n = cr(sub(b, a), sub(c, a));
          const d = cr(n, w);
          if (n.every((x) => x === 0) || d.every((x) => x === 0)) return;
          const r = ray(v(e[0], e[1], e[2]), v(d[0], d[1], d[2]));
          const t3 = tri(v(a[0], a[1], a[2]), v(b[0], b[1], b[2]), v(c[0], c[1], c[2]));
          const st = traceSphere(r, S);
          const cramer = traceTriangle(r, t3, { method: 'cramer', tMin, tMax });
          expect(cramer.M === 0).toBe(true); // +0 or −0
          expect(cramer.hit).toBe(false);
          const inv = 1 / cramer.M; // ±∞, with the sign of the zero the kernel computed
          const ab = sub(a, b),
            ac = sub(a, c),
            ae = sub(a, e);
          const ub = det(ae, ac, d) * inv,
            ug = det(ab, ae, d) * inv,
            ut = det(ab, ac, ae) * inv;
          const want = !(ub < 0 || ug < 0 || ub + ug > 1 || ut < tMin || ut > tMax);
          seen.add(`${want} ${Math.sign(ub)} ${Math.sign(ug)} ${Math.sign(ut)}`);
          expect(computeSlips(r, S, t3, st, cramer, tMin, createSlips(), tMax).unguardedHit).toBe(want);
        },
      ),
      { seed: 34, numRuns: 600 },
    );
    // hits and misses, and quotients of every sign and NaN, were met
    expect([...seen].some((k) => k.startsWith('true'))).toBe(true);
    expect([...seen].some((k) => k.startsWith('false'))).toBe(true);
    expect(seen.size).toBeGreaterThan(8);
  });
  test('bad input (M is NaN): no slip is blamed on the guard', () => {
    const { out, cramer } = slips(ray(v(NaN, 0, 1), v(0, 0, -1)), S, T);
    expect(cramer.invalid).toBeDefined();
    expect(out.unguardedHit).toBe(false);
  });
});
