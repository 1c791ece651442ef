// GENERATED from build/kernels/triangle.ts by build/gen-kernels.ts (npm run gen:kernels):
// do not edit; change the template. tests/math/generated.test.ts fails when
// this file is stale.
//
// precision 'float32': what a GPU shader computes. Inputs are rounded to
// float32 and every operation is rounded with Math.fround, so each result is
// the IEEE float32 result: a float32 +, −, ×, ÷ or √ evaluated in double and
// rounded once more is correctly rounded (double has 53 ≥ 2·24 + 2 bits;
// Figueroa, "When is double rounding innocuous?", SIGNUM 1995). Same shapes
// as the float64 methods: packed arrays in, nearest t or +Infinity out, steps
// filled only when given. JavaScript has no float32 FMA either, and GPUs
// often fuse a·b + c; these do not, so a shader can be a rounding or two
// better than this and no worse.

import { fillCommon, clearCramer, fillCramer } from './triangle';
import { bit } from './bits';
import { triangleInputCode32 } from './float32';
import type { TriangleKernel } from './registry';
import { OK } from './validate';

/** triangleCramer in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleCramer32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    // Shirley's entries: a..c = a − b, d..f = a − c, g..i = d, j..l = a − e.
    const xa = fr(tris[pj]),
      ya = fr(tris[pj + 1]),
      za = fr(tris[pj + 2]);
    const a = fr(xa - fr(tris[pj + 3])),
      b = fr(ya - fr(tris[pj + 4])),
      c = fr(za - fr(tris[pj + 5]));
    const d = fr(xa - fr(tris[pj + 6])),
      e = fr(ya - fr(tris[pj + 7])),
      f = fr(za - fr(tris[pj + 8]));
    const g = fr(rays[ri + 3]),
      h = fr(rays[ri + 4]),
      i = fr(rays[ri + 5]);
    const j = fr(xa - fr(rays[ri])),
      k = fr(ya - fr(rays[ri + 1])),
      l = fr(za - fr(rays[ri + 2]));
    const eihf = fr(fr(e * i) - fr(h * f));
    const gfdi = fr(fr(g * f) - fr(d * i));
    const dheg = fr(fr(d * h) - fr(e * g));
    const M = fr(fr(fr(a * eihf) + fr(b * gfdi)) + fr(c * dheg));
    const akjb = fr(fr(a * k) - fr(j * b));
    const jcal = fr(fr(j * c) - fr(a * l));
    const blkc = fr(fr(b * l) - fr(k * c));
    // M = 0: the ray is parallel to the plane, or the triangle is degenerate.
    // One division shared by β, γ and t (each then has two roundings, not
    // one; the bound below counts them). M = 0 gives NaN for all three.
    const invM = M === 0 ? NaN : fr(1 / M);
    const beta = fr(fr(fr(fr(j * eihf) + fr(k * gfdi)) + fr(l * dheg)) * invM);
    const gamma = fr(fr(fr(fr(i * akjb) + fr(h * jcal)) + fr(g * blkc)) * invM);
    const t = fr(-fr(fr(fr(f * akjb) + fr(e * jcal)) + fr(d * blkc)) * invM);
    const culled = cull && M > 0;
    if (s !== undefined) {
      fillCommon(s, beta, gamma, fr(fr(1 - beta) - gamma), t, M, M < 0, culled);
      fillCramer(s, a, b, c, d, e, f, g, h, i, j, k, l, M);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const inside =
      bit(!culled) & bit(beta >= 0) & bit(gamma >= 0) & bit(fr(beta + gamma) <= 1) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0; // +0, never −0
      hits++;
    }
    out[m] = tk;
  }
  return hits;
};

/** triangleMollerTrumbore in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleMollerTrumbore32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const ox = fr(rays[ri]),
      oy = fr(rays[ri + 1]),
      oz = fr(rays[ri + 2]);
    const dx = fr(rays[ri + 3]),
      dy = fr(rays[ri + 4]),
      dz = fr(rays[ri + 5]);
    const ax = fr(tris[pj]),
      ay = fr(tris[pj + 1]),
      az = fr(tris[pj + 2]);
    const bx = fr(tris[pj + 3]),
      by = fr(tris[pj + 4]),
      bz = fr(tris[pj + 5]);
    const cx = fr(tris[pj + 6]),
      cy = fr(tris[pj + 7]),
      cz = fr(tris[pj + 8]);
    const e1x = fr(bx - ax),
      e1y = fr(by - ay),
      e1z = fr(bz - az);
    const e2x = fr(cx - ax),
      e2y = fr(cy - ay),
      e2z = fr(cz - az);
    // P = d × e2
    const px = fr(fr(dy * e2z) - fr(dz * e2y));
    const py = fr(fr(dz * e2x) - fr(dx * e2z));
    const pz = fr(fr(dx * e2y) - fr(dy * e2x));
    const det = fr(fr(fr(e1x * px) + fr(e1y * py)) + fr(e1z * pz));
    const sx = fr(ox - ax),
      sy = fr(oy - ay),
      sz = fr(oz - az);
    // Q = s × e1
    const qx = fr(fr(sy * e1z) - fr(sz * e1y));
    const qy = fr(fr(sz * e1x) - fr(sx * e1z));
    const qz = fr(fr(sx * e1y) - fr(sy * e1x));
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate.
    const inv = det === 0 ? NaN : fr(1 / det);
    const beta = fr(fr(fr(fr(sx * px) + fr(sy * py)) + fr(sz * pz)) * inv);
    const gamma = fr(fr(fr(fr(dx * qx) + fr(dy * qy)) + fr(dz * qz)) * inv);
    const t = fr(fr(fr(fr(e2x * qx) + fr(e2y * qy)) + fr(e2z * qz)) * inv);
    const culled = cull && det < 0;
    if (s !== undefined) {
      fillCommon(s, beta, gamma, fr(fr(1 - beta) - gamma), t, det, det > 0, culled);
      clearCramer(s);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const inside =
      bit(!culled) & bit(beta >= 0) & bit(gamma >= 0) & bit(fr(beta + gamma) <= 1) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0; // +0, never −0
      hits++;
    }
    out[m] = tk;
  }
  return hits;
};

/** triangleWatertight in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleWatertight32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const dx = fr(rays[ri + 3]),
      dy = fr(rays[ri + 4]),
      dz = fr(rays[ri + 5]);
    // kz: the dimension where |d| is largest, (kx, ky, kz) a cyclic
    // permutation of (x, y, z); kx and ky swap when d_kz < 0 (or NaN), which
    // mirrors the projection and keeps front faces at det > 0. The
    // permutation is read as indices into the packed arrays (the paper and
    // pbrt-v4 do the same).
    const adx = Math.abs(dx),
      ady = Math.abs(dy),
      adz = Math.abs(dz);
    const kz = adx >= ady && adx >= adz ? 0 : ady >= adz ? 1 : 2;
    const dkz = fr(rays[ri + 3 + kz]);
    const flip = dkz >= 0 ? 0 : 1;
    const kx = ((kz + 1 + flip) % 3) | 0,
      ky = ((kz + 2 - flip) % 3) | 0;
    // Shear so the ray becomes the +kz axis.
    const Sx = fr(fr(rays[ri + 3 + kx]) / dkz);
    const Sy = fr(fr(rays[ri + 3 + ky]) / dkz);
    const Sz = fr(1 / dkz);
    // The vertices relative to the origin, permuted, then sheared.
    const ox = fr(rays[ri + kx]),
      oy = fr(rays[ri + ky]),
      oz = fr(rays[ri + kz]);
    const Akz = fr(fr(tris[pj + kz]) - oz),
      Bkz = fr(fr(tris[pj + 3 + kz]) - oz),
      Ckz = fr(fr(tris[pj + 6 + kz]) - oz);
    const Ax = fr(fr(fr(tris[pj + kx]) - ox) - fr(Sx * Akz)),
      Ay = fr(fr(fr(tris[pj + ky]) - oy) - fr(Sy * Akz));
    const Bx = fr(fr(fr(tris[pj + 3 + kx]) - ox) - fr(Sx * Bkz)),
      By = fr(fr(fr(tris[pj + 3 + ky]) - oy) - fr(Sy * Bkz));
    const Cx = fr(fr(fr(tris[pj + 6 + kx]) - ox) - fr(Sx * Ckz)),
      Cy = fr(fr(fr(tris[pj + 6 + ky]) - oy) - fr(Sy * Ckz));
    // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
    let U = fr(fr(Cx * By) - fr(Cy * Bx));
    let V = fr(fr(Ax * Cy) - fr(Ay * Cx));
    let W = fr(fr(Bx * Ay) - fr(By * Ax));
    if (U === 0 || V === 0 || W === 0) {
      // float32, as the paper's single-precision version does (its fallback
      // to double precision): an edge function that rounds to exactly 0 may hide its
      // sign, so all three are recomputed in double from the float32 sheared
      // coordinates — each product of two float32s is exact in double and the
      // difference is rounded once, so the sign is the exact one — and
      // rounded back to float32. Otherwise U, V, W are float32 throughout.
      U = fr(Cx * By - Cy * Bx);
      V = fr(Ax * Cy - Ay * Cx);
      W = fr(Bx * Ay - By * Ax);
    }
    // Outside: the edge functions have mixed signs (a zero is on the edge, inside).
    const outside = (bit(U < 0) | bit(V < 0) | bit(W < 0)) & (bit(U > 0) | bit(V > 0) | bit(W > 0));
    // Without steps to fill, an outside ray stops here, before the division
    // (as in the paper); with steps the page needs det, t, α, β, γ anyway.
    if (outside === 1 && s === undefined) {
      out[m] = Infinity;
      continue;
    }
    const det = fr(fr(U + V) + W);
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate.
    const inv = det === 0 ? NaN : fr(1 / det);
    const T = fr(fr(fr(U * fr(Sz * Akz)) + fr(V * fr(Sz * Bkz))) + fr(W * fr(Sz * Ckz)));
    const t = fr(T * inv);
    const culled = cull && det < 0;
    if (s !== undefined) {
      const beta = fr(V * inv);
      const gamma = fr(W * inv);
      fillCommon(s, beta, gamma, fr(U * inv), t, det, det > 0, culled);
      clearCramer(s);
    }
    const inside = (outside ^ 1) & bit(!culled) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0; // +0, never −0
      hits++;
    }
    out[m] = tk;
  }
  return hits;
};
