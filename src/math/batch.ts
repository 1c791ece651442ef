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

import { DEFAULT_PRECISION, DEFAULT_SPHERE_METHOD, DEFAULT_TRIANGLE_METHOD, kernelOf } from './registry';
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

/** Nearest t per ray–sphere pair into out (+Infinity for a miss); returns the hit count. */
export function intersectSpheres(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  options: SphereBatchOptions = {},
): number {
  const n = Math.min(Math.floor(rays.length / 6), Math.floor(spheres.length / 4), out.length);
  const kernel = kernelOf(
    'sphere',
    options.method ?? DEFAULT_SPHERE_METHOD,
    options.precision ?? DEFAULT_PRECISION,
    true,
  );
  // A bad range is data, not a wrong option: every ray misses, as the trace says why.
  if (!resolveRange(options.tMin, options.tMax, range)) {
    out.fill(Infinity, 0, n);
    return 0;
  }
  return kernel(rays, spheres, out, n, range[0], range[1], undefined, resolveMaxUlps(options.maxUlps));
}

/** t per ray–triangle pair into out (+Infinity for a miss); returns the hit count. */
export function intersectTriangles(
  rays: Float64Array,
  triangles: Float64Array,
  out: Float64Array,
  options: TriangleBatchOptions = {},
): number {
  const n = Math.min(Math.floor(rays.length / 6), Math.floor(triangles.length / 9), out.length);
  const kernel = kernelOf(
    'triangle',
    options.method ?? DEFAULT_TRIANGLE_METHOD,
    options.precision ?? DEFAULT_PRECISION,
    true,
  );
  if (!resolveRange(options.tMin, options.tMax, range)) {
    out.fill(Infinity, 0, n);
    return 0;
  }
  return kernel(
    rays,
    triangles,
    out,
    n,
    range[0],
    range[1],
    options.cullBackfaces === true,
    undefined,
    resolveMaxUlps(options.maxUlps),
  );
}
