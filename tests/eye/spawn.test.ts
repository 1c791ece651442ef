// Shadow-ray spawning: the hit point's error bound holds (checked exactly, in
// BigInt), the error-bounded offset never self-intersects on the surface-spawn
// family while the raw point with tMin 0 does, and the next-float steps.
import { describe, expect, test } from 'vitest';
import { decompose, traceSphere, type Precision, type SphereMethod } from '../../src/math';
import {
  createSurfacePoint,
  gammaN,
  nextDouble,
  nextFloat32,
  offsetOrigin,
  sphereSurfacePoint,
  triangleSurfacePoint,
  unitRoundoff,
} from '../../src/eye/spawn';
import { sphereFamilies } from '../../src/bench/hardcases';
import { prng } from '../../src/bench/scene';

/** Doubles as BigInts at one common scale 2^1100 (every finite double is an integer there). */
const K = 1100n;
function big(x: number): bigint {
  const [m, k] = decompose(x);
  return m << (BigInt(k) + K);
}
const babs = (x: bigint) => (x < 0n ? -x : x);

describe('next representable numbers', () => {
  test.each([
    [1, 1, 1 + 2 ** -52],
    [1, -1, 1 - 2 ** -53],
    [-1, 1, -1 + 2 ** -53],
    [-1, -1, -1 - 2 ** -52],
    [0, 1, Number.MIN_VALUE],
    [-0, -1, -Number.MIN_VALUE],
    [Number.MIN_VALUE, -1, 0],
    [Number.MAX_VALUE, 1, Infinity],
    // The low 32 bits all ones: the carry reaches the high word.
    [1 + (2 ** 32 - 1) * 2 ** -52, 1, 1 + 2 ** -20],
    [1 + 2 ** -20, -1, 1 + (2 ** 32 - 1) * 2 ** -52],
    [Infinity, 1, Infinity],
  ] as const)('nextDouble(%d, %d) = %d', (x, s, want) => {
    expect(nextDouble(x, s)).toBe(want);
  });
  test('nextDouble of NaN is NaN', () => expect(nextDouble(NaN, 1)).toBeNaN());
  test.each([
    [1, 1, 1 + 2 ** -23],
    [1, -1, 1 - 2 ** -24],
    [-2, 1, -2 + 2 ** -23],
    [0, -1, -(2 ** -149)],
    [Math.fround(0.1), 1, Math.fround(0.1) + 2 ** -27],
  ] as const)('nextFloat32(%d, %d) = %d', (x, s, want) => {
    expect(nextFloat32(x, s)).toBe(want);
  });
});

/** Distance range (squared) from c to the box [p − err, p + err], exactly. */
function boxDistance2(p: number[], err: number[], c: number[]): [bigint, bigint] {
  let lo = 0n,
    hi = 0n;
  for (let i = 0; i < 3; i++) {
    const a = big(p[i]) - big(err[i]) - big(c[i]),
      b = big(p[i]) + big(err[i]) - big(c[i]);
    const near = a <= 0n && b >= 0n ? 0n : babs(a) < babs(b) ? babs(a) : babs(b);
    const far = babs(a) > babs(b) ? babs(a) : babs(b);
    lo += near * near;
    hi += far * far;
  }
  return [lo, hi];
}

describe('the hit point error bounds hold (exactly)', () => {
  test.each(['float64', 'float32'] as const)(
    'sphere, %s: the error box around the projected point meets the sphere',
    (precision) => {
      const r = precision === 'float32' ? Math.fround : (x: number) => x;
      const rnd = prng(7);
      const sp = createSurfacePoint();
      let misses = 0,
        tight = 0;
      for (let k = 0; k < 3000; k++) {
        const R = r(10 ** (-2 + 4 * rnd()));
        const c = [0, 1, 2].map(() => r((rnd() - 0.5) * 10 ** (4 * rnd())));
        const dir = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
        const l = Math.hypot(dir[0], dir[1], dir[2]);
        // A point near the surface, as a hit point is: off by up to 10⁻⁴ R.
        const f = 1 + (rnd() - 0.5) * 2e-4;
        const p = [0, 1, 2].map((i) => r(c[i] + (dir[i] / l) * R * f));
        sphereSurfacePoint(new Float64Array(p), 0, new Float64Array([...c, R]), 0, precision, sp);
        const [lo, hi] = boxDistance2([sp.x, sp.y, sp.z], [sp.errX, sp.errY, sp.errZ], c);
        const R2 = big(R) * big(R);
        if (!(lo <= R2 && R2 <= hi)) misses++;
        // The box is not absurdly large: a tenth of the bound would miss somewhere.
        const [lo2, hi2] = boxDistance2([sp.x, sp.y, sp.z], [sp.errX / 10, sp.errY / 10, sp.errZ / 10], c);
        if (!(lo2 <= R2 && R2 <= hi2)) tight++;
      }
      expect(misses).toBe(0);
      expect(tight).toBeGreaterThan(0);
    },
  );

  test.each(['float64', 'float32'] as const)(
    'triangle, %s: the error box around α·a + β·b + γ·c meets the plane',
    (precision) => {
      const r = precision === 'float32' ? Math.fround : (x: number) => x;
      const rnd = prng(8);
      const sp = createSurfacePoint();
      const tri = new Float64Array(9);
      let misses = 0;
      for (let k = 0; k < 3000; k++) {
        const s = 10 ** (4 * rnd() - 1);
        const off = (rnd() - 0.5) * 10 ** (5 * rnd());
        for (let i = 0; i < 9; i++) tri[i] = r(off + (rnd() - 0.5) * s);
        const beta = r(rnd()),
          gamma = r(rnd() * (1 - beta));
        triangleSurfacePoint(new Float64Array([beta]), new Float64Array([gamma]), 0, tri, 0, precision, sp);
        // n = (b − a) × (c − a) exactly; the box meets the plane iff n·(corner − a) takes both signs (or 0).
        const A = [0, 1, 2].map((i) => big(tri[i])),
          B = [3, 4, 5].map((i) => big(tri[i])),
          C = [6, 7, 8].map((i) => big(tri[i]));
        const e1 = [0, 1, 2].map((i) => B[i] - A[i]),
          e2 = [0, 1, 2].map((i) => C[i] - A[i]);
        const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        const p = [sp.x, sp.y, sp.z].map(big),
          err = [sp.errX, sp.errY, sp.errZ].map(big);
        // min and max of n·(x − a) over the box: n·(p − a) ∓ Σ|nᵢ|errᵢ.
        let mid = 0n,
          spread = 0n;
        for (let i = 0; i < 3; i++) {
          mid += n[i] * (p[i] - A[i]);
          spread += babs(n[i]) * err[i];
        }
        if (!(mid - spread <= 0n && mid + spread >= 0n)) misses++;
      }
      expect(misses).toBe(0);
    },
  );
});

describe('surface-spawn family: the error-bounded offset never self-intersects, tMin 0 does', () => {
  const fam = sphereFamilies(400).find((f) => f.id === 'surface-spawn')!;
  const combos: [SphereMethod, Precision][] = [
    ['textbook', 'float64'],
    ['stable', 'float64'],
    ['robust', 'float64'],
    ['textbook', 'float32'],
    ['stable', 'float32'],
  ];
  const sp = createSurfacePoint();
  const o = new Float64Array(3);

  test.each(combos)('%s, %s', (method, precision) => {
    const r = precision === 'float32' ? Math.fround : (x: number) => x;
    let selfRaw = 0,
      selfOffset = 0,
      outward = 0,
      inward = 0;
    for (let k = 0; k < fam.rays.length / 6; k++) {
      const e = [...fam.rays.subarray(6 * k, 6 * k + 3)];
      const d = [...fam.rays.subarray(6 * k + 3, 6 * k + 6)];
      const c = [...fam.spheres.subarray(4 * k, 4 * k + 3)];
      const R = fam.spheres[4 * k + 3];
      // The family's origin is a point of the surface as rounded: a hit point.
      // Outward: d·(e − c) > 0, the ray leaves the sphere; exactly, it meets it nowhere ahead.
      // Inward: it meets the far side, at t = 2R·cos θ/|d| with cos θ = −d̂·n̂.
      const dn = (d[0] * (e[0] - c[0]) + d[1] * (e[1] - c[1]) + d[2] * (e[2] - c[2])) / R;
      const out = dn > 0;
      if (out) outward++;
      else inward++;
      const dl = Math.hypot(d[0], d[1], d[2]);
      const farT = (2 * R * Math.abs(dn)) / (dl * dl);
      // A self-intersection: a hit leaving outward, or a hit short of the far side leaving inward.
      const selfHit = (hit: boolean, t: number) => hit && (out || t < 0.5 * farT);
      const sphere = { center: { x: c[0], y: c[1], z: c[2] }, radius: R };
      const dir = { x: d[0], y: d[1], z: d[2] };
      const raw = traceSphere({ origin: { x: r(e[0]), y: r(e[1]), z: r(e[2]) }, direction: dir }, sphere, {
        method,
        precision,
      });
      if (selfHit(raw.hit, raw.t)) selfRaw++;
      // Leaving outward: along +n; inward: along −n.
      sphereSurfacePoint(fam.rays, 6 * k, fam.spheres, 4 * k, precision, sp);
      offsetOrigin(sp, out ? 1 : -1, precision, o, 0);
      const off = traceSphere({ origin: { x: o[0], y: o[1], z: o[2] }, direction: dir }, sphere, { method, precision });
      if (selfHit(off.hit, off.t)) selfOffset++;
      // Inward the offset ray still finds the far side.
      if (!out) expect(off.hit, `case ${k}`).toBe(true);
    }
    expect(outward).toBeGreaterThan(150);
    expect(inward).toBeGreaterThan(150);
    expect(selfOffset).toBe(0);
    // robust decides exactly: from the raw point it self-hits only where the rounded point is inside.
    expect(selfRaw).toBeGreaterThan(method === 'robust' ? 0 : 40);
  });
});

describe('the offset', () => {
  test('moves past the box along n and rounds away: δ = Σ|nᵢ|errᵢ', () => {
    const p = createSurfacePoint();
    Object.assign(p, { x: 1, y: 2, z: -3, errX: 1e-15, errY: 2e-15, errZ: 0, nx: 0.6, ny: -0.8, nz: 0 });
    const o = new Float64Array(3);
    offsetOrigin(p, 1, 'float64', o, 0);
    const delta = 0.6 * 1e-15 + 0.8 * 2e-15;
    expect(o[0]).toBe(nextDouble(1 + delta * 0.6, 1));
    expect(o[1]).toBe(nextDouble(2 - delta * 0.8, -1));
    expect(o[2]).toBe(-3);
    // float32: the origin is a float32 number, one float32 step beyond.
    offsetOrigin(p, 1, 'float32', o, 0);
    expect(o[0]).toBe(1 + 2 ** -23);
    expect(o[1]).toBe(2 - 2 ** -23);
    expect(Math.fround(o[1])).toBe(o[1]);
  });
  test('γ(n) and u', () => {
    expect(unitRoundoff('float64')).toBe(2 ** -53);
    expect(unitRoundoff('float32')).toBe(2 ** -24);
    expect(gammaN(7, 2 ** -24)).toBeCloseTo((7 * 2 ** -24) / (1 - 7 * 2 ** -24), 20);
  });
});
