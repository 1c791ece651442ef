// traceSphere/traceTriangle's own work, beside the kernels they call: the
// blank trace, which reason bad input gets when several checks could answer,
// the default method, and the triangle's geometric normal. Mutation testing
// of trace.ts found each unchecked (docs/mutation.md).
import { describe, expect, test } from 'vitest';
import {
  createSphereTrace,
  createTriangleTrace,
  methodsOf,
  precisionsOf,
  traceSphere,
  traceTriangle,
  vec3,
  type Precision,
  type TriangleMethod,
} from '../../src/math';
import { DD_RANGE, DEGENERATE, NOT_FINITE, REASONS } from '../../src/math/validate';

const ray = (e: [number, number, number], d: [number, number, number]) => ({
  origin: vec3(...e),
  direction: vec3(...d),
});

describe('blank traces', () => {
  test('createSphereTrace: every number NaN, no hit, root −1, the default method', () => {
    const nan = { x: NaN, y: NaN, z: NaN };
    expect(createSphereTrace()).toEqual({
      method: 'stable',
      precision: 'float64',
      A: NaN,
      B: NaN,
      C: NaN,
      discriminant: NaN,
      t0: NaN,
      t1: NaN,
      perpDistance: NaN,
      hit: false,
      t: NaN,
      root: -1,
      originInside: false,
      point: nan,
      normal: nan,
      invalid: undefined,
      decidedBy: undefined,
      tBound: NaN,
      tBoundUlps: NaN,
    });
  });
  test('createTriangleTrace: every number NaN, no hit, not front-facing, not culled', () => {
    const t = createTriangleTrace();
    expect([t.method, t.precision, t.hit, t.frontFace, t.culled]).toEqual([
      'watertight',
      'float64',
      false,
      false,
      false,
    ]);
    for (const k of ['t', 'beta', 'gamma', 'alpha', 'tPlane', 'det', 'M', 'a', 'l', 'tBound'] as const)
      expect(t[k]).toBeNaN();
    expect(t.point).toEqual({ x: NaN, y: NaN, z: NaN });
    expect(t.normal).toEqual({ x: NaN, y: NaN, z: NaN });
  });
});

describe('which reason bad input gets', () => {
  test('float64 textbook, d = (1e200, 0, 0): d·d overflows (not a float32 reason)', () => {
    expect(
      traceSphere(ray([0, 0, 5], [1e200, 0, 0]), { center: vec3(0, 0, 0), radius: 1 }, { method: 'textbook' }).invalid,
    ).toBe(REASONS[DD_RANGE]);
  });
  test('float64 cramer, a triangle degenerate in float64 though its float32 rounding is not: degenerate', () => {
    // c = 3b exactly in double, so (b − a) × (c − a) = 0; in float32 b.x rounds
    // up to 1 + 2⁻²³ and c.x to 3 + 2⁻²², which is not 3·b.x.
    const bx = 1 + 0.6 * 2 ** -23;
    const tri = { a: vec3(0, 0, 0), b: vec3(bx, 1, 0), c: vec3(3 * bx, 3, 0) };
    expect(traceTriangle(ray([0.5, 0.5, 1], [0, 0, -1]), tri, { method: 'cramer', precision: 'float64' }).invalid).toBe(
      REASONS[DEGENERATE],
    );
    expect(Math.fround(3 * bx)).not.toBe(3 * Math.fround(bx));
  });
  test('robust, NaN in the origin and a degenerate triangle: not finite (checked first)', () => {
    const tri = { a: vec3(0, 0, 0), b: vec3(1, 0, 0), c: vec3(2, 0, 0) };
    expect(traceTriangle(ray([NaN, 0, 1], [0, 0, -1]), tri, { method: 'robust' }).invalid).toBe(REASONS[NOT_FINITE]);
  });
});

describe('traceTriangle', () => {
  test('without a method it runs watertight', () => {
    const T = { a: vec3(0, 0, 0), b: vec3(1, 0, 0), c: vec3(0, 1, 0) };
    const t = traceTriangle(ray([0.25, 0.25, 1], [0, 0, -1]), T);
    expect([t.method, t.t]).toEqual(['watertight', 1]);
  });
  // The trace runs the kernel's steps loop (one ray, with steps), not the batch's lanes.
  const methods = methodsOf('triangle').flatMap((m) =>
    precisionsOf('triangle', m).map((p): [TriangleMethod, Precision] => [m as TriangleMethod, p]),
  );
  test.each(methods)('%s %s: t exactly at tMax is a hit, 2⁻¹⁰ below it a miss', (method, precision) => {
    // t = 1, exact in float32 and float64.
    const T = { a: vec3(0, 0, 0), b: vec3(1, 0, 0), c: vec3(0, 1, 0) };
    const r = ray([0.25, 0.25, 1], [0, 0, -1]);
    expect(traceTriangle(r, T, { method, precision, tMin: 0, tMax: 1 }).hit).toBe(true);
    expect(traceTriangle(r, T, { method, precision, tMin: 0, tMax: 1 - 2 ** -10 }).hit).toBe(false);
  });
  test('the normal is (b − a) × (c − a) normalised: (1, 1, 1)/√3 for a = (2, 1, 1), b = (1, 2, 1), c = (1, 1, 2)', () => {
    // e1 = (−1, 1, 0), e2 = (−1, 0, 1): e1 × e2 = (1·1 − 0·0, 0·(−1) − (−1)·1, (−1)·0 − 1·(−1)) = (1, 1, 1).
    const tri = { a: vec3(2, 1, 1), b: vec3(1, 2, 1), c: vec3(1, 1, 2) };
    const t = traceTriangle(ray([2, 2, 2], [-1, -1, -1]), tri);
    const k = 1 / Math.sqrt(3);
    expect(t.normal).toEqual({ x: k, y: k, z: k });
    // the plane x + y + z = 4 at t = 2/3, the centroid (4/3, 4/3, 4/3): a front-face hit
    expect(t.hit).toBe(true);
    expect(t.t).toBeCloseTo(2 / 3, 15);
  });
});
