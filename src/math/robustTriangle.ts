// robust triangle: the watertight method (Woop, Benthin and Wald 2013) with a
// certified sign test on its edge functions, a compensated t, and the exact
// reference when either cannot be certified. Error bounds in pbrt's γ(n)
// vocabulary, u = 2⁻⁵³; every bound below is an upper bound on the distance to
// the exact value computed from the given doubles (the derivations are in the
// comments; tests/stability holds the method to them against `exact`).
//
// Tier 1 (double, every ray): watertight's translation, permutation and shear.
//   A sheared coordinate P̂x = fl(P̂kx − fl(Ŝx·P̂kz)) is within
//   u(|P̂x| + |P̂kx| + 3|P̂kz|)/(1 − u)² of the exactly sheared exact vertex
//   (|Ŝx| ≤ 1: kz is d's largest component; the 3 counts fl(Ŝx), the product
//   and P̂kz's own rounding). An edge function Û = fl(fl(ĈxB̂y) − fl(ĈyB̂x)) is
//   then within u(|Û| + n_B n_C) + n_C E_B + n_B E_C + 2E_B E_C of the exact one
//   (n_P = |P̂x| + |P̂y|, E_P the coordinate bound). Those exact edge functions
//   are the exact barycentric numerators times one positive factor, so a sign
//   that clears its bound is exact's sign. Two certified opposite signs: a
//   certain miss. Three certified equal signs: a certain hit of the plane
//   inside the triangle (and det's sign, for culling, is certain too).
// Tier 2 (hits): t. e1 = b − a and e2 = c − a are exact double-doubles
//   (TwoSum); n = e1 × e2 is computed to ~106 bits (Dekker/Veltkamp
//   TwoProduct) as n̂ + n_l, within 64u²(|p| + |q|) per component of the
//   exact normal. From t₀ = (n̂·(a − e))/(n̂·d) one Newton step on the plane's
//   residual f(t) = n·(e + t d − a), with e + t₀d − a formed error-free and
//   f summed with TwoProduct/TwoSum (Ogita–Rump–Oishi's Dot2): f is linear, so
//   the step lands on the root up to f's evaluation error over |n·d|. The
//   normal's own error moves the plane by at most |δn·(p − a)|/|n·d| with p
//   inside the triangle, so |p − a| ≤ max(|b − a|, |c − a|) per component. t is
//   kept when the total bound E satisfies E ≤ 3u(|t| − E): then t is within 4
//   ulps of exact's correctly rounded t. tMin and tMax must clear t by E.
// Tier 3: exact (exact.ts) for the rest: rays through an edge or a vertex
//   (a zero edge function is never certified), rays within the bounds of one,
//   rays nearly parallel to the plane, slivers, t at tMin or tMax, vertices
//   1e59 or more from e, |d| of 1e59 or more, and |n·d| ≤ 1e-100 (absolute
//   slack terms in every bound cover underflow).
//
// Stated bound: the verdict is exact's (closed triangle: the boundary hits),
// t is within 4 ulps of exact's correctly rounded t; in a trace β, γ, α are
// exact's, correctly rounded (within 2⁻⁵³, inside the 4·2⁻⁵³ target; the
// kernels return t only). Consistent across shared edges because exact is.

import { bit } from './bits';
import { triangleExactOne } from './exact';
import type { TriangleSteps } from './types';

const u = 2 ** -53;
/** 1/(1 − u)² and the rounding of the bound's own evaluation, with room. */
const K1 = u * (1 + 8 * u);
const K2 = 1 + 16 * u;
const U2 = u * u;

/** Tier 2's result: t, or NaN when it cannot certify (module scratch, no allocation). */
const T2 = new Float64Array(1);

/** Veltkamp's splitting constant 2^27 + 1: x = hi + lo with 26-bit halves whose products are exact. */
const SPLIT = 134217729;

/**
 * Tier 2: t where the ray meets the plane of a, b, c, certified within 4 ulps
 * of the exact t and clear of tMin and tMax; sets T2[0] to t, Infinity when t
 * is certainly outside [tMin, tMax], or NaN when uncertain. The error-free
 * transformations (TwoSum, TwoProduct; robust.ts cites them) are written out here with every factor split once
 * (measured: with helper calls this function ran at half the speed).
 */
function planeT(x: Float64Array, i: number, prim: Float64Array, j: number, tMin: number, tMax: number): void {
  T2[0] = NaN;
  // Read from the arrays here: a call passing 15 doubles would box each one (measured: half the cost of this tier).
  const ox = x[i],
    oy = x[i + 1],
    oz = x[i + 2],
    dx = x[i + 3],
    dy = x[i + 4],
    dz = x[i + 5];
  const ax = prim[j],
    ay = prim[j + 1],
    az = prim[j + 2],
    bx = prim[j + 3],
    by = prim[j + 4],
    bz = prim[j + 5],
    cx = prim[j + 6],
    cy = prim[j + 7],
    cz = prim[j + 8];
  let z: number, w: number;
  // Edges and q = a − e as exact double-doubles (TwoSum: hi + lo).
  const e1x = bx - ax;
  w = e1x - bx;
  const e1xl = bx - (e1x - w) + (-ax - w);
  const e1y = by - ay;
  w = e1y - by;
  const e1yl = by - (e1y - w) + (-ay - w);
  const e1z = bz - az;
  w = e1z - bz;
  const e1zl = bz - (e1z - w) + (-az - w);
  const e2x = cx - ax;
  w = e2x - cx;
  const e2xl = cx - (e2x - w) + (-ax - w);
  const e2y = cy - ay;
  w = e2y - cy;
  const e2yl = cy - (e2y - w) + (-ay - w);
  const e2z = cz - az;
  w = e2z - cz;
  const e2zl = cz - (e2z - w) + (-az - w);
  const qx = ax - ox;
  w = qx - ax;
  const qxl = ax - (qx - w) + (-ox - w);
  const qy = ay - oy;
  w = qy - ay;
  const qyl = ay - (qy - w) + (-oy - w);
  const qz = az - oz;
  w = qz - az;
  const qzl = az - (qz - w) + (-oz - w);
  // Magnitudes (checked by the caller): the vertices within 1e59 of e and |d|
  // under 1e59, so products of up to four stay finite; an underflow errs by at
  // most 2⁻¹⁰⁷⁴ per operation, which the 1e-300 slacks below cover (every later
  // product carries them through the bounds explicitly), and |n·d| > 1e-100
  // keeps the division tame.
  // Veltkamp splits of the edge components (hi: 26 bits, lo: the rest).
  z = SPLIT * e1x;
  const e1xh = z - (z - e1x),
    e1xs = e1x - e1xh;
  z = SPLIT * e1y;
  const e1yh = z - (z - e1y),
    e1ys = e1y - e1yh;
  z = SPLIT * e1z;
  const e1zh = z - (z - e1z),
    e1zs = e1z - e1zh;
  z = SPLIT * e2x;
  const e2xh = z - (z - e2x),
    e2xs = e2x - e2xh;
  z = SPLIT * e2y;
  const e2yh = z - (z - e2y),
    e2ys = e2y - e2yh;
  z = SPLIT * e2z;
  const e2zh = z - (z - e2z),
    e2zs = e2z - e2zh;
  // n = e1 × e2 to ~106 bits: n̂ (rounded once) + nl, each component within
  // 64u²(|p| + |q|) of the exact normal (p, q its two products).
  let p = e1y * e2z,
    q = e1z * e2y;
  let pl = e1ys * e2zs - (p - e1yh * e2zh - e1ys * e2zh - e1yh * e2zs);
  let ql = e1zs * e2ys - (q - e1zh * e2yh - e1zs * e2yh - e1zh * e2ys);
  let sh = p - q;
  w = sh - p;
  let sl = p - (sh - w) + (-q - w);
  let c = sl + (pl - ql) + (e1yl * e2z + e1y * e2zl - e1zl * e2y - e1z * e2yl);
  const nx = sh + c;
  w = nx - sh;
  const nxl = sh - (nx - w) + (c - w);
  const dnx = 64 * U2 * (Math.abs(p) + Math.abs(q)) + 1e-300;
  p = e1z * e2x;
  q = e1x * e2z;
  pl = e1zs * e2xs - (p - e1zh * e2xh - e1zs * e2xh - e1zh * e2xs);
  ql = e1xs * e2zs - (q - e1xh * e2zh - e1xs * e2zh - e1xh * e2zs);
  sh = p - q;
  w = sh - p;
  sl = p - (sh - w) + (-q - w);
  c = sl + (pl - ql) + (e1zl * e2x + e1z * e2xl - e1xl * e2z - e1x * e2zl);
  const ny = sh + c;
  w = ny - sh;
  const nyl = sh - (ny - w) + (c - w);
  const dny = 64 * U2 * (Math.abs(p) + Math.abs(q)) + 1e-300;
  p = e1x * e2y;
  q = e1y * e2x;
  pl = e1xs * e2ys - (p - e1xh * e2yh - e1xs * e2yh - e1xh * e2ys);
  ql = e1ys * e2xs - (q - e1yh * e2xh - e1ys * e2xh - e1yh * e2xs);
  sh = p - q;
  w = sh - p;
  sl = p - (sh - w) + (-q - w);
  c = sl + (pl - ql) + (e1xl * e2y + e1x * e2yl - e1yl * e2x - e1y * e2xl);
  const nz = sh + c;
  w = nz - sh;
  const nzl = sh - (nz - w) + (c - w);
  const dnz = 64 * U2 * (Math.abs(p) + Math.abs(q)) + 1e-300;
  // n·d in double: within 4u·Σ|n̂ᵢdᵢ| of (n̂ + nl)·d (|nl| ≤ u|n̂| per component).
  const den = nx * dx + ny * dy + nz * dz;
  const errDen = 4.001 * u * (Math.abs(nx * dx) + Math.abs(ny * dy) + Math.abs(nz * dz)) + 1e-300;
  const aden = Math.abs(den);
  if (!(aden > 4 * errDen) || !(aden > 1e-100)) return;
  // One reciprocal serves t₀, the step and the bounds below.
  const inv = 1 / den;
  const t0 = (nx * qx + ny * qy + nz * qz) * inv;
  if (!(Math.abs(t0) < 1e100)) return;
  // ρ = e + t₀d − a = t₀d − q, error-free but for one rounding of its lo part: ρ̂ + ρl.
  z = SPLIT * t0;
  const th = z - (z - t0),
    ts = t0 - th;
  z = SPLIT * dx;
  let hh = z - (z - dx),
    ll = dx - hh;
  p = t0 * dx;
  pl = ts * ll - (p - th * hh - ts * hh - th * ll);
  const rx = p - qx;
  w = rx - p;
  const rxl = p - (rx - w) + (-qx - w) + pl - qxl;
  const erx = 2.01 * U2 * (Math.abs(rx) + Math.abs(p) + Math.abs(qx)) + 1e-300;
  z = SPLIT * dy;
  hh = z - (z - dy);
  ll = dy - hh;
  p = t0 * dy;
  pl = ts * ll - (p - th * hh - ts * hh - th * ll);
  const ry = p - qy;
  w = ry - p;
  const ryl = p - (ry - w) + (-qy - w) + pl - qyl;
  const ery = 2.01 * U2 * (Math.abs(ry) + Math.abs(p) + Math.abs(qy)) + 1e-300;
  z = SPLIT * dz;
  hh = z - (z - dz);
  ll = dz - hh;
  p = t0 * dz;
  pl = ts * ll - (p - th * hh - ts * hh - th * ll);
  const rz = p - qz;
  w = rz - p;
  const rzl = p - (rz - w) + (-qz - w) + pl - qzl;
  const erz = 2.01 * U2 * (Math.abs(rz) + Math.abs(p) + Math.abs(qz)) + 1e-300;
  // f = (n̂ + nl)·(ρ̂ + ρl) (Ogita–Rump–Oishi's Dot2: the products n̂ᵢρ̂ᵢ and their
  // sum error-free, the lo terms in double).
  z = SPLIT * nx;
  hh = z - (z - nx);
  ll = nx - hh;
  z = SPLIT * rx;
  let h2 = z - (z - rx),
    l2 = rx - h2;
  const f1 = nx * rx;
  const f1l = ll * l2 - (f1 - hh * h2 - ll * h2 - hh * l2);
  z = SPLIT * ny;
  hh = z - (z - ny);
  ll = ny - hh;
  z = SPLIT * ry;
  h2 = z - (z - ry);
  l2 = ry - h2;
  const f2 = ny * ry;
  const f2l = ll * l2 - (f2 - hh * h2 - ll * h2 - hh * l2);
  z = SPLIT * nz;
  hh = z - (z - nz);
  ll = nz - hh;
  z = SPLIT * rz;
  h2 = z - (z - rz);
  l2 = rz - h2;
  const f3 = nz * rz;
  const f3l = ll * l2 - (f3 - hh * h2 - ll * h2 - hh * l2);
  const s1 = f1 + f2;
  w = s1 - f1;
  const s1l = f1 - (s1 - w) + (f2 - w);
  const s2 = s1 + f3;
  w = s2 - s1;
  const s2l = s1 - (s2 - w) + (f3 - w);
  const f = s2 + (s2l + s1l + f1l + f2l + f3l + (nx * rxl + ny * ryl + nz * rzl) + (nxl * rx + nyl * ry + nzl * rz));
  const anr = Math.abs(f1) + Math.abs(f2) + Math.abs(f3);
  const anrl = Math.abs(nx * rxl) + Math.abs(ny * ryl) + Math.abs(nz * rzl);
  const errF =
    u * Math.abs(f) +
    100 * U2 * anr +
    16 * u * anrl +
    1.02 * (Math.abs(nx) * erx + Math.abs(ny) * ery + Math.abs(nz) * erz) +
    1e-300;
  const delta = -f * inv; // two roundings: 2u|δ| below
  const t = t0 + delta;
  // 1/(|n·d| − errDen) ≤ |1/den|(1 + u)/(1 − ε) ≤ |1/den|(1 + 2ε + 2u), ε = errDen/|den| < ¼.
  const ainv = Math.abs(inv) * (1 + 2 * errDen * Math.abs(inv) * (1 + 2 * u) + 2 * u);
  // |δ̂ − δ| (f's error and den's, over |n·d|), and the plane's own shift from δn.
  const errDelta = (2 * u * Math.abs(delta) + (errF + Math.abs(delta) * errDen) * ainv) * K2;
  const wx = Math.max(Math.abs(e1x), Math.abs(e2x)),
    wy = Math.max(Math.abs(e1y), Math.abs(e2y)),
    wz = Math.max(Math.abs(e1z), Math.abs(e2z));
  const errPlane = (dnx * wx + dny * wy + dnz * wz) * (1 + 4 * u) * ainv;
  const at = Math.abs(t);
  const E = (u * at + errDelta + errPlane) * K2 + 1e-290;
  if (!(E <= 3 * u * (at - E))) return;
  if (t - E >= tMin && t + E <= tMax) T2[0] = t + 0;
  else if (t + E < tMin || t - E > tMax) T2[0] = Infinity;
}

/** Ray k against triangle k for k < n, robust: t in [tMin, tMax] or +Infinity (see the top of this file). */
export function triangleRobust(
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
    const ox = rays[ri],
      oy = rays[ri + 1],
      oz = rays[ri + 2];
    const dx = rays[ri + 3],
      dy = rays[ri + 4],
      dz = rays[ri + 5];
    const ax = tris[pj],
      ay = tris[pj + 1],
      az = tris[pj + 2];
    const bx = tris[pj + 3],
      by = tris[pj + 4],
      bz = tris[pj + 5];
    const cx = tris[pj + 6],
      cy = tris[pj + 7],
      cz = tris[pj + 8];
    // Tier 1: watertight's edge functions (as in triangle.ts).
    const Ax0 = ax - ox,
      Ay0 = ay - oy,
      Az0 = az - oz;
    const Bx0 = bx - ox,
      By0 = by - oy,
      Bz0 = bz - oz;
    const Cx0 = cx - ox,
      Cy0 = cy - oy,
      Cz0 = cz - oz;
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
    const Sx = dkx / dkz;
    const Sy = dky / dkz;
    const Ax = Akx - Sx * Akz,
      Ay = Aky - Sy * Akz;
    const Bx = Bkx - Sx * Bkz,
      By = Bky - Sy * Bkz;
    const Cx = Ckx - Sx * Ckz,
      Cy = Cky - Sy * Ckz;
    const U = Cx * By - Cy * Bx;
    const V = Ax * Cy - Ay * Cx;
    const W = Bx * Ay - By * Ax;
    // One bound for all three edge functions, from the vertices' sums
    // (n_S ≥ every n_P, E_S ≥ every E_P): |Û − U| ≤ u|Û| + err0. The 1e-307 and
    // 1e-300 cover underflow (each rounding then errs by at most 2⁻¹⁰⁷⁵).
    const nS = Math.abs(Ax) + Math.abs(Ay) + Math.abs(Bx) + Math.abs(By) + Math.abs(Cx) + Math.abs(Cy);
    // Σ|vertex − e| over the nine translated coordinates, kz counted once more in ES.
    const zS = Math.abs(Akz) + Math.abs(Bkz) + Math.abs(Ckz);
    const M0 = Math.abs(Akx) + Math.abs(Aky) + Math.abs(Bkx) + Math.abs(Bky) + Math.abs(Ckx) + Math.abs(Cky) + zS;
    const ES = K1 * (nS + M0 + 2 * zS) + 1e-307;
    const err0 = K2 * (u * nS * nS + 2 * nS * ES + 2 * ES * ES) + 1e-300;
    // Certain signs: |Û|(1 − u) > err0, i.e. |U| itself clears the bound (NaN or ∞: never certain).
    const lim = err0 * (1 + 2 * u);
    const pos = bit(U > lim) | (bit(V > lim) << 1) | (bit(W > lim) << 2);
    const neg = bit(U < -lim) | (bit(V < -lim) << 1) | (bit(W < -lim) << 2);
    let tk = Infinity;
    let tier2 = NaN;
    let certain = false;
    if (pos !== 0 && neg !== 0) {
      certain = true; // two edges disagree: the ray passes outside
    } else if (pos === 7 || neg === 7) {
      if (cull && neg === 7)
        certain = true; // back face, culled
      else {
        // Tier 2 wants the vertices within 1e59 of e and |d| under 1e59 (sums; NaN fails):
        // products of up to four such stay finite. (The translation itself is exact in tier 2.)
        if (M0 < 1e59 && adx + ady + adz < 1e59) planeT(rays, ri, tris, pj, tMin, tMax);
        else T2[0] = NaN;
        tier2 = T2[0];
        if (tier2 === tier2) {
          certain = true;
          tk = tier2;
        }
      }
    }
    if (!certain) {
      tk = triangleExactOne(rays, ri, tris, pj, tMin, tMax, cull, s);
      if (s !== undefined) s.decidedBy = 'exact';
    } else if (s !== undefined) {
      // The page's numbers: exact's β, γ, α, det (correctly rounded); t is this method's.
      triangleExactOne(rays, ri, tris, pj, tMin, tMax, cull, s);
      if (tier2 === tier2 && tier2 !== Infinity) s.tPlane = tier2;
      s.decidedBy = tier2 === tier2 ? 'double-double' : 'double';
    }
    out[m] = tk;
    if (tk !== Infinity) hits++;
  }
  return hits;
}
