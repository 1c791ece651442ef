// robust's tiers, seen from the trace: which one decided, on rays whose answer
// is known by hand. (The tiers' bounds are held in tests/stability and the
// fuzz tests; here, that each tier is reached and says so.)
import { describe, expect, test } from 'vitest';
import { traceSphere, traceTriangle, ulpDistance } from '../../src/math';

const v = (x: number, y: number, z: number) => ({ x, y, z });
const ray = (e: [number, number, number], d: [number, number, number]) => ({ origin: v(...e), direction: v(...d) });

describe('robust sphere', () => {
  const unit = { center: v(0, 0, 0), radius: 1 };
  test('a clear miss is decided in double', () => {
    const t = traceSphere(ray([0, 3, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.hit).toBe(false);
    expect(t.decidedBy).toBe('double');
  });
  test('two hits: a certified Newton step, t = 4 exactly', () => {
    const t = traceSphere(ray([0, 0, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.hit).toBe(true);
    expect(t.t).toBe(4);
    expect([t.t0, t.t1]).toEqual([4, 6]);
    expect(t.decidedBy).toBe('double-double');
  });
  test('a tangent ray (|l| = R exactly) goes to exact, which hits at t = 5', () => {
    const t = traceSphere(ray([1, 0, 5], [0, 0, -1]), unit, { method: 'robust' });
    expect(t.decidedBy).toBe('exact');
    expect(t.hit).toBe(true);
    expect(t.t).toBe(5);
  });
  test('the other methods leave decidedBy undefined', () => {
    expect(traceSphere(ray([0, 0, 5], [0, 0, -1]), unit, { method: 'stable' }).decidedBy).toBeUndefined();
  });
});

describe('robust triangle', () => {
  const tri = { a: v(0, 0, 0), b: v(1, 0, 0), c: v(0, 1, 0) };
  test('a clear miss is decided in double', () => {
    const t = traceTriangle(ray([2, 2, 1], [0, 0, -1]), tri, { method: 'robust' });
    expect(t.hit).toBe(false);
    expect(t.decidedBy).toBe('double');
  });
  test('inside: a certified compensated t (t = 2), exact β and γ', () => {
    const t = traceTriangle(ray([0.25, 0.5, 2], [0, 0, -1]), tri, { method: 'robust' });
    expect(t.hit).toBe(true);
    expect(t.t).toBe(2);
    expect([t.beta, t.gamma, t.alpha]).toEqual([0.25, 0.5, 0.25]);
    expect(t.decidedBy).toBe('double-double');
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
