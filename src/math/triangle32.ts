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
    const outside = (+(U < 0) | +(V < 0) | +(W < 0)) & (+(U > 0) | +(V > 0) | +(W > 0));
    // Without steps to fill, an outside ray stops here, before the division
    // (as in the paper); with steps the page needs det, t, α, β, γ anyway.
    // (A branch, unlike cramer's branch-free verdict: skipping a division and
    // the rest for most rays wins; measured.)
    if (outside === 1 && s === undefined) {
      out[m] = Infinity;
      continue;
    }
    const det = fr(fr(U + V) + W);
    // det = 0: the ray is parallel to the plane, or the triangle is degenerate
    // (0 / 0 is NaN: see the top of this file).
    const inv = det === 0 ? fr(0 / 0) : fr(1 / det);
    const Sz = fr(1 / dkz);
    const T = fr(fr(fr(U * fr(Sz * Akz)) + fr(V * fr(Sz * Bkz))) + fr(W * fr(Sz * Ckz)));
    const t = fr(T * inv);
    const culled = cull === true && det < 0;
    // (b − a) × (c − a) as validate.ts forms it, from the unpermuted input.
    const e1x = fr(fr(tris[pj + 3]) - fr(tris[pj])),
      e1y = fr(fr(tris[pj + 4]) - fr(tris[pj + 1])),
      e1z = fr(fr(tris[pj + 5]) - fr(tris[pj + 2]));
    const e2x = fr(fr(tris[pj + 6]) - fr(tris[pj])),
      e2y = fr(fr(tris[pj + 7]) - fr(tris[pj + 1])),
      e2z = fr(fr(tris[pj + 8]) - fr(tris[pj + 2]));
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
  return hits;
};
