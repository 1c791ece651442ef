// Edge cases in every lane of the generated batch loops. The generator unrolls
// each batch loop ×4 (build/gen-kernels.ts, `// unroll 4`) and writes a
// remainder loop, so each line of a template becomes four lanes and a tail:
// a case must reach each of them, not only lane 0. Mutation testing of
// sphere32.ts found lanes 1 and 2 never saw a non-positive radius, and no
// lane saw a root exactly at tMin or tMax (docs/mutation.md). Batches of 11
// identical rays cover two unrolled passes and a tail of three (and, for
// watertight, unrolled ×2, five passes and a tail of one).
import { describe, expect, test } from 'vitest';
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../../src/math';

const N = 11;

/** N copies of one ray and sphere, through the batch; every t. */
function batch(ray: number[], sphere: number[], options: SphereBatchOptions): number[] {
  const rays = new Float64Array(6 * N),
    spheres = new Float64Array(4 * N),
    out = new Float64Array(N).fill(-1);
  for (let k = 0; k < N; k++) {
    rays.set(ray, 6 * k);
    spheres.set(sphere, 4 * k);
  }
  const hits = intersectSpheres(rays, spheres, out, options);
  expect(hits).toBe([...out].filter((t) => t !== Infinity).length);
  return [...out];
}

const sphereBatch = batchCombinations('sphere').map(
  (c) => [c.method as SphereBatchOptions['method'], c.precision] as const,
);

// e = (0, 0, 5), d = (0, 0, −1) against the unit sphere at the origin: A = 1,
// B = −10, C = 24, B² − 4AC = 4, roots 4 and 6 — exact in float32 and float64.
const e = [0, 0, 5, 0, 0, -1];
const unit = [0, 0, 0, 1];

describe.each(sphereBatch)('sphere %s %s, every lane', (method, precision) => {
  test('a root exactly at tMin is taken, not skipped for the far one', () => {
    expect(batch(e, unit, { method, precision, tMin: 4 })).toEqual(Array(N).fill(4));
  });
  test('a root exactly at tMax is a hit', () => {
    expect(batch(e, unit, { method, precision, tMin: 0, tMax: 4 })).toEqual(Array(N).fill(4));
  });
  test('just inside tMin the far root is taken', () => {
    expect(batch(e, unit, { method, precision, tMin: 4.5 })).toEqual(Array(N).fill(6));
  });
  test('a negative radius misses, though R² is that of a sphere the ray crosses', () => {
    expect(batch(e, [0, 0, 0, -1], { method, precision })).toEqual(Array(N).fill(Infinity));
  });
  test('a zero radius misses, though the ray passes through the centre (B² − 4AC = 0)', () => {
    expect(batch(e, [0, 0, 0, 0], { method, precision })).toEqual(Array(N).fill(Infinity));
  });
  test('tangent at the origin (h = 0, B² − 4AC = 0; stable: q = 0): a hit at t = 0', () => {
    // textbook gives −0 here ((−B − √0)/2A with B = +0); stable's q = 0 case gives +0
    const zero = method === 'textbook' ? -0 : 0;
    expect(batch([1, 0, 0, 0, 0, -1], unit, { method, precision, tMin: 0 })).toEqual(Array(N).fill(zero));
  });
});

/** N copies of one ray and triangle, through the batch; every t. */
function batchTri(ray: number[], tri: number[], options: TriangleBatchOptions): number[] {
  const rays = new Float64Array(6 * N),
    tris = new Float64Array(9 * N),
    out = new Float64Array(N).fill(-1);
  for (let k = 0; k < N; k++) {
    rays.set(ray, 6 * k);
    tris.set(tri, 9 * k);
  }
  const hits = intersectTriangles(rays, tris, out, options);
  expect(hits).toBe([...out].filter((t) => t !== Infinity).length);
  return [...out];
}

const triangleBatch = batchCombinations('triangle').map(
  (c) => [c.method as TriangleBatchOptions['method'], c.precision] as const,
);

// The triangle a = (0, 0, 0), b = (1, 0, 0), c = (0, 1, 0) in the plane z = 0,
// and rays straight down from (x, y, 1), d = (0, 0, −1): t = 1, β = x and
// γ = y, every step exact in float32 and float64 for these x, y.
const T = [0, 0, 0, 1, 0, 0, 0, 1, 0];
const down = (x: number, y: number) => [x, y, 1, 0, 0, -1];
const all = (t: number) => Array(N).fill(t);

describe.each(triangleBatch)('triangle %s %s, every lane', (method, precision) => {
  const o = { method, precision };
  test('inside (β = γ = ¼): a hit at t = 1', () => {
    expect(batchTri(down(0.25, 0.25), T, o)).toEqual(all(1));
  });
  test('on the edges and at the vertices (β = 0, γ = 0, β + γ = 1, both 0): hits', () => {
    for (const [x, y] of [
      [0, 0.5],
      [0.5, 0],
      [0.5, 0.5],
      [0, 0],
      [1, 0],
      [0, 1],
    ])
      expect(batchTri(down(x, y), T, o), `(${x}, ${y})`).toEqual(all(1));
  });
  test('just outside each edge (2⁻¹⁰ past it): misses', () => {
    const j = 2 ** -10;
    for (const [x, y] of [
      [-j, 0.5],
      [0.5, -j],
      [0.5 + j, 0.5],
    ])
      expect(batchTri(down(x, y), T, o), `(${x}, ${y})`).toEqual(all(Infinity));
  });
  test('t exactly at tMin and at tMax is a hit; past either, a miss', () => {
    const r = down(0.25, 0.25);
    expect(batchTri(r, T, { ...o, tMin: 1 })).toEqual(all(1));
    expect(batchTri(r, T, { ...o, tMin: 0, tMax: 1 })).toEqual(all(1));
    expect(batchTri(r, T, { ...o, tMin: 1 + 2 ** -10 })).toEqual(all(Infinity));
    expect(batchTri(r, T, { ...o, tMin: 0, tMax: 1 - 2 ** -10 })).toEqual(all(Infinity));
  });
  test('culling: of the two rays through the same point from either side, exactly one hits', () => {
    const up = [0.25, 0.25, -1, 0, 0, 1];
    expect(batchTri(up, T, o)).toEqual(all(1));
    const culled = [
      batchTri(down(0.25, 0.25), T, { ...o, cullBackfaces: true }),
      batchTri(up, T, { ...o, cullBackfaces: true }),
    ];
    expect(culled.map((ts) => ts[0] === 1)).toContain(true);
    expect(culled.map((ts) => ts[0] === Infinity)).toContain(true);
    for (const ts of culled) expect(new Set(ts).size, 'the same in every lane').toBe(1);
  });
  test('a ray parallel to the plane, above it or in it (M = 0): misses', () => {
    expect(batchTri([0, 0, 1, 1, 0, 0], T, o)).toEqual(all(Infinity));
    expect(batchTri([-1, 0.25, 0, 1, 0, 0], T, o)).toEqual(all(Infinity));
  });
  test('a degenerate triangle (c = b, or all three on a line): misses', () => {
    expect(batchTri(down(0.25, 0.25), [0, 0, 0, 1, 0, 0, 1, 0, 0], o)).toEqual(all(Infinity));
    expect(batchTri(down(0.25, 0), [0, 0, 0, 1, 0, 0, 0.5, 0, 0], o)).toEqual(all(Infinity));
  });
  test('NaN or ∞ in any input coordinate: misses', () => {
    for (let k = 0; k < 15; k++)
      for (const bad of [NaN, Infinity]) {
        const r = down(0.25, 0.25),
          t = [...T];
        if (k < 6) r[k] = bad;
        else t[k - 6] = bad;
        expect(batchTri(r, t, o), `coordinate ${k} = ${bad}`).toEqual(all(Infinity));
      }
  });
});
