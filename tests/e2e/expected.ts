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
import type { StateJSON } from './browser';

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
  for (const k of ['A', 'B', 'C', 'discriminant', 'perpDistance', 't0', 't1', 't'] as const) sphere.set(k, st[k]);
  sphere.set('tErrorUlps', st.hit && sx.hit ? ulp(sp)(st.t, sx.t) : NaN);
  vec(sphere, 'point', st.point);
  vec(sphere, 'normal', st.normal);
  const triangle = new Map<string, number>();
  for (const k of ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j', 'k', 'l', 'M'] as const) triangle.set(k, tc[k]);
  for (const k of ['beta', 'gamma', 'alpha', 'tPlane', 't'] as const) triangle.set(k, tt[k]);
  triangle.set('tErrorUlps', tt.hit && tx.hit ? ulp(tp)(tt.t, tx.t) : NaN);
  return { sphere, triangle };
}
