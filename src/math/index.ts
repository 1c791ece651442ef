// raylab's math: ray–sphere and ray–triangle intersection, pure TypeScript
// with no DOM, no three.js and no dependencies. The contract is in
// docs/architecture.md; tests/math holds it to it.

export type { Vec3 } from './vec3';
export { vec3, dot, sub, cross, length, rayPoint, sphereNormal, copy, set } from './vec3';
export type {
  Ray,
  Sphere,
  Triangle,
  Precision,
  SphereMethod,
  TriangleMethod,
  SphereOptions,
  TriangleOptions,
  SphereTrace,
  TriangleTrace,
  TraceResult,
  ShirleyEntries,
  SphereSteps,
  RobustTier,
  TriangleSteps,
} from './types';
export {
  traceSphere,
  traceTriangle,
  createSphereTrace,
  createTriangleTrace,
  SPHERE_METHODS,
  TRIANGLE_METHODS,
  SPHERE_CORES,
  TRIANGLE_CORES,
} from './trace';
export {
  PRECISIONS,
  DEFAULT_PRECISION,
  DEFAULT_SPHERE_METHOD,
  DEFAULT_TRIANGLE_METHOD,
  SPHERE_REGISTRY,
  TRIANGLE_REGISTRY,
  methodsOf,
  precisionsOf,
  hasPrecision,
  batchCombinations,
  infoOf,
  kernelOf,
} from './registry';
export type { Kind, MethodInfo, SphereKernel, TriangleKernel } from './registry';
export { intersectSpheres, intersectTriangles } from './batch';
export type { SphereBatchOptions, TriangleBatchOptions } from './batch';
export { sphereTextbook, sphereStable } from './sphere';
export { triangleCramer, triangleMollerTrumbore, triangleWatertight } from './triangle';
export { DEFAULT_MAX_ULPS, sphereRobust } from './robust';
export { triangleRobust } from './robustTriangle';
export { sphereExact, triangleExact, ratToDouble, decompose, isqrt } from './exact';
export { REASONS } from './validate';
export { ulpDistance, ulpDistance32 } from './ulp';
export { computeSlips, createSlips } from './slips';
export type { Slips } from './slips';
export {
  castRays,
  castCombinations,
  createCastHits,
  createCastScratch,
  type CastHits,
  type CastOptions,
  type CastScene,
  type CastScratch,
  type CastSphereMethod,
  type CastTriangleMethod,
} from './cast';
