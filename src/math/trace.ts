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

function fillPrim(e: Vec3, d: Vec3, a: Vec3, b: Vec3, c: Vec3): void {
  RAY[0] = e.x;
  RAY[1] = e.y;
  RAY[2] = e.z;
  RAY[3] = d.x;
  RAY[4] = d.y;
  RAY[5] = d.z;
  PRIM[0] = a.x;
  PRIM[1] = a.y;
  PRIM[2] = a.z;
  PRIM[3] = b.x;
  PRIM[4] = b.y;
  PRIM[5] = b.z;
  PRIM[6] = c.x;
  PRIM[7] = c.y;
  PRIM[8] = c.z;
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
    point: nanVec(),
    normal: nanVec(),
    invalid: undefined,
    decidedBy: undefined,
    tBound: NaN,
    tBoundUlps: NaN,
  };
}

const range = [0, 0];

function resetSphere(out: SphereTrace, method: SphereMethod, precision: Precision) {
  out.method = method;
  out.precision = precision;
  out.A = out.B = out.C = out.discriminant = out.t0 = out.t1 = out.perpDistance = out.t = NaN;
  out.hit = false;
  out.root = -1;
  out.originInside = false;
  out.point.x = out.point.y = out.point.z = NaN;
  out.normal.x = out.normal.y = out.normal.z = NaN;
  out.invalid = undefined;
  out.decidedBy = undefined;
  out.tBound = out.tBoundUlps = NaN;
  return out;
}

/**
 * Traces one ray against one sphere with the chosen method (default stable,
 * float64). A miss has hit false and t NaN; bad input has `invalid` set and
 * never hits. d need not be unit length.
 */
export function traceSphere(ray: Ray, sphere: Sphere, options: SphereOptions = {}, out?: SphereTrace): SphereTrace {
  const method = options.method ?? DEFAULT_SPHERE_METHOD;
  const precision = options.precision ?? DEFAULT_PRECISION;
  const maxUlps = resolveMaxUlps(options.maxUlps);
  // An unknown method or precision, or robust/exact in float32: a RangeError.
  const core = kernelOf('sphere', method, precision, false);
  const scaleFree = infoOf('sphere', method)!.exactVerdicts;
  const trace = resetSphere(out ?? createSphereTrace(), method, precision);
  const f32 = precision === 'float32';
  if (!resolveRange(options.tMin, options.tMax, range)) {
    trace.invalid = REASONS[BAD_RANGE];
    return trace;
  }
  const e = ray.origin,
    d = ray.direction,
    c = sphere.center,
    R = sphere.radius;
  // Methods with exact verdicts (robust falls back to exact) take any finite
  // nonzero d; float32 checks d·d in its own range below.
  let code = sphereInputCode(e.x, e.y, e.z, d.x, d.y, d.z, c.x, c.y, c.z, R, scaleFree || f32);
  RAY[0] = e.x;
  RAY[1] = e.y;
  RAY[2] = e.z;
  RAY[3] = d.x;
  RAY[4] = d.y;
  RAY[5] = d.z;
  PRIM[0] = c.x;
  PRIM[1] = c.y;
  PRIM[2] = c.z;
  PRIM[3] = R;
  if (code === OK && f32) code = sphereInputCode32(RAY, 0, PRIM, 0);
  if (code !== OK) {
    trace.invalid = REASONS[code];
    return trace;
  }
  core(RAY, PRIM, T, 1, range[0], range[1], trace, maxUlps);
  const t = T[0];
  trace.originInside = trace.C < 0;
  if (t === Infinity) {
    trace.tBound = NaN;
    return trace;
  }
  trace.hit = true;
  trace.t = t;
  trace.tBoundUlps = trace.tBound / ulpOf(t);
  trace.root = t === trace.t0 ? 0 : 1;
  const p = trace.point;
  p.x = e.x + t * d.x;
  p.y = e.y + t * d.y;
  p.z = e.z + t * d.z;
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
  out.point.x = out.point.y = out.point.z = NaN;
  out.normal.x = out.normal.y = out.normal.z = NaN;
  out.invalid = undefined;
  out.decidedBy = undefined;
  out.tBound = out.tBoundUlps = NaN;
  return out;
}

/**
 * Traces one ray against one closed triangle (default watertight, float64).
 * Edge and vertex hits count. On a miss β, γ, α and tPlane keep the values the
 * method computed; bad input has `invalid` set and never hits.
 */
export function traceTriangle(
  ray: Ray,
  triangle: Triangle,
  options: TriangleOptions = {},
  out?: TriangleTrace,
): TriangleTrace {
  const method = options.method ?? DEFAULT_TRIANGLE_METHOD;
  const precision = options.precision ?? DEFAULT_PRECISION;
  const maxUlps = resolveMaxUlps(options.maxUlps);
  const core = kernelOf('triangle', method, precision, false);
  const exact = infoOf('triangle', method)!.exactVerdicts;
  const trace = resetTriangle(out ?? createTriangleTrace(), method, precision);
  const f32 = precision === 'float32';
  if (!resolveRange(options.tMin, options.tMax, range)) {
    trace.invalid = REASONS[BAD_RANGE];
    return trace;
  }
  const e = ray.origin,
    d = ray.direction,
    a = triangle.a,
    b = triangle.b,
    c = triangle.c;
  // Methods with exact verdicts reject only exactly degenerate triangles.
  let code = triangleInputCode(
    e.x,
    e.y,
    e.z,
    d.x,
    d.y,
    d.z,
    a.x,
    a.y,
    a.z,
    b.x,
    b.y,
    b.z,
    c.x,
    c.y,
    c.z,
    !exact && !f32,
  );
  if (code === OK && exact && triangleDegenerateExact(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z)) code = DEGENERATE;
  if (code !== OK) {
    trace.invalid = REASONS[code];
    return trace;
  }
  if (f32) {
    fillPrim(e, d, a, b, c);
    code = triangleInputCode32(RAY, 0, PRIM, 0);
    if (code !== OK) {
      trace.invalid = REASONS[code];
      return trace;
    }
  }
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
  const cull = options.cullBackfaces === true;
  fillPrim(e, d, a, b, c);
  core(RAY, PRIM, T, 1, range[0], range[1], cull, trace, maxUlps);
  const t = T[0];
  if (t === Infinity) {
    trace.tBound = NaN;
    return trace;
  }
  trace.hit = true;
  trace.t = t;
  trace.tBoundUlps = trace.tBound / ulpOf(t);
  trace.point.x = e.x + t * d.x;
  trace.point.y = e.y + t * d.y;
  trace.point.z = e.z + t * d.z;
  return trace;
}
