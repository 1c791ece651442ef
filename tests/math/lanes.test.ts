// Edge cases in every lane of the generated batch loops. The generator unrolls
// each batch loop ×4 (build/gen-kernels.ts, `// unroll 4`) and writes a
// remainder loop, so each line of a template becomes four lanes and a tail:
// a case must reach each of them, not only lane 0. Mutation testing of
// sphere32.ts found lanes 1 and 2 never saw a non-positive radius, and no
// lane saw a root exactly at tMin or tMax (docs/mutation.md). Batches of 11
// identical rays cover two unrolled passes and a tail of three.
import { describe, expect, test } from 'vitest';
import { batchCombinations, intersectSpheres, type SphereBatchOptions } from '../../src/math';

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
