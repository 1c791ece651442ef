// The model: everything the page shows, computed from the state in one step.
// computeModel(state, model) traces the ray with the chosen methods and
// precision, with `exact` (for the error readout) and with Cramer's rule (the
// panel's matrix and the slips), names the cases, and measures the errors
// against exact in ulps. The scene and the panels only read the model; the
// model reads only the state. One model is created and refilled on every
// call: nothing is allocated per call (docs/architecture.md).

import {
  REASONS,
  computeSlips,
  createSlips,
  createSphereTrace,
  createTriangleTrace,
  rayPoint,
  sphereNormal,
  SPHERE_REGISTRY,
  traceSphere,
  traceTriangle,
  TRIANGLE_REGISTRY,
  ulpDistance,
  ulpDistance32,
  type Ray,
  type Slips,
  type Sphere,
  type SphereOptions,
  type SphereTrace,
  type Triangle,
  type TriangleOptions,
  type TriangleTrace,
  type Vec3,
} from '../math';
import { toIntegers } from '../math/exact';
import { DEGENERATE } from '../math/validate';
import { sphereCase, triangleCase, type Case, type SphereCaseId, type TriangleCaseId } from './cases';
import { computeFraming, createFraming, type Framing } from './framing';
import { defaultState, type AppState } from './state';

/** One condition of the inside test: passed, failed, or not evaluated (no plane hit). */
export type Check = boolean | null;

export interface SphereModel {
  /** The chosen method and precision. */
  trace: SphereTrace;
  /** method exact: the reference verdict and correctly rounded t. */
  exact: SphereTrace;
  case: Case<SphereCaseId>;
  /** |t − exact t| in ulps of the chosen precision; NaN unless both hit. */
  errorUlps: number;
  /** e + tᵢ d at each root t₀, t₁ (NaN coordinates when there is no real root). */
  rootPoints: [Vec3, Vec3];
  /** The unit outward normal (p − c)/R at each root. */
  rootNormals: [Vec3, Vec3];
  /** f = e − c, the vector the substitution names. */
  f: Vec3;
  /** What the discriminant says, before the roots are found: no real root, one double root, two. */
  roots: 'none' | 'double' | 'two';
  /**
   * The hit's normal came out (0, 0, 0): p = e + t d rounded onto the centre,
   * which no point of the sphere can be — t is wrong in this precision.
   */
  zeroNormal: boolean;
  /** The chosen precision does not exist for the chosen method: it ran in the trace's precision instead. */
  precisionFallback: boolean;
}

/** Where a ray with M = 0 runs: parallel to the plane and off it, or in the plane itself. */
export type PlaneCase = 'crosses' | 'parallel' | 'in-plane';
/** Where a triangle hit lies: inside, on an edge (named by its ends) or at a vertex. */
export type HitPlace = 'interior' | 'edge-ab' | 'edge-bc' | 'edge-ca' | 'vertex-a' | 'vertex-b' | 'vertex-c';

export interface TriangleModel {
  /** The chosen method and precision. */
  trace: TriangleTrace;
  /** method cramer, float64: Shirley's entries a..l, M and Cramer's own β, γ, t. */
  cramer: TriangleTrace;
  exact: TriangleTrace;
  case: Case<TriangleCaseId>;
  errorUlps: number;
  /** Where the ray meets the triangle's plane (the chosen method's tPlane; NaN when parallel). */
  planePoint: Vec3;
  /** The inside test on the chosen method's β, γ, tPlane, each passed, failed or not evaluated. */
  checks: { beta: Check; gamma: Check; sum: Check; range: Check; face: Check };
  /** The chosen method found no plane hit (M = 0): is the ray in the plane or beside it? ('crosses' otherwise.) */
  plane: PlaneCase;
  /** A hit of the chosen method: where on the triangle, by its own β, γ ('interior' otherwise). */
  place: HitPlace;
  /** The vertices are collinear: Shirley's a..l and M are still shown (M = 0 for every ray). */
  degenerate: boolean;
  precisionFallback: boolean;
}

/** The inputs as the math reads them: the state's own vectors, and the options of each trace. */
export interface ModelInputs {
  ray: Ray;
  sphere: Sphere;
  triangle: Triangle;
  sphereOptions: SphereOptions;
  sphereExactOptions: SphereOptions;
  triangleOptions: TriangleOptions;
  cramerOptions: TriangleOptions;
  triangleExactOptions: TriangleOptions;
}

export interface Model {
  /** The state the model was last computed from. */
  state: AppState;
  inputs: ModelInputs;
  sphere: SphereModel;
  triangle: TriangleModel;
  /** The classic mistakes, for the current ray (src/math/slips.ts). */
  slips: Slips;
  /** How the 3D view frames the scene at its scale (src/state/framing.ts). */
  framing: Framing;
}

const nan3 = (): Vec3 => ({ x: NaN, y: NaN, z: NaN });

/** A model, with every trace allocated once (the default state until the first computeModel). */
export function createModel(): Model {
  const state = defaultState();
  const model: Model = {
    state,
    inputs: {
      ray: { origin: state.e, direction: state.d },
      sphere: { center: state.center, radius: state.radius },
      triangle: { a: state.a, b: state.b, c: state.c },
      sphereOptions: {},
      sphereExactOptions: { method: 'exact' },
      triangleOptions: {},
      // Cramer's rule as on the board: float64, whatever the chosen precision.
      cramerOptions: { method: 'cramer', precision: 'float64' },
      triangleExactOptions: { method: 'exact' },
    },
    sphere: {
      trace: createSphereTrace(),
      exact: createSphereTrace(),
      case: { id: 'miss', text: '' },
      errorUlps: NaN,
      rootPoints: [nan3(), nan3()],
      rootNormals: [nan3(), nan3()],
      f: nan3(),
      roots: 'none',
      zeroNormal: false,
      precisionFallback: false,
    },
    triangle: {
      trace: createTriangleTrace(),
      cramer: createTriangleTrace(),
      exact: createTriangleTrace(),
      case: { id: 'parallel', text: '' },
      errorUlps: NaN,
      planePoint: nan3(),
      checks: { beta: null, gamma: null, sum: null, range: null, face: null },
      plane: 'crosses',
      place: 'interior',
      degenerate: false,
      precisionFallback: false,
    },
    slips: createSlips(),
    framing: createFraming(),
  };
  return computeModel(state, model);
}

/** t's error against exact's in ulps of the precision it was computed in; NaN unless both hit. */
function errorUlps(t: SphereTrace | TriangleTrace, exact: SphereTrace | TriangleTrace): number {
  if (!t.hit || !exact.hit) return NaN;
  return t.precision === 'float32' ? ulpDistance32(t.t, exact.t) : ulpDistance(t.t, exact.t);
}

/** Fills `model` from `s`: every trace and derived value. Returns the model. */
export function computeModel(s: AppState, model: Model): Model {
  model.state = s;
  const o = model.inputs;
  const { ray, sphere, triangle } = o;
  ray.origin = s.e;
  ray.direction = s.d;
  sphere.center = s.center;
  sphere.radius = s.radius;
  triangle.a = s.a;
  triangle.b = s.b;
  triangle.c = s.c;

  // The sphere: the chosen method, then exact over the same [tMin, tMax].
  o.sphereOptions.method = s.sphereMethod;
  // A method that has no version in the chosen precision (robust, exact in
  // float32) runs in its own default: the math throws for combinations that do not exist.
  // (Read from the registry directly: hasPrecision builds a list on every call.)
  o.sphereOptions.precision = SPHERE_REGISTRY[s.sphereMethod].kernels[s.precision] ? s.precision : 'float64';
  o.sphereOptions.tMin = o.sphereExactOptions.tMin = s.tMin;
  o.sphereOptions.tMax = o.sphereExactOptions.tMax = s.tMax;
  const sm = model.sphere;
  traceSphere(ray, sphere, o.sphereOptions, sm.trace);
  traceSphere(ray, sphere, o.sphereExactOptions, sm.exact);
  sm.case = sphereCase(sm.trace);
  sm.errorUlps = errorUlps(sm.trace, sm.exact);
  sm.precisionFallback = sm.trace.precision !== s.precision;
  sm.f.x = s.e.x - s.center.x;
  sm.f.y = s.e.y - s.center.y;
  sm.f.z = s.e.z - s.center.z;
  const disc = sm.trace.discriminant;
  sm.roots = disc > 0 ? 'two' : disc === 0 ? 'double' : 'none';
  const n = sm.trace.normal;
  sm.zeroNormal = sm.trace.hit && n.x === 0 && n.y === 0 && n.z === 0;
  for (let i = 0; i < 2; i++) {
    const t = i === 0 ? sm.trace.t0 : sm.trace.t1;
    const p = sm.rootPoints[i],
      n = sm.rootNormals[i];
    if (sm.trace.root === i) {
      // The hit root: the trace's own point and normal.
      copy(p, sm.trace.point);
      copy(n, sm.trace.normal);
    } else {
      rayPoint(p, s.e, s.d, t);
      sphereNormal(n, s.center, s.radius, p);
    }
  }

  // The triangle: the chosen method, Cramer's rule (float64, as on the board), exact.
  o.triangleOptions.method = s.triangleMethod;
  o.triangleOptions.precision = TRIANGLE_REGISTRY[s.triangleMethod].kernels[s.precision] ? s.precision : 'float64';
  o.triangleOptions.cullBackfaces =
    o.cramerOptions.cullBackfaces =
    o.triangleExactOptions.cullBackfaces =
      s.cullBackfaces;
  o.triangleOptions.tMin = o.cramerOptions.tMin = o.triangleExactOptions.tMin = s.tMin;
  o.triangleOptions.tMax = o.cramerOptions.tMax = o.triangleExactOptions.tMax = s.tMax;
  const tm = model.triangle;
  traceTriangle(ray, triangle, o.triangleOptions, tm.trace);
  traceTriangle(ray, triangle, o.cramerOptions, tm.cramer);
  traceTriangle(ray, triangle, o.triangleExactOptions, tm.exact);
  tm.precisionFallback = tm.trace.precision !== s.precision;
  // A degenerate triangle: the cramer trace is invalid and keeps no entries;
  // Shirley's a..l and M are what the kernel computes all the same (M = 0 for
  // every ray), so the panel can show why there is no unique solution.
  tm.degenerate = tm.cramer.invalid === REASONS[DEGENERATE];
  if (tm.degenerate) cramerEntries(s, tm.cramer);
  const t = tm.trace;
  tm.plane = Number.isFinite(t.tPlane) || t.invalid !== undefined ? 'crosses' : inPlane(s) ? 'in-plane' : 'parallel';
  tm.place = t.hit ? hitPlace(t.beta, t.gamma, t.alpha) : 'interior';
  tm.case = triangleCase(t, tm.plane, tm.place);
  tm.errorUlps = errorUlps(tm.trace, tm.exact);
  rayPoint(tm.planePoint, s.e, s.d, t.tPlane);
  const planeOk = Number.isFinite(t.tPlane) && t.invalid === undefined;
  const c = tm.checks;
  c.beta = planeOk ? t.beta >= 0 : null;
  c.gamma = planeOk ? t.gamma >= 0 : null;
  c.sum = planeOk ? t.beta + t.gamma <= 1 : null;
  c.range = planeOk ? t.tPlane >= s.tMin && t.tPlane <= s.tMax : null;
  c.face = planeOk ? !t.culled : null;

  computeSlips(ray, sphere, triangle, sm.trace, tm.cramer, s.tMin, model.slips);
  computeFraming(s, sm.exact.hit ? sm.exact.t : NaN, model.framing);
  return model;
}

const RAY = new Float64Array(6);
const PRIM = new Float64Array(9);
const OUT = new Float64Array(1);
const STEPS = createTriangleTrace();

/** Shirley's a..l and M as the cramer kernel computes them, written into `to` (its verdict left as it was). */
function cramerEntries(s: AppState, to: TriangleTrace): void {
  RAY[0] = s.e.x;
  RAY[1] = s.e.y;
  RAY[2] = s.e.z;
  RAY[3] = s.d.x;
  RAY[4] = s.d.y;
  RAY[5] = s.d.z;
  PRIM[0] = s.a.x;
  PRIM[1] = s.a.y;
  PRIM[2] = s.a.z;
  PRIM[3] = s.b.x;
  PRIM[4] = s.b.y;
  PRIM[5] = s.b.z;
  PRIM[6] = s.c.x;
  PRIM[7] = s.c.y;
  PRIM[8] = s.c.z;
  TRIANGLE_REGISTRY.cramer.kernels.float64!(RAY, PRIM, OUT, 1, s.tMin, s.tMax, false, STEPS);
  to.a = STEPS.a;
  to.b = STEPS.b;
  to.c = STEPS.c;
  to.d = STEPS.d;
  to.e = STEPS.e;
  to.f = STEPS.f;
  to.g = STEPS.g;
  to.h = STEPS.h;
  to.i = STEPS.i;
  to.j = STEPS.j;
  to.k = STEPS.k;
  to.l = STEPS.l;
  to.M = STEPS.M;
}

/**
 * Where a hit lies by the method's own β, γ, α — the numbers the panel shows:
 * β = 0 puts it on the edge c–a (the side without b), γ = 0 on a–b, α = 0
 * (β + γ = 1) on b–c; two of them at the vertex they share.
 */
function hitPlace(beta: number, gamma: number, alpha: number): HitPlace {
  const onCA = beta === 0,
    onAB = gamma === 0,
    onBC = alpha === 0 || beta + gamma === 1;
  if (onCA && onAB) return 'vertex-a';
  if (onAB && onBC) return 'vertex-b';
  if (onCA && onBC) return 'vertex-c';
  if (onBC) return 'edge-bc';
  if (onCA) return 'edge-ca';
  if (onAB) return 'edge-ab';
  return 'interior';
}

/** Shewchuk's orient3d error bound (Adaptive Precision Floating-Point Arithmetic, 1997): (7 + 56u)·u, u = 2⁻⁵³. */
const ORIENT_BOUND = (7 + 56 * 2 ** -53) * 2 ** -53;

/**
 * Does e lie in the triangle's plane — (e − a)·((b − a) × (c − a)) = 0
 * exactly? In doubles with Shewchuk's bound first: a determinant larger than
 * the bound times its permanent has its sign for certain. Only a ray within
 * rounding of the plane (or in it) reaches the exact test, in BigInt.
 */
function inPlane(s: AppState): boolean {
  const { e, a, b, c } = s;
  const ux = b.x - a.x,
    uy = b.y - a.y,
    uz = b.z - a.z;
  const vx = c.x - a.x,
    vy = c.y - a.y,
    vz = c.z - a.z;
  const wx = e.x - a.x,
    wy = e.y - a.y,
    wz = e.z - a.z;
  const det = wx * (uy * vz - uz * vy) + wy * (uz * vx - ux * vz) + wz * (ux * vy - uy * vx);
  const perm =
    Math.abs(wx) * (Math.abs(uy * vz) + Math.abs(uz * vy)) +
    Math.abs(wy) * (Math.abs(uz * vx) + Math.abs(ux * vz)) +
    Math.abs(wz) * (Math.abs(ux * vy) + Math.abs(uy * vx));
  if (Math.abs(det) > ORIENT_BOUND * perm) return false;
  const [Ax, Ay, Az, Bx, By, Bz, Cx, Cy, Cz, Ex, Ey, Ez] = toIntegers([
    a.x,
    a.y,
    a.z,
    b.x,
    b.y,
    b.z,
    c.x,
    c.y,
    c.z,
    e.x,
    e.y,
    e.z,
  ]).ints;
  const Ux = Bx - Ax,
    Uy = By - Ay,
    Uz = Bz - Az;
  const Vx = Cx - Ax,
    Vy = Cy - Ay,
    Vz = Cz - Az;
  const Wx = Ex - Ax,
    Wy = Ey - Ay,
    Wz = Ez - Az;
  return Wx * (Uy * Vz - Uz * Vy) + Wy * (Uz * Vx - Ux * Vz) + Wz * (Ux * Vy - Uy * Vx) === 0n;
}

function copy(to: Vec3, from: Vec3): void {
  to.x = from.x;
  to.y = from.y;
  to.z = from.z;
}
