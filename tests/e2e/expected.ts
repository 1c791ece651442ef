// What every data-quantity on the page must show for a state, computed in
// node with the same math module the page uses.
import {
  hasPrecision,
  traceSphere,
  traceTriangle,
  ulpDistance,
  ulpDistance32,
  type Precision,
  type SphereMethod,
  type TriangleMethod,
} from '../../src/math';
import { DEGENERATE } from '../../src/math/validate';
import { REASONS, TRIANGLE_REGISTRY, createTriangleTrace, type TriangleTrace } from '../../src/math';
import type { StateJSON } from './browser';

/** Shirley's a..l and M as the cramer kernel writes them (it writes them before deciding, degenerate or not). */
function cramerEntries(s: StateJSON): TriangleTrace {
  const steps = createTriangleTrace();
  const rays = new Float64Array([s.e.x, s.e.y, s.e.z, s.d.x, s.d.y, s.d.z]);
  const tris = new Float64Array([s.a.x, s.a.y, s.a.z, s.b.x, s.b.y, s.b.z, s.c.x, s.c.y, s.c.z]);
  TRIANGLE_REGISTRY.cramer.kernels.float64!(rays, tris, new Float64Array(1), 1, 0, Infinity, false, steps);
  return steps;
}

export function expectedQuantities(s: StateJSON): { sphere: Map<string, number>; triangle: Map<string, number> } {
  const ray = { origin: s.e, direction: s.d };
  const sph = { center: s.center, radius: s.radius };
  const tri = { a: s.a, b: s.b, c: s.c };
  const chosen = (s.precision ?? 'float64') as Precision;
  // As the page does: a method with no version in the chosen precision (robust, exact in float32) runs in float64.
  const sp = hasPrecision('sphere', s.sphereMethod, chosen) ? chosen : 'float64';
  const tp = hasPrecision('triangle', s.triangleMethod, chosen) ? chosen : 'float64';
  const ulp = (p: Precision) => (p === 'float32' ? ulpDistance32 : ulpDistance);
  const tMin = s.tMin ?? 0;
  const tMax = s.tMax ?? Infinity; // +∞ reads back from JSON as null
  const st = traceSphere(ray, sph, { method: s.sphereMethod as SphereMethod, precision: sp, tMin, tMax });
  const sx = traceSphere(ray, sph, { method: 'exact', tMin, tMax });
  const cull = s.cullBackfaces;
  const tt = traceTriangle(ray, tri, {
    method: s.triangleMethod as TriangleMethod,
    precision: tp,
    cullBackfaces: cull,
    tMin,
    tMax,
  });
  const tc = traceTriangle(ray, tri, { method: 'cramer', cullBackfaces: cull, tMin, tMax });
  const tx = traceTriangle(ray, tri, { method: 'exact', cullBackfaces: cull, tMin, tMax });
  const sphere = new Map<string, number>();
  const vec = (m: Map<string, number>, name: string, v: { x: number; y: number; z: number }) => {
    m.set(`${name}.x`, v.x);
    m.set(`${name}.y`, v.y);
    m.set(`${name}.z`, v.z);
  };
  vec(sphere, 'e', s.e);
  vec(sphere, 'd', s.d);
  vec(sphere, 'center', s.center);
  sphere.set('R', s.radius);
  for (const k of ['A', 'B', 'C', 'discriminant', 'perpDistance', 't0', 't1', 't', 'tBoundUlps'] as const)
    sphere.set(k, st[k]);
  vec(sphere, 'f', { x: s.e.x - s.center.x, y: s.e.y - s.center.y, z: s.e.z - s.center.z });
  sphere.set('tErrorUlps', st.hit && sx.hit ? ulp(sp)(st.t, sx.t) : NaN);
  vec(sphere, 'point', st.point);
  vec(sphere, 'normal', st.normal);
  const triangle = new Map<string, number>();
  // Shirley's entries from the cramer kernel itself: a degenerate triangle's trace keeps none, the page shows them.
  const entries = tc.invalid === REASONS[DEGENERATE] ? cramerEntries(s) : tc;
  for (const k of ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j', 'k', 'l', 'M'] as const)
    triangle.set(k, entries[k]);
  // Cramer's rule with Cramer's own numbers; the chosen method's verdict apart.
  for (const k of ['beta', 'gamma', 'alpha', 'tPlane'] as const) triangle.set(`cramer.${k}`, tc[k]);
  for (const k of ['beta', 'gamma', 'alpha', 'tPlane', 't', 'tBoundUlps'] as const) triangle.set(k, tt[k]);
  triangle.set('tErrorUlps', tt.hit && tx.hit ? ulp(tp)(tt.t, tx.t) : NaN);
  return { sphere, triangle };
}
