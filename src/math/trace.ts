// traceSphere and traceTriangle: one ray against one primitive, every
// intermediate kept for the page. The trace object doubles as the method's
// steps object, so passing `out` lets a caller trace without allocating.

import { triangleDegenerateExact } from './exact';
import { sphereInputCode32, triangleInputCode32 } from './float32';
import {
  DEFAULT_PRECISION,
  DEFAULT_SPHERE_METHOD,
  DEFAULT_TRIANGLE_METHOD,
  infoOf,
  kernelOf,
  methodsOf,
  SPHERE_REGISTRY,
  TRIANGLE_REGISTRY,
  type Kind,
  type SphereKernel,
  type TriangleKernel,
} from './registry';
import { resolveMaxUlps, ulpOf } from './robust';
import type {
  Precision,
  Ray,
  Sphere,
  SphereMethod,
  SphereOptions,
  SphereTrace,
  TraceOptions,
  Triangle,
  TriangleMethod,
  TriangleOptions,
  TriangleTrace,
} from './types';
import { BAD_RANGE, DEGENERATE, OK, REASONS, resolveRange, sphereInputCode, triangleInputCode } from './validate';
import type { Vec3 } from './vec3';

export type SphereCore = SphereKernel;
export type TriangleCore = TriangleKernel;

// One ray and one primitive packed as the methods read them (module scratch:
// tracing allocates nothing when given `out`).
const RAY = new Float64Array(6);
const PRIM = new Float64Array(9);
const T = new Float64Array(1);

/** Packs a vector into a scratch array at offset i. */
function put(to: Float64Array, i: number, v: Vec3): void {
  to[i] = v.x;
  to[i + 1] = v.y;
  to[i + 2] = v.z;
}

/** The float64 implementation of each sphere method (registry.ts has every precision). */
export const SPHERE_CORES: Partial<Record<SphereMethod, SphereCore>> = Object.fromEntries(
  Object.entries(SPHERE_REGISTRY).map(([m, info]) => [m, info.kernels.float64]),
);

/** The float64 implementation of each triangle method. */
export const TRIANGLE_CORES: Partial<Record<TriangleMethod, TriangleCore>> = Object.fromEntries(
  Object.entries(TRIANGLE_REGISTRY).map(([m, info]) => [m, info.kernels.float64]),
);

/** Every sphere method, in the registry's order. */
export const SPHERE_METHODS: readonly SphereMethod[] = methodsOf('sphere');
/** Every triangle method, in the registry's order. */
export const TRIANGLE_METHODS: readonly TriangleMethod[] = methodsOf('triangle');

const nanVec = (): Vec3 => ({ x: NaN, y: NaN, z: NaN });

/** A blank sphere trace (every number NaN), for reuse as `out`. */
export function createSphereTrace(): SphereTrace {
  return {
    method: 'stable',
    precision: 'float64',
    A: NaN,
    B: NaN,
    C: NaN,
    discriminant: NaN,
    t0: NaN,
    t1: NaN,
    perpDistance: NaN,
    hit: false,
    t: NaN,
    root: -1,
    originInside: false,
    ...blankResult(),
  };
}

/** What both blank traces end with: no point, normal, reason, tier or bound. */
function blankResult() {
  return {
    point: nanVec(),
    normal: nanVec(),
    invalid: undefined,
    decidedBy: undefined,
    tBound: NaN,
    tBoundUlps: NaN,
  };
}

/** A blank triangle trace (every number NaN), for reuse as `out`. */
export function createTriangleTrace(): TriangleTrace {
  return {
    method: 'watertight',
    precision: 'float64',
    hit: false,
    t: NaN,
    beta: NaN,
    gamma: NaN,
    alpha: NaN,
    tPlane: NaN,
    det: NaN,
    frontFace: false,
    culled: false,
    a: NaN,
    b: NaN,
    c: NaN,
    d: NaN,
    e: NaN,
    f: NaN,
    g: NaN,
    h: NaN,
    i: NaN,
    j: NaN,
    k: NaN,
    l: NaN,
    M: NaN,
    ...blankResult(),
  };
}

const range = [0, 0];

/** What every trace clears before a method fills it: the point, the normal, why not, the tier. */
function resetCommon<T extends SphereTrace | TriangleTrace>(out: T): T {
  out.point.x = out.point.y = out.point.z = NaN;
  out.normal.x = out.normal.y = out.normal.z = NaN;
  out.invalid = undefined;
  out.decidedBy = undefined;
  out.tBound = out.tBoundUlps = NaN;
  return out;
}

function resetSphere(out: SphereTrace, method: SphereMethod, precision: Precision) {
  out.method = method;
  out.precision = precision;
  out.A = out.B = out.C = out.discriminant = out.t0 = out.t1 = out.perpDistance = out.t = NaN;
  out.hit = false;
  out.root = -1;
  out.originInside = false;
  return resetCommon(out);
}

/** A trace's method, precision and maxUlps, as checkedKernel resolved them (module scratch: nothing allocated per trace). */
const CHECKED = { method: '', precision: DEFAULT_PRECISION as Precision, maxUlps: 0 };

/**
 * The kernel a trace runs, its options resolved into CHECKED (defaults: stable
 * or watertight, float64, maxUlps 4). An unknown method or precision, one the
 * method does not exist in (robust or exact in float32), or a wrong maxUlps:
 * a RangeError.
 */
function checkedKernel(kind: 'sphere', options: SphereOptions): SphereKernel;
function checkedKernel(kind: 'triangle', options: TriangleOptions): TriangleKernel;
function checkedKernel(kind: Kind, options: SphereOptions | TriangleOptions): SphereKernel | TriangleKernel {
  const method = options.method ?? (kind === 'sphere' ? DEFAULT_SPHERE_METHOD : DEFAULT_TRIANGLE_METHOD);
  const precision = options.precision ?? DEFAULT_PRECISION;
  CHECKED.maxUlps = resolveMaxUlps(options.maxUlps);
  const core = kernelOf(kind, method, precision, false);
  CHECKED.method = method;
  CHECKED.precision = precision;
  return core;
}

/**
 * Why the packed ray and sphere (RAY, PRIM) cannot be traced with this method
 * and precision, or undefined. Methods with exact verdicts (robust falls back
 * to exact) take any finite nonzero d; float32 also checks the rounded input.
 */
function sphereWhy(exactVerdicts: boolean, f32: boolean): string | undefined {
  const x = RAY,
    p = PRIM;
  let code = sphereInputCode(x[0], x[1], x[2], x[3], x[4], x[5], p[0], p[1], p[2], p[3], exactVerdicts || f32);
  if (code === OK && f32) code = sphereInputCode32(x, 0, p, 0);
  return code === OK ? undefined : REASONS[code];
}

/**
 * Traces one ray against one sphere with the chosen method (default stable,
 * float64). A miss has hit false and t NaN; bad input has `invalid` set and
 * never hits. d need not be unit length. An unknown method or precision, or
 * one the method does not exist in, throws a RangeError (registry.ts).
 */
export function traceSphere(ray: Ray, sphere: Sphere, options: SphereOptions = {}, out?: SphereTrace): SphereTrace {
  const core = checkedKernel('sphere', options);
  const { method, precision, maxUlps } = CHECKED;
  const trace = resetSphere(out ?? createSphereTrace(), method as SphereMethod, precision);
  const c = sphere.center,
    R = sphere.radius;
  put(PRIM, 0, c);
  PRIM[3] = R;
  trace.invalid = whyNot('sphere', ray, method, precision, options);
  if (trace.invalid !== undefined) return trace;
  core(RAY, PRIM, T, 1, range[0], range[1], trace, maxUlps);
  trace.originInside = trace.C < 0;
  if (!recordHit(trace, ray)) return trace;
  trace.root = trace.t === trace.t0 ? 0 : 1;
  const p = trace.point;
  // Unit outward normal n = (p − c)/R.
  trace.normal.x = (p.x - c.x) / R;
  trace.normal.y = (p.y - c.y) / R;
  trace.normal.z = (p.z - c.z) / R;
  return trace;
}

function resetTriangle(out: TriangleTrace, method: TriangleMethod, precision: Precision) {
  out.method = method;
  out.precision = precision;
  out.t = out.beta = out.gamma = out.alpha = out.tPlane = out.det = NaN;
  out.a = out.b = out.c = out.d = out.e = out.f = out.g = out.h = out.i = out.j = out.k = out.l = out.M = NaN;
  out.hit = out.frontFace = out.culled = false;
  return resetCommon(out);
}

/**
 * Why the packed ray and triangle (RAY, PRIM) cannot be traced, or
 * undefined. Methods with exact verdicts reject only exactly degenerate
 * triangles; float32 checks the rounded input (degenerate when its float32
 * cross product is 0).
 */
function triangleWhy(exactVerdicts: boolean, f32: boolean): string | undefined {
  const x = RAY,
    p = PRIM;
  // prettier-ignore
  let code = triangleInputCode(x[0], x[1], x[2], x[3], x[4], x[5], p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], !exactVerdicts && !f32);
  if (code === OK && exactVerdicts && triangleDegenerateExact(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]))
    code = DEGENERATE;
  if (code === OK && f32) code = triangleInputCode32(x, 0, p, 0);
  return code === OK ? undefined : REASONS[code];
}

/**
 * Traces one ray against one closed triangle (default watertight, float64).
 * Edge and vertex hits count. On a miss β, γ, α and tPlane keep the values the
 * method computed; bad input has `invalid` set and never hits. A bad method
 * or precision throws, as for traceSphere.
 */
export function traceTriangle(
  ray: Ray,
  triangle: Triangle,
  options: TriangleOptions = {},
  out?: TriangleTrace,
): TriangleTrace {
  const core = checkedKernel('triangle', options);
  const { method, precision, maxUlps } = CHECKED;
  const trace = resetTriangle(out ?? createTriangleTrace(), method as TriangleMethod, precision);
  const a = triangle.a,
    b = triangle.b,
    c = triangle.c;
  put(PRIM, 0, a);
  put(PRIM, 3, b);
  put(PRIM, 6, c);
  trace.invalid = whyNot('triangle', ray, method, precision, options);
  if (trace.invalid !== undefined) return trace;
  // Geometric unit normal of the front face, (b − a) × (c − a) normalised.
  const e1x = b.x - a.x,
    e1y = b.y - a.y,
    e1z = b.z - a.z;
  const e2x = c.x - a.x,
    e2y = c.y - a.y,
    e2z = c.z - a.z;
  const nx = e1y * e2z - e1z * e2y,
    ny = e1z * e2x - e1x * e2z,
    nz = e1x * e2y - e1y * e2x;
  // √ of the sum of squares, not Math.hypot: engines differ in hypot's last
  // bit, and IEEE +, ×, √ give every engine the same normal.
  const nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
  trace.normal.x = nx / nl;
  trace.normal.y = ny / nl;
  trace.normal.z = nz / nl;
  core(RAY, PRIM, T, 1, range[0], range[1], options.cullBackfaces === true, trace, maxUlps);
  recordHit(trace, ray);
  return trace;
}

/**
 * Packs the ray into RAY and says why the packed input (the primitive already
 * in PRIM) cannot be traced with this method and precision: a bad range
 * first, then the input. undefined when it can; the range is then in `range`.
 */
function whyNot(kind: Kind, ray: Ray, method: string, precision: Precision, options: TraceOptions): string | undefined {
  put(RAY, 0, ray.origin);
  put(RAY, 3, ray.direction);
  if (!resolveRange(options.tMin, options.tMax, range)) return REASONS[BAD_RANGE];
  const exactVerdicts = infoOf(kind, method)!.exactVerdicts,
    f32 = precision === 'float32';
  return kind === 'sphere' ? sphereWhy(exactVerdicts, f32) : triangleWhy(exactVerdicts, f32);
}

/**
 * The kernel's T[0] into the trace: false for a miss (no bound), else the hit,
 * its t, the bound in ulps of t and the point e + t·d.
 */
function recordHit(trace: SphereTrace | TriangleTrace, ray: Ray): boolean {
  const t = T[0];
  if (t === Infinity) {
    trace.tBound = NaN;
    return false;
  }
  const e = ray.origin,
    d = ray.direction;
  trace.hit = true;
  trace.t = t;
  trace.tBoundUlps = trace.tBound / ulpOf(t);
  trace.point.x = e.x + t * d.x;
  trace.point.y = e.y + t * d.y;
  trace.point.z = e.z + t * d.z;
  return true;
}
