// Batch kernels: ray i against primitive i, from packed typed arrays.
// rays: ox, oy, oz, dx, dy, dz per ray; spheres: cx, cy, cz, r; triangles:
// ax, ay, az, bx, by, bz, cx, cy, cz. Each writes the nearest t in [tMin, tMax]
// or +Infinity to out[i] and returns the number of hits. They run the very
// functions traceSphere/traceTriangle run (without steps), with the same
// input checks, so a kernel's t is bit for bit the trace's t; they allocate
// nothing per call. The count is the smallest of what the arrays hold. The
// method and precision come from the registry (registry.ts); one it does not
// list throws a RangeError naming the choices.
//
// Each method's loop lives in the method itself (sphere.ts, triangle.ts), so
// V8 compiles one tight loop per method with no call per ray; a shared loop
// calling its method through a parameter is one call site seeing several
// functions, which V8 will not inline (measured 2.4× slower for spheres).

import {
  DEFAULT_PRECISION,
  DEFAULT_SPHERE_METHOD,
  DEFAULT_TRIANGLE_METHOD,
  kernelOf,
  type Kind,
  type SphereKernel,
  type TriangleKernel,
} from './registry';
import { resolveMaxUlps } from './robust';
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

/**
 * Writes the options' [tMin, tMax] to `range`; for a bad range (data, not a
 * wrong option: the trace says why) every ray misses and it returns false.
 */
function inRange(options: TraceOptions, out: Float64Array, n: number): boolean {
  if (resolveRange(options.tMin, options.tMax, range)) return true;
  out.fill(Infinity, 0, n);
  return false;
}

/**
 * What both primitives' batches share: the method, precision and maxUlps
 * checked (a RangeError for a wrong one), the count of pairs the arrays hold
 * (`stride` numbers a primitive), and the range; then the kernel, or every ray
 * a miss for a bad range.
 */
function run(
  kind: Kind,
  method: SphereMethod | TriangleMethod,
  rays: Float64Array,
  prims: Float64Array,
  stride: number,
  out: Float64Array,
  options: TraceOptions,
  cull: boolean,
): number {
  const maxUlps = resolveMaxUlps(options.maxUlps);
  const kernel = kernelOf(kind, method, options.precision ?? DEFAULT_PRECISION, true);
  const n = Math.min(Math.floor(rays.length / 6), Math.floor(prims.length / stride), out.length);
  if (!inRange(options, out, n)) return 0;
  return kind === 'sphere'
    ? (kernel as SphereKernel)(rays, prims, out, n, range[0], range[1], undefined, maxUlps)
    : (kernel as TriangleKernel)(rays, prims, out, n, range[0], range[1], cull, undefined, maxUlps);
}

/** Nearest t per ray–sphere pair into out (+Infinity for a miss); returns the hit count. */
export function intersectSpheres(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  options: SphereBatchOptions = {},
): number {
  return run('sphere', options.method ?? DEFAULT_SPHERE_METHOD, rays, spheres, 4, out, options, false);
}

/** t per ray–triangle pair into out (+Infinity for a miss); returns the hit count. */
export function intersectTriangles(
  rays: Float64Array,
  triangles: Float64Array,
  out: Float64Array,
  options: TriangleBatchOptions = {},
): number {
  const cull = options.cullBackfaces === true;
  return run('triangle', options.method ?? DEFAULT_TRIANGLE_METHOD, rays, triangles, 9, out, options, cull);
}
