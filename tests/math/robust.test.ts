// robust's tiers, seen from the trace: which one decided, on rays whose answer
// is known by hand; the maxUlps option and its errors. (The certificates
// themselves, at their thresholds and on every family, are held in
// robust-certificates.test.ts and the fuzz tests.)
import { describe, expect, test } from 'vitest';
import { intersectSpheres, intersectTriangles, traceSphere, traceTriangle, ulpDistance } from '../../src/math';
import { sphereRobust } from '../../src/math/robust';
import { triangleRobust } from '../../src/math/robustTriangle';

const v = (x: number, y: number, z: number) => ({ x, y, z });
const ray = (e: [number, number, number], d: [number, number, number]) => ({ origin: v(...e), direction: v(...d) });

describe('robust sphere', () => {
  const unit = { center: v(0, 0, 0), radius: 1 };
  test('a clear miss is decided in double', () => {
    const t = traceSphere(ray([0, 3, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.hit).toBe(false);
    expect(t.decidedBy).toBe('double');
  });
  test("two hits: stable's t = 4 exactly, certified in double by its residual (P(4) = 0, so E is only P's evaluation bound)", () => {
    const t = traceSphere(ray([0, 0, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.hit).toBe(true);
    expect(t.t).toBe(4);
    expect([t.t0, t.t1]).toEqual([4, 6]);
    expect(t.decidedBy).toBe('double');
    // |t − 4| ≤ E with E a few u·t (the residual's counted roundings over P′ + A·g = 4).
    expect(t.tBound).toBeGreaterThan(0);
    expect(t.tBound).toBeLessThan(16 * 2 ** -53 * 4);
    expect(t.tBoundUlps).toBeCloseTo(t.tBound / 2 ** -50, 12);
  });
  test("at maxUlps 1 the same hit is still tier 1's: compensated, its bound is 7u/2, under half an ulp of 4", () => {
    // S = |w|² = 1 and R² = 1: P's evaluation errs by about 7u (the squares' γ(4),
    // R²'s u, what compensation leaves, 2u); E = 2·7u/(2P′/2 + A·g) = 14u/4.
    const t = traceSphere(ray([0, 0, 5], [0, 0, -1]), unit, { method: 'robust', maxUlps: 1 });
    expect(t.t).toBe(4);
    expect(t.decidedBy).toBe('double');
    expect(t.tBoundUlps).toBeGreaterThan(0.4);
    expect(t.tBoundUlps).toBeLessThan(0.5);
  });
  test('R = 2 (t = 3): tier 1 bounds t to 1.76 ulps, enough at 4; at 1, tier 2: a Newton step whose rounding is exact (E ≪ 1 ulp)', () => {
    // S = R² = 4 makes P's evaluation error 4× larger against P′ = 2R = 4: E ≈ 28u·2/8 = 7u, 1.75 ulps of 3.
    const two = { center: v(0, 0, 0), radius: 2 };
    const t4 = traceSphere(ray([0, 0, 5], [0, 0, -1]), two, { method: 'robust' });
    expect([t4.t, t4.decidedBy]).toEqual([3, 'double']);
    expect(t4.tBoundUlps).toBeGreaterThan(1.5);
    expect(t4.tBoundUlps).toBeLessThan(2);
    const t1 = traceSphere(ray([0, 0, 5], [0, 0, -1]), two, { method: 'robust', maxUlps: 1 });
    expect(t1.t).toBe(3);
    expect(t1.decidedBy).toBe('double-double');
    expect(t1.tBoundUlps).toBeLessThan(0.01);
  });
  test('a tangent ray (|l| = R exactly) goes to exact, which hits at t = 5', () => {
    const t = traceSphere(ray([1, 0, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.decidedBy).toBe('exact');
    expect(t.hit).toBe(true);
    expect(t.t).toBe(5);
  });
  test('exact deciding reports half an ulp (a correctly rounded t)', () => {
    const t = traceSphere(ray([1, 0, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.tBound).toBe(0.5 * 2 ** -50);
    expect(t.tBoundUlps).toBe(0.5);
  });
  test('the other methods leave decidedBy undefined and tBound, tBoundUlps NaN; misses have NaN bounds', () => {
    for (const method of ['stable', 'textbook', 'exact'] as const) {
      const t = traceSphere(ray([0, 0, 5], [0, 0, -1]), unit, { method });
      expect(t.decidedBy).toBeUndefined();
      expect(t.tBound).toBeNaN();
      expect(t.tBoundUlps).toBeNaN();
    }
    const miss = traceSphere(ray([0, 3, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect([miss.tBound, miss.tBoundUlps]).toEqual([NaN, NaN]);
  });
});

describe('robust triangle', () => {
  const tri = { a: v(0, 0, 0), b: v(1, 0, 0), c: v(0, 1, 0) };
  test('a clear miss is decided in double', () => {
    const t = traceTriangle(ray([2, 2, 1], [0, 0, -1]), tri, { method: 'robust' });
    expect(t.hit).toBe(false);
    expect(t.decidedBy).toBe('double');
  });
  test('inside: t = 2 by tier 1 (certified edge signs, one Newton step on the split residual), exact β and γ', () => {
    const t = traceTriangle(ray([0.25, 0.5, 2], [0, 0, -1]), tri, { method: 'robust' });
    expect(t.hit).toBe(true);
    expect(t.t).toBe(2);
    expect([t.beta, t.gamma, t.alpha]).toEqual([0.25, 0.5, 0.25]);
    expect(t.decidedBy).toBe('double');
    expect(t.tBoundUlps).toBeLessThanOrEqual(4);
  });
  test('the same ray at maxUlps 1 still by tier 1: its roundings vanish here, so its bound is below one ulp', () => {
    const t = traceTriangle(ray([0.25, 0.5, 2], [0, 0, -1]), tri, { method: 'robust', maxUlps: 1 });
    expect(t.t).toBe(2);
    expect(t.decidedBy).toBe('double');
    expect(t.tBoundUlps).toBeLessThanOrEqual(1);
  });
  test('through an edge (β + γ = 1 exactly) the signs cannot be certified: exact decides, a hit', () => {
    const t = traceTriangle(ray([0.5, 0.5, 2], [0, 0, -1]), tri, { method: 'robust' });
    expect(t.decidedBy).toBe('exact');
    expect(t.hit).toBe(true);
    expect(t.t).toBe(2);
  });
  test('a culled back face is decided in double', () => {
    const t = traceTriangle(ray([0.25, 0.25, -2], [0, 0, 1]), tri, { method: 'robust', cullBackfaces: true });
    expect(t.hit).toBe(false);
    expect(t.culled).toBe(true);
    expect(t.decidedBy).toBe('double');
  });
});

describe('robust across scales (the whole scene times 10^k, k = −300..300): exact’s verdicts, t within 4 ulps', () => {
  const ks = Array.from({ length: 61 }, (_, i) => -300 + 10 * i);
  test.each(ks)('10^%i', (k) => {
    const s = 10 ** k;
    const sc = (x: number, y: number, z: number) => v(x * s, y * s, z * s);
    // a triangle hit inside and a sphere hit twice; t is scale-free (d scales too)
    const ray = { origin: sc(0.3, 0.2, 2), direction: sc(0.01, -0.02, -1) };
    const tri = { a: sc(0, 0, 0), b: sc(1.3, 0.1, 0.2), c: sc(-0.1, 1.1, -0.3) };
    const sph = { center: sc(0.2, 0.1, -1), radius: 0.7 * s };
    for (const [r, x] of [
      [traceTriangle(ray, tri, { method: 'robust' }), traceTriangle(ray, tri, { method: 'exact' })],
      [traceSphere(ray, sph, { method: 'robust' }), traceSphere(ray, sph, { method: 'exact' })],
    ] as const) {
      expect(r.invalid).toBe(x.invalid);
      expect(r.hit).toBe(x.hit);
      if (x.hit) expect(ulpDistance(r.t, x.t)).toBeLessThanOrEqual(4);
    }
  });
});

describe('maxUlps: a number ≥ 1, else a RangeError naming what is allowed', () => {
  const bad = [0.5, 0, -1, NaN, '4', null, {}, -Infinity];
  const unit = { center: v(0, 0, 0), radius: 1 };
  const tr = { a: v(0, 0, 0), b: v(1, 0, 0), c: v(0, 1, 0) };
  const r = ray([0.25, 0.25, 5], [0, 0, -1]);
  test.each(bad.map((x) => [String(x), x]))('maxUlps %s', (_, x) => {
    const o = { method: 'robust' as const, maxUlps: x as number };
    const msg = /maxUlps must be a number ≥ 1/;
    expect(() => traceSphere(r, unit, o)).toThrow(RangeError);
    expect(() => traceSphere(r, unit, o)).toThrow(msg);
    expect(() => traceTriangle(r, tr, o)).toThrow(msg);
    const out = new Float64Array(1);
    expect(() => intersectSpheres(new Float64Array(6), new Float64Array(4), out, o)).toThrow(msg);
    expect(() => intersectTriangles(new Float64Array(6), new Float64Array(9), out, o)).toThrow(msg);
    expect(() => sphereRobust(new Float64Array(6), new Float64Array(4), out, 1, 0, 1, undefined, x as number)).toThrow(
      msg,
    );
    expect(() =>
      triangleRobust(new Float64Array(6), new Float64Array(9), out, 1, 0, 1, false, undefined, x as number),
    ).toThrow(msg);
  });
  test('1, 4.5, 64 and Infinity are accepted; the kernels and traces agree bit for bit', () => {
    const rays = new Float64Array([0.25, 0.25, 5, 0, 0, -1]);
    for (const m of [1, 4.5, 64, Infinity]) {
      const out = new Float64Array(1);
      intersectSpheres(rays, new Float64Array([0, 0, 0, 1]), out, { method: 'robust', maxUlps: m });
      expect(out[0]).toBe(traceSphere(r, unit, { method: 'robust', maxUlps: m }).t);
      intersectTriangles(rays, new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), out, { method: 'robust', maxUlps: m });
      expect(out[0]).toBe(traceTriangle(r, tr, { method: 'robust', maxUlps: m }).t);
    }
  });
});
