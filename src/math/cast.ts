// castRays: the nearest hit of each ray over a small scene — a flat list of
// spheres and triangles in the batch layouts (cx, cy, cz, r per sphere; ax, …,
// cz per triangle). The scene the page casts has one sphere and one triangle,
// so there is no acceleration structure: every ray meets every primitive
// (docs/architecture.md, "Model only what a scene needs").
//
// It runs the batch kernels (intersectSpheres/intersectTriangles, from the
// registry: an unknown method or precision is their RangeError), which test
// ray k against primitive k, so each primitive is laid out once per ray in
// scratch (by doubling copies: a memmove, not a loop) and kept there while the
// scene stays the same — a drag of e or d casts new rays against the same
// copies. The kernels' t is bit for bit the trace's t (batch.ts), so the
// nearest hit is the one traceSphere/traceTriangle would report.
//
// β and γ are the method's own numbers, the values its trace shows: for each
// ray whose nearest hit is a triangle, the method's kernel runs on that ray
// alone with a steps object (n = 1), the call traceTriangle makes. Only
// triangle pixels pay for it; the batch kernels stay the fast path for the
// rest. Measured per triangle pixel: ~0.05–0.2 µs for cramer … watertight
// (float32 too; a whole traceTriangle call costs 0.2–1 µs). robust's steps
// path computes exact's correctly rounded β, γ in BigInt (~14 µs: 100 ms for
// an image the triangle fills), so for robust the same doubles are certified
// without BigInt first (triangleRobustBarycentrics, robustTriangle.ts),
// robust's own path taking the rest. src/eye/bench.ts reports what each costs
// an image.

import { intersectSpheres, intersectTriangles, type SphereBatchOptions, type TriangleBatchOptions } from './batch';
import { hasPrecision, kernelOf, methodsOf, PRECISIONS, type TriangleKernel } from './registry';
import { createTriangleTrace } from './trace';
import type { Precision, SphereMethod, TriangleMethod, TriangleSteps } from './types';
import { triangleRobustBarycentrics } from './robustTriangle';
import { resolveRange } from './validate';

/** The methods castRays can cast with: those with a batch kernel (exact has none). */
export type CastSphereMethod = Exclude<SphereMethod, 'exact'>;
export type CastTriangleMethod = Exclude<TriangleMethod, 'exact'>;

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
  /** One ray, one triangle, one t and a steps object: the n = 1 call that gives β and γ. */
  ray: Float64Array;
  prim: Float64Array;
  t1: Float64Array;
  steps: TriangleSteps;
}

export function createCastScratch(): CastScratch {
  return {
    sphereCopies: [],
    triangleCopies: [],
    sphereCopied: [],
    triangleCopied: [],
    t: new Float64Array(0),
    ray: new Float64Array(6),
    prim: new Float64Array(9),
    t1: new Float64Array(1),
    steps: createTriangleTrace(),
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
const range = [0, 0];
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

/**
 * Every sphere method × triangle method × precision castRays can cast with
 * (both with a batch kernel in that precision), float64 first, from the registry.
 */
export function castCombinations(): [CastSphereMethod, CastTriangleMethod, Precision][] {
  const out: [CastSphereMethod, CastTriangleMethod, Precision][] = [];
  for (const p of PRECISIONS)
    for (const sm of methodsOf('sphere', { batch: true }))
      for (const tm of methodsOf('triangle', { batch: true }))
        if (hasPrecision('sphere', sm, p) && hasPrecision('triangle', tm, p))
          out.push([sm as CastSphereMethod, tm as CastTriangleMethod, p]);
  return out;
}

/**
 * The kernels castRays runs (the registry's lookup, registry.ts): an unknown
 * method or precision, exact (no batch kernel), or robust in float32 throws a
 * RangeError naming the choices.
 */
function checkMethods(sphereMethod: string, triangleMethod: string, precision: string): TriangleKernel {
  kernelOf('sphere', sphereMethod, precision, true);
  return kernelOf('triangle', triangleMethod, precision, true);
}

/** Per ray, primitive `index`'s t where it is nearer than the nearest so far (ties keep the lower index). */
function keepNearer(tk: Float64Array, t: Float64Array, prim: Int32Array, n: number, index: number): void {
  for (let k = 0; k < n; k++)
    if (tk[k] < t[k]) {
      t[k] = tk[k];
      prim[k] = index;
    }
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
  const triangleKernel = checkMethods(sphereMethod, triangleMethod, precision);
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
    if (intersectSpheres(rays, copy, tk, sphereOptions) > 0) keepNearer(tk, t, prim, n, q);
  }
  triangleOptions.method = triangleMethod;
  triangleOptions.precision = precision;
  triangleOptions.tMin = options.tMin;
  triangleOptions.tMax = options.tMax;
  triangleOptions.cullBackfaces = options.cullBackfaces === true;
  for (let q = 0; q < nT; q++) {
    const copy = layOut(scene.triangles, q, 9, n, s.triangleCopies, s.triangleCopied);
    if (intersectTriangles(rays, copy, tk, triangleOptions) > 0) keepNearer(tk, t, prim, n, nS + q);
  }

  let count = 0;
  for (let k = 0; k < n; k++) count += prim[k] >= 0 ? 1 : 0;
  if (options.barycentrics !== false && nT > 0)
    fillBarycentrics(rays, scene.triangles, nS, n, hits, s, options, triangleKernel);
  return count;
}

/**
 * β, γ of each triangle hit: the method's core on that ray alone, n = 1 with a
 * steps object — the very call traceTriangle makes (trace.ts), so the numbers
 * are the ones its trace shows (tests/math/cast.test.ts holds them bit for bit).
 * The kernel already found the hit, so the input passed the trace's checks.
 */
function fillBarycentrics(
  rays: Float64Array,
  tris: Float64Array,
  nS: number,
  n: number,
  hits: CastHits,
  s: CastScratch,
  options: CastOptions,
  core: TriangleKernel,
): void {
  // β and γ do not depend on the range (every method computes them before it decides),
  // but the call is the trace's: [tMin, tMax] resolved as it resolves them.
  if (!resolveRange(options.tMin, options.tMax, range)) return;
  const cull = options.cullBackfaces === true;
  const robust = options.triangleMethod === 'robust';
  const ray = s.ray,
    prim = s.prim,
    steps = s.steps,
    t1 = s.t1;
  let loaded = -1;
  for (let k = 0; k < n; k++) {
    const q = hits.primitive[k] - nS;
    if (q < 0) continue;
    if (q !== loaded) {
      for (let i = 0; i < 9; i++) prim[i] = tris[9 * q + i];
      loaded = q;
    }
    // robust: its β, γ are exact's, correctly rounded; certified here without BigInt when possible.
    if (robust) {
      if (triangleRobustBarycentrics(rays, 6 * k, prim, BG)) {
        hits.beta[k] = BG[0];
        hits.gamma[k] = BG[1];
        robustBarycentricCount.certified++;
        continue;
      }
      robustBarycentricCount.fallback++;
    }
    for (let i = 0; i < 6; i++) ray[i] = rays[6 * k + i];
    core(ray, prim, t1, 1, range[0], range[1], cull, steps);
    hits.beta[k] = steps.beta;
    hits.gamma[k] = steps.gamma;
  }
}

/** How many robust β, γ pairs the certified path gave, and how many went to robust's own steps path (for tests and the bench). */
export const robustBarycentricCount = { certified: 0, fallback: 0 };

/** β, γ out of triangleRobustBarycentrics (robustTriangle.ts). */
const BG = new Float64Array(2);
