// Batch kernels: ray i against primitive i, from packed typed arrays.
// rays: ox, oy, oz, dx, dy, dz per ray; spheres: cx, cy, cz, r; triangles:
// ax, ay, az, bx, by, bz, cx, cy, cz. Each writes the nearest t in [tMin, tMax]
// or +Infinity to out[i] and returns the number of hits. They run the very
// functions traceSphere/traceTriangle run (without steps), with the same
// input checks, so a kernel's t is bit for bit the trace's t; they allocate
// nothing per call. The count is the smallest of what the arrays hold.
//
// Each method's loop lives in the method itself (sphere.ts, triangle.ts), so
// V8 compiles one tight loop per method with no call per ray; a shared loop
// calling its method through a parameter is one call site seeing several
// functions, which V8 will not inline (measured 2.4× slower for spheres).

import {
  sphereStable32,
  sphereTextbook32,
  triangleCramer32,
  triangleMollerTrumbore32,
  triangleWatertight32,
} from './float32';
import { checkMaxUlps, DEFAULT_MAX_ULPS, sphereRobust } from './robust';
import { triangleRobust } from './robustTriangle';
import { sphereStable, sphereTextbook } from './sphere';
import { triangleCramer, triangleMollerTrumbore, triangleWatertight } from './triangle';
import type { SphereMethod, TriangleMethod, TraceOptions } from './types';
import { resolveRange } from './validate';

export interface SphereBatchOptions extends TraceOptions {
  method?: Exclude<SphereMethod, 'exact'>;
}

export interface TriangleBatchOptions extends TraceOptions {
  method?: Exclude<TriangleMethod, 'exact'>;
  cullBackfaces?: boolean;
}

const range = [0, 0];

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
  const maxUlps = options.maxUlps === undefined ? DEFAULT_MAX_ULPS : checkMaxUlps(options.maxUlps);
  // Methods and precisions the kernels do not have, and bad ranges, miss everywhere.
  const ok = resolveRange(options.tMin, options.tMax, range);
  const f32 = precision === 'float32';
  if (ok && (f32 || precision === 'float64')) {
    if (method === 'textbook')
      return (f32 ? sphereTextbook32 : sphereTextbook)(rays, spheres, out, n, range[0], range[1]);
    if (method === 'stable') return (f32 ? sphereStable32 : sphereStable)(rays, spheres, out, n, range[0], range[1]);
    if (method === 'robust' && !f32) return sphereRobust(rays, spheres, out, n, range[0], range[1], undefined, maxUlps);
  }
  out.fill(Infinity, 0, n);
  return 0;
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
  const maxUlps = options.maxUlps === undefined ? DEFAULT_MAX_ULPS : checkMaxUlps(options.maxUlps);
  const ok = resolveRange(options.tMin, options.tMax, range);
  const f32 = precision === 'float32';
  const lo = range[0],
    hi = range[1];
  if (ok && (f32 || precision === 'float64')) {
    if (method === 'cramer') return (f32 ? triangleCramer32 : triangleCramer)(rays, triangles, out, n, lo, hi, cull);
    if (method === 'moller-trumbore')
      return (f32 ? triangleMollerTrumbore32 : triangleMollerTrumbore)(rays, triangles, out, n, lo, hi, cull);
    if (method === 'watertight')
      return (f32 ? triangleWatertight32 : triangleWatertight)(rays, triangles, out, n, lo, hi, cull);
    if (method === 'robust' && !f32) return triangleRobust(rays, triangles, out, n, lo, hi, cull, undefined, maxUlps);
  }
  out.fill(Infinity, 0, n);
  return 0;
}
