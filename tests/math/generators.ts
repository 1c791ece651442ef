// Seeded fast-check generators for the well-conditioned cases the property
// tests' bounds refer to (src/math/bounds.ts, CONDITIONED): coordinates within
// ±20, spheres of radius 0.5 to 5, triangles with no angle under 10°, rays
// aimed near the primitive. (The benchmark's ordinary scene is
// src/bench/scene.ts; its bounds are the 'ordinary' family's.)
import fc from 'fast-check';

export type V3 = [number, number, number];
// k·2⁻²⁶ for an integer k: ordinary magnitudes, no subnormals or 1e-300s
// (those are the precision issue’s hard cases, not these well-conditioned ones).
const num = (min: number, max: number) =>
  fc.integer({ min: Math.ceil(min * 2 ** 26), max: Math.floor(max * 2 ** 26) }).map((k) => k / 2 ** 26);
const vec = (min: number, max: number) => fc.tuple(num(min, max), num(min, max), num(min, max));

export interface SphereCase {
  e: V3;
  d: V3;
  c: V3;
  R: number;
}

/** A ray aimed at a point within 1.5 R of the centre, d scaled by 0.1 to 10 (|d| ≥ 0.01). */
export const sphereCase: fc.Arbitrary<SphereCase> = fc
  .tuple(vec(-10, 10), num(0.5, 5), vec(-20, 20), vec(-1.5, 1.5), num(0.1, 10))
  .map(([c, R, e, aim, k]) => {
    const target: V3 = [c[0] + aim[0] * R, c[1] + aim[1] * R, c[2] + aim[2] * R];
    const d: V3 = [(target[0] - e[0]) * k, (target[1] - e[1]) * k, (target[2] - e[2]) * k];
    return { e, d, c, R };
  })
  .filter(({ d }) => Math.hypot(...d) >= 0.01);

export interface TriangleCase {
  e: V3;
  d: V3;
  a: V3;
  b: V3;
  c: V3;
}

function angle(p: V3, q: V3, s: V3): number {
  const u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
  const w = [s[0] - p[0], s[1] - p[1], s[2] - p[2]];
  const c = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) / Math.hypot(u[0], u[1], u[2]) / Math.hypot(w[0], w[1], w[2]);
  return Math.acos(Math.min(1, Math.max(-1, c)));
}

const dist = (p: V3, q: V3) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
const TEN_DEGREES = (10 * Math.PI) / 180;

/**
 * A well-shaped triangle (edges ≥ 0.1, angles ≥ 10°) and a ray aimed at
 * barycentric (β, γ) in [−0.3, 1.3]², meeting the plane at 10° or more.
 */
export const triangleCase: fc.Arbitrary<TriangleCase> = fc
  .tuple(vec(-5, 5), vec(-5, 5), vec(-5, 5), num(-0.3, 1.3), num(-0.3, 1.3), vec(-20, 20), num(0.1, 10))
  .filter(([a, b, c]) => Math.min(dist(a, b), dist(b, c), dist(c, a)) >= 0.1)
  .filter(([a, b, c]) => Math.min(angle(a, b, c), angle(b, c, a), angle(c, a, b)) >= TEN_DEGREES)
  .map(([a, b, c, beta, gamma, e, k]) => {
    const p = [0, 1, 2].map((i) => a[i] + beta * (b[i] - a[i]) + gamma * (c[i] - a[i]));
    const d = [0, 1, 2].map((i) => (p[i] - e[i]) * k) as V3;
    return { e, d, a, b, c };
  })
  .filter(({ d, a, b, c }) => {
    const e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    const s =
      Math.abs(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / Math.hypot(n[0], n[1], n[2]) / Math.hypot(d[0], d[1], d[2]);
    return Math.hypot(...d) >= 0.01 && s >= Math.sin(TEN_DEGREES);
  });

export const toRay = (e: V3, d: V3) => ({
  origin: { x: e[0], y: e[1], z: e[2] },
  direction: { x: d[0], y: d[1], z: d[2] },
});
export const toSphere = (c: V3, R: number) => ({ center: { x: c[0], y: c[1], z: c[2] }, radius: R });
export const toTriangle = (a: V3, b: V3, c: V3) => ({
  a: { x: a[0], y: a[1], z: a[2] },
  b: { x: b[0], y: b[1], z: b[2] },
  c: { x: c[0], y: c[1], z: c[2] },
});

/** A grid value k·2⁻¹⁶ within ±2⁸: sums and differences of these are exact. */
export const gridNum = fc.integer({ min: -(2 ** 24), max: 2 ** 24 }).map((k) => k / 2 ** 16);
export const gridVec = fc.tuple(gridNum, gridNum, gridNum);
