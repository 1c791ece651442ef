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
import type { TriangleKernel } from './registry';

/** undefined in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
const PICK = new Float64Array([Infinity, 0]);

/** triangleCramer in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleCramer32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  const lo = tMin,
    hi = tMax,
    sel = PICK;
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
    // one; the bound below counts them). M = 0 gives NaN for all three
    // (0 / 0, not the global NaN: see the top of this file).
    const invM = M === 0 ? fr(0 / 0) : fr(1 / M);
    const beta = fr(fr(fr(fr(j * eihf) + fr(k * gfdi)) + fr(l * dheg)) * invM);
    const gamma = fr(fr(fr(fr(i * akjb) + fr(h * jcal)) + fr(g * blkc)) * invM);
    const t = fr(-fr(fr(fr(f * akjb) + fr(e * jcal)) + fr(d * blkc)) * invM);
    const culled = cull === true && M > 0;
    // (b − a) × (c − a) from the entries (a..f are −(b − a) and −(c − a):
    // the same products, bit for bit, as validate.ts's).
    const nx = fr(fr(b * f) - fr(c * e)),
      ny = fr(fr(c * d) - fr(a * f)),
      nz = fr(fr(a * e) - fr(b * d));
    const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
    if (s !== undefined) {
      fillCommon(s, beta, gamma, fr(fr(1 - beta) - gamma), t, M, M < 0, culled);
      fillCramer(s, a, b, c, d, e, f, g, h, i, j, k, l, M);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const hit = +!culled & +(beta >= 0) & +(gamma >= 0) & +(fr(beta + gamma) <= 1) & +(t >= lo) & +(t <= hi) & valid;
    // t (+0, never −0) for a hit, +Infinity (sel[0]) for a miss, without a branch.
    out[m] = ((sel[1] = t + 0), sel[hit]);
    hits += hit;
  }
  return hits;
};

/** triangleMollerTrumbore in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleMollerTrumbore32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const ax = fr(tris[pj]),
      ay = fr(tris[pj + 1]),
      az = fr(tris[pj + 2]);
    const e1x = fr(fr(tris[pj + 3]) - ax),
      e1y = fr(fr(tris[pj + 4]) - ay),
      e1z = fr(fr(tris[pj + 5]) - az);
    const e2x = fr(fr(tris[pj + 6]) - ax),
      e2y = fr(fr(tris[pj + 7]) - ay),
      e2z = fr(fr(tris[pj + 8]) - az);
    const dx = fr(rays[ri + 3]),
      dy = fr(rays[ri + 4]),
      dz = fr(rays[ri + 5]);
    // P = d × e2
    const px = fr(fr(dy * e2z) - fr(dz * e2y));
    const py = fr(fr(dz * e2x) - fr(dx * e2z));
    const pz = fr(fr(dx * e2y) - fr(dy * e2x));
    const det = fr(fr(fr(e1x * px) + fr(e1y * py)) + fr(e1z * pz));
    const sx = fr(fr(rays[ri]) - ax),
      sy = fr(fr(rays[ri + 1]) - ay),
      sz = fr(fr(rays[ri + 2]) - az);
    // Q = s × e1
    const qx = fr(fr(sy * e1z) - fr(sz * e1y));
    const qy = fr(fr(sz * e1x) - fr(sx * e1z));
    const qz = fr(fr(sx * e1y) - fr(sy * e1x));
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate
    // (0 / 0 is NaN: see the top of this file).
    const inv = det === 0 ? fr(0 / 0) : fr(1 / det);
    const beta = fr(fr(fr(fr(sx * px) + fr(sy * py)) + fr(sz * pz)) * inv);
    const gamma = fr(fr(fr(fr(dx * qx) + fr(dy * qy)) + fr(dz * qz)) * inv);
    const t = fr(fr(fr(fr(e2x * qx) + fr(e2y * qy)) + fr(e2z * qz)) * inv);
    const culled = cull === true && det < 0;
    // n = e1 × e2, validate.ts's degenerate test on the same differences (a NaN n: NaN input, a miss anyway).
    const nx = fr(fr(e1y * e2z) - fr(e1z * e2y)),
      ny = fr(fr(e1z * e2x) - fr(e1x * e2z)),
      nz = fr(fr(e1x * e2y) - fr(e1y * e2x));
    const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
    if (s !== undefined) {
      fillCommon(s, beta, gamma, fr(fr(1 - beta) - gamma), t, det, det > 0, culled);
      clearCramer(s);
    }
    // Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1; NaN fails every test.
    const hit = +!culled & +(beta >= 0) & +(gamma >= 0) & +(fr(beta + gamma) <= 1) & +(t >= lo) & +(t <= hi) & valid;
    out[m] = ((sel[1] = t + 0), sel[hit]);
    hits += hit;
  }
  return hits;
};

/** triangleWatertight in float32: its arithmetic (triangle.ts) with every input and operation rounded to float32. */
export const triangleWatertight32: TriangleKernel = function (rays, tris, out, n, tMin, tMax, cull, s) {
  const fr = Math.fround; // read once, outside the loop
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  if (s !== undefined) {
    // With steps (a trace), as written; without, the same loop without the steps (split by build/gen-kernels.ts).
    for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
      const dx = fr(rays[ri + 3]),
        dy = fr(rays[ri + 4]),
        dz = fr(rays[ri + 5]);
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
      const dkz = fr(rays[ri + 3 + kz]);
      const flip = +(dkz >= 0) ^ 1;
      const kx = ((kz + 1 + flip) % 3) | 0,
        ky = ((kz + 2 - flip) % 3) | 0;
      // Shear so the ray becomes the +kz axis.
      const Sx = fr(fr(rays[ri + 3 + kx]) / dkz);
      const Sy = fr(fr(rays[ri + 3 + ky]) / dkz);
      // The vertices relative to the origin, permuted, then sheared.
      const ox = fr(rays[ri + kx]),
        oy = fr(rays[ri + ky]),
        oz = fr(rays[ri + kz]);
      // The vertices, permuted, each coordinate read once.
      const ax = fr(tris[pj + kx]),
        ay = fr(tris[pj + ky]),
        az = fr(tris[pj + kz]);
      const bx = fr(tris[pj + 3 + kx]),
        by = fr(tris[pj + 3 + ky]),
        bz = fr(tris[pj + 3 + kz]);
      const cx = fr(tris[pj + 6 + kx]),
        cy = fr(tris[pj + 6 + ky]),
        cz = fr(tris[pj + 6 + kz]);
      const Akz = fr(az - oz),
        Bkz = fr(bz - oz),
        Ckz = fr(cz - oz);
      const Ax = fr(fr(ax - ox) - fr(Sx * Akz)),
        Ay = fr(fr(ay - oy) - fr(Sy * Akz));
      const Bx = fr(fr(bx - ox) - fr(Sx * Bkz)),
        By = fr(fr(by - oy) - fr(Sy * Bkz));
      const Cx = fr(fr(cx - ox) - fr(Sx * Ckz)),
        Cy = fr(fr(cy - oy) - fr(Sy * Ckz));
      // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
      let U = fr(fr(Cx * By) - fr(Cy * Bx));
      let V = fr(fr(Ax * Cy) - fr(Ay * Cx));
      let W = fr(fr(Bx * Ay) - fr(By * Ax));
      if (U === 0 || V === 0 || W === 0) {
        // float32, as the paper's single-precision version does (its fallback
        // to double precision): an edge function that rounds to exactly 0 may
        // hide its sign, so all three are recomputed in double from the float32
        // sheared coordinates — each product of two float32s is exact in
        // double and the difference is rounded once, so the sign is the exact
        // one — and rounded back to float32. Otherwise U, V, W are float32
        // throughout.
        U = fr(Cx * By - Cy * Bx);
        V = fr(Ax * Cy - Ay * Cx);
        W = fr(Bx * Ay - By * Ax);
      }
      // Outside: the edge functions have mixed signs (a zero is on the edge, inside).
      // An outside ray does not stop here (the paper's early exit): on the
      // benchmark's scene 70% of the rays are outside, at random (β, γ drawn
      // from [−0.3, 1]), so the branch was mispredicted often; computing det and t for every ray, branch-free and
      // two rays per pass, is faster (measured: +9% without the exit, +21%
      // more unrolled).
      const outside = (+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0));
      const det = fr(fr(U + V) + W);
      // det = 0: the ray is parallel to the plane, or the triangle is degenerate
      // (0 / 0 is NaN: see the top of this file).
      const inv = det === 0 ? fr(0 / 0) : fr(1 / det);
      const Sz = fr(1 / dkz);
      const T = fr(fr(fr(U * fr(Sz * Akz)) + fr(V * fr(Sz * Bkz))) + fr(W * fr(Sz * Ckz)));
      const t = fr(T * inv);
      const culled = cull === true && det < 0;
      // (b − a) × (c − a) from the permuted coordinates: a cyclic permutation
      // of the axes permutes the cross product's components, each formed from
      // the same two products as validate.ts forms it, and the kx/ky swap
      // negates them as well (fl(xy − zw) = −fl(zw − xy)), so n is the zero
      // vector exactly when validate.ts's is.
      const e1x = fr(bx - ax),
        e1y = fr(by - ay),
        e1z = fr(bz - az);
      const e2x = fr(cx - ax),
        e2y = fr(cy - ay),
        e2z = fr(cz - az);
      const nx = fr(fr(e1y * e2z) - fr(e1z * e2y)),
        ny = fr(fr(e1z * e2x) - fr(e1x * e2z)),
        nz = fr(fr(e1x * e2y) - fr(e1y * e2x));
      const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
      if (s !== undefined) {
        fillCommon(s, fr(V * inv), fr(W * inv), fr(U * inv), t, det, det > 0, culled);
        clearCramer(s);
      }
      // Sz = 0 exactly when d_kz is ±∞ (1/x of a finite double is never 0):
      // the shear would then flatten an infinite d into a finite picture.
      const hit = (outside ^ 1) & +!culled & +(t >= lo) & +(t <= hi) & valid & +(Sz !== 0);
      out[m] = ((sel[1] = t + 0), sel[hit]);
      hits += hit;
    }
  } else {
    let m = 0,
      ri = 0,
      pj = 0;
    // 2 at a time (unrolled by build/gen-kernels.ts), then the rest
    for (; m + 1 < n; m += 2, ri += 12, pj += 18) {
      const dx = fr(rays[ri + 3]),
        dy = fr(rays[ri + 4]),
        dz = fr(rays[ri + 5]);
      const dx_1 = fr(rays[ri + 9]),
        dy_1 = fr(rays[ri + 10]),
        dz_1 = fr(rays[ri + 11]);
      // kz: the dimension where |d| is largest (the first on ties), (kx, ky,
      // kz) a cyclic permutation of (x, y, z); kx and ky swap when d_kz < 0
      // (or NaN), which mirrors the projection and keeps front faces at
      // det > 0. Chosen without a branch (a ray's direction is random on the
      // benchmark's scene) and read as indices into the packed arrays (the
      // paper and pbrt-v4 index the same way).
      const adx = Math.abs(dx),
        ady = Math.abs(dy),
        adz = Math.abs(dz);
      const adx_1 = Math.abs(dx_1),
        ady_1 = Math.abs(dy_1),
        adz_1 = Math.abs(dz_1);
      const xMax = +(adx >= ady) & +(adx >= adz);
      const xMax_1 = +(adx_1 >= ady_1) & +(adx_1 >= adz_1);
      const yMax = (xMax ^ 1) & +(ady >= adz);
      const yMax_1 = (xMax_1 ^ 1) & +(ady_1 >= adz_1);
      const kz = ((xMax ^ 1) * (2 - yMax)) | 0;
      const kz_1 = ((xMax_1 ^ 1) * (2 - yMax_1)) | 0;
      const dkz = fr(rays[ri + 3 + kz]);
      const dkz_1 = fr(rays[ri + 6 + 3 + kz_1]);
      const flip = +(dkz >= 0) ^ 1;
      const flip_1 = +(dkz_1 >= 0) ^ 1;
      const kx = ((kz + 1 + flip) % 3) | 0,
        ky = ((kz + 2 - flip) % 3) | 0;
      const kx_1 = ((kz_1 + 1 + flip_1) % 3) | 0,
        ky_1 = ((kz_1 + 2 - flip_1) % 3) | 0;
      // Shear so the ray becomes the +kz axis.
      const Sx = fr(fr(rays[ri + 3 + kx]) / dkz);
      const Sx_1 = fr(fr(rays[ri + 6 + 3 + kx_1]) / dkz_1);
      const Sy = fr(fr(rays[ri + 3 + ky]) / dkz);
      const Sy_1 = fr(fr(rays[ri + 6 + 3 + ky_1]) / dkz_1);
      // The vertices relative to the origin, permuted, then sheared.
      const ox = fr(rays[ri + kx]),
        oy = fr(rays[ri + ky]),
        oz = fr(rays[ri + kz]);
      const ox_1 = fr(rays[ri + 6 + kx_1]),
        oy_1 = fr(rays[ri + 6 + ky_1]),
        oz_1 = fr(rays[ri + 6 + kz_1]);
      // The vertices, permuted, each coordinate read once.
      const ax = fr(tris[pj + kx]),
        ay = fr(tris[pj + ky]),
        az = fr(tris[pj + kz]);
      const ax_1 = fr(tris[pj + 9 + kx_1]),
        ay_1 = fr(tris[pj + 9 + ky_1]),
        az_1 = fr(tris[pj + 9 + kz_1]);
      const bx = fr(tris[pj + 3 + kx]),
        by = fr(tris[pj + 3 + ky]),
        bz = fr(tris[pj + 3 + kz]);
      const bx_1 = fr(tris[pj + 9 + 3 + kx_1]),
        by_1 = fr(tris[pj + 9 + 3 + ky_1]),
        bz_1 = fr(tris[pj + 9 + 3 + kz_1]);
      const cx = fr(tris[pj + 6 + kx]),
        cy = fr(tris[pj + 6 + ky]),
        cz = fr(tris[pj + 6 + kz]);
      const cx_1 = fr(tris[pj + 9 + 6 + kx_1]),
        cy_1 = fr(tris[pj + 9 + 6 + ky_1]),
        cz_1 = fr(tris[pj + 9 + 6 + kz_1]);
      const Akz = fr(az - oz),
        Bkz = fr(bz - oz),
        Ckz = fr(cz - oz);
      const Akz_1 = fr(az_1 - oz_1),
        Bkz_1 = fr(bz_1 - oz_1),
        Ckz_1 = fr(cz_1 - oz_1);
      const Ax = fr(fr(ax - ox) - fr(Sx * Akz)),
        Ay = fr(fr(ay - oy) - fr(Sy * Akz));
      const Ax_1 = fr(fr(ax_1 - ox_1) - fr(Sx_1 * Akz_1)),
        Ay_1 = fr(fr(ay_1 - oy_1) - fr(Sy_1 * Akz_1));
      const Bx = fr(fr(bx - ox) - fr(Sx * Bkz)),
        By = fr(fr(by - oy) - fr(Sy * Bkz));
      const Bx_1 = fr(fr(bx_1 - ox_1) - fr(Sx_1 * Bkz_1)),
        By_1 = fr(fr(by_1 - oy_1) - fr(Sy_1 * Bkz_1));
      const Cx = fr(fr(cx - ox) - fr(Sx * Ckz)),
        Cy = fr(fr(cy - oy) - fr(Sy * Ckz));
      const Cx_1 = fr(fr(cx_1 - ox_1) - fr(Sx_1 * Ckz_1)),
        Cy_1 = fr(fr(cy_1 - oy_1) - fr(Sy_1 * Ckz_1));
      // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
      let U = fr(fr(Cx * By) - fr(Cy * Bx));
      let U_1 = fr(fr(Cx_1 * By_1) - fr(Cy_1 * Bx_1));
      let V = fr(fr(Ax * Cy) - fr(Ay * Cx));
      let V_1 = fr(fr(Ax_1 * Cy_1) - fr(Ay_1 * Cx_1));
      let W = fr(fr(Bx * Ay) - fr(By * Ax));
      let W_1 = fr(fr(Bx_1 * Ay_1) - fr(By_1 * Ax_1));
      if (U === 0 || V === 0 || W === 0) {
        // float32, as the paper's single-precision version does (its fallback
        // to double precision): an edge function that rounds to exactly 0 may
        // hide its sign, so all three are recomputed in double from the float32
        // sheared coordinates — each product of two float32s is exact in
        // double and the difference is rounded once, so the sign is the exact
        // one — and rounded back to float32. Otherwise U, V, W are float32
        // throughout.
        U = fr(Cx * By - Cy * Bx);
        V = fr(Ax * Cy - Ay * Cx);
        W = fr(Bx * Ay - By * Ax);
      }
      if (U_1 === 0 || V_1 === 0 || W_1 === 0) {
        // float32, as the paper's single-precision version does (its fallback
        // to double precision): an edge function that rounds to exactly 0 may
        // hide its sign, so all three are recomputed in double from the float32
        // sheared coordinates — each product of two float32s is exact in
        // double and the difference is rounded once, so the sign is the exact
        // one — and rounded back to float32. Otherwise U, V, W are float32
        // throughout.
        U_1 = fr(Cx_1 * By_1 - Cy_1 * Bx_1);
        V_1 = fr(Ax_1 * Cy_1 - Ay_1 * Cx_1);
        W_1 = fr(Bx_1 * Ay_1 - By_1 * Ax_1);
      }
      // Outside: the edge functions have mixed signs (a zero is on the edge, inside).
      // An outside ray does not stop here (the paper's early exit): on the
      // benchmark's scene 70% of the rays are outside, at random (β, γ drawn
      // from [−0.3, 1]), so the branch was mispredicted often; computing det and t for every ray, branch-free and
      // two rays per pass, is faster (measured: +9% without the exit, +21%
      // more unrolled).
      const outside = (+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0));
      const outside_1 = (+(U_1 < 0) | +(V_1 < 0) | +(W_1 < 0)) & (+(U_1 > 0) | +(V_1 > 0) | +(W_1 > 0));
      const det = fr(fr(U + V) + W);
      const det_1 = fr(fr(U_1 + V_1) + W_1);
      // det = 0: the ray is parallel to the plane, or the triangle is degenerate
      // (0 / 0 is NaN: see the top of this file).
      const inv = det === 0 ? fr(0 / 0) : fr(1 / det);
      const inv_1 = det_1 === 0 ? fr(0 / 0) : fr(1 / det_1);
      const Sz = fr(1 / dkz);
      const Sz_1 = fr(1 / dkz_1);
      const T = fr(fr(fr(U * fr(Sz * Akz)) + fr(V * fr(Sz * Bkz))) + fr(W * fr(Sz * Ckz)));
      const T_1 = fr(fr(fr(U_1 * fr(Sz_1 * Akz_1)) + fr(V_1 * fr(Sz_1 * Bkz_1))) + fr(W_1 * fr(Sz_1 * Ckz_1)));
      const t = fr(T * inv);
      const t_1 = fr(T_1 * inv_1);
      const culled = cull === true && det < 0;
      const culled_1 = cull === true && det_1 < 0;
      // (b − a) × (c − a) from the permuted coordinates: a cyclic permutation
      // of the axes permutes the cross product's components, each formed from
      // the same two products as validate.ts forms it, and the kx/ky swap
      // negates them as well (fl(xy − zw) = −fl(zw − xy)), so n is the zero
      // vector exactly when validate.ts's is.
      const e1x = fr(bx - ax),
        e1y = fr(by - ay),
        e1z = fr(bz - az);
      const e1x_1 = fr(bx_1 - ax_1),
        e1y_1 = fr(by_1 - ay_1),
        e1z_1 = fr(bz_1 - az_1);
      const e2x = fr(cx - ax),
        e2y = fr(cy - ay),
        e2z = fr(cz - az);
      const e2x_1 = fr(cx_1 - ax_1),
        e2y_1 = fr(cy_1 - ay_1),
        e2z_1 = fr(cz_1 - az_1);
      const nx = fr(fr(e1y * e2z) - fr(e1z * e2y)),
        ny = fr(fr(e1z * e2x) - fr(e1x * e2z)),
        nz = fr(fr(e1x * e2y) - fr(e1y * e2x));
      const nx_1 = fr(fr(e1y_1 * e2z_1) - fr(e1z_1 * e2y_1)),
        ny_1 = fr(fr(e1z_1 * e2x_1) - fr(e1x_1 * e2z_1)),
        nz_1 = fr(fr(e1x_1 * e2y_1) - fr(e1y_1 * e2x_1));
      const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
      const valid_1 = +(nx_1 !== 0) | +(ny_1 !== 0) | +(nz_1 !== 0);

      // Sz = 0 exactly when d_kz is ±∞ (1/x of a finite double is never 0):
      // the shear would then flatten an infinite d into a finite picture.
      const hit = (outside ^ 1) & +!culled & +(t >= lo) & +(t <= hi) & valid & +(Sz !== 0);
      const hit_1 = (outside_1 ^ 1) & +!culled_1 & +(t_1 >= lo) & +(t_1 <= hi) & valid_1 & +(Sz_1 !== 0);
      out[m] = ((sel[1] = t + 0), sel[hit]);
      out[m + 1] = ((sel[1] = t_1 + 0), sel[hit_1]);
      hits += hit;
      hits += hit_1;
    }
    for (; m < n; m++, ri += 6, pj += 9) {
      const dx = fr(rays[ri + 3]),
        dy = fr(rays[ri + 4]),
        dz = fr(rays[ri + 5]);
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
      const dkz = fr(rays[ri + 3 + kz]);
      const flip = +(dkz >= 0) ^ 1;
      const kx = ((kz + 1 + flip) % 3) | 0,
        ky = ((kz + 2 - flip) % 3) | 0;
      // Shear so the ray becomes the +kz axis.
      const Sx = fr(fr(rays[ri + 3 + kx]) / dkz);
      const Sy = fr(fr(rays[ri + 3 + ky]) / dkz);
      // The vertices relative to the origin, permuted, then sheared.
      const ox = fr(rays[ri + kx]),
        oy = fr(rays[ri + ky]),
        oz = fr(rays[ri + kz]);
      // The vertices, permuted, each coordinate read once.
      const ax = fr(tris[pj + kx]),
        ay = fr(tris[pj + ky]),
        az = fr(tris[pj + kz]);
      const bx = fr(tris[pj + 3 + kx]),
        by = fr(tris[pj + 3 + ky]),
        bz = fr(tris[pj + 3 + kz]);
      const cx = fr(tris[pj + 6 + kx]),
        cy = fr(tris[pj + 6 + ky]),
        cz = fr(tris[pj + 6 + kz]);
      const Akz = fr(az - oz),
        Bkz = fr(bz - oz),
        Ckz = fr(cz - oz);
      const Ax = fr(fr(ax - ox) - fr(Sx * Akz)),
        Ay = fr(fr(ay - oy) - fr(Sy * Akz));
      const Bx = fr(fr(bx - ox) - fr(Sx * Bkz)),
        By = fr(fr(by - oy) - fr(Sy * Bkz));
      const Cx = fr(fr(cx - ox) - fr(Sx * Ckz)),
        Cy = fr(fr(cy - oy) - fr(Sy * Ckz));
      // Edge functions: twice the signed areas of the sub-triangles seen along the ray.
      let U = fr(fr(Cx * By) - fr(Cy * Bx));
      let V = fr(fr(Ax * Cy) - fr(Ay * Cx));
      let W = fr(fr(Bx * Ay) - fr(By * Ax));
      if (U === 0 || V === 0 || W === 0) {
        // float32, as the paper's single-precision version does (its fallback
        // to double precision): an edge function that rounds to exactly 0 may
        // hide its sign, so all three are recomputed in double from the float32
        // sheared coordinates — each product of two float32s is exact in
        // double and the difference is rounded once, so the sign is the exact
        // one — and rounded back to float32. Otherwise U, V, W are float32
        // throughout.
        U = fr(Cx * By - Cy * Bx);
        V = fr(Ax * Cy - Ay * Cx);
        W = fr(Bx * Ay - By * Ax);
      }
      // Outside: the edge functions have mixed signs (a zero is on the edge, inside).
      // An outside ray does not stop here (the paper's early exit): on the
      // benchmark's scene 70% of the rays are outside, at random (β, γ drawn
      // from [−0.3, 1]), so the branch was mispredicted often; computing det and t for every ray, branch-free and
      // two rays per pass, is faster (measured: +9% without the exit, +21%
      // more unrolled).
      const outside = (+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0));
      const det = fr(fr(U + V) + W);
      // det = 0: the ray is parallel to the plane, or the triangle is degenerate
      // (0 / 0 is NaN: see the top of this file).
      const inv = det === 0 ? fr(0 / 0) : fr(1 / det);
      const Sz = fr(1 / dkz);
      const T = fr(fr(fr(U * fr(Sz * Akz)) + fr(V * fr(Sz * Bkz))) + fr(W * fr(Sz * Ckz)));
      const t = fr(T * inv);
      const culled = cull === true && det < 0;
      // (b − a) × (c − a) from the permuted coordinates: a cyclic permutation
      // of the axes permutes the cross product's components, each formed from
      // the same two products as validate.ts forms it, and the kx/ky swap
      // negates them as well (fl(xy − zw) = −fl(zw − xy)), so n is the zero
      // vector exactly when validate.ts's is.
      const e1x = fr(bx - ax),
        e1y = fr(by - ay),
        e1z = fr(bz - az);
      const e2x = fr(cx - ax),
        e2y = fr(cy - ay),
        e2z = fr(cz - az);
      const nx = fr(fr(e1y * e2z) - fr(e1z * e2y)),
        ny = fr(fr(e1z * e2x) - fr(e1x * e2z)),
        nz = fr(fr(e1x * e2y) - fr(e1y * e2x));
      const valid = +(nx !== 0) | +(ny !== 0) | +(nz !== 0);
      // Sz = 0 exactly when d_kz is ±∞ (1/x of a finite double is never 0):
      // the shear would then flatten an infinite d into a finite picture.
      const hit = (outside ^ 1) & +!culled & +(t >= lo) & +(t <= hi) & valid & +(Sz !== 0);
      out[m] = ((sel[1] = t + 0), sel[hit]);
      hits += hit;
    }
  }
  return hits;
};
