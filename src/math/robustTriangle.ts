// robust triangle: the watertight method (Woop, Benthin and Wald 2013) with a
// certified sign test on its edge functions, t certified within maxUlps ulps
// of exact's correctly rounded t (default 4), and the exact reference when
// either cannot be certified. Error bounds in pbrt's γ(n) vocabulary (u =
// 2⁻⁵³, γ(n) = n·u/(1 − n·u)); every bound below is an upper bound on the
// distance to the exact value computed from the given doubles.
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
//   For such a hit, t in double (planeT1): the plane through a with the normal
//   n̂ = ê1 × ê2 in double, t₀ = n̂·(a − e)/(n̂·d), its leading 26 bits t_h, and
//   one Newton step on the residual n̂·(e + t_h d − a): with a − e exact
//   (TwoSum) and d split in halves, t_h·d is two exact products, so the
//   residual carries only roundings of the small vector e + t_h d − a; the
//   residual is linear, so the step lands on the computed plane's root up to
//   that evaluation error over |n̂·d|; the normal's own error moves the plane
//   by at most |δn·(p* − a)|/|n·d|, |p* − a| bounded from the residual vector
//   itself. The step's rounding is known exactly (TwoSum). From maxUlps 32 on,
//   a − e and t₀·d are left uncompensated, their roundings counted. Measured
//   on the benchmark's scene: tier 1 keeps 24% of the hits at 1 ulp, 74% at 4,
//   94% at 16, 97% at 64.
// The kernel runs in blocks: tier 1's signs over a block first (certain
//   misses end there), then the survivors one by one.
// Tier 2 (hits whose tier-1 bound is too wide): t. e1 = b − a and e2 = c − a
//   are exact double-doubles (TwoSum); n = e1 × e2 is computed to ~106 bits
//   (Dekker/Veltkamp TwoProduct) as n̂ + n_l. From t₀ one Newton step on the
//   plane's residual with e + t₀d − a formed error-free and the residual
//   summed with TwoProduct/TwoSum (Ogita–Rump–Oishi's Dot2).
// Tier 3: exact (exact.ts) for the rest: rays through an edge or a vertex
//   (a zero edge function is never certified), rays within the bounds of one,
//   rays nearly parallel to the plane, slivers, t at tMin or tMax, vertices
//   1e59 or more from e, |d| of 1e59 or more, and |n·d| ≤ 1e-100.
//
// Either tier's t is kept when its bound E satisfies E ≤ m·u·(|t| − E) for m
// = maxUlps (robust.ts, acceptFactor: then exact's correctly rounded t is
// within m ulps), and tMin and tMax clear t by E.
//
// Stated bound (tests/math/robust-certificates.test.ts, fuzz-triangles): the
// verdict is exact's (closed triangle: the boundary hits); a hit's t is
// within tBound of the exact t, tBound ≤ maxUlps ulps of t; in a trace β, γ,
// α are exact's, correctly rounded (the kernels return t only). Consistent
// across shared edges because exact is.

import { bit } from './bits';
import { triangleExactOne } from './exact';
import { acceptFactor, checkMaxUlps, DEFAULT_MAX_ULPS, roundedBound } from './robust';
import type { TriangleSteps } from './types';

const u = 2 ** -53;
/** pbrt's γ(n): a chain of n roundings multiplies a value by at most 1 + γ(n). */
const gamma = (n: number) => (n * u) / (1 - n * u);
/** A sheared coordinate's bound u(…)/(1 − u)², with the bound's own roundings: u(1 + γ(8)). */
const SHEAR_ERR = u * (1 + gamma(8));
/**
 * A bound of non-negative terms evaluated in at most 15 roundings comes out at
 * least (1 − γ(15)) times its exact value; BOUND_UP ≥ 1/(1 − γ(15)), itself
 * one more rounding, keeps it an upper bound.
 */
const BOUND_UP = 1 + gamma(17);
/**
 * Absolute slack for underflow: a rounding in the subnormal range errs by at
 * most 2⁻¹⁰⁷⁵ instead of u relative; 64·2⁻¹⁰⁷⁴ covers the roundings of one
 * bound (each term's underflow slack is carried through the products it
 * enters: |n̂|·UNDERFLOW below).
 */
const UNDERFLOW = 64 * 2 ** -1074;
/**
 * Tier 1's edge functions in the subnormal range: a sheared coordinate errs
 * by at most 2⁻¹⁰⁷⁴ more (EDGE_UNDERFLOW_P, 2⁻¹⁰²⁰ with room for the three
 * roundings); an edge function by that times the coordinates' sum and the
 * two roundings' 2⁻¹⁰⁷⁴ each (EDGE_UNDERFLOW, 2⁻⁹⁹⁰ with room).
 */
const EDGE_UNDERFLOW_P = 2 ** -1020,
  EDGE_UNDERFLOW = 2 ** -990;
/** Tier 2's and tier 1's magnitude limits: vertices within 1e59 of e and |d| < 1e59 (products of four stay finite). */
const TRI_HUGE = 1e59;
/** |n·d| must exceed this, and |t₀| stay below TAME_T, for the relative bounds (the division stays tame). */
const DEN_MIN = 1e-100,
  TAME_T = 1e100;

/** δ = fl(−f̂·fl(1/den)): two roundings, γ(2)|δ|. */
const STEP_ROUND = gamma(2);
/** One rounding up (a product of a bound with an exact quantity; |p − a| ≤ (1 + u)·max(|ê1ᵢ|, |ê2ᵢ|)). */
const ONE_UP = 1 + gamma(1);
/** Tier 2: ρ's error through (n̂ + n_l): |n_l| ≤ u|n̂| and the products' roundings: 1 + γ(2). */
const RHO_THROUGH_N = 1 + gamma(2);

/** Each tier's result: [t, E], t NaN when it cannot bound t (module scratch, no allocation). */
const T2 = new Float64Array(2);

/** Veltkamp's splitting constant 2^27 + 1: x = hi + lo with 26-bit halves whose products are exact. */
const SPLIT = 134217729;

/**
 * n̂ + n_l = e1 × e2 in tier 2 is within NORMAL_DD·(|p| + |q|) per component
 * of the exact normal (p, q its two products): the correction c sums seven
 * terms totalling at most 4u(|p| + |q|) (sl, pl − ql and four lo×hi
 * products) in seven roundings, 4u·γ(7); the four lo×hi products' own
 * roundings and the two dropped lo×lo products add 6u².
 */
const NORMAL_DD = 4 * u * gamma(7) + 6 * u * u;
/** n̂·d against (n̂ + n_l)·d: γ(3) for the dot product, u for |n_l| ≤ u|n̂|, u for the magnitudes' own products: γ(5). */
const DEN_DD = gamma(5);
/** ρ's lo part in tier 2: three terms of at most u|ρ̂|, u|p|, u|q| summed in two roundings, γ(2)·u of their sum. */
const RHO_LO = u * gamma(2);
/**
 * The residual f's evaluation in tier 2 (Dot2): seven lo terms totalling at
 * most 4u·Σ|n̂ᵢρ̂ᵢ| + Σ|n̂ᵢρ_lᵢ| summed in six roundings (γ(6)), the two dot
 * products inside them (γ(3) each), and the dropped n_l·ρ_l (u·Σ|n̂ᵢρ_lᵢ|).
 */
const F_NR = u * (4 * gamma(6) + gamma(3)) * (1 + gamma(3)),
  F_NRL = gamma(6) + gamma(3) + u;

/**
 * Tier 2: t where the ray meets the plane of a, b, c, with its bound: sets
 * T2 to [t, E], t NaN when it cannot bound it. The error-free
 * transformations (TwoSum, TwoProduct; robust.ts cites them) are written out here with every factor split once
 * (measured: with helper calls this function ran at half the speed).
 */
function planeT(x: Float64Array, i: number, prim: Float64Array, j: number): void {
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
  // Magnitudes (checked by the caller): the vertices within TRI_HUGE of e and
  // |d| under it, so products of up to four stay finite; an underflow errs by
  // at most 2⁻¹⁰⁷⁴ per operation, which the UNDERFLOW slacks below cover (every
  // later product carries them through the bounds explicitly), and |n·d| >
  // DEN_MIN keeps the division tame.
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
  // NORMAL_DD·(|p| + |q|) of the exact normal (p, q its two products).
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
  const dnx = NORMAL_DD * (Math.abs(p) + Math.abs(q)) + UNDERFLOW;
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
  const dny = NORMAL_DD * (Math.abs(p) + Math.abs(q)) + UNDERFLOW;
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
  const dnz = NORMAL_DD * (Math.abs(p) + Math.abs(q)) + UNDERFLOW;
  // n·d in double: within 4u·Σ|n̂ᵢdᵢ| of (n̂ + nl)·d (|nl| ≤ u|n̂| per component).
  const den = nx * dx + ny * dy + nz * dz;
  const errDen = DEN_DD * (Math.abs(nx * dx) + Math.abs(ny * dy) + Math.abs(nz * dz)) + UNDERFLOW;
  const aden = Math.abs(den);
  if (!(aden > 4 * errDen) || !(aden > DEN_MIN)) return;
  // One reciprocal serves t₀, the step and the bounds below.
  const inv = 1 / den;
  const t0 = (nx * qx + ny * qy + nz * qz) * inv;
  if (!(Math.abs(t0) < TAME_T)) return;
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
  const erx = RHO_LO * (Math.abs(rx) + Math.abs(p) + Math.abs(qx)) + UNDERFLOW;
  z = SPLIT * dy;
  hh = z - (z - dy);
  ll = dy - hh;
  p = t0 * dy;
  pl = ts * ll - (p - th * hh - ts * hh - th * ll);
  const ry = p - qy;
  w = ry - p;
  const ryl = p - (ry - w) + (-qy - w) + pl - qyl;
  const ery = RHO_LO * (Math.abs(ry) + Math.abs(p) + Math.abs(qy)) + UNDERFLOW;
  z = SPLIT * dz;
  hh = z - (z - dz);
  ll = dz - hh;
  p = t0 * dz;
  pl = ts * ll - (p - th * hh - ts * hh - th * ll);
  const rz = p - qz;
  w = rz - p;
  const rzl = p - (rz - w) + (-qz - w) + pl - qzl;
  const erz = RHO_LO * (Math.abs(rz) + Math.abs(p) + Math.abs(qz)) + UNDERFLOW;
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
    (u * Math.abs(f) +
      F_NR * anr +
      F_NRL * anrl +
      RHO_THROUGH_N * (Math.abs(nx) * erx + Math.abs(ny) * ery + Math.abs(nz) * erz) +
      UNDERFLOW) *
    BOUND_UP;
  const delta = -f * inv; // two roundings: γ(2)|δ| below
  // t = fl(t₀ + δ) and its rounding error, exactly (TwoSum).
  const t = t0 + delta;
  w = t - t0;
  const tErr = t0 - (t - w) + (delta - w);
  // 1/(|n·d| − errDen) ≤ |1/den|(1 + u)/(1 − ε) ≤ |1/den|(1 + 2ε + 2u), ε = errDen/|den| < ¼.
  const ainv = Math.abs(inv) * (1 + 2 * errDen * Math.abs(inv) * (1 + 2 * u) + 2 * u);
  // |δ̂ − δ| (f's error and den's, over |n·d|), and the plane's own shift from δn:
  // |δn·(p − a)| with p inside the triangle, |p − a| ≤ max(|e1|, |e2|) per component.
  const errDelta = STEP_ROUND * Math.abs(delta) + (errF + Math.abs(delta) * errDen) * ainv;
  const wx = Math.max(Math.abs(e1x), Math.abs(e2x)),
    wy = Math.max(Math.abs(e1y), Math.abs(e2y)),
    wz = Math.max(Math.abs(e1z), Math.abs(e2z));
  const errPlane = (dnx * wx + dny * wy + dnz * wz) * ainv;
  T2[0] = t + 0;
  T2[1] = (errDelta + errPlane) * BOUND_UP + Math.abs(tErr) * ONE_UP + UNDERFLOW;
}

/**
 * Tier 2 alone, for tests of its certificate: [t, E] for ray x[i..] and
 * triangle p[j..] into out (t and E NaN when it cannot bound t: n·d's sign
 * not certain, |n·d| ≤ 10⁻¹⁰⁰ or |t₀| ≥ 10¹⁰⁰). Through the kernel tier 2 runs
 * only where tier 1's bound is too wide, and there E is made of the step's
 * rounding |tErr|; alone it runs on any input.
 */
export function trianglePlaneT(x: Float64Array, i: number, p: Float64Array, j: number, out: Float64Array): void {
  planeT(x, i, p, j);
  out[0] = T2[0];
  // (planeT leaves E as it was when it bounds nothing)
  out[1] = T2[0] === T2[0] ? T2[1] : NaN;
}

/**
 * The normal n̂ = fl(ê1 × ê2) in tier 1 is within NORMAL_1·(|p| + |q|) per
 * component of the exact (b − a) × (c − a) (p, q the computed products):
 * γ(2) for the two products and the difference, γ(2) for ê1, ê2 against the
 * exact edges, and one u for |p| against the exact product: γ(5).
 */
const NORMAL_1 = gamma(5);
/**
 * |p* − a| from ρ̂ in tier 1: ρ̂ᵢ's roundings, u(2 + u)|ρ̂ᵢ| + 2u|βᵢ| (RES_NR's note), give PA_RHO =
 * 1 + 4u of |ρ̂ᵢ| and, with |βᵢ| ≤ (1 + u)(2⁻²⁶|t_h||dᵢ| + 2u(|t_h dᵢ| + |ρ̂ᵢ|)), PA_TH = 2⁻²⁴·u of
 * |t_h||dᵢ| (2u(1 + u)(2⁻²⁶ + 2u) ≤ 2⁻²⁴u). 1/(1 − K) ≤ 1 + 2K for K < ½.
 */
const PA_RHO = 1 + 4 * u,
  PA_TH = 2 ** -24 * u;
/**
 * Tier 1 uncompensated (maxUlps ≥ COMPENSATE_BELOW): ρ̂ᵢ = fl(fl(t₀dᵢ) − q̂ᵢ) errs by
 * u|t₀dᵢ|(1 + u) + u|qᵢ| + u|ρ̂ᵢ| ≤ 2u(1 + 2u)|t₀||dᵢ| + 2u(1 + u)|ρ̂ᵢ| (|q̂ᵢ| ≤ (1 + u)(|t₀dᵢ| + |ρ̂ᵢ|)):
 * RES_NR covers the second, RES_ND_RAW the first (with the magnitudes' γ(4)), PA_TH_RAW the
 * first in |p* − a|.
 */
const RES_ND_RAW = 2 * u * (1 + 2 * u) * (1 + gamma(4)),
  PA_TH_RAW = 2 * u * (1 + 4 * u);
/**
 * maxUlps from which tier 1 leaves a − e and t₀·d uncompensated: its bound
 * grows by about 2u·|t|/cos θ, which at 64 ulps still certifies 97% of the
 * benchmark scene's hits (99% compensated), for some 30 fewer operations per
 * hit; at 16 it would send a tenth of the hits to tier 2 (measured), which
 * costs more than it saves.
 */
const COMPENSATE_BELOW = 32;
/** n̂·d in double: γ(3) of Σ|n̂ᵢdᵢ| (three products, two sums), one more for the magnitudes' own products: γ(4). */
const DEN_1 = gamma(4);
/**
 * The residual's evaluation in tier 1: ρᵢ = fl(fl(t_h·d_hᵢ − q_hᵢ) + fl(t_h·d_lᵢ − q_lᵢ))
 * errs by u(|αᵢ| + |βᵢ| + |ρ̂ᵢ|) ≤ u(2 + u)|ρ̂ᵢ| + 2u|βᵢ|; with f̂ = fl(n̂·ρ̂)'s γ(3),
 * RES_NR = γ(3) + 2u(1 + u), slackened to γ(6) for the magnitudes' roundings, of
 * Σ|n̂ᵢρ̂ᵢ|. |βᵢ| ≤ (1 + u)(|t_h||d_lᵢ| + |q_lᵢ|) with |d_lᵢ| ≤ 2⁻²⁶|dᵢ| (the split's
 * lo half) and |q_lᵢ| ≤ u|q_hᵢ| ≤ u(|t_h dᵢ| + |ρ̂ᵢ|)(1 + γ(2)): RES_ND = 2u(2⁻²⁶ + 2u)
 * of |t_h|·Σ|n̂ᵢdᵢ| (and 2u² of Σ|n̂ᵢρ̂ᵢ|, inside RES_NR's slack).
 */
const RES_NR = gamma(6),
  RES_ND = 2 * u * (2 ** -26 + 2 * u) * (1 + gamma(4));

/** Rays per block: pass 1's survivors are listed, then decided one by one. */
const BLOCK = 256;
const SURVIVORS = new Int32Array(BLOCK);
const FLAGS = new Int32Array(BLOCK);
/** The kernel's parameters for triangleOne: [tMin, tMax, acceptance factor] (doubles passed as arguments are boxed). */
const PARAMS = new Float64Array(4);

// Which tier decided.
const TIER_DOUBLE = 0,
  TIER_DD = 1;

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
  maxUlps: number = DEFAULT_MAX_ULPS,
): number {
  PARAMS[0] = tMin;
  PARAMS[1] = tMax;
  PARAMS[2] = acceptFactor(checkMaxUlps(maxUlps));
  PARAMS[3] = maxUlps < COMPENSATE_BELOW ? 1 : 0;
  // A trace (steps) decides every ray in pass 2.
  const all = s !== undefined ? 1 : 0;
  const culling = cull ? 1 : 0;
  let hits = 0;
  for (let base = 0; base < n; base += BLOCK) {
    const end = Math.min(n, base + BLOCK);
    let count = 0;
    // Pass 1: tier 1's certified edge signs; a ray survives unless it certainly misses.
    for (let m = base, ri = 6 * base, pj = 9 * base; m < end; m++, ri += 6, pj += 9) {
      const dx = rays[ri + 3],
        dy = rays[ri + 4],
        dz = rays[ri + 5];
      // kz: where |d| is largest (the first on ties), kx and ky swapped when
      // d_kz < 0 or NaN, chosen without a branch and read as indices (as
      // triangle.ts does). Six branches on the ray's direction, as before,
      // were mispredicted on random directions: robust/watertight on the
      // benchmark's scene was 0.39 at 64 ulps with them, 0.43 without. The
      // values are those of translating, then permuting.
      const adx = Math.abs(dx),
        ady = Math.abs(dy),
        adz = Math.abs(dz);
      const xMax = bit(adx >= ady) & bit(adx >= adz);
      const yMax = (xMax ^ 1) & bit(ady >= adz);
      const kz = ((xMax ^ 1) * (2 - yMax)) | 0;
      const dkz = rays[ri + 3 + kz];
      const flip = bit(dkz >= 0) ^ 1;
      const kx = ((kz + 1 + flip) % 3) | 0,
        ky = ((kz + 2 - flip) % 3) | 0;
      const dkx = rays[ri + 3 + kx],
        dky = rays[ri + 3 + ky];
      const ox = rays[ri + kx],
        oy = rays[ri + ky],
        oz = rays[ri + kz];
      const Akx = tris[pj + kx] - ox,
        Aky = tris[pj + ky] - oy,
        Akz = tris[pj + kz] - oz;
      const Bkx = tris[pj + 3 + kx] - ox,
        Bky = tris[pj + 3 + ky] - oy,
        Bkz = tris[pj + 3 + kz] - oz;
      const Ckx = tris[pj + 6 + kx] - ox,
        Cky = tris[pj + 6 + ky] - oy,
        Ckz = tris[pj + 6 + kz] - oz;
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
      // (n_S ≥ every n_P, E_S ≥ every E_P): |Û − U| ≤ u|Û| + err0, with the
      // underflow slacks EDGE_UNDERFLOW_P and EDGE_UNDERFLOW.
      const nS = Math.abs(Ax) + Math.abs(Ay) + Math.abs(Bx) + Math.abs(By) + Math.abs(Cx) + Math.abs(Cy);
      // Σ|vertex − e| over the nine translated coordinates, kz counted once more in ES.
      const zS = Math.abs(Akz) + Math.abs(Bkz) + Math.abs(Ckz);
      const M0 = Math.abs(Akx) + Math.abs(Aky) + Math.abs(Bkx) + Math.abs(Bky) + Math.abs(Ckx) + Math.abs(Cky) + zS;
      const ES = SHEAR_ERR * (nS + M0 + 2 * zS) + EDGE_UNDERFLOW_P;
      const err0 = BOUND_UP * (u * nS * nS + 2 * nS * ES + 2 * ES * ES) + EDGE_UNDERFLOW;
      // Certain signs: |Û|(1 − u) > err0, i.e. |U| itself clears the bound (NaN or ∞: never certain).
      const lim = err0 * (1 + 2 * u);
      const pos = bit(U > lim) | (bit(V > lim) << 1) | (bit(W > lim) << 2);
      const neg = bit(U < -lim) | (bit(V < -lim) << 1) | (bit(W < -lim) << 2);
      // Tiers 1 and 2 want the vertices within TRI_HUGE of e and |d| under it (sums; NaN
      // fails): products of up to four such stay finite.
      const tame = bit(M0 < TRI_HUGE) & bit(adx + ady + adz < TRI_HUGE);
      out[m] = Infinity;
      SURVIVORS[count] = m;
      FLAGS[count] = pos | (neg << 3) | (tame << 6);
      // Two edges disagreeing: the ray passes outside; a certain back face with culling: culled.
      count += ((bit(pos === 0) | bit(neg === 0)) & (bit(neg !== 7) | (culling ^ 1))) | all;
    }
    for (let c = 0; c < count; c++) hits += triangleOne(rays, tris, out, SURVIVORS[c], FLAGS[c], cull, s);
  }
  return hits;
}

/** Ray m against triangle m, robust, given pass 1's signs (flags: pos | neg << 3 | tame << 6); writes out[m], returns 1 for a hit. */
function triangleOne(
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  m: number,
  flags: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  const ri = 6 * m,
    pj = 9 * m;
  const tMin = PARAMS[0],
    tMax = PARAMS[1],
    accept = PARAMS[2];
  const compensate = PARAMS[3] === 1;
  const pos = flags & 7,
    neg = (flags >> 3) & 7;
  let tk = Infinity;
  let E = NaN;
  let tier = TIER_DOUBLE;
  let certain = false;
  if (pos !== 0 && neg !== 0) {
    certain = true; // two edges disagree: the ray passes outside
  } else if (pos === 7 || neg === 7) {
    if (cull && neg === 7)
      certain = true; // back face, culled
    else if (flags & 64) {
      // Tier 1's t (see the top of this file).
      const ox = rays[ri],
        oy = rays[ri + 1],
        oz = rays[ri + 2],
        dx = rays[ri + 3],
        dy = rays[ri + 4],
        dz = rays[ri + 5];
      const ax = tris[pj],
        ay = tris[pj + 1],
        az = tris[pj + 2];
      // q = a − e exactly, as qh + ql (TwoSum), when maxUlps needs it (COMPENSATE_BELOW).
      const qx = ax - ox,
        qy = ay - oy,
        qz = az - oz;
      let qxl = 0,
        qyl = 0,
        qzl = 0;
      if (compensate) {
        let w = qx - ax;
        qxl = ax - (qx - w) + (-ox - w);
        w = qy - ay;
        qyl = ay - (qy - w) + (-oy - w);
        w = qz - az;
        qzl = az - (qz - w) + (-oz - w);
      }
      // n̂ = ê1 × ê2 in double.
      const e1x = tris[pj + 3] - ax,
        e1y = tris[pj + 4] - ay,
        e1z = tris[pj + 5] - az;
      const e2x = tris[pj + 6] - ax,
        e2y = tris[pj + 7] - ay,
        e2z = tris[pj + 8] - az;
      const p1 = e1y * e2z,
        q1 = e1z * e2y,
        p2 = e1z * e2x,
        q2 = e1x * e2z,
        p3 = e1x * e2y,
        q3 = e1y * e2x;
      const nx = p1 - q1,
        ny = p2 - q2,
        nz = p3 - q3;
      const mx = nx * dx,
        my = ny * dy,
        mz = nz * dz;
      const den = mx + my + mz;
      const ND = Math.abs(mx) + Math.abs(my) + Math.abs(mz);
      const errDen = DEN_1 * ND + UNDERFLOW;
      const aden = Math.abs(den);
      const inv = 1 / den;
      const t0 = (nx * qx + ny * qy + nz * qz) * inv;
      // n̂·d's sign certain and the magnitudes tame, else t is NaN (tier 2 or exact decide).
      const ok1 = aden > 4 * errDen && aden > DEN_MIN && Math.abs(t0) < TAME_T;
      // t_h: t₀'s leading 26 bits, and d's halves: t_h·d_hᵢ and t_h·d_lᵢ are exact (when
      // compensating; else t_h = t₀ and d whole, the product's rounding counted).
      let th = t0,
        dxh = dx,
        dyh = dy,
        dzh = dz;
      if (compensate) {
        let z = SPLIT * t0;
        th = z - (z - t0);
        z = SPLIT * dx;
        dxh = z - (z - dx);
        z = SPLIT * dy;
        dyh = z - (z - dy);
        z = SPLIT * dz;
        dzh = z - (z - dz);
      }
      const rx = th * dxh - qx + (th * (dx - dxh) - qxl),
        ry = th * dyh - qy + (th * (dy - dyh) - qyl),
        rz = th * dzh - qz + (th * (dz - dzh) - qzl);
      const f1 = nx * rx,
        f2 = ny * ry,
        f3 = nz * rz;
      const f = f1 + f2 + f3;
      const NR = Math.abs(f1) + Math.abs(f2) + Math.abs(f3);
      const an = Math.abs(nx) + Math.abs(ny) + Math.abs(nz);
      const ath = Math.abs(th);
      const errF = (RES_NR * NR + (compensate ? RES_ND : RES_ND_RAW) * ath * ND) * BOUND_UP + UNDERFLOW * (1 + an);
      // One Newton step: the residual is linear, δ = −f̂/den up to f's and den's errors.
      const delta = -f * inv;
      const t = th + delta;
      const w = t - th;
      const tErr = th - (t - w) + (delta - w);
      const ainv = Math.abs(inv) * (1 + 2 * errDen * Math.abs(inv) * (1 + 2 * u) + 2 * u);
      const errDelta = STEP_ROUND * Math.abs(delta) + (errF + Math.abs(delta) * errDen) * ainv;
      // The plane's shift from δn: X = |τ̂ − t*| = |δn·(p* − a)|/|n̂·d| for the computed
      // plane's root τ̂ and the exact hit p*, with |δnᵢ| ≤ NORMAL_1·Nᵢ. p* − a = ρ + (t* − t_h)d
      // (ρ = e + t_h d − a, within PA_RHO·|ρ̂ᵢ| + PA_TH·|t_h||dᵢ| of ρ̂), and |t* − t_h| ≤ X + |δ̂| +
      // errDelta, so X ≤ c·(Σ Nᵢ|ρ̂ᵢ|PA_RHO + (|δ̂| + errDelta + PA_TH|t_h|)·Σ Nᵢ|dᵢ|)/(1 − K) with
      // c = NORMAL_1/|n̂·d| and K = c·Σ Nᵢ|dᵢ| (< ½ required).
      const N1 = Math.abs(p1) + Math.abs(q1),
        N2 = Math.abs(p2) + Math.abs(q2),
        N3 = Math.abs(p3) + Math.abs(q3);
      const cN = NORMAL_1 * ONE_UP * ainv;
      const K = cN * (N1 * Math.abs(dx) + N2 * Math.abs(dy) + N3 * Math.abs(dz));
      const errPlane =
        (cN * (N1 * Math.abs(rx) + N2 * Math.abs(ry) + N3 * Math.abs(rz)) * PA_RHO +
          K * (Math.abs(delta) + errDelta + (compensate ? PA_TH : PA_TH_RAW) * ath)) *
        (1 + 2 * K);
      tk = ok1 && K < 0.5 ? t + 0 : NaN;
      let e = (errDelta + errPlane) * BOUND_UP + Math.abs(tErr) * ONE_UP + UNDERFLOW;
      if (!(e <= accept * (Math.abs(tk) - e) || tk + e < tMin || tk - e > tMax)) {
        planeT(rays, ri, tris, pj);
        tk = T2[0];
        e = T2[1];
        tier = TIER_DD;
      }
      if (tk + e < tMin || tk - e > tMax) {
        certain = true; // the plane is met outside [tMin, tMax]
        tk = Infinity;
      } else if (tk - e > tMin && tk + e < tMax && e <= accept * (Math.abs(tk) - e)) {
        certain = true;
        E = e;
      } else tk = Infinity;
    }
  }
  if (!certain) {
    tk = triangleExactOne(rays, ri, tris, pj, tMin, tMax, cull, s);
    if (s !== undefined) {
      s.decidedBy = 'exact';
      // a correctly rounded t is within half an ulp of the exact one
      s.tBound = tk === Infinity ? NaN : roundedBound(tk);
    }
  } else if (s !== undefined) {
    // The page's numbers: exact's β, γ, α, det (correctly rounded); t is this method's.
    triangleExactOne(rays, ri, tris, pj, tMin, tMax, cull, s);
    if (tk !== Infinity) s.tPlane = tk;
    s.decidedBy = tier === TIER_DD ? 'double-double' : 'double';
    s.tBound = tk === Infinity ? NaN : E;
  }
  out[m] = tk;
  return tk === Infinity ? 0 : 1;
}

// ---------------------------------------------------------------------------
// robust's β and γ, fast (triangleRobustBarycentrics; the eye's shading,
// cast.ts, calls it per hit pixel). robust's steps path (triangleOne) reports
// exact's β = βN/det and γ = γN/det correctly rounded (ties to even), computed
// in BigInt (~14 µs a ray), with exact.ts's
//   βN = s·(d × e2),  γN = d·(s × e1),  det = e1·(d × e2),   s = e − a, e1 = b − a, e2 = c − a.
// By the triple product's symmetries all three are linear in d for a fixed
// origin and triangle:
//   βN = d·Wβ, Wβ = e2 × s;   γN = d·Wγ, Wγ = s × e1;   det = d·WD, WD = e2 × e1,
// and every pixel ray of the eye shares its origin. So the W's are formed once
// per origin and triangle to ~106 bits (s, e1, e2 exact as double-doubles by
// TwoSum; products by Dekker/Veltkamp TwoProduct; sums by Ogita–Rump–Oishi's
// Sum2, "Accurate sum and dot product", SISC 2005), and per ray three dot
// products and a double-double quotient give β with a counted error bound E
// (pbrt's γ(n) vocabulary, u = 2⁻⁵³). Ziv's rounding test then certifies the
// correct rounding: when the interval [q − E, q + E] around the quotient lies
// strictly between the two midpoints around the nearest double m, m is the
// correctly rounded exact β — the very number robust's trace shows. When it
// cannot certify (E too large: det or βN nearly cancelled; β within E of a
// midpoint, e.g. exactly half-way; β = 0 on an edge; magnitudes near over- or
// underflow), robust's own steps path decides. tests/math/cast.test.ts holds
// the results to traceTriangle's bit for bit.

/** The rounding of each bound's own evaluation, with room. */
const KB = 1 + 16 * u;
/** Absolute slack: an underflowing rounding errs by at most 2⁻¹⁰⁷⁵ (far below this). */
const TINY = 1e-300;
/** Inputs below this magnitude keep every product of three finite (1e50³ = 1e150). */
const TAME = 1e50;

/** The origin and triangle the W's were formed for; NaN: none yet. */
const KEY = new Float64Array(12).fill(NaN);
/** Wβ, Wγ, WD: per vector 3 hi parts, their Veltkamp halves (3 + 3), 3 lo parts, 3 error bounds (15 numbers). */
const WV = new Float64Array(45);
let wOk = false;

/** x as hi + lo, both written to DD (module scratch). */
const DD = new Float64Array(2);
function twoSum(a: number, b: number): void {
  const s = a + b;
  const w = s - a;
  DD[0] = s;
  DD[1] = a - (s - w) + (b - w);
}

/** The difference p − q as an exact double-double into XS[i], XS[i + 3] (hi, lo). */
function diff(out: Float64Array, i: number, p: number, q: number): void {
  twoSum(p, -q);
  out[i] = DD[0];
  out[i + 3] = DD[1];
}

/** s, e1, e2 as double-doubles: [sh(3), sl(3), e1h(3), e1l(3), e2h(3), e2l(3)]. */
const XS = new Float64Array(18);
/** Terms of one sum (at most 9). */
const TERMS = new Float64Array(9);

/** Σ TERMS[0..n) as hi + lo into DD (exact sum of the two), returning the bound on |hi + lo − Σ|: γ(n−1)²Σ|terms| (Sum2). */
function sum2(n: number): number {
  let s = TERMS[0],
    e = 0,
    abs = Math.abs(TERMS[0]);
  for (let i = 1; i < n; i++) {
    const x = TERMS[i];
    const t = s + x;
    const w = t - s;
    e += s - (t - w) + (x - w);
    s = t;
    abs += Math.abs(x);
  }
  twoSum(s, e);
  const g = gamma(n - 1);
  return g * g * abs * KB;
}

/**
 * One component of W = Z × X from double-doubles: Z_j X_k − Z_k X_j, into WV at
 * `at` (hi, its halves, lo, error bound). Each product of double-doubles
 * (ah + al)(bh + bl) = TwoProduct(ah, bh) + fl(ah·bl + al·bh), dropping al·bl:
 * within 6u²|ah·bh| (|al| ≤ u|ah|, |bl| ≤ u|bh| after TwoSum).
 */
function crossPart(zj: number, xk: number, zk: number, xj: number, at: number, comp: number): void {
  // zj etc. are offsets into XS of a hi part; the lo part is 3 further.
  let n = 0;
  let extra = 0;
  for (let side = 0; side < 2; side++) {
    const ah = XS[side === 0 ? zj : zk],
      al = XS[(side === 0 ? zj : zk) + 3];
    const bh = XS[side === 0 ? xk : xj],
      bl = XS[(side === 0 ? xk : xj) + 3];
    const sg = side === 0 ? 1 : -1;
    const p = ah * bh;
    let z = SPLIT * ah;
    const ahh = z - (z - ah),
      ahl = ah - ahh;
    z = SPLIT * bh;
    const bhh = z - (z - bh),
      bhl = bh - bhh;
    const pe = ahl * bhl - (p - ahh * bhh - ahl * bhh - ahh * bhl);
    TERMS[n++] = sg * p;
    TERMS[n++] = sg * pe;
    TERMS[n++] = sg * (ah * bl + al * bh);
    extra += Math.abs(p);
  }
  const errSum = sum2(n);
  const h = DD[0],
    l = DD[1];
  const z = SPLIT * h;
  const hh = z - (z - h);
  WV[at + comp] = h;
  WV[at + 3 + comp] = hh;
  WV[at + 6 + comp] = h - hh;
  WV[at + 9 + comp] = l;
  WV[at + 12 + comp] = (6 * u * u * extra * (1 + 4 * u) + errSum) * KB + TINY;
}

/** Forms Wβ = e2 × s, Wγ = s × e1, WD = e2 × e1 for origin (ox, oy, oz) and triangle prim; false when not tame. */
function formW(ox: number, oy: number, oz: number, prim: Float64Array): boolean {
  let big = Math.abs(ox) + Math.abs(oy) + Math.abs(oz);
  for (let i = 0; i < 9; i++) big += Math.abs(prim[i]);
  // NaN fails too.
  if (!(big < TAME)) return false;
  diff(XS, 0, ox, prim[0]); // s = e − a
  diff(XS, 1, oy, prim[1]);
  diff(XS, 2, oz, prim[2]);
  for (let i = 0; i < 3; i++) {
    diff(XS, 6 + i, prim[3 + i], prim[i]); // e1 = b − a
    diff(XS, 12 + i, prim[6 + i], prim[i]); // e2 = c − a
  }
  // (Z × X) = (Z_y X_z − Z_z X_y, Z_z X_x − Z_x X_z, Z_x X_y − Z_y X_x); XS offsets: s 0, e1 6, e2 12.
  crossInto(12, 0, 0); // Wβ = e2 × s
  crossInto(0, 6, 15); // Wγ = s × e1
  crossInto(12, 6, 30); // WD = e2 × e1
  return true;
}

function crossInto(Z: number, X: number, at: number): void {
  crossPart(Z + 1, X + 2, Z + 2, X + 1, at, 0);
  crossPart(Z + 2, X, Z, X + 2, at, 1);
  crossPart(Z, X + 1, Z + 1, X, at, 2);
}

/** d·W for W at `at` in WV, as hi + lo into DD; returns the bound on its distance to the exact d·W*. */
function dotW(dx: number, dy: number, dz: number, dh: Float64Array, at: number): number {
  let n = 0;
  let lo = 0,
    far = 0;
  for (let i = 0; i < 3; i++) {
    const di = i === 0 ? dx : i === 1 ? dy : dz;
    const wh = WV[at + i];
    const p = di * wh;
    const dhh = dh[i],
      dhl = di - dhh;
    const whh = WV[at + 3 + i],
      whl = WV[at + 6 + i];
    TERMS[n++] = p;
    TERMS[n++] = dhl * whl - (p - dhh * whh - dhl * whh - dhh * whl);
    const q = di * WV[at + 9 + i];
    TERMS[n++] = q;
    lo += Math.abs(q);
    far += Math.abs(di) * WV[at + 12 + i];
  }
  const errSum = sum2(n);
  // Sum2's γ(8)² is in errSum; each q is one rounding; W's own error reaches d·W through |d|.
  return (errSum + u * lo + far) * KB + TINY;
}

const DH = new Float64Array(3);
const F = new Float64Array(1);
const W32 = new Uint32Array(F.buffer);
/** Which 32-bit word holds the sign and exponent (little- or big-endian). */
const HIW = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 1 : 0;

/**
 * (Nh + Nl)/(Dh + Dl) correctly rounded when Ziv's test certifies it, else NaN;
 * EN, ED bound the numerator's and the denominator's distance to the exact ones.
 */
function roundedQuotient(Nh: number, Nl: number, EN: number, Dh: number, Dl: number, ED: number): number {
  const aD = Math.abs(Dh);
  if (!(aD * (1 - u) > 4 * ED)) return NaN;
  // Double-double division: q1 = Nh/Dh, the remainder r = Ñ − q1·D̃ (Nh − p is exact by
  // Sterbenz, p being fl(q1·Dh) ≈ Nh), q2 = r/Dh.
  const q1 = Nh / Dh;
  const p = q1 * Dh;
  let z = SPLIT * q1;
  const qh = z - (z - q1),
    ql = q1 - qh;
  z = SPLIT * Dh;
  const Dhh = z - (z - Dh),
    Dhl = Dh - Dhh;
  const pe = ql * Dhl - (p - qh * Dhh - ql * Dhh - qh * Dhl);
  const r0 = Nh - p;
  const qDl = q1 * Dl;
  const r = r0 - pe + Nl - qDl;
  const q2 = r / Dh;
  // |q1 + q2 − Ñ/D̃|: r's three roundings and the product's, over |Dh|; r/Dh against r/D̃ (|Dl| ≤ u|Dh|); q2's rounding.
  const errQ =
    ((gamma(4) * (Math.abs(r0) + Math.abs(pe) + Math.abs(Nl) + Math.abs(qDl)) + 3 * u * Math.abs(r)) / aD +
      2 * u * Math.abs(q2)) *
    KB;
  // |Ñ/D̃ − N*/D*| ≤ (EN + |Ñ/D̃|·ED)/(|D̃| − ED), with |Ñ/D̃| ≤ |q1|(1 + 4u) and |D̃| ≥ |Dh|(1 − u).
  const E = ((EN + Math.abs(q1) * (1 + 4 * u) * ED) / (aD * (1 - u) - ED) + errQ) * KB;
  twoSum(q1, q2);
  const m = DD[0],
    res = DD[1];
  const am = Math.abs(m);
  // Normal results only (a subnormal or zero β: let robust decide).
  if (!(am >= 2 ** -1000 && am < 2 ** 1000)) return NaN;
  // ulp(m) from its exponent; the gap below is half as wide when m is a power of two.
  F[0] = am;
  const pow2 = W32[1 - HIW] === 0 && (W32[HIW] & 0xfffff) === 0;
  W32[HIW] &= 0x7ff00000;
  W32[1 - HIW] = 0;
  const ulp = F[0] * 2 ** -52;
  // Towards zero the gap is ulp/2 at a power of two; away from zero always ulp.
  const halfAway = ulp / 2,
    halfToward = pow2 ? ulp / 4 : ulp / 2;
  // res measured away from zero: the exact value lies in (m + res − E, m + res + E) (times sign m).
  const ra = m > 0 ? res : -res;
  if (ra + E < halfAway && ra - E > -halfToward) return m;
  return NaN;
}

/**
 * robust's β, γ for ray i (at rays[i..i + 6)) and the triangle in prim, into
 * out, certified equal to exact's correctly rounded values; false when it
 * cannot certify (then robust's own steps path must decide).
 */
export function triangleRobustBarycentrics(
  rays: Float64Array,
  i: number,
  prim: Float64Array,
  out: Float64Array,
): boolean {
  const ox = rays[i],
    oy = rays[i + 1],
    oz = rays[i + 2];
  if (!(KEY[0] === ox && KEY[1] === oy && KEY[2] === oz && sameTriangle(prim))) {
    KEY[0] = ox;
    KEY[1] = oy;
    KEY[2] = oz;
    for (let q = 0; q < 9; q++) KEY[3 + q] = prim[q];
    wOk = formW(ox, oy, oz, prim);
  }
  if (!wOk) return false;
  const dx = rays[i + 3],
    dy = rays[i + 4],
    dz = rays[i + 5];
  // NaN fails too.
  if (!(Math.abs(dx) + Math.abs(dy) + Math.abs(dz) < TAME)) return false;
  let z = SPLIT * dx;
  DH[0] = z - (z - dx);
  z = SPLIT * dy;
  DH[1] = z - (z - dy);
  z = SPLIT * dz;
  DH[2] = z - (z - dz);
  const ED = dotW(dx, dy, dz, DH, 30);
  const Dh = DD[0],
    Dl = DD[1];
  const EB = dotW(dx, dy, dz, DH, 0);
  const beta = roundedQuotient(DD[0], DD[1], EB, Dh, Dl, ED);
  if (beta !== beta) return false;
  const EG = dotW(dx, dy, dz, DH, 15);
  const gamma = roundedQuotient(DD[0], DD[1], EG, Dh, Dl, ED);
  if (gamma !== gamma) return false;
  out[0] = beta;
  out[1] = gamma;
  return true;
}

function sameTriangle(prim: Float64Array): boolean {
  for (let q = 0; q < 9; q++) if (KEY[3 + q] !== prim[q]) return false;
  return true;
}
