// precision 'float32': what a GPU shader computes, inputs and every operation
// rounded with Math.fround. The kernels are sphere32.ts and triangle32.ts,
// generated from the same templates as the float64 ones (build/kernels/);
// this module holds what the trace asks of float32 input: whether it is
// valid once rounded, and if not why.

import { F32_RANGE, NOT_FINITE, OK, BAD_RADIUS, ZERO_DIRECTION, DEGENERATE } from './validate';

const r = Math.fround;
const F32_MAX = 3.4028234663852886e38;

/** Validity after rounding to float32: finite, d ≠ 0 with d·d in float32 range, R > 0. */
export function sphereInputCode32(x: Float64Array, i: number, p: Float64Array, j: number): number {
  let z = 0;
  for (let k = 0; k < 6; k++) z += r(x[i + k]) * 0;
  for (let k = 0; k < 4; k++) z += r(p[j + k]) * 0;
  if (z !== 0) return checkRange(x, i, p, j, 4);
  const dx = r(x[i + 3]),
    dy = r(x[i + 4]),
    dz = r(x[i + 5]);
  if (dx === 0 && dy === 0 && dz === 0) return ZERO_DIRECTION;
  if (!(r(p[j + 3]) > 0)) return BAD_RADIUS;
  const A = r(r(r(dx * dx) + r(dy * dy)) + r(dz * dz));
  if (A === 0 || A > F32_MAX) return F32_RANGE;
  return OK;
}

/** NaN or ±∞ as given is NOT_FINITE; a finite double beyond float32 is F32_RANGE. */
function checkRange(x: Float64Array, i: number, p: Float64Array, j: number, np: number): number {
  for (let k = 0; k < 6; k++) if (!Number.isFinite(x[i + k])) return NOT_FINITE;
  for (let k = 0; k < np; k++) if (!Number.isFinite(p[j + k])) return NOT_FINITE;
  return F32_RANGE;
}

/** Validity after rounding to float32, with the triangle degenerate when its float32 cross product is 0. */
export function triangleInputCode32(x: Float64Array, i: number, p: Float64Array, j: number): number {
  let z = 0;
  for (let k = 0; k < 6; k++) z += r(x[i + k]) * 0;
  for (let k = 0; k < 9; k++) z += r(p[j + k]) * 0;
  if (z !== 0) return checkRange(x, i, p, j, 9);
  if (r(x[i + 3]) === 0 && r(x[i + 4]) === 0 && r(x[i + 5]) === 0) return ZERO_DIRECTION;
  const ax = r(p[j]),
    ay = r(p[j + 1]),
    az = r(p[j + 2]);
  const e1x = r(r(p[j + 3]) - ax),
    e1y = r(r(p[j + 4]) - ay),
    e1z = r(r(p[j + 5]) - az);
  const e2x = r(r(p[j + 6]) - ax),
    e2y = r(r(p[j + 7]) - ay),
    e2z = r(r(p[j + 8]) - az);
  const nx = r(r(e1y * e2z) - r(e1z * e2y)),
    ny = r(r(e1z * e2x) - r(e1x * e2z)),
    nz = r(r(e1x * e2y) - r(e1y * e2x));
  if (nx === 0 && ny === 0 && nz === 0) return DEGENERATE;
  return OK;
}
