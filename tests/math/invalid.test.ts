// Bad input for every method and precision (the registry's): no throw, hit
// false, `invalid` says why, and the batch kernels miss on the same inputs.
// Bad options (an unknown method or precision, or a combination that does
// not exist) are programming errors: a RangeError naming the choices.
import { describe, expect, test } from 'vitest';
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  methodsOf,
  precisionsOf,
  traceSphere,
  traceTriangle,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../../src/math';

/** Every method × precision that exists, for traces. */
const sphereVariants = methodsOf('sphere').flatMap((m) => precisionsOf('sphere', m).map((p) => [m, p] as const));
const triangleVariants = methodsOf('triangle').flatMap((m) => precisionsOf('triangle', m).map((p) => [m, p] as const));
const bad = [NaN, Infinity, -Infinity];

// A valid ray–sphere pair that hits: ox..dz, cx, cy, cz, r.
const goodSphere = [0, 0, 5, 0, 0, -1, 0, 0, 0, 1];
// A valid ray–triangle pair that hits: ox..dz, ax..cz.
const goodTri = [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 1, 0];

function sphereFrom(x: number[]) {
  return {
    ray: { origin: { x: x[0], y: x[1], z: x[2] }, direction: { x: x[3], y: x[4], z: x[5] } },
    sphere: { center: { x: x[6], y: x[7], z: x[8] }, radius: x[9] },
  };
}
function triFrom(x: number[]) {
  const p = (i: number) => ({ x: x[i], y: x[i + 1], z: x[i + 2] });
  return { ray: { origin: p(0), direction: p(3) }, tri: { a: p(6), b: p(9), c: p(12) } };
}

// Every coordinate replaced by every non-finite value.
const sphereNonFinite = goodSphere.flatMap((_, i) =>
  bad.map((b) => ({
    name: `input ${i} = ${b}`,
    x: goodSphere.map((g, j) => (j === i ? b : g)),
    why: /NaN or infinite/,
  })),
);
const sphereOther = [
  { name: 'zero direction', x: [0, 0, 5, 0, 0, 0, 0, 0, 0, 1], why: /zero vector/ },
  { name: 'negative radius', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, -1], why: /positive/ },
  { name: 'zero radius', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, 0], why: /positive/ },
];

test("the variants are the registry's: every method, float32 only where it exists", () => {
  expect(sphereVariants.map((v) => v.join(' '))).toEqual([
    'textbook float64',
    'textbook float32',
    'stable float64',
    'stable float32',
    'robust float64',
    'exact float64',
  ]);
  expect(triangleVariants).toHaveLength(8);
});

describe.each(sphereVariants)('sphere, invalid input (%s, %s)', (method, precision) => {
  test.each([...sphereNonFinite, ...sphereOther])('$name', ({ x, why }) => {
    const { ray, sphere } = sphereFrom(x);
    const tr = traceSphere(ray, sphere, { method, precision });
    expect(tr.hit).toBe(false);
    expect(tr.t).toBeNaN();
    expect(tr.invalid).toMatch(why);
  });
});

test('sphere: d·d outside the double range is invalid for double methods, fine for exact and robust', () => {
  const tiny = sphereFrom([0, 0, 5, 0, 0, -1e-200, 0, 0, 0, 1]);
  expect(traceSphere(tiny.ray, tiny.sphere, { method: 'stable' }).invalid).toMatch(/double range/);
  for (const method of ['exact', 'robust'] as const) {
    const ex = traceSphere(tiny.ray, tiny.sphere, { method });
    expect(ex.invalid).toBeUndefined();
    expect(ex.hit).toBe(true);
    // t = 4 in units of d, d = 1e-200: t = 4e200 correctly rounded
    expect(ex.t).toBe(4e200);
  }
  const rays = new Float64Array([0, 0, 5, 0, 0, -1e-200]),
    spheres = new Float64Array([0, 0, 0, 1]),
    out = new Float64Array(1);
  expect(intersectSpheres(rays, spheres, out, { method: 'robust' })).toBe(1);
  expect(out[0]).toBe(4e200);
});

const triNonFinite = goodTri.flatMap((_, i) =>
  bad.map((b) => ({ name: `input ${i} = ${b}`, x: goodTri.map((g, j) => (j === i ? b : g)), why: /NaN or infinite/ })),
);
const triOther = [
  { name: 'zero direction', x: [0.25, 0.25, 2, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0], why: /zero vector/ },
  { name: 'collinear vertices', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 2, 3, 2, 4, 6], why: /degenerate/ },
  { name: 'a = b', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 1, 0], why: /degenerate/ },
  { name: 'b = c', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 0, 0, 1, 0, 0], why: /degenerate/ },
  { name: 'all three equal', x: [0.25, 0.25, 2, 0, 0, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1], why: /degenerate/ },
];

describe.each(triangleVariants)('triangle, invalid input (%s, %s)', (method, precision) => {
  test.each([...triNonFinite, ...triOther])('$name', ({ x, why }) => {
    const { ray, tri } = triFrom(x);
    const tr = traceTriangle(ray, tri, { method, precision });
    expect(tr.hit).toBe(false);
    expect(tr.t).toBeNaN();
    expect(tr.invalid).toMatch(why);
  });
});

test('bad t ranges are invalid', () => {
  const { ray, sphere } = sphereFrom(goodSphere);
  for (const [tMin, tMax] of [
    [NaN, 1],
    [0, NaN],
    [2, 1],
    [Infinity, Infinity],
  ])
    expect(traceSphere(ray, sphere, { tMin, tMax }).invalid).toMatch(/tMin/);
});

const unitTri = { a: { x: 0, y: 0, z: 0 }, b: { x: 1, y: 0, z: 0 }, c: { x: 0, y: 1, z: 0 } };

test('an unknown method or precision, or a combination that does not exist, throws a RangeError naming the choices', () => {
  const { ray, sphere } = sphereFrom(goodSphere);
  const sm = (o: object) => () => traceSphere(ray, sphere, o);
  const tm = (o: object) => () => traceTriangle(ray, unitTri, o);
  expect(sm({ method: 'magic' })).toThrow(RangeError);
  expect(sm({ method: 'magic' })).toThrow(/unknown sphere method 'magic' \(one of textbook, stable, robust, exact\)/);
  expect(sm({ precision: 'float64x' })).toThrow(/unknown precision 'float64x' \(one of float64, float32\)/);
  expect(sm({ method: 'robust', precision: 'float32' })).toThrow(
    /'robust' has no float32 version \(it exists in float64\)/,
  );
  expect(sm({ method: 'exact', precision: 'float32' })).toThrow(RangeError);
  expect(tm({ method: 'robust', precision: 'float32' })).toThrow(/'robust' has no float32 version/);
  expect(tm({ method: 'mollertrumbore' })).toThrow(
    /unknown triangle method 'mollertrumbore' \(one of cramer, moller-trumbore, watertight, robust, exact\)/,
  );
  // a prototype key is not a method
  expect(sm({ method: 'toString' })).toThrow(/unknown sphere method/);
  const rays = new Float64Array(goodSphere.slice(0, 6)),
    spheres = new Float64Array(goodSphere.slice(6)),
    tris = new Float64Array(goodTri.slice(6)),
    out = new Float64Array(1);
  const bs = (o: object) => () => intersectSpheres(rays, spheres, out, o as SphereBatchOptions);
  const bt = (o: object) => () => intersectTriangles(rays, tris, out, o as TriangleBatchOptions);
  expect(bs({ method: 'stabel' })).toThrow(/unknown sphere method 'stabel' \(one of textbook, stable, robust\)/);
  expect(bs({ method: 'exact' })).toThrow(/no batch kernel: 'exact'/);
  expect(bs({ precision: 'float16' })).toThrow(/unknown precision 'float16'/);
  expect(bs({ method: 'robust', precision: 'float32' })).toThrow(/no float32 version/);
  expect(bt({ method: 'robust', precision: 'float32' })).toThrow(/no float32 version/);
  expect(bt({ method: 'exact' })).toThrow(RangeError);
  expect(bt({ method: 'cramer ' })).toThrow(/unknown triangle method/);
  // the same batch call with a real method hits
  expect(bs({ method: 'stable' })()).toBe(1);
});

test("beyond float32's range: valid as doubles, invalid once rounded to float32", () => {
  const huge = sphereFrom([0, 0, 1e39, 0, 0, -1, 0, 0, 0, 1]);
  expect(traceSphere(huge.ray, huge.sphere, { precision: 'float32' }).invalid).toMatch(/float32 range/);
  expect(traceSphere(huge.ray, huge.sphere).invalid).toBeUndefined();
});

// Inputs valid as doubles that float32 cannot hold: a coordinate beyond
// 3.4e38, d·d underflowing to 0 in float32 (|d| = 1e-25), a radius that
// rounds to 0.
const sphere32 = [
  { name: 'centre beyond float32', x: [0, 0, 5, 0, 0, -1, 0, 0, 1e39, 1], why: /float32 range/ },
  { name: 'd·d underflows', x: [0, 0, 5, 0, 0, -1e-25, 0, 0, 0, 1], why: /float32 range/ },
  { name: 'radius rounds to 0', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, 1e-50], why: /positive/ },
];
const tri32 = [
  { name: 'vertex beyond float32', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, -1e39, 1, 0, 0, 0, 1, 0], why: /float32 range/ },
  { name: 'direction rounds to 0', x: [0.25, 0.25, 2, 0, 0, -1e-50, 0, 0, 0, 1, 0, 0, 0, 1, 0], why: /zero vector/ },
  {
    name: 'degenerate once rounded',
    // (b − a) × (c − a) = (0, 0, 1e-50): nonzero in doubles, 0 in float32
    x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1e-25, 0, 0, 0, 1e-25, 0],
    why: /degenerate/,
  },
];

describe.each(sphereVariants.filter(([, p]) => p === 'float32'))('float32-only invalid input (%s)', (method) => {
  test.each(sphere32)('$name', ({ x, why }) => {
    const { ray, sphere } = sphereFrom(x);
    expect(traceSphere(ray, sphere, { method }).invalid).toBeUndefined();
    const tr = traceSphere(ray, sphere, { method, precision: 'float32' });
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(why);
  });
});

describe.each(triangleVariants.filter(([, p]) => p === 'float32'))('float32-only invalid input (%s)', (method) => {
  test.each(tri32)('$name', ({ x, why }) => {
    const { ray, tri } = triFrom(x);
    const tr = traceTriangle(ray, tri, { method, precision: 'float32' });
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(why);
  });
});

describe('batch kernels miss on every invalid input', () => {
  test.each(batchCombinations('sphere').map((c) => [c.method, c.precision] as const))(
    'spheres (%s, %s)',
    (method, precision) => {
      const all = [
        ...sphereNonFinite,
        ...sphereOther,
        ...(method === 'robust' ? [] : [{ x: [0, 0, 5, 0, 0, -1e-200, 0, 0, 0, 1] }]),
        ...(precision === 'float32' ? sphere32 : []),
      ];
      const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
      const spheres = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
      const out = new Float64Array(all.length);
      const opts = { method, precision } as SphereBatchOptions;
      expect(intersectSpheres(rays, spheres, out, opts)).toBe(0);
      expect([...out].every((t) => t === Infinity)).toBe(true);
      // each one alone, and beside the valid pair (which hits)
      for (const { x } of all) {
        const r2 = new Float64Array([...x.slice(0, 6), ...goodSphere.slice(0, 6)]),
          s2 = new Float64Array([...x.slice(6), ...goodSphere.slice(6)]),
          o2 = new Float64Array(2);
        expect(intersectSpheres(r2, s2, o2, opts), `${x}`).toBe(1);
        expect(o2[0]).toBe(Infinity);
        expect(o2[1]).toBe(4);
      }
    },
  );
  test.each(batchCombinations('triangle').map((c) => [c.method, c.precision] as const))(
    'triangles (%s, %s)',
    (method, precision) => {
      const all = [...triNonFinite, ...triOther, ...(precision === 'float32' ? tri32 : [])];
      const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
      const tris = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
      const out = new Float64Array(all.length);
      for (const cullBackfaces of [false, true]) {
        const opts = { method, precision, cullBackfaces } as TriangleBatchOptions;
        expect(intersectTriangles(rays, tris, out, opts)).toBe(0);
        expect([...out].every((t) => t === Infinity)).toBe(true);
      }
    },
  );
});
