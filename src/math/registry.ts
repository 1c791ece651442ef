// The one list of methods: per primitive, each method with its label, the
// precisions it exists in and their kernel functions, whether the batch API
// offers it, and how its inputs are validated. batch.ts, trace.ts, the
// benchmark's contestants, the page's choices and the tests all read it, so
// adding a method (or a precision of one) is one entry here. A method, a
// precision or a combination not listed is a programming error: the lookups
// throw a RangeError naming the choices (docs/architecture.md, "bad options").

import { sphereExact, triangleExact } from './exact';
import { sphereRobust } from './robust';
import { triangleRobust } from './robustTriangle';
import { sphereStable, sphereTextbook } from './sphere';
import { sphereStable32, sphereTextbook32 } from './sphere32';
import { triangleCramer, triangleMollerTrumbore, triangleWatertight } from './triangle';
import { triangleCramer32, triangleMollerTrumbore32, triangleWatertight32 } from './triangle32';
import type { Precision, SphereMethod, SphereSteps, TriangleMethod, TriangleSteps } from './types';

/** What every kernel takes first: the packed arrays, the count and the t range. */
type Packed = [rays: Float64Array, prims: Float64Array, out: Float64Array, n: number, tMin: number, tMax: number];

/**
 * A sphere kernel: ray k (rays: ox, oy, oz, dx, dy, dz) against sphere k
 * (prims: cx, cy, cz, r) for k < n; the nearest t in [tMin, tMax] or
 * +Infinity into out[k]; returns the hit count. With `s` (n = 1) it also
 * writes its steps. `maxUlps` is robust's error knob; the others ignore it.
 */
export type SphereKernel = (...args: [...Packed, s?: SphereSteps, maxUlps?: number]) => number;

/** A triangle kernel: as SphereKernel, with triangles packed ax, ay, az, bx, …, cz and back-face culling. */
export type TriangleKernel = (...args: [...Packed, cull: boolean, s?: TriangleSteps, maxUlps?: number]) => number;

export type Kind = 'sphere' | 'triangle';

export interface MethodInfo<K> {
  /** How the page and the report name it. */
  label: string;
  /** The precisions it exists in, each with its kernel; the first is its default. */
  kernels: Partial<Record<Precision, K>>;
  /** intersectSpheres / intersectTriangles offer it (exact is a reference, not a kernel to batch). */
  batch: boolean;
  /**
   * Its verdicts are exact (robust, exact): it takes any finite nonzero d
   * (d·d is not formed in doubles) and a triangle is degenerate only when
   * exactly so.
   */
  exactVerdicts: boolean;
}

/** Every precision, float64 (the default) first. */
export const PRECISIONS: readonly Precision[] = ['float64', 'float32'];
export const DEFAULT_PRECISION: Precision = 'float64';
export const DEFAULT_SPHERE_METHOD: SphereMethod = 'stable';
export const DEFAULT_TRIANGLE_METHOD: TriangleMethod = 'watertight';

/** A registry entry: by default in the batch API, with verdicts as the method computes them. */
function entry<K>(
  label: string,
  kernels: Partial<Record<Precision, K>>,
  { batch = true, exactVerdicts = false } = {},
): MethodInfo<K> {
  return { label, kernels, batch, exactVerdicts };
}

export const SPHERE_REGISTRY: Readonly<Record<SphereMethod, MethodInfo<SphereKernel>>> = {
  textbook: entry('textbook', { float64: sphereTextbook, float32: sphereTextbook32 }),
  stable: entry('stable', { float64: sphereStable, float32: sphereStable32 }),
  robust: entry('robust', { float64: sphereRobust }, { exactVerdicts: true }),
  exact: entry('exact', { float64: sphereExact }, { batch: false, exactVerdicts: true }),
};

export const TRIANGLE_REGISTRY: Readonly<Record<TriangleMethod, MethodInfo<TriangleKernel>>> = {
  cramer: entry('cramer', { float64: triangleCramer, float32: triangleCramer32 }),
  'moller-trumbore': entry('moller-trumbore', { float64: triangleMollerTrumbore, float32: triangleMollerTrumbore32 }),
  watertight: entry('watertight', { float64: triangleWatertight, float32: triangleWatertight32 }),
  robust: entry('robust', { float64: triangleRobust }, { exactVerdicts: true }),
  exact: entry('exact', { float64: triangleExact }, { batch: false, exactVerdicts: true }),
};

const REGISTRY = { sphere: SPHERE_REGISTRY, triangle: TRIANGLE_REGISTRY } as const;

/** The methods of a primitive, in the registry's order (`batch`: only those intersectSpheres/Triangles offer). */
export function methodsOf(kind: 'sphere', options?: { batch?: boolean }): readonly SphereMethod[];
export function methodsOf(kind: 'triangle', options?: { batch?: boolean }): readonly TriangleMethod[];
export function methodsOf(kind: Kind, options?: { batch?: boolean }): readonly string[];
export function methodsOf(kind: Kind, options: { batch?: boolean } = {}): readonly string[] {
  const reg = REGISTRY[kind] as Record<string, MethodInfo<unknown>>;
  return Object.keys(reg).filter((m) => options.batch !== true || reg[m].batch);
}

/** The precisions a method exists in (its default first); [] for an unknown method. */
export function precisionsOf(kind: Kind, method: string): readonly Precision[] {
  const info = infoOf(kind, method);
  return info === undefined ? [] : PRECISIONS.filter((p) => info.kernels[p] !== undefined);
}

/** True when the method exists in that precision. */
export function hasPrecision(kind: Kind, method: string, precision: string): boolean {
  return (precisionsOf(kind, method) as readonly string[]).includes(precision);
}

/** Every method × precision with a batch kernel, float64 first: the benchmark's contestants. */
export function batchCombinations(kind: Kind): { method: string; precision: Precision }[] {
  return PRECISIONS.flatMap((precision) =>
    methodsOf(kind, { batch: true })
      .filter((method) => hasPrecision(kind, method, precision))
      .map((method) => ({ method, precision })),
  );
}

/** The registry entry of a method, or undefined when it has none. */
export function infoOf(kind: 'sphere', method: string): MethodInfo<SphereKernel> | undefined;
export function infoOf(kind: 'triangle', method: string): MethodInfo<TriangleKernel> | undefined;
export function infoOf(kind: Kind, method: string): MethodInfo<SphereKernel | TriangleKernel> | undefined;
export function infoOf(kind: Kind, method: string): MethodInfo<SphereKernel | TriangleKernel> | undefined {
  const reg = REGISTRY[kind] as Record<string, MethodInfo<SphereKernel | TriangleKernel>>;
  return typeof method === 'string' && Object.hasOwn(reg, method) ? reg[method] : undefined;
}

const list = (xs: readonly string[]) => xs.join(', ');

/**
 * The kernel of method × precision, or a RangeError naming the choices: an
 * unknown method, an unknown precision, a precision the method does not exist
 * in (robust and exact in float32), or (with `batch`) a method the batch API
 * does not offer. Allocates nothing.
 */
export function kernelOf(kind: 'sphere', method: string, precision: string, batch: boolean): SphereKernel;
export function kernelOf(kind: 'triangle', method: string, precision: string, batch: boolean): TriangleKernel;
export function kernelOf(kind: Kind, method: string, precision: string, batch: boolean): SphereKernel | TriangleKernel;
export function kernelOf(kind: Kind, method: string, precision: string, batch: boolean): SphereKernel | TriangleKernel {
  const info = infoOf(kind, method);
  if (info === undefined || (batch && !info.batch)) {
    const what = info === undefined ? `unknown ${kind} method` : `${kind} method with no batch kernel:`;
    throw new RangeError(`${what} '${String(method)}' (one of ${list(methodsOf(kind, { batch }))})`);
  }
  const kernel = (PRECISIONS as readonly unknown[]).includes(precision)
    ? info.kernels[precision as Precision]
    : undefined;
  if (kernel !== undefined) return kernel;
  if (!(PRECISIONS as readonly unknown[]).includes(precision))
    throw new RangeError(`unknown precision '${String(precision)}' (one of ${list(PRECISIONS)})`);
  throw new RangeError(
    `${kind} method '${method}' has no ${precision} version (it exists in ${list(precisionsOf(kind, method))})`,
  );
}
