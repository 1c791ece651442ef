// three.js's own Ray tests for intersectSphere, intersectsSphere and
// intersectTriangle, re-expressed against raylab's API: an outside suite that
// no one here wrote. Adapted from three.js test/unit/src/math/Ray.tests.js
// (MIT License, Copyright © 2010-2025 three.js authors).
//
// Where the semantics differ, the test says so:
// - three.js returns only the hit point (or null); raylab returns t, and the
//   point e + t·d. Its rays use unit d, so its distances are our t.
// - three.js's intersectSphere returns the origin-side point even when the
//   origin is inside (the exit point); raylab's nearest root in [0, ∞) is the
//   same point.
// - three.js's intersectTriangle takes `backfaceCulling`; raylab's
//   `cullBackfaces` has the same meaning (reject when d·((b−a)×(c−a)) > 0).
// - three.js treats d = 0 as "no intersection"; raylab rejects it as invalid.
import { describe, expect, test } from 'vitest';
import { methodsOf, traceSphere, traceTriangle } from '../../src/math';
import { ray, sphere, tri, v } from './helpers';

const TOL = 0.0001; // three.js's tolerance for these tests
const zero3 = v(0, 0, 0);
const one3 = v(1, 1, 1);
const two3 = v(2, 2, 2);

const dist = (p: { x: number; y: number; z: number }, q: { x: number; y: number; z: number }) =>
  Math.hypot(p.x - q.x, p.y - q.y, p.z - q.z);

// Every method (the registry's), in float64: three.js's tolerances are float64's.
const sphereMethods = methodsOf('sphere');

describe.each(sphereMethods)('three.js Ray.intersectSphere, re-expressed (%s)', (method) => {
  const a0 = ray(zero3, v(0, 0, -1)); // origin at 0, looking down −z
  const a1 = ray(one3, v(-1, 0, 0)); // origin at (1,1,1), looking down −x
  const hitPoint = (r: ReturnType<typeof ray>, c: ReturnType<typeof v>, R: number) => {
    const tr = traceSphere(r, sphere(c, R), { method });
    return tr.hit ? tr.point : null;
  };

  test('sphere (radius 2) behind ray a0: null', () => {
    expect(hitPoint(a0, v(0, 0, 3), 2)).toBeNull();
  });
  test('sphere in front of but too far right of a0: null', () => {
    expect(hitPoint(a0, v(3, 0, -1), 2)).toBeNull();
  });
  test('sphere below a1: null', () => {
    expect(hitPoint(a1, v(1, -2, 1), 2)).toBeNull();
  });
  test('sphere (radius 1) left of a1: hit at (0,1,1)', () => {
    expect(dist(hitPoint(a1, v(-1, 1, 1), 1)!, v(0, 1, 1))).toBeLessThan(TOL);
  });
  test('sphere (radius 1) in front of a0: hit at (0,0,−1)', () => {
    expect(dist(hitPoint(a0, v(0, 0, -2), 1)!, v(0, 0, -1))).toBeLessThan(TOL);
  });
  test('sphere (radius 2) in front and right of a0: tangent at (0,0,−1)', () => {
    // Exactly tangent in binary: f = (−2,0,1), h = −1, C = 1, disc/4 = 1 − 1 = 0.
    expect(dist(hitPoint(a0, v(2, 0, -1), 2)!, v(0, 0, -1))).toBeLessThan(TOL);
  });
  test('the same sphere moved to x = 2.01: a miss', () => {
    expect(hitPoint(a0, v(2.01, 0, -1), 2)).toBeNull();
  });
  test('origin at the centre of a unit sphere: the exit point (0,0,−1)', () => {
    expect(dist(hitPoint(a0, zero3, 1)!, v(0, 0, -1))).toBeLessThan(TOL);
  });
  test('origin inside, centre behind it: the exit point (0,0,−3)', () => {
    expect(dist(hitPoint(a0, v(0, 0, 1), 4)!, v(0, 0, -3))).toBeLessThan(TOL);
  });
  test('origin inside, centre in front: the exit point (0,0,−5)', () => {
    expect(dist(hitPoint(a0, v(0, 0, -1), 4)!, v(0, 0, -5))).toBeLessThan(TOL);
  });
});

describe.each(sphereMethods)('three.js Ray.intersectsSphere, re-expressed (%s)', (method) => {
  // three.js answers "does the ray meet the sphere" (hit anywhere for t ≥ 0).
  const a = ray(one3, v(0, 0, 1));
  test.each([
    [zero3, 0.5, false],
    [zero3, 1.5, false],
    [one3, 0.1, true],
    [two3, 0.1, false],
    [two3, 1, false],
  ] as const)('centre %o, radius %d: %s', (c, R, expected) => {
    expect(traceSphere(a, sphere(c, R), { method }).hit).toBe(expected);
  });
});

const triangleMethods = methodsOf('triangle');

describe.each(triangleMethods)('three.js Ray.intersectTriangle, re-expressed (%s)', (method) => {
  // three.js mutates a, b, c and the direction in sequence; each state is spelt out here.
  const a = v(1, 1, 0);
  const b = v(0, 1, 1);
  const c = v(1, 0, 1);
  const neg = (p: ReturnType<typeof v>) => v(-p.x, -p.y, -p.z);

  test('d = 0: no intersection (raylab: invalid, zero direction)', () => {
    const tr = traceTriangle(ray(zero3, zero3), tri(a, b, c), { method });
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(/zero vector/);
  });
  test('d·n > 0 with backface culling: no intersection', () => {
    expect(traceTriangle(ray(zero3, one3), tri(a, b, c), { method, cullBackfaces: true }).hit).toBe(false);
  });
  test('d·n > 0 without culling: hit at (2/3, 2/3, 2/3)', () => {
    const tr = traceTriangle(ray(zero3, one3), tri(a, b, c), { method });
    expect(tr.hit).toBe(true);
    for (const x of [tr.point.x, tr.point.y, tr.point.z]) expect(Math.abs(x - 2 / 3)).toBeLessThanOrEqual(2 ** -52);
  });
  test('b negated (DdQxE2 < 0): no intersection', () => {
    expect(traceTriangle(ray(zero3, one3), tri(a, neg(b), c), { method }).hit).toBe(false);
  });
  test('a and b negated (DdE1xQ < 0): no intersection', () => {
    expect(traceTriangle(ray(zero3, one3), tri(neg(a), neg(b), c), { method }).hit).toBe(false);
  });
  test('a negated (DdQxE2 + DdE1xQ > DdN): no intersection', () => {
    expect(traceTriangle(ray(zero3, one3), tri(neg(a), b, c), { method }).hit).toBe(false);
  });
  test('a restored, b negated, d negated (DdN < 0, QdN < 0: looking the wrong way): no intersection', () => {
    expect(traceTriangle(ray(zero3, neg(one3)), tri(a, neg(b), c), { method }).hit).toBe(false);
  });
});
