// precision 'float32': what a GPU shader computes. Inputs are rounded to
// float32 and every operation is rounded with Math.fround, so each result is
// the IEEE float32 result: a float32 +, −, ×, ÷ or √ evaluated in double and
// rounded once more is correctly rounded (double has 53 ≥ 2·24 + 2 bits;
// Figueroa, "When is double rounding innocuous?", SIGNUM 1995). Same shapes
// as the float64 methods (sphere.ts, triangle.ts): packed arrays in, nearest t
// or +Infinity out, steps filled only when given. JavaScript has no float32
// FMA either, and GPUs often fuse a·b + c; these do not, so a shader can be a
// rounding or two better than this and no worse.

import { bit } from './bits';
import { clearCramer, fillCommon } from './triangle';
import type { SphereSteps, TriangleSteps } from './types';
import { F32_RANGE, NOT_FINITE, OK, BAD_RADIUS, ZERO_DIRECTION, DEGENERATE } from './validate';

const r = Math.fround;
const F32_MAX = 3.4028234663852886e38;

/** Validity after rounding to float32: finite, d ≠ 0 with d·d in float32 range, R > 0. */
export function sphereInputCode32(x: Float64Array, i: number, p: Float64Array, j: number): number {
  let z = 0;
  for (let k = 0; k < 6; k++) z += r(x[i + k]) * 0;
  for (let k = 0; k < 4; k++) z += r(p[j + k]) * 0;
  if (z !== 0) return checkRange(x, i, p, j, 4);
  const dx = r(x[i + 3]),
    dy = r(x[i + 4]),
    dz = r(x[i + 5]);
  if (dx === 0 && dy === 0 && dz === 0) return ZERO_DIRECTION;
  if (!(r(p[j + 3]) > 0)) return BAD_RADIUS;
  const A = r(r(r(dx * dx) + r(dy * dy)) + r(dz * dz));
  if (A === 0 || A > F32_MAX) return F32_RANGE;
  return OK;
}

/** NaN or ±∞ as given is NOT_FINITE; a finite double beyond float32 is F32_RANGE. */
function checkRange(x: Float64Array, i: number, p: Float64Array, j: number, np: number): number {
  for (let k = 0; k < 6; k++) if (!Number.isFinite(x[i + k])) return NOT_FINITE;
  for (let k = 0; k < np; k++) if (!Number.isFinite(p[j + k])) return NOT_FINITE;
  return F32_RANGE;
}

/** Validity after rounding to float32, with the triangle degenerate when its float32 cross product is 0. */
export function triangleInputCode32(x: Float64Array, i: number, p: Float64Array, j: number): number {
  let z = 0;
  for (let k = 0; k < 6; k++) z += r(x[i + k]) * 0;
  for (let k = 0; k < 9; k++) z += r(p[j + k]) * 0;
  if (z !== 0) return checkRange(x, i, p, j, 9);
  if (r(x[i + 3]) === 0 && r(x[i + 4]) === 0 && r(x[i + 5]) === 0) return ZERO_DIRECTION;
  const ax = r(p[j]),
    ay = r(p[j + 1]),
    az = r(p[j + 2]);
  const e1x = r(r(p[j + 3]) - ax),
    e1y = r(r(p[j + 4]) - ay),
    e1z = r(r(p[j + 5]) - az);
  const e2x = r(r(p[j + 6]) - ax),
    e2y = r(r(p[j + 7]) - ay),
    e2z = r(r(p[j + 8]) - az);
  const nx = r(r(e1y * e2z) - r(e1z * e2y)),
    ny = r(r(e1z * e2x) - r(e1x * e2z)),
    nz = r(r(e1x * e2y) - r(e1y * e2x));
  if (nx === 0 && ny === 0 && nz === 0) return DEGENERATE;
  return OK;
}

/** textbook in float32: A, B, C, B² − 4AC and (−B ∓ √disc)·(1/(2A)), every step rounded to float32. */
export function sphereTextbook32(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  s?: SphereSteps,
): number {
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
    const dx = r(rays[i + 3]),
      dy = r(rays[i + 4]),
      dz = r(rays[i + 5]);
    const R = r(spheres[j + 3]);
    const fx = r(r(rays[i]) - r(spheres[j]));
    const fy = r(r(rays[i + 1]) - r(spheres[j + 1]));
    const fz = r(r(rays[i + 2]) - r(spheres[j + 2]));
    const A = r(r(r(dx * dx) + r(dy * dy)) + r(dz * dz));
    const B = r(2 * r(r(r(dx * fx) + r(dy * fy)) + r(dz * fz)));
    const C = r(r(r(r(fx * fx) + r(fy * fy)) + r(fz * fz)) - r(R * R));
    const disc = r(r(B * B) - r(r(4 * A) * C));
    let t = Infinity;
    let t0 = NaN,
      t1 = NaN;
    if (disc >= 0) {
      const sq = r(Math.sqrt(disc));
      const inv2A = r(0.5 / A);
      t0 = r(r(-B - sq) * inv2A);
      t1 = r(r(-B + sq) * inv2A);
      if (t0 >= tMin && t0 <= tMax) t = t0;
      else if (t1 >= tMin && t1 <= tMax) t = t1;
    }
    if (s !== undefined) {
      s.A = A;
      s.B = B;
      s.C = C;
      s.discriminant = disc;
      s.perpDistance = NaN;
      s.t0 = t0;
      s.t1 = t1;
    }
    if (t !== Infinity && sphereInputCode32(rays, i, spheres, j) === OK) hits++;
    else t = Infinity;
    out[k] = t;
  }
  return hits;
}

/** stable in float32: the perpendicular-distance discriminant and q = −(h + sign(h)√disc), in float32. */
export function sphereStable32(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  s?: SphereSteps,
): number {
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
    const dx = r(rays[i + 3]),
      dy = r(rays[i + 4]),
      dz = r(rays[i + 5]);
    const R = r(spheres[j + 3]);
    const fx = r(r(rays[i]) - r(spheres[j]));
    const fy = r(r(rays[i + 1]) - r(spheres[j + 1]));
    const fz = r(r(rays[i + 2]) - r(spheres[j + 2]));
    const A = r(r(r(dx * dx) + r(dy * dy)) + r(dz * dz));
    const h = r(r(r(dx * fx) + r(dy * fy)) + r(dz * fz));
    const C = r(r(r(r(fx * fx) + r(fy * fy)) + r(fz * fz)) - r(R * R));
    const kk = r(h / A);
    const lx = r(fx - r(kk * dx)),
      ly = r(fy - r(kk * dy)),
      lz = r(fz - r(kk * dz));
    const l = r(Math.sqrt(r(r(r(lx * lx) + r(ly * ly)) + r(lz * lz))));
    const discQ = r(r(A * r(R - l)) * r(R + l));
    let t = Infinity;
    let t0 = NaN,
      t1 = NaN;
    if (discQ >= 0) {
      const sq = r(Math.sqrt(discQ));
      const q = h >= 0 ? -r(h + sq) : r(sq - h);
      if (q === 0) t0 = t1 = 0;
      else {
        const ta = r(C / q) + 0;
        const tb = r(q / A);
        t0 = ta < tb ? ta : tb;
        t1 = ta < tb ? tb : ta;
      }
      if (t0 >= tMin && t0 <= tMax) t = t0;
      else if (t1 >= tMin && t1 <= tMax) t = t1;
    }
    if (s !== undefined) {
      s.A = A;
      s.B = r(2 * h);
      s.C = C;
      s.discriminant = r(4 * discQ);
      s.perpDistance = l;
      s.t0 = t0;
      s.t1 = t1;
    }
    if (t !== Infinity && sphereInputCode32(rays, i, spheres, j) === OK) hits++;
    else t = Infinity;
    out[k] = t;
  }
  return hits;
}

/** Shirley's Cramer's rule in float32 (entries a..l and M rounded as a shader would). */
export function triangleCramer32(
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const xa = r(tris[pj]),
      ya = r(tris[pj + 1]),
      za = r(tris[pj + 2]);
    const a = r(xa - r(tris[pj + 3])),
      b = r(ya - r(tris[pj + 4])),
      c = r(za - r(tris[pj + 5]));
    const d = r(xa - r(tris[pj + 6])),
      e = r(ya - r(tris[pj + 7])),
      f = r(za - r(tris[pj + 8]));
    const g = r(rays[ri + 3]),
      h = r(rays[ri + 4]),
      i = r(rays[ri + 5]);
    const j = r(xa - r(rays[ri])),
      k = r(ya - r(rays[ri + 1])),
      l = r(za - r(rays[ri + 2]));
    const eihf = r(r(e * i) - r(h * f));
    const gfdi = r(r(g * f) - r(d * i));
    const dheg = r(r(d * h) - r(e * g));
    const M = r(r(r(a * eihf) + r(b * gfdi)) + r(c * dheg));
    const akjb = r(r(a * k) - r(j * b));
    const jcal = r(r(j * c) - r(a * l));
    const blkc = r(r(b * l) - r(k * c));
    const invM = M === 0 ? NaN : r(1 / M);
    const beta = r(r(r(r(j * eihf) + r(k * gfdi)) + r(l * dheg)) * invM);
    const gamma = r(r(r(r(i * akjb) + r(h * jcal)) + r(g * blkc)) * invM);
    const t = r(-r(r(r(f * akjb) + r(e * jcal)) + r(d * blkc)) * invM);
    const culled = cull && M > 0;
    if (s !== undefined) {
      fillCommon(s, beta, gamma, r(r(1 - beta) - gamma), t, M, M < 0, culled);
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
    const inside =
      bit(!culled) & bit(beta >= 0) & bit(gamma >= 0) & bit(r(beta + gamma) <= 1) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0;
      hits++;
    }
    out[m] = tk;
  }
  return hits;
}

/** Möller–Trumbore in float32. */
export function triangleMollerTrumbore32(
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const ax = r(tris[pj]),
      ay = r(tris[pj + 1]),
      az = r(tris[pj + 2]);
    const e1x = r(r(tris[pj + 3]) - ax),
      e1y = r(r(tris[pj + 4]) - ay),
      e1z = r(r(tris[pj + 5]) - az);
    const e2x = r(r(tris[pj + 6]) - ax),
      e2y = r(r(tris[pj + 7]) - ay),
      e2z = r(r(tris[pj + 8]) - az);
    const dx = r(rays[ri + 3]),
      dy = r(rays[ri + 4]),
      dz = r(rays[ri + 5]);
    const px = r(r(dy * e2z) - r(dz * e2y)),
      py = r(r(dz * e2x) - r(dx * e2z)),
      pz = r(r(dx * e2y) - r(dy * e2x));
    const det = r(r(r(e1x * px) + r(e1y * py)) + r(e1z * pz));
    const sx = r(r(rays[ri]) - ax),
      sy = r(r(rays[ri + 1]) - ay),
      sz = r(r(rays[ri + 2]) - az);
    const qx = r(r(sy * e1z) - r(sz * e1y)),
      qy = r(r(sz * e1x) - r(sx * e1z)),
      qz = r(r(sx * e1y) - r(sy * e1x));
    const inv = det === 0 ? NaN : r(1 / det);
    const beta = r(r(r(r(sx * px) + r(sy * py)) + r(sz * pz)) * inv);
    const gamma = r(r(r(r(dx * qx) + r(dy * qy)) + r(dz * qz)) * inv);
    const t = r(r(r(r(e2x * qx) + r(e2y * qy)) + r(e2z * qz)) * inv);
    const culled = cull && det < 0;
    if (s !== undefined) {
      fillCommon(s, beta, gamma, r(r(1 - beta) - gamma), t, det, det > 0, culled);
      clearCramer(s);
    }
    const inside =
      bit(!culled) & bit(beta >= 0) & bit(gamma >= 0) & bit(r(beta + gamma) <= 1) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0;
      hits++;
    }
    out[m] = tk;
  }
  return hits;
}

/**
 * Watertight in float32: translation, permutation and shear in float32 (as
 * the paper's float version), but the edge functions U = Cx·By − Cy·Bx etc.
 * formed in double from the float32 sheared coordinates: each product of two
 * float32s is exact in double, and a difference rounded once keeps the exact
 * sign — so U, V, W have exactly the signs of the float32 edge functions'
 * exact values, the paper's double-precision fallback for zero edge
 * functions is never needed, and shared edges stay crack-free. det, t, α, β,
 * γ are then rounded to float32.
 */
export function triangleWatertight32(
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  let hits = 0;
  for (let m = 0, ri = 0, pj = 0; m < n; m++, ri += 6, pj += 9) {
    const ox = r(rays[ri]),
      oy = r(rays[ri + 1]),
      oz = r(rays[ri + 2]);
    const dx = r(rays[ri + 3]),
      dy = r(rays[ri + 4]),
      dz = r(rays[ri + 5]);
    const Ax0 = r(r(tris[pj]) - ox),
      Ay0 = r(r(tris[pj + 1]) - oy),
      Az0 = r(r(tris[pj + 2]) - oz);
    const Bx0 = r(r(tris[pj + 3]) - ox),
      By0 = r(r(tris[pj + 4]) - oy),
      Bz0 = r(r(tris[pj + 5]) - oz);
    const Cx0 = r(r(tris[pj + 6]) - ox),
      Cy0 = r(r(tris[pj + 7]) - oy),
      Cz0 = r(r(tris[pj + 8]) - oz);
    const adx = Math.abs(dx),
      ady = Math.abs(dy),
      adz = Math.abs(dz);
    let dkx: number, dky: number, dkz: number;
    let Akx: number, Aky: number, Akz: number, Bkx: number, Bky: number, Bkz: number;
    let Ckx: number, Cky: number, Ckz: number;
    // prettier-ignore
    if (adx >= ady && adx >= adz) {
      dkz = dx; Akz = Ax0; Bkz = Bx0; Ckz = Cx0;
      if (dx >= 0) { dkx = dy; dky = dz; Akx = Ay0; Aky = Az0; Bkx = By0; Bky = Bz0; Ckx = Cy0; Cky = Cz0; }
      else { dkx = dz; dky = dy; Akx = Az0; Aky = Ay0; Bkx = Bz0; Bky = By0; Ckx = Cz0; Cky = Cy0; }
    } else if (ady >= adz) {
      dkz = dy; Akz = Ay0; Bkz = By0; Ckz = Cy0;
      if (dy >= 0) { dkx = dz; dky = dx; Akx = Az0; Aky = Ax0; Bkx = Bz0; Bky = Bx0; Ckx = Cz0; Cky = Cx0; }
      else { dkx = dx; dky = dz; Akx = Ax0; Aky = Az0; Bkx = Bx0; Bky = Bz0; Ckx = Cx0; Cky = Cz0; }
    } else {
      dkz = dz; Akz = Az0; Bkz = Bz0; Ckz = Cz0;
      if (dz >= 0) { dkx = dx; dky = dy; Akx = Ax0; Aky = Ay0; Bkx = Bx0; Bky = By0; Ckx = Cx0; Cky = Cy0; }
      else { dkx = dy; dky = dx; Akx = Ay0; Aky = Ax0; Bkx = By0; Bky = Bx0; Ckx = Cy0; Cky = Cx0; }
    }
    const Sx = r(dkx / dkz),
      Sy = r(dky / dkz),
      Sz = r(1 / dkz);
    const Ax = r(Akx - r(Sx * Akz)),
      Ay = r(Aky - r(Sy * Akz));
    const Bx = r(Bkx - r(Sx * Bkz)),
      By = r(Bky - r(Sy * Bkz));
    const Cx = r(Ckx - r(Sx * Ckz)),
      Cy = r(Cky - r(Sy * Ckz));
    // Exact products of float32s, one double rounding: exact signs.
    const U = Cx * By - Cy * Bx;
    const V = Ax * Cy - Ay * Cx;
    const W = Bx * Ay - By * Ax;
    const outside = (bit(U < 0) | bit(V < 0) | bit(W < 0)) & (bit(U > 0) | bit(V > 0) | bit(W > 0));
    const U32 = r(U),
      V32 = r(V),
      W32 = r(W);
    const det = r(r(U32 + V32) + W32);
    const inv = det === 0 ? NaN : r(1 / det);
    const T = r(r(r(U32 * r(Sz * Akz)) + r(V32 * r(Sz * Bkz))) + r(W32 * r(Sz * Ckz)));
    const t = r(T * inv);
    const culled = cull && det < 0;
    if (s !== undefined) {
      fillCommon(s, r(V32 * inv), r(W32 * inv), r(U32 * inv), t, det, det > 0, culled);
      clearCramer(s);
    }
    const inside = (outside ^ 1) & bit(!culled) & bit(t >= tMin) & bit(t <= tMax);
    let tk = Infinity;
    if (inside === 1 && triangleInputCode32(rays, ri, tris, pj) === OK) {
      tk = t + 0;
      hits++;
    }
    out[m] = tk;
  }
  return hits;
}
