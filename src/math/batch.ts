// Batch kernels: ray i against primitive i, from packed typed arrays.
// rays: ox, oy, oz, dx, dy, dz per ray; spheres: cx, cy, cz, r; triangles:
// ax, ay, az, bx, by, bz, cx, cy, cz. Each writes the nearest t in [tMin, tMax]
// or +Infinity to out[i] and returns the number of hits. They run the very
// functions traceSphere/traceTriangle run (without steps), after the same
// input checks, so a kernel's t is bit for bit the trace's t; they allocate
// nothing per call. The count is the smallest of what the arrays hold.

import { sphereStable, sphereTextbook } from './sphere';
import { triangleCramer, triangleMollerTrumbore, triangleWatertight } from './triangle';
import type { SphereMethod, TriangleMethod, TraceOptions } from './types';
import { OK, resolveRange, sphereInputCode, triangleInputCode } from './validate';
import type { SphereCore, TriangleCore } from './trace';

export interface SphereBatchOptions extends TraceOptions {
  method?: Exclude<SphereMethod, 'exact'>;
}

export interface TriangleBatchOptions extends TraceOptions {
  method?: Exclude<TriangleMethod, 'exact'>;
  cullBackfaces?: boolean;
}

const range = [0, 0];

function sphereLoop(
  core: SphereCore,
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
): number {
  let hits = 0;
  for (let i = 0, ri = 0, si = 0; i < n; i++, ri += 6, si += 4) {
    const ox = rays[ri],
      oy = rays[ri + 1],
      oz = rays[ri + 2];
    const dx = rays[ri + 3],
      dy = rays[ri + 4],
      dz = rays[ri + 5];
    const cx = spheres[si],
      cy = spheres[si + 1],
      cz = spheres[si + 2],
      r = spheres[si + 3];
    // Bad input (the trace's `invalid`) is a miss.
    if (sphereInputCode(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, false) !== OK) {
      out[i] = Infinity;
      continue;
    }
    const t = core(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, tMin, tMax);
    out[i] = t;
    if (t !== Infinity) hits++;
  }
  return hits;
}

/** Nearest t per ray–sphere pair into out (+Infinity for a miss); returns the hit count. */
export function intersectSpheres(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  options: SphereBatchOptions = {},
): number {
  const n = Math.min(Math.floor(rays.length / 6), Math.floor(spheres.length / 4), out.length);
  const method = options.method ?? 'stable';
  const precision = options.precision ?? 'float64';
  // Methods and precisions the kernels do not have, and bad ranges, miss everywhere.
  const ok = precision === 'float64' && resolveRange(options.tMin, options.tMax, range);
  if (ok && method === 'textbook') return sphereLoop(sphereTextbook, rays, spheres, out, n, range[0], range[1]);
  if (ok && method === 'stable') return sphereLoop(sphereStable, rays, spheres, out, n, range[0], range[1]);
  out.fill(Infinity, 0, n);
  return 0;
}

function triangleLoop(
  core: TriangleCore,
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  cull: boolean,
): number {
  let hits = 0;
  for (let i = 0, ri = 0, ti = 0; i < n; i++, ri += 6, ti += 9) {
    const ox = rays[ri],
      oy = rays[ri + 1],
      oz = rays[ri + 2];
    const dx = rays[ri + 3],
      dy = rays[ri + 4],
      dz = rays[ri + 5];
    const ax = tris[ti],
      ay = tris[ti + 1],
      az = tris[ti + 2];
    const bx = tris[ti + 3],
      by = tris[ti + 4],
      bz = tris[ti + 5];
    const cx = tris[ti + 6],
      cy = tris[ti + 7],
      cz = tris[ti + 8];
    if (triangleInputCode(ox, oy, oz, dx, dy, dz, ax, ay, az, bx, by, bz, cx, cy, cz, true) !== OK) {
      out[i] = Infinity;
      continue;
    }
    const t = core(ox, oy, oz, dx, dy, dz, ax, ay, az, bx, by, bz, cx, cy, cz, tMin, tMax, cull);
    out[i] = t;
    if (t !== Infinity) hits++;
  }
  return hits;
}

/** t per ray–triangle pair into out (+Infinity for a miss); returns the hit count. */
export function intersectTriangles(
  rays: Float64Array,
  triangles: Float64Array,
  out: Float64Array,
  options: TriangleBatchOptions = {},
): number {
  const n = Math.min(Math.floor(rays.length / 6), Math.floor(triangles.length / 9), out.length);
  const method = options.method ?? 'watertight';
  const precision = options.precision ?? 'float64';
  const cull = options.cullBackfaces === true;
  const ok = precision === 'float64' && resolveRange(options.tMin, options.tMax, range);
  const [lo, hi] = range;
  if (ok && method === 'cramer') return triangleLoop(triangleCramer, rays, triangles, out, n, lo, hi, cull);
  if (ok && method === 'moller-trumbore')
    return triangleLoop(triangleMollerTrumbore, rays, triangles, out, n, lo, hi, cull);
  if (ok && method === 'watertight') return triangleLoop(triangleWatertight, rays, triangles, out, n, lo, hi, cull);
  out.fill(Infinity, 0, n);
  return 0;
}
