// traceSphere and traceTriangle: one ray against one primitive, every
// intermediate kept for the page. The trace object doubles as the method's
// steps object, so passing `out` lets a caller trace without allocating.

import { sphereExact, triangleDegenerateExact, triangleExact } from './exact';
import {
  sphereInputCode32,
  sphereStable32,
  sphereTextbook32,
  triangleCramer32,
  triangleInputCode32,
  triangleMollerTrumbore32,
  triangleWatertight32,
} from './float32';
import { checkMaxUlps, DEFAULT_MAX_ULPS, sphereRobust, ulpOf } from './robust';
import { triangleRobust } from './robustTriangle';
import { sphereStable, sphereTextbook } from './sphere';
import { triangleCramer, triangleMollerTrumbore, triangleWatertight } from './triangle';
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

export type SphereCore = typeof sphereStable;
export type TriangleCore = typeof triangleCramer;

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

/** The float64 implementation of each sphere method. */
export const SPHERE_CORES: Partial<Record<SphereMethod, SphereCore>> = {
  textbook: sphereTextbook,
  stable: sphereStable,
  robust: sphereRobust,
  exact: sphereExact,
};

/** The float64 implementation of each triangle method. */
export const TRIANGLE_CORES: Partial<Record<TriangleMethod, TriangleCore>> = {
  cramer: triangleCramer,
  'moller-trumbore': triangleMollerTrumbore,
  watertight: triangleWatertight,
  robust: triangleRobust,
  exact: triangleExact,
};

/** The float32 implementations (exact and robust have none: their point is exactness). */
export const SPHERE_CORES_32: Partial<Record<SphereMethod, SphereCore>> = {
  textbook: sphereTextbook32,
  stable: sphereStable32,
};
export const TRIANGLE_CORES_32: Partial<Record<TriangleMethod, TriangleCore>> = {
  cramer: triangleCramer32,
  'moller-trumbore': triangleMollerTrumbore32,
  watertight: triangleWatertight32,
};

export const SPHERE_METHODS: readonly SphereMethod[] = ['textbook', 'stable', 'robust', 'exact'];
export const TRIANGLE_METHODS: readonly TriangleMethod[] = [
  'cramer',
  'moller-trumbore',
  'watertight',
  'robust',
  'exact',
];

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

function resetSphere(out: SphereTrace, method: SphereMethod, precision: Precision, invalid: string | undefined) {
  out.method = method;
  out.precision = precision;
  out.A = out.B = out.C = out.discriminant = out.t0 = out.t1 = out.perpDistance = out.t = NaN;
  out.hit = false;
  out.root = -1;
  out.originInside = false;
  out.point.x = out.point.y = out.point.z = NaN;
  out.normal.x = out.normal.y = out.normal.z = NaN;
  out.invalid = invalid;
  out.decidedBy = undefined;
  out.tBound = out.tBoundUlps = NaN;
  return out;
}

function unavailable(method: string, precision: string, known: readonly string[]): string | undefined {
  if (!known.includes(method)) return `unknown method '${String(method)}'`;
  if (precision !== 'float64' && precision !== 'float32') return `unknown precision '${String(precision)}'`;
  return undefined;
}

/**
 * Traces one ray against one sphere with the chosen method (default stable,
 * float64). A miss has hit false and t NaN; bad input has `invalid` set and
 * never hits. d need not be unit length.
 */
export function traceSphere(ray: Ray, sphere: Sphere, options: SphereOptions = {}, out?: SphereTrace): SphereTrace {
  const method = options.method ?? 'stable';
  const precision = options.precision ?? 'float64';
  const maxUlps = options.maxUlps === undefined ? DEFAULT_MAX_ULPS : checkMaxUlps(options.maxUlps);
  const trace = out ?? createSphereTrace();
  const f32 = precision === 'float32';
  const core = (f32 ? SPHERE_CORES_32 : SPHERE_CORES)[method];
  const why =
    unavailable(method, precision, SPHERE_METHODS) ??
    (core === undefined ? `method '${method}' has no float32 version` : undefined);
  resetSphere(trace, method, precision, why);
  if (why !== undefined || core === undefined) return trace;
  if (!resolveRange(options.tMin, options.tMax, range)) {
    trace.invalid = REASONS[BAD_RANGE];
    return trace;
  }
  const e = ray.origin,
    d = ray.direction,
    c = sphere.center,
    R = sphere.radius;
  // exact and robust (which falls back to exact) take any finite nonzero d.
  let code = sphereInputCode(
    e.x,
    e.y,
    e.z,
    d.x,
    d.y,
    d.z,
    c.x,
    c.y,
    c.z,
    R,
    method === 'exact' || method === 'robust' || f32,
  );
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
  if (core === sphereRobust) sphereRobust(RAY, PRIM, T, 1, range[0], range[1], trace, maxUlps);
  else core(RAY, PRIM, T, 1, range[0], range[1], trace);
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

function resetTriangle(out: TriangleTrace, method: TriangleMethod, precision: Precision, invalid: string | undefined) {
  out.method = method;
  out.precision = precision;
  out.t = out.beta = out.gamma = out.alpha = out.tPlane = out.det = NaN;
  out.a = out.b = out.c = out.d = out.e = out.f = out.g = out.h = out.i = out.j = out.k = out.l = out.M = NaN;
  out.hit = out.frontFace = out.culled = false;
  out.point.x = out.point.y = out.point.z = NaN;
  out.normal.x = out.normal.y = out.normal.z = NaN;
  out.invalid = invalid;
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
  const method = options.method ?? 'watertight';
  const precision = options.precision ?? 'float64';
  const maxUlps = options.maxUlps === undefined ? DEFAULT_MAX_ULPS : checkMaxUlps(options.maxUlps);
  const trace = out ?? createTriangleTrace();
  const f32 = precision === 'float32';
  const core = (f32 ? TRIANGLE_CORES_32 : TRIANGLE_CORES)[method];
  const why =
    unavailable(method, precision, TRIANGLE_METHODS) ??
    (core === undefined ? `method '${method}' has no float32 version` : undefined);
  resetTriangle(trace, method, precision, why);
  if (why !== undefined || core === undefined) return trace;
  if (!resolveRange(options.tMin, options.tMax, range)) {
    trace.invalid = REASONS[BAD_RANGE];
    return trace;
  }
  const e = ray.origin,
    d = ray.direction,
    a = triangle.a,
    b = triangle.b,
    c = triangle.c;
  // exact and robust (whose verdicts are exact's) reject only exactly degenerate triangles.
  const exact = method === 'exact' || method === 'robust';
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
  const nl = Math.hypot(nx, ny, nz);
  trace.normal.x = nx / nl;
  trace.normal.y = ny / nl;
  trace.normal.z = nz / nl;
  const cull = options.cullBackfaces === true;
  fillPrim(e, d, a, b, c);
  if (core === triangleRobust) triangleRobust(RAY, PRIM, T, 1, range[0], range[1], cull, trace, maxUlps);
  else core(RAY, PRIM, T, 1, range[0], range[1], cull, trace);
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
