// Ray–triangle methods: the one source of their arithmetic, for float64 and
// float32 (build/gen-kernels.ts writes triangle.ts and triangle32.ts from
// it). Each runs over packed arrays — rays (ox, oy, oz, dx, dy, dz per ray)
// and triangles (ax, ay, az, bx, …, cz) — testing ray k against triangle k
// for k < n, writes t where the ray meets the closed triangle inside
// [tMin, tMax], or +Infinity, to out[k], and returns the number of hits.
// traceTriangle calls the same function with n = 1 and a steps object; the
// kernels pass none. d need not be unit length; a ray through an edge or
// vertex hits. Every method computes all its quantities before it decides,
// so on a miss the page can show which condition failed. Callers pass
// tMax ≤ Number.MAX_VALUE.
//
// Bad input is a miss. Each kernel checks what NaN and ±∞ do not already
// make one: that (b − a) × (c − a), formed as validate.ts forms it, is not
// the zero vector (a degenerate triangle whose determinant rounds to nonzero
// would otherwise be hit). Every other bad input makes β, γ or t NaN or
// infinite, which no closed-triangle test passes: an infinite vertex makes
// the determinant infinite (its reciprocal 0) and the other cross products
// infinite, so some ∞·0 is NaN; a NaN anywhere propagates; a zero d makes the
// determinant 0 (in watertight the shear NaN); a NaN or ±∞ in e or d makes
// the s-vector or the determinant's terms infinite alike — except an
// infinite d in watertight, whose shear flattens it to a finite picture, so
// it checks Sz ≠ 0 too. tests/math/invalid.test.ts tries every input
// position with NaN and ±∞, degenerate triangles and random spoilt inputs.
// The trace says why with validate.ts's test before it calls the kernel.
//
// Written for V8, as sphere.ts's kernels are: inputs from outside the loop
// read once and the output picked without a branch. Unrolling ×2 slows
// cramer and Möller–Trumbore (−12%, measured: their loops hold too many
// values for the registers) but speeds watertight up (+21%: its permuted
// reads hang on a chain of dependent loads and comparisons, which two rays
// per pass overlap). Inside
// the loop, NaN is written 0 / 0: the global NaN, read in a branch the
// benchmark never takes, compiled to a generic global lookup whose result
// joined 1/M's, so every 1/M was boxed in a fresh heap number (a heap
// allocation per ray; measured +25% without it). cull === true, not cull
// alone: V8 tests the truth of a bare parameter of unknown type in full on
// every pass.

import type { TriangleKernel } from '../../src/math/registry';
import type { TriangleSteps } from '../../src/math/types';
import { F32, f64 } from './markers';

/** Two slots to pick a kernel's output from without a branch: [+Infinity, t] indexed by hit (0 or 1). */
const PICK = new Float64Array([Infinity, 0]);

/** Writes the quantities every method shares and clears Shirley's entries. */
export function fillCommon(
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
export function clearCramer(s: TriangleSteps): void {
  s.a = s.b = s.c = s.d = s.e = s.f = s.g = s.h = s.i = s.j = s.k = s.l = s.M = NaN;
}

/** Writes Shirley's entries a..l and M (cramer). */
export function fillCramer(
  s: TriangleSteps,
  a: number,
  b: number,
  c: number,
  d: number,
  e: number,
  f: number,
  g: number,
  h: number,
  i: number,
  j: number,
  k: number,
  l: number,
  M: number,
): void {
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

/**
 * Cramer's rule as in Shirley & Marschner, Fundamentals of Computer Graphics
 * (§4.4.2): e + t·d = a + β(b − a) + γ(c − a) written as a 3×3 system with
 * entries a..l, M its determinant. Returns t inside [tMin, tMax] or +Infinity.
 *
 * M = d·((b − a) × (c − a)), so M > 0 is a back face. M = 0 is a miss: a
 * literal transcription divides by zero and, since every comparison with NaN
 * is false, would report a hit.
 *
 * Bound on well-conditioned cases (tests/math/properties.test.ts: coordinates
 * within ±20, rays meeting the plane at 10° or more, no triangle angle under
 * 10°): β and γ within 256·2⁻⁵³ absolute of exact (125 measured over 20,000
 * cases), tPlane within 64 ulps (19 measured), and so the verdict matches
 * exact whenever min(α, β, γ) is further than 256·2⁻⁵³ from 0. On the
 * benchmark's scene (no angle limits): β, γ within 2^19·2⁻⁵³, t within 2^16
 * ulps. Near-parallel rays and slivers are the hard cases; every figure per
 * family and precision is stated once, in src/math/bounds.ts.
 */
export const triangleCramer: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    // Shirley's entries: a..c = a − b, d..f = a − c, g..i = d, j..l = a − e.
    const xa = tris[pj],
      ya = tris[pj + 1],
      za = tris[pj + 2];
    const a = xa - tris[pj + 3],
      b = ya - tris[pj + 4],
      c = za - tris[pj + 5];
    const d = xa - tris[pj + 6],
      e = ya - tris[pj + 7],
      f = za - tris[pj + 8];
    const g = rays[ri + 3],
      h = rays[ri + 4],
      i = rays[ri + 5];
    const j = xa - rays[ri],
      k = ya - rays[ri + 1],
      l = za - rays[ri + 2];
    const eihf = e * i - h * f;
    const gfdi = g * f - d * i;
    const dheg = d * h - e * g;
    const M = a * eihf + b * gfdi + c * dheg;
    const akjb = a * k - j * b;
    const jcal = j * c - a * l;
    const blkc = b * l - k * c;
    // M = 0: the ray is parallel to the plane, or the triangle is degenerate.
    // One division shared by β, γ and t (each then has two roundings, not
    // one; the bound below counts them). M = 0 gives NaN for all three
    // (0 / 0, not the global NaN: see the top of this file).
    const invM = M === 0 ? 0 / 0 : 1 / M;
    const beta = (j * eihf + k * gfdi + l * dheg) * invM;
    const gamma = (i * akjb + h * jcal + g * blkc) * invM;
    const t = -(f * akjb + e * jcal + d * blkc) * invM;
    const culled = cull === true && M > 0;
    // (b − a) × (c − a) from the entries (a..f are −(b − a) and −(c − a):
    // the same products, bit for bit, as validate.ts's).
    const nx = b * f - c * e,
      ny = c * d - a * f,
      nz = a * e - b * d;
    const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
    if (s !== undefined) {
      fillCommon(s, beta, gamma, 1 - beta - gamma, t, M, M < 0, culled);
      fillCramer(s, a, b, c, d, e, f, g, h, i, j, k, l, M);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const hit = +!culled & +(beta >= 0) & +(gamma >= 0) & +(beta + gamma <= 1) & +(t >= lo) & +(t <= hi) & valid;
    // t (+0, never −0) for a hit, +Infinity (sel[0]) for a miss, without a branch.
    out[m] = ((sel[1] = t + 0), sel[hit]);
    hits += hit;
  }
  return hits;
};

/**
 * Möller–Trumbore ("Fast, Minimum Storage Ray/Triangle Intersection", JGT
 * 1997): Cramer's rule with the determinant as a triple product,
 * det = e1·(d × e2) = −d·n, without the paper's epsilon (det = 0 exactly is the
 * miss). Returns t inside [tMin, tMax] or +Infinity.
 *
 * Bound: as for cramer, on well-conditioned cases β, γ within 256·2⁻⁵³ (97
 * measured) and tPlane within 64 ulps (18); on the benchmark's scene β, γ
 * within 2^19·2⁻⁵³ and t within 2^15 ulps (src/math/bounds.ts).
 */
export const triangleMollerTrumbore: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const ax = tris[pj],
      ay = tris[pj + 1],
      az = tris[pj + 2];
    const e1x = tris[pj + 3] - ax,
      e1y = tris[pj + 4] - ay,
      e1z = tris[pj + 5] - az;
    const e2x = tris[pj + 6] - ax,
      e2y = tris[pj + 7] - ay,
      e2z = tris[pj + 8] - az;
    const dx = rays[ri + 3],
      dy = rays[ri + 4],
      dz = rays[ri + 5];
    // P = d × e2
    const px = dy * e2z - dz * e2y;
    const py = dz * e2x - dx * e2z;
    const pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    const sx = rays[ri] - ax,
      sy = rays[ri + 1] - ay,
      sz = rays[ri + 2] - az;
    // Q = s × e1
    const qx = sy * e1z - sz * e1y;
    const qy = sz * e1x - sx * e1z;
    const qz = sx * e1y - sy * e1x;
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate
    // (0 / 0 is NaN: see the top of this file).
    const inv = det === 0 ? 0 / 0 : 1 / det;
    const beta = (sx * px + sy * py + sz * pz) * inv;
    const gamma = (dx * qx + dy * qy + dz * qz) * inv;
    const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
    const culled = cull === true && det < 0;
    // n = e1 × e2, validate.ts's degenerate test on the same differences (a NaN n: NaN input, a miss anyway).
    const nx = e1y * e2z - e1z * e2y,
      ny = e1z * e2x - e1x * e2z,
      nz = e1x * e2y - e1y * e2x;
    const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
    if (s !== undefined) {
      fillCommon(s, beta, gamma, 1 - beta - gamma, t, det, det > 0, culled);
      clearCramer(s);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const hit = +!culled & +(beta >= 0) & +(gamma >= 0) & +(beta + gamma <= 1) & +(t >= lo) & +(t <= hi) & valid;
    out[m] = ((sel[1] = t + 0), sel[hit]);
    hits += hit;
  }
  return hits;
};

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
 * Bound: on well-conditioned cases β, γ within 128·2⁻⁵³ (58 measured) and
 * tPlane within 32 ulps (12); on the benchmark's scene β, γ within 2^17·2⁻⁵³
 * and t within 2^14 ulps; and the verdict is consistent across shared edges in
 * any case: no cracks in closed meshes at shared edges and vertices
 * (tests/stability), where cramer and Möller–Trumbore do crack. Rays nearly
 * parallel to the plane (1e-9 rad): exact verdicts, t within 8 ulps. Slivers
 * and near-edge rays: verdicts not bounded (src/math/bounds.ts has the figures).
 */
export const triangleWatertight: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  // split steps
  // unroll 2
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const dx = rays[ri + 3],
      dy = rays[ri + 4],
      dz = rays[ri + 5];
    // kz: the dimension where |d| is largest (the first on ties), (kx, ky,
    // kz) a cyclic permutation of (x, y, z); kx and ky swap when d_kz < 0
    // (or NaN), which mirrors the projection and keeps front faces at
    // det > 0. Chosen without a branch (a ray's direction is random on the
    // benchmark's scene) and read as indices into the packed arrays (the
    // paper and pbrt-v4 index the same way).
    const adx = Math.abs(dx),
      ady = Math.abs(dy),
      adz = Math.abs(dz);
    const xMax = +(adx >= ady) & +(adx >= adz);
    const yMax = (xMax ^ 1) & +(ady >= adz);
    const kz = ((xMax ^ 1) * (2 - yMax)) | 0;
    const dkz = rays[ri + 3 + kz];
    const flip = +(dkz >= 0) ^ 1;
    const kx = ((kz + 1 + flip) % 3) | 0,
      ky = ((kz + 2 - flip) % 3) | 0;
    // Shear so the ray becomes the +kz axis.
    const Sx = rays[ri + 3 + kx] / dkz;
    const Sy = rays[ri + 3 + ky] / dkz;
    // The vertices relative to the origin, permuted, then sheared.
    const ox = rays[ri + kx],
      oy = rays[ri + ky],
      oz = rays[ri + kz];
    // The vertices, permuted, each coordinate read once.
    const ax = tris[pj + kx],
      ay = tris[pj + ky],
      az = tris[pj + kz];
    const bx = tris[pj + 3 + kx],
      by = tris[pj + 3 + ky],
      bz = tris[pj + 3 + kz];
    const cx = tris[pj + 6 + kx],
      cy = tris[pj + 6 + ky],
      cz = tris[pj + 6 + kz];
    const Akz = az - oz,
      Bkz = bz - oz,
      Ckz = cz - oz;
    const Ax = ax - ox - Sx * Akz,
      Ay = ay - oy - Sy * Akz;
    const Bx = bx - ox - Sx * Bkz,
      By = by - oy - Sy * Bkz;
    const Cx = cx - ox - Sx * Ckz,
      Cy = cy - oy - Sy * Ckz;
    // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
    let U = Cx * By - Cy * Bx;
    let V = Ax * Cy - Ay * Cx;
    let W = Bx * Ay - By * Ax;
    if (F32 && (U === 0 || V === 0 || W === 0)) {
      // float32, as the paper's single-precision version does (its fallback
      // to double precision): an edge function that rounds to exactly 0 may
      // hide its sign, so all three are recomputed in double from the float32
      // sheared coordinates — each product of two float32s is exact in
      // double and the difference is rounded once, so the sign is the exact
      // one — and rounded back to float32. Otherwise U, V, W are float32
      // throughout.
      U = f64(Cx * By - Cy * Bx);
      V = f64(Ax * Cy - Ay * Cx);
      W = f64(Bx * Ay - By * Ax);
    }
    // Outside: the edge functions have mixed signs (a zero is on the edge, inside).
    // An outside ray does not stop here (the paper's early exit): on the
    // benchmark's scene 70% of the rays are outside, at random (β, γ drawn
    // from [−0.3, 1]), so the branch was mispredicted often; computing det and t for every ray, branch-free and
    // two rays per pass, is faster (measured: +9% without the exit, +21%
    // more unrolled).
    const outside = (+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0));
    const det = U + V + W;
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate
    // (0 / 0 is NaN: see the top of this file).
    const inv = det === 0 ? 0 / 0 : 1 / det;
    const Sz = 1 / dkz;
    const T = U * (Sz * Akz) + V * (Sz * Bkz) + W * (Sz * Ckz);
    const t = T * inv;
    const culled = cull === true && det < 0;
    // (b − a) × (c − a) from the permuted coordinates: a cyclic permutation
    // of the axes permutes the cross product's components, each formed from
    // the same two products as validate.ts forms it, and the kx/ky swap
    // negates them as well (fl(xy − zw) = −fl(zw − xy)), so n is the zero
    // vector exactly when validate.ts's is.
    const e1x = bx - ax,
      e1y = by - ay,
      e1z = bz - az;
    const e2x = cx - ax,
      e2y = cy - ay,
      e2z = cz - az;
    const nx = e1y * e2z - e1z * e2y,
      ny = e1z * e2x - e1x * e2z,
      nz = e1x * e2y - e1y * e2x;
    const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
    if (s !== undefined) {
      fillCommon(s, V * inv, W * inv, U * inv, t, det, det > 0, culled);
      clearCramer(s);
    }
    // Sz = 0 exactly when d_kz is ±∞ (1/x of a finite double is never 0):
    // the shear would then flatten an infinite d into a finite picture.
    const hit = (outside ^ 1) & +!culled & +(t >= lo) & +(t <= hi) & valid & +(Sz !== 0);
    out[m] = ((sel[1] = t + 0), sel[hit]);
    hits += hit;
  }
  return hits;
};
