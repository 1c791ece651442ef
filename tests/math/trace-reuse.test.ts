// A trace written into a reused `out` (the page traces into the same objects
// on every pointer move) must be the trace a fresh object gets: every field a
// method does not set is reset, whatever the previous trace left there — a
// hit's point and normal, an inside origin, a reason, a tier, a bound, a
// culled back face. Each input is traced after each other input, for every
// method and precision (tests/math/fuzz-*.test.ts reuse `out` too, but check
// only t, hit and the bound).
import { describe, expect, test } from 'vitest';
import {
  createSphereTrace,
  createTriangleTrace,
  methodsOf,
  precisionsOf,
  type Precision,
  type Ray,
  type Sphere,
  type SphereMethod,
  type SphereOptions,
  traceSphere,
  traceTriangle,
  type Triangle,
  type TriangleMethod,
  type TriangleOptions,
  vec3,
} from '../../src/math';

const ray = (e: [number, number, number], d: [number, number, number]): Ray => ({
  origin: vec3(...e),
  direction: vec3(...d),
});
const unit: Sphere = { center: vec3(0, 0, 0), radius: 1 };

const SPHERE_CASES: [string, Ray, Sphere, SphereOptions][] = [
  ['a hit from outside (t = 4)', ray([0, 0, 5], [0, 0, -1]), unit, {}],
  ['the origin inside (t = 1, the far root)', ray([0, 0, 0], [1, 0, 0]), unit, {}],
  ['a miss (B² − 4AC < 0)', ray([0, 2, 5], [0, 0, -1]), unit, {}],
  ['a negative radius (invalid)', ray([0, 0, 5], [0, 0, -1]), { center: vec3(0, 0, 0), radius: -1 }, {}],
  ['tMin > tMax (a bad range)', ray([0, 0, 5], [0, 0, -1]), unit, { tMin: 2, tMax: 1 }],
  ['both roots before tMin', ray([0, 0, 5], [0, 0, -1]), unit, { tMin: 7 }],
  [
    'a sphere off the origin, |d| = 2 (t = 0.5, in units of d)',
    ray([3, 1, 0], [-2, 0, 0]),
    { center: vec3(1, 1, 0), radius: 1 },
    {},
  ],
];

const T: Triangle = { a: vec3(0, 0, 0), b: vec3(1, 0, 0), c: vec3(0, 1, 0) };
const TRIANGLE_CASES: [string, Ray, Triangle, TriangleOptions][] = [
  ['a front-face hit (β = γ = ¼, t = 1)', ray([0.25, 0.25, 1], [0, 0, -1]), T, {}],
  ['a back-face hit', ray([0.25, 0.25, -1], [0, 0, 1]), T, {}],
  ['a back face culled', ray([0.25, 0.25, -1], [0, 0, 1]), T, { cullBackfaces: true }],
  ['outside an edge', ray([1, 1, 1], [0, 0, -1]), T, {}],
  ['parallel to the plane (M = 0)', ray([0.25, 0.25, 1], [1, 0, 0]), T, {}],
  ['a degenerate triangle (invalid)', ray([0.25, 0.25, 1], [0, 0, -1]), { a: T.a, b: T.b, c: T.b }, {}],
  ['NaN in the origin (invalid)', ray([NaN, 0.25, 1], [0, 0, -1]), T, {}],
  ['past tMax', ray([0.25, 0.25, 1], [0, 0, -1]), T, { tMax: 0.5 }],
];

/** Every method with each precision it exists in, from the registry. */
function combos<M extends string>(kind: 'sphere' | 'triangle'): [M, Precision][] {
  return methodsOf(kind).flatMap((m) => precisionsOf(kind, m).map((p): [M, Precision] => [m as M, p]));
}

describe.each(combos<SphereMethod>('sphere'))(
  'sphere %s %s: a reused trace equals a fresh one',
  (method, precision) => {
    test.each(SPHERE_CASES)('%s, after every other case', (_, r, s, o) => {
      const options = { ...o, method, precision };
      const fresh = traceSphere(r, s, options);
      for (const [, r0, s0, o0] of SPHERE_CASES) {
        const out = createSphereTrace();
        traceSphere(r0, s0, { ...o0, method, precision }, out);
        expect(traceSphere(r, s, options, out)).toEqual(fresh);
      }
    });
  },
);

describe.each(combos<TriangleMethod>('triangle'))(
  'triangle %s %s: a reused trace equals a fresh one',
  (method, precision) => {
    test.each(TRIANGLE_CASES)('%s, after every other case', (_, r, t, o) => {
      const options = { ...o, method, precision };
      const fresh = traceTriangle(r, t, options);
      for (const [, r0, t0, o0] of TRIANGLE_CASES) {
        const out = createTriangleTrace();
        traceTriangle(r0, t0, { ...o0, method, precision }, out);
        expect(traceTriangle(r, t, options, out)).toEqual(fresh);
      }
    });
  },
);

test('the cases reach what they are named for, and bad input leaves the blank trace but for its reason', () => {
  const s = (k: number) => traceSphere(SPHERE_CASES[k][1], SPHERE_CASES[k][2], SPHERE_CASES[k][3]);
  expect(s(0).t).toBe(4);
  expect(s(1).originInside).toBe(true);
  expect(s(1).t).toBe(1);
  expect(s(2).hit).toBe(false);
  expect(s(2).root).toBe(-1);
  expect(s(3).invalid).toBeDefined();
  // Bad input: nothing computed, so the trace is the blank one but for the reason.
  expect({ ...s(3), invalid: undefined }).toEqual(createSphereTrace());
  expect(s(4).invalid).toBeDefined();
  expect(s(5).hit).toBe(false);
  expect(s(6).t).toBe(0.5);
  const t = (k: number) => traceTriangle(TRIANGLE_CASES[k][1], TRIANGLE_CASES[k][2], TRIANGLE_CASES[k][3]);
  expect(t(0).t).toBe(1);
  expect(t(0).frontFace).toBe(true);
  expect(t(1).frontFace).toBe(false);
  expect(t(1).hit).toBe(true);
  expect(t(2).culled).toBe(true);
  expect(t(3).hit).toBe(false);
  expect(t(4).hit).toBe(false);
  expect(t(5).invalid).toBeDefined();
  expect({ ...t(5), invalid: undefined }).toEqual(createTriangleTrace());
  expect(t(6).invalid).toBeDefined();
  expect(t(7).hit).toBe(false);
});
