// castRays: the nearest hit of each ray over a small scene — a flat list of
// spheres and triangles in the batch layouts (cx, cy, cz, r per sphere; ax, …,
// cz per triangle). The scene the page casts has one sphere and one triangle,
// so there is no acceleration structure: every ray meets every primitive
// (docs/architecture.md, "Model only what a scene needs").
//
// It runs the batch kernels (intersectSpheres/intersectTriangles), which test
// ray k against primitive k, so each primitive is laid out once per ray in
// scratch (by doubling copies: a memmove, not a loop) and kept there while the
// scene stays the same — a drag of e or d casts new rays against the same
// copies. The kernels' t is bit for bit the trace's t (batch.ts), so the
// nearest hit is the one traceSphere/traceTriangle would report.
//
// β and γ are the method's own numbers, the values its trace shows: for each
// ray whose nearest hit is a triangle, traceTriangle runs on that ray alone
// (the method's n = 1 steps path) into a reused trace. Only triangle pixels pay
// for it; the kernels stay the fast path for the rest (src/eye/bench.ts
// measures the cost).

import { intersectSpheres, intersectTriangles, type SphereBatchOptions, type TriangleBatchOptions } from './batch';
import { createTriangleTrace, traceTriangle } from './trace';
import type { Precision, Ray, SphereMethod, TriangleMethod, TriangleOptions, TriangleTrace } from './types';
import type { Vec3 } from './vec3';

/** The methods castRays can cast with: those with a batch kernel (exact has none). */
export type CastSphereMethod = Exclude<SphereMethod, 'exact'>;
export type CastTriangleMethod = Exclude<TriangleMethod, 'exact'>;

const CAST_SPHERE_METHODS: readonly CastSphereMethod[] = ['textbook', 'stable', 'robust'];
const CAST_TRIANGLE_METHODS: readonly CastTriangleMethod[] = ['cramer', 'moller-trumbore', 'watertight', 'robust'];

/** A scene as packed arrays: 4 numbers per sphere, 9 per triangle. */
export interface CastScene {
  spheres: Float64Array;
  triangles: Float64Array;
}

/** Per ray: the nearest hit. */
export interface CastHits {
  /** The nearest t in [tMin, tMax]; +Infinity for a miss (the kernels' convention). */
  t: Float64Array;
  /** Which primitive: 0 … S−1 the spheres, S … S+T−1 the triangles; −1 for none. */
  primitive: Int32Array;
  /** β and γ of a triangle hit, as the method computed them; NaN otherwise (or when not asked for). */
  beta: Float64Array;
  gamma: Float64Array;
}

export interface CastOptions {
  sphereMethod?: CastSphereMethod;
  triangleMethod?: CastTriangleMethod;
  precision?: Precision;
  tMin?: number;
  tMax?: number;
  cullBackfaces?: boolean;
  /** Fill beta and gamma (default true); shadow rays need only t and which primitive. */
  barycentrics?: boolean;
  /** Cast only the first `count` rays (default: as many as rays and hits hold). */
  count?: number;
  /** Caller-held scratch; by default one module-level scratch is shared. */
  scratch?: CastScratch;
}

/** Scratch for castRays: grown when the ray count or the scene grows, reused otherwise. */
export interface CastScratch {
  /** One buffer per primitive, that primitive repeated once per ray (the kernels' layout). */
  sphereCopies: Float64Array[];
  triangleCopies: Float64Array[];
  /** How many rays each copy holds, valid while its first entry equals the scene's (checked per call). */
  sphereCopied: number[];
  triangleCopied: number[];
  /** One primitive's t per ray. */
  t: Float64Array;
  /** traceTriangle's ray, options and trace, reused for β and γ. */
  ray: Ray;
  triangle: { a: Vec3; b: Vec3; c: Vec3 };
  traceOptions: TriangleOptions;
  trace: TriangleTrace;
}

export function createCastScratch(): CastScratch {
  const v = (): Vec3 => ({ x: 0, y: 0, z: 0 });
  return {
    sphereCopies: [],
    triangleCopies: [],
    sphereCopied: [],
    triangleCopied: [],
    t: new Float64Array(0),
    ray: { origin: v(), direction: v() },
    triangle: { a: v(), b: v(), c: v() },
    traceOptions: {},
    trace: createTriangleTrace(),
  };
}

/** Hit arrays for n rays. */
export function createCastHits(n: number): CastHits {
  return {
    t: new Float64Array(n),
    primitive: new Int32Array(n),
    beta: new Float64Array(n),
    gamma: new Float64Array(n),
  };
}

const shared = createCastScratch();
const sphereOptions: SphereBatchOptions = {};
const triangleOptions: TriangleBatchOptions = {};

/**
 * Makes copies[index] hold primitive `index` of `prims` (stride numbers each)
 * repeated n times. Kept from the last call when the values are the same
 * (compared as numbers: a NaN never matches, so it is simply copied again).
 */
function layOut(
  prims: Float64Array,
  index: number,
  stride: number,
  n: number,
  copies: Float64Array[],
  copied: number[],
): Float64Array {
  let buf = copies[index];
  if (buf === undefined || buf.length < n * stride) {
    // Grow to the ray count (allocation only when the count grows).
    buf = copies[index] = new Float64Array(n * stride);
    copied[index] = 0;
  }
  const base = index * stride;
  let same = copied[index] >= n;
  for (let q = 0; q < stride && same; q++) same = buf[q] === prims[base + q];
  if (!same) {
    for (let q = 0; q < stride; q++) buf[q] = prims[base + q];
    // Doubling copies: log₂ n memmoves instead of n·stride scalar writes.
    const total = n * stride;
    for (let len = stride; len < total; len *= 2) buf.copyWithin(len, 0, Math.min(len, total - len));
    copied[index] = n;
  }
  return buf;
}

function checkMethods(sphereMethod: string, triangleMethod: string, precision: string): void {
  if (!CAST_SPHERE_METHODS.includes(sphereMethod as CastSphereMethod))
    throw new RangeError(
      `castRays: sphereMethod must be one of ${CAST_SPHERE_METHODS.join(', ')} (got '${sphereMethod}')`,
    );
  if (!CAST_TRIANGLE_METHODS.includes(triangleMethod as CastTriangleMethod))
    throw new RangeError(
      `castRays: triangleMethod must be one of ${CAST_TRIANGLE_METHODS.join(', ')} (got '${triangleMethod}')`,
    );
  if (precision !== 'float64' && precision !== 'float32')
    throw new RangeError(`castRays: precision must be float64 or float32 (got '${precision}')`);
  // robust's point is exactness: it has no float32 kernel (batch.ts), so asking for one is a programming error.
  if (precision === 'float32' && (sphereMethod === 'robust' || triangleMethod === 'robust'))
    throw new RangeError("castRays: method 'robust' has no float32 kernel (use float64)");
}

/**
 * Casts each ray (ox, oy, oz, dx, dy, dz) against every sphere and triangle of
 * the scene; writes the nearest hit to `hits` and returns how many rays hit.
 * Ties go to the lower primitive index. Bad input (NaN, zero d, a negative
 * radius, a degenerate triangle) never hits, as in the kernels; an unknown
 * method or precision throws a RangeError.
 */
export function castRays(rays: Float64Array, scene: CastScene, hits: CastHits, options: CastOptions = {}): number {
  const sphereMethod = options.sphereMethod ?? 'stable';
  const triangleMethod = options.triangleMethod ?? 'watertight';
  const precision = options.precision ?? 'float64';
  checkMethods(sphereMethod, triangleMethod, precision);
  const s = options.scratch ?? shared;
  const n = Math.max(
    0,
    Math.min(
      Math.floor(rays.length / 6),
      hits.t.length,
      hits.primitive.length,
      hits.beta.length,
      hits.gamma.length,
      options.count ?? Infinity,
    ),
  );
  const nS = Math.floor(scene.spheres.length / 4);
  const nT = Math.floor(scene.triangles.length / 9);
  const t = hits.t,
    prim = hits.primitive;
  t.fill(Infinity, 0, n);
  prim.fill(-1, 0, n);
  hits.beta.fill(NaN, 0, n);
  hits.gamma.fill(NaN, 0, n);
  if (n === 0) return 0;
  if (s.t.length < n) s.t = new Float64Array(n);
  const tk = s.t;

  sphereOptions.method = sphereMethod;
  sphereOptions.precision = precision;
  sphereOptions.tMin = options.tMin;
  sphereOptions.tMax = options.tMax;
  for (let q = 0; q < nS; q++) {
    const copy = layOut(scene.spheres, q, 4, n, s.sphereCopies, s.sphereCopied);
    if (intersectSpheres(rays, copy, tk, sphereOptions) === 0) continue;
    for (let k = 0; k < n; k++)
      if (tk[k] < t[k]) {
        t[k] = tk[k];
        prim[k] = q;
      }
  }
  triangleOptions.method = triangleMethod;
  triangleOptions.precision = precision;
  triangleOptions.tMin = options.tMin;
  triangleOptions.tMax = options.tMax;
  triangleOptions.cullBackfaces = options.cullBackfaces === true;
  for (let q = 0; q < nT; q++) {
    const copy = layOut(scene.triangles, q, 9, n, s.triangleCopies, s.triangleCopied);
    if (intersectTriangles(rays, copy, tk, triangleOptions) === 0) continue;
    for (let k = 0; k < n; k++)
      if (tk[k] < t[k]) {
        t[k] = tk[k];
        prim[k] = nS + q;
      }
  }

  let count = 0;
  for (let k = 0; k < n; k++) count += prim[k] >= 0 ? 1 : 0;
  if (options.barycentrics !== false && nT > 0) fillBarycentrics(rays, scene.triangles, nS, n, hits, s, options);
  return count;
}

/** β, γ of each triangle hit from the method's trace of that ray alone. */
function fillBarycentrics(
  rays: Float64Array,
  tris: Float64Array,
  nS: number,
  n: number,
  hits: CastHits,
  s: CastScratch,
  options: CastOptions,
): void {
  const o = s.traceOptions;
  o.method = options.triangleMethod ?? 'watertight';
  o.precision = options.precision ?? 'float64';
  o.tMin = options.tMin;
  o.tMax = options.tMax;
  o.cullBackfaces = options.cullBackfaces === true;
  const ray = s.ray,
    e = ray.origin,
    d = ray.direction;
  const tri = s.triangle;
  let loaded = -1;
  for (let k = 0; k < n; k++) {
    const q = hits.primitive[k] - nS;
    if (q < 0) continue;
    if (q !== loaded) {
      const j = 9 * q;
      tri.a.x = tris[j];
      tri.a.y = tris[j + 1];
      tri.a.z = tris[j + 2];
      tri.b.x = tris[j + 3];
      tri.b.y = tris[j + 4];
      tri.b.z = tris[j + 5];
      tri.c.x = tris[j + 6];
      tri.c.y = tris[j + 7];
      tri.c.z = tris[j + 8];
      loaded = q;
    }
    const i = 6 * k;
    e.x = rays[i];
    e.y = rays[i + 1];
    e.z = rays[i + 2];
    d.x = rays[i + 3];
    d.y = rays[i + 4];
    d.z = rays[i + 5];
    const tr = traceTriangle(ray, tri, o, s.trace);
    hits.beta[k] = tr.beta;
    hits.gamma[k] = tr.gamma;
  }
}
