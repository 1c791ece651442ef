// Bad input for every method: no throw, hit false, `invalid` says why, and the
// batch kernels miss on the same inputs.
import { describe, expect, test } from 'vitest';
import {
  intersectSpheres,
  intersectTriangles,
  traceSphere,
  traceTriangle,
  type Precision,
  type SphereMethod,
  type TriangleMethod,
} from '../../src/math';

const sphereMethods: SphereMethod[] = ['textbook', 'stable', 'robust', 'exact'];
const triangleMethods: TriangleMethod[] = ['cramer', 'moller-trumbore', 'watertight', 'robust', 'exact'];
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

describe.each(sphereMethods)('sphere, invalid input (%s)', (method) => {
  test.each([...sphereNonFinite, ...sphereOther])('$name', ({ x, why }) => {
    const { ray, sphere } = sphereFrom(x);
    const tr = traceSphere(ray, sphere, { method });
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

describe.each(triangleMethods)('triangle, invalid input (%s)', (method) => {
  test.each([...triNonFinite, ...triOther])('$name', ({ x, why }) => {
    const { ray, tri } = triFrom(x);
    const tr = traceTriangle(ray, tri, { method });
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

test('unknown methods and not-yet-available ones are reported, not thrown', () => {
  const { ray, sphere } = sphereFrom(goodSphere);
  expect(traceSphere(ray, sphere, { method: 'magic' as SphereMethod }).invalid).toMatch(/unknown method/);
  expect(traceSphere(ray, sphere, { method: 'robust', precision: 'float32' }).invalid).toMatch(/no float32 version/);
  expect(
    traceTriangle(
      { origin: ray.origin, direction: ray.direction },
      { a: { x: 0, y: 0, z: 0 }, b: { x: 1, y: 0, z: 0 }, c: { x: 0, y: 1, z: 0 } },
      { method: 'robust', precision: 'float32' },
    ).invalid,
  ).toMatch(/no float32 version/);
  expect(traceSphere(ray, sphere, { method: 'exact', precision: 'float32' }).invalid).toMatch(/no float32 version/);
  expect(traceSphere(ray, sphere, { precision: 'float64x' as Precision }).invalid).toMatch(/unknown precision/);
  // beyond float32's range: valid as doubles, invalid once rounded to float32
  const huge = sphereFrom([0, 0, 1e39, 0, 0, -1, 0, 0, 0, 1]);
  expect(traceSphere(huge.ray, huge.sphere, { precision: 'float32' }).invalid).toMatch(/float32 range/);
  expect(traceSphere(huge.ray, huge.sphere).invalid).toBeUndefined();
});

describe('batch kernels miss on every invalid input', () => {
  test.each(['textbook', 'stable', 'robust'] as const)('spheres (%s)', (method) => {
    const all = [
      ...sphereNonFinite,
      ...sphereOther,
      ...(method === 'robust' ? [] : [{ x: [0, 0, 5, 0, 0, -1e-200, 0, 0, 0, 1] }]),
    ];
    const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
    const spheres = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
    const out = new Float64Array(all.length);
    expect(intersectSpheres(rays, spheres, out, { method })).toBe(0);
    expect([...out].every((t) => t === Infinity)).toBe(true);
  });
  test.each(['cramer', 'moller-trumbore', 'watertight', 'robust'] as const)('triangles (%s)', (method) => {
    const all = [...triNonFinite, ...triOther];
    const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
    const tris = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
    const out = new Float64Array(all.length);
    expect(intersectTriangles(rays, tris, out, { method })).toBe(0);
    expect([...out].every((t) => t === Infinity)).toBe(true);
  });
});
