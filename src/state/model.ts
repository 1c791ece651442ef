// The model: everything the page shows, computed from the state in one step.
// computeModel(state, model) traces the ray with the chosen methods and
// precision, with `exact` (for the error readout) and with Cramer's rule (the
// panel's matrix and the slips), names the cases, and measures the errors
// against exact in ulps. The scene and the panels only read the model; the
// model reads only the state. One model is created and refilled on every
// call: nothing is allocated per call (docs/architecture.md).

import {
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
import { sphereCase, triangleCase, type Case, type SphereCaseId, type TriangleCaseId } from './cases';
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
}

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
    },
    triangle: {
      trace: createTriangleTrace(),
      cramer: createTriangleTrace(),
      exact: createTriangleTrace(),
      case: { id: 'parallel', text: '' },
      errorUlps: NaN,
      planePoint: nan3(),
      checks: { beta: null, gamma: null, sum: null, range: null, face: null },
    },
    slips: createSlips(),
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
  tm.case = triangleCase(tm.trace);
  tm.errorUlps = errorUlps(tm.trace, tm.exact);
  const t = tm.trace;
  rayPoint(tm.planePoint, s.e, s.d, t.tPlane);
  const planeOk = Number.isFinite(t.tPlane) && t.invalid === undefined;
  const c = tm.checks;
  c.beta = planeOk ? t.beta >= 0 : null;
  c.gamma = planeOk ? t.gamma >= 0 : null;
  c.sum = planeOk ? t.beta + t.gamma <= 1 : null;
  c.range = planeOk ? t.tPlane >= s.tMin && t.tPlane <= s.tMax : null;
  c.face = planeOk ? !t.culled : null;

  computeSlips(ray, sphere, triangle, sm.trace, tm.cramer, s.tMin, model.slips);
  return model;
}

function copy(to: Vec3, from: Vec3): void {
  to.x = from.x;
  to.y = from.y;
  to.z = from.z;
}
