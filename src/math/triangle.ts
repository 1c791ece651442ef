// Ray–triangle methods. Each takes the ray and triangle as scalars, returns
// the ray's t where it meets the closed triangle inside [tMin, tMax] or
// +Infinity for a miss, and fills `s` with its intermediates only when given
// one. d need not be unit length; a ray through an edge or vertex hits.
// Every method computes all its quantities before it decides, so on a miss the
// page can show which condition failed. Callers pass tMax ≤ Number.MAX_VALUE.

import type { TriangleSteps } from './types';

/** Writes the quantities every method shares and clears Shirley's entries. */
function fillCommon(
  s: TriangleSteps,
  beta: number,
  gamma: number,
  alpha: number,
  tPlane: number,
  det: number,
  frontFace: boolean,
  culled: boolean,
): void {
  // x + 0 turns −0 into +0 (IEEE 754) and leaves every other value alone, so
  // an edge hit reads β = 0, not −0.
  s.beta = beta + 0;
  s.gamma = gamma + 0;
  s.alpha = alpha + 0;
  s.tPlane = tPlane + 0;
  s.det = det;
  s.frontFace = frontFace;
  s.culled = culled;
}

/** Sets Shirley's entries a..l and M to NaN (methods other than cramer). */
function clearCramer(s: TriangleSteps): void {
  s.a = s.b = s.c = s.d = s.e = s.f = s.g = s.h = s.i = s.j = s.k = s.l = s.M = NaN;
}

/**
 * Cramer's rule as in Shirley & Marschner, Fundamentals of Computer Graphics
 * (§4.4.2): e + t·d = a + β(b − a) + γ(c − a) written as a 3×3 system with
 * entries a..l, M its determinant. Returns t inside [tMin, tMax] or +Infinity.
 *
 * M = d·((b − a) × (c − a)), so M > 0 is a back face. M = 0 is a miss: a
 * literal transcription divides by zero and, since every comparison with NaN
 * is false, would report a hit.
 *
 * Bound (tests/math/properties.test.ts, the "ordinary scene": coordinates
 * within ±20, rays meeting the plane at 10° or more, no triangle angle under
 * 10°): β and γ within 256·2⁻⁵³ absolute of exact (48 measured over 20,000
 * cases), tPlane within 64 ulps (11 measured), and so the verdict matches
 * exact whenever min(α, β, γ) is further than 256·2⁻⁵³ from 0. Near-parallel
 * rays and slivers are the precision issue's hard cases.
 */
export function triangleCramer(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  const a = ax - bx,
    b = ay - by,
    c = az - bz;
  const d = ax - cx,
    e = ay - cy,
    f = az - cz;
  const g = dx,
    h = dy,
    i = dz;
  const j = ax - ox,
    k = ay - oy,
    l = az - oz;
  const eihf = e * i - h * f;
  const gfdi = g * f - d * i;
  const dheg = d * h - e * g;
  const M = a * eihf + b * gfdi + c * dheg;
  const akjb = a * k - j * b;
  const jcal = j * c - a * l;
  const blkc = b * l - k * c;
  // M = 0: the ray is parallel to the plane, or the triangle is degenerate.
  const parallel = M === 0;
  const beta = parallel ? NaN : (j * eihf + k * gfdi + l * dheg) / M;
  const gamma = parallel ? NaN : (i * akjb + h * jcal + g * blkc) / M;
  const t = parallel ? NaN : -(f * akjb + e * jcal + d * blkc) / M;
  const culled = cull && M > 0;
  if (s !== undefined) {
    fillCommon(s, beta, gamma, 1 - beta - gamma, t, M, M < 0, culled);
    s.a = a;
    s.b = b;
    s.c = c;
    s.d = d;
    s.e = e;
    s.f = f;
    s.g = g;
    s.h = h;
    s.i = i;
    s.j = j;
    s.k = k;
    s.l = l;
    s.M = M;
  }
  // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
  if (!culled && beta >= 0 && gamma >= 0 && beta + gamma <= 1 && t >= tMin && t <= tMax) return t + 0; // +0, never −0
  return Infinity;
}

/**
 * Möller–Trumbore ("Fast, Minimum Storage Ray/Triangle Intersection", JGT
 * 1997): Cramer's rule with the determinant as a triple product,
 * det = e1·(d × e2) = −d·n, without the paper's epsilon (det = 0 exactly is the
 * miss). Returns t inside [tMin, tMax] or +Infinity.
 *
 * Bound: as for cramer (β, γ 48.5·2⁻⁵³ and tPlane 10 ulps measured).
 */
export function triangleMollerTrumbore(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  const e1x = bx - ax,
    e1y = by - ay,
    e1z = bz - az;
  const e2x = cx - ax,
    e2y = cy - ay,
    e2z = cz - az;
  // P = d × e2
  const px = dy * e2z - dz * e2y;
  const py = dz * e2x - dx * e2z;
  const pz = dx * e2y - dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  const sx = ox - ax,
    sy = oy - ay,
    sz = oz - az;
  // Q = s × e1
  const qx = sy * e1z - sz * e1y;
  const qy = sz * e1x - sx * e1z;
  const qz = sx * e1y - sy * e1x;
  // det = 0: the ray is parallel to the plane, or the triangle is degenerate.
  const inv = det === 0 ? NaN : 1 / det;
  const beta = (sx * px + sy * py + sz * pz) * inv;
  const gamma = (dx * qx + dy * qy + dz * qz) * inv;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  const culled = cull && det < 0;
  if (s !== undefined) {
    fillCommon(s, beta, gamma, 1 - beta - gamma, t, det, det > 0, culled);
    clearCramer(s);
  }
  if (!culled && beta >= 0 && gamma >= 0 && beta + gamma <= 1 && t >= tMin && t <= tMax) return t + 0; // +0, never −0
  return Infinity;
}

/**
 * Watertight (Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection",
 * JCGT 2(1), 2013): translate to the ray's origin, permute so the ray's largest
 * component is z, shear so the ray becomes the +z axis, and test the signs of
 * the 2D edge functions U, V, W. Returns t inside [tMin, tMax] or +Infinity.
 *
 * Two triangles sharing an edge evaluate that edge's function from the same
 * two sheared vertices, bit for bit, with opposite signs, so a ray can never
 * slip between them (no cracks); a zero edge function counts as inside (closed
 * triangle). The kx/ky swap when d_kz < 0 keeps the winding, so det = U + V + W
 * > 0 is a front face in every octant. α = U/det, β = V/det, γ = W/det.
 *
 * Bound: as for cramer (β, γ 24·2⁻⁵³ and tPlane 5 ulps measured); and the
 * verdict is consistent across shared edges in any case.
 */
export function triangleWatertight(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  // kz: the dimension where |d| is largest; (kx, ky, kz) a cyclic permutation.
  const adx = Math.abs(dx),
    ady = Math.abs(dy),
    adz = Math.abs(dz);
  const kz = adx >= ady ? (adx >= adz ? 0 : 2) : ady >= adz ? 1 : 2;
  let kx = kz === 2 ? 0 : kz + 1;
  let ky = kx === 2 ? 0 : kx + 1;
  const dkz = kz === 0 ? dx : kz === 1 ? dy : dz;
  if (dkz < 0) {
    // Swapping kx and ky mirrors the projection, keeping front faces at det > 0.
    const tmp = kx;
    kx = ky;
    ky = tmp;
  }
  const dkx = kx === 0 ? dx : kx === 1 ? dy : dz;
  const dky = ky === 0 ? dx : ky === 1 ? dy : dz;
  const Sx = dkx / dkz;
  const Sy = dky / dkz;
  const Sz = 1 / dkz;
  // Vertices relative to the origin, permuted.
  const Ax0 = ax - ox,
    Ay0 = ay - oy,
    Az0 = az - oz;
  const Bx0 = bx - ox,
    By0 = by - oy,
    Bz0 = bz - oz;
  const Cx0 = cx - ox,
    Cy0 = cy - oy,
    Cz0 = cz - oz;
  const Akz = kz === 0 ? Ax0 : kz === 1 ? Ay0 : Az0;
  const Bkz = kz === 0 ? Bx0 : kz === 1 ? By0 : Bz0;
  const Ckz = kz === 0 ? Cx0 : kz === 1 ? Cy0 : Cz0;
  const Ax = (kx === 0 ? Ax0 : kx === 1 ? Ay0 : Az0) - Sx * Akz;
  const Ay = (ky === 0 ? Ax0 : ky === 1 ? Ay0 : Az0) - Sy * Akz;
  const Bx = (kx === 0 ? Bx0 : kx === 1 ? By0 : Bz0) - Sx * Bkz;
  const By = (ky === 0 ? Bx0 : ky === 1 ? By0 : Bz0) - Sy * Bkz;
  const Cx = (kx === 0 ? Cx0 : kx === 1 ? Cy0 : Cz0) - Sx * Ckz;
  const Cy = (ky === 0 ? Cx0 : ky === 1 ? Cy0 : Cz0) - Sy * Ckz;
  // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
  const U = Cx * By - Cy * Bx;
  const V = Ax * Cy - Ay * Cx;
  const W = Bx * Ay - By * Ax;
  const outside = (U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0);
  const det = U + V + W;
  // det = 0: the ray is parallel to the plane, or the triangle is degenerate.
  const inv = det === 0 ? NaN : 1 / det;
  const T = U * (Sz * Akz) + V * (Sz * Bkz) + W * (Sz * Ckz);
  const t = T * inv;
  const culled = cull && det < 0;
  if (s !== undefined) {
    const beta = V * inv;
    const gamma = W * inv;
    fillCommon(s, beta, gamma, U * inv, t, det, det > 0, culled);
    clearCramer(s);
  }
  if (!outside && !culled && t >= tMin && t <= tMax) return t + 0; // +0, never −0
  return Infinity;
}
