// robust sphere: exact verdicts everywhere, and t certified within maxUlps
// ulps of the correctly rounded root (default 4), each hit paying only for
// what its bound needs. Every bound is an upper bound on the distance to the
// exact value computed from the given doubles, in pbrt's γ(n) vocabulary
// (u = 2⁻⁵³, γ(n) = n·u/(1 − n·u) bounds the relative error of a chain of n
// roundings; Pharr, Jakob and Humphreys, pbrt-v4 §6.8). The kernel runs in
// blocks (as the kernels issue's fast stable does): a branch-free,
// division-free pass drops the lines that certainly pass outside (|A·f −
// h·d| > A·(R + PERP_V·|f|)), a second, also branch-free, certifies the
// survivors' front roots in tier 1, and the rest are decided one by one.
// Tiers:
//
// 1. double, stable's arithmetic (sphere.ts). The line's verdict is certain
//    when |R − |l̂|| > ε_l (PERP_F, PERP_L below). For a root t̂ of stable's the
//    residual P(t̂) = |f + t̂d|² − R² is evaluated in double with every
//    rounding counted; below maxUlps 16, f = e − c's rounding (TwoSum) and
//    t̂·d's (Dekker's TwoProduct) are added back, from 16 on they are
//    counted instead; P′(t̂) = 2d·w gives the side of
//    the root (P′ < 0 before the midpoint), and since P(t̂) = A·x·(x + σg)
//    with x = t̂ − t* and g the gap between the roots, |x| = 2|P|/(σP′ + A·g)
//    ≤ E, A·g bracketed from ε_l (GAP_MARGIN). t̂ is kept when E certifies
//    maxUlps (measured on the benchmark's scene: 30% of hits at 1 ulp, 71%
//    at 2, 96% at 4, 98% at 16, 99.9% at 64; t̂·d's TwoProduct took 4 ulps
//    from 81%).
// 2. double-double, when tier 1's E is too wide: one Newton step on P from
//    stable's root with the residual formed almost error-free (TwoSum,
//    Dekker/Veltkamp TwoProduct — JavaScript has no FMA — as in Shewchuk 1997,
//    "Adaptive precision floating-point arithmetic"; written out inline, each
//    factor split once: helpers writing their results to a shared array
//    halved the triangle's tier 2, measured). For a quadratic the step is
//    exact up to A·x²/|P′| (x bounded from P′ and the gap's bracket) plus P's
//    and P′'s evaluation errors over |P′|; the step's own rounding is known
//    exactly (TwoSum). Only the root that decides the verdict is refined.
// 2b. the root nearest the origin (stable's C/q), when tiers 1 and 2 leave it
//    undecided: rays leaving the surface, whose root lies within rounding of
//    0 (the eye's shadow rays, tMin 0). C formed exactly, one Newton step on
//    C + 2ht + At² (refineNear below): E about half an ulp of t.
// 3. exact (exact.ts) when none certifies: tangents, grazes tighter than
//    the bounds, roots at tMin or tMax (an origin exactly on the surface with
//    tMin 0), and inputs beyond 10^±100 (or with d·d outside the double
//    range), where the relative bounds stop holding.
//
// Acceptance (ACCEPT below): with |t − t*| ≤ E and E ≤ m·u·(|t| − E), the
// correctly rounded root is within m ulps of t: every gap between adjacent
// doubles y < y′ of one sign is at least u·|y′| (2u·2^k inside the binade
// [2^k, 2^(k+1)), u·2^k just below its start), so m gaps beside t span at
// least m·u·(|t| − E) on either side, which E does not exceed; and rounding
// is monotonic, so the rounded root lies between the rounded ends.
//
// Stated bound (tests/math/robust-certificates.test.ts, robust-near, fuzz-spheres): the
// verdict is exact's on every input; a hit's t is within tBound of the exact
// root, and tBound ≤ maxUlps ulps of t.

import { bit } from './bits';
import { sphereExactOne } from './exact';
import type { SphereSteps } from './types';

const u = 2 ** -53;
/** pbrt's γ(n): a chain of n roundings multiplies a value by at most 1 + γ(n) (and at least 1 − γ(n)). */
const gamma = (n: number) => (n * u) / (1 - n * u);

/** The default and the smallest allowed maxUlps. */
export const DEFAULT_MAX_ULPS = 4;

/** maxUlps as robust accepts it: a number ≥ 1 (∞ allowed: any certified t); anything else is a RangeError. */
export function checkMaxUlps(maxUlps: unknown): number {
  if (typeof maxUlps !== 'number' || !(maxUlps >= 1))
    throw new RangeError(
      `maxUlps must be a number ≥ 1 (the certified bound on t in ulps; default ${DEFAULT_MAX_ULPS}), got ${String(maxUlps)}`,
    );
  return maxUlps;
}

/** options.maxUlps as the kernels take it: the default when absent, else checked (a RangeError when not a number ≥ 1). */
export const resolveMaxUlps = (maxUlps: unknown) => (maxUlps === undefined ? DEFAULT_MAX_ULPS : checkMaxUlps(maxUlps));

/**
 * The acceptance factor m·u·(1 − γ(3)): t is kept when E ≤ factor·(|t| − E);
 * the factor's own rounding, the difference's and the product's are the three
 * (rounded down, the test stays sufficient).
 */
export const acceptFactor = (maxUlps: number) => maxUlps * u * (1 - gamma(3));

/**
 * Magnitudes where the relative bounds hold: A = d·d, |f|² and R² within
 * (10⁻¹⁰⁰, 10¹⁰⁰) (|f|² may be 0), so products of up to four such stay finite
 * and an underflow can only occur in a term already u² smaller than the
 * quantity it is added to (covered by UNDERFLOW below).
 */
const TAME_LO = 1e-100,
  TAME_HI = 1e100;
/**
 * Absolute slack for underflow: a rounding in the subnormal range errs by at
 * most 2⁻¹⁰⁷⁵ instead of u relative. The bounds below chain at most 64 such
 * roundings, none amplified (no division by a number below 1 before the final
 * one by |P′|), so 64·2⁻¹⁰⁷⁴ covers them all.
 */
const UNDERFLOW = 64 * 2 ** -1074;
/**
 * |l̂ − |l|| ≤ PERP_F·|f| + PERP_L·l̂ for stable's l̂ = fl(√(Σ l̂ᵢ²)), l̂ᵢ =
 * fl(f̂ᵢ − fl(k̂·dᵢ)), k̂ = fl(ĥ/Â): f̂ᵢ is within u|f̂ᵢ| of fᵢ; ĥ within γ(4)H of
 * h = d·f (H = Σ|dᵢ||f̂ᵢ| ≤ |d||f̂|: three products, two sums, and f̂'s
 * rounding); Â within γ(3)A; so k̂ is within γ(8)·H/A of h/A (the division
 * adds one), and k̂·dᵢ's rounding, f̂'s and the subtraction's add u|f̂| + u|f̂|
 * + u|l̂| in norm: γ(10)|f̂| + u|l̂|, slackened to γ(12) for f̂ against f. The
 * sum of squares (γ(3)) and the square root (u) move l̂ by γ(2) relative
 * more, slackened to PERP_L = γ(4).
 */
const PERP_F = gamma(12),
  PERP_L = gamma(4);
/**
 * Tier 1's gap bracket: when R − l̂ > GAP_MARGIN·ε_l, the exact
 * (R − |l|)(R + |l|) is at least (1 − 1/GAP_MARGIN)² times the computed one,
 * so A·g = 2√(A(R² − |l|²)) ≥ 2·sq·(1 − 1/GAP_MARGIN)·(1 − γ(6)) (sq =
 * fl√(fl(fl(A(R − l̂))(R + l̂))): A's γ(3), two products, two sums and the
 * root, halved by the root, slackened). Nearer tangency tier 2 brackets g
 * itself.
 */
const GAP_MARGIN = 64;
const GAP_LO = (1 - 1 / GAP_MARGIN) * (1 - gamma(6));
/**
 * A bound of non-negative terms evaluated in at most 15 roundings comes out at
 * least (1 − γ(15)) times its exact value; multiplying by BOUND_UP ≥ 1/(1 −
 * γ(15)) (the multiplication itself one more rounding) keeps it an upper bound.
 */
const BOUND_UP = 1 + gamma(17);
/** Veltkamp's splitting constant 2^27 + 1: x = hi + lo with 26-bit halves whose products are exact. */
const SPLIT = 134217729;

/** Tier 1's clear-miss ε_l with F = (ff + 1)/2 ≥ |f̂| (AM–GM, |f̂|² ≤ ff(1 + γ(4))), and with F = √ff(1 + γ(3)) (the root's rounding too). */
const PERP_F_CHEAP = PERP_F * (1 + gamma(4)) * 0.5,
  PERP_F_ROOT = PERP_F * (1 + gamma(3));
/** Tier 1's residual: Σŵᵢ² in three products and two sums, γ(3)/(1 − γ(3)) ≤ γ(4) of the computed S. */
const P_SQUARES = gamma(4);
/**
 * Tier 1's residual, compensated (maxUlps below COMPENSATE_BELOW): f = f̂ + fl
 * (TwoSum) and a·dᵢ = pᵢ + perrᵢ (Dekker's TwoProduct) exactly, so w = ŵ + δ
 * with ŵᵢ = fl(f̂ᵢ + pᵢ) = f̂ᵢ + pᵢ + εᵢ, |εᵢ| ≤ u|ŵᵢ|, and δᵢ = flᵢ + perrᵢ − εᵢ;
 * the correction 2ŵ·g, gᵢ = fl(flᵢ + perrᵢ), is added to P̂. Left: 2ŵ·ε,
 * at most 2u·Σŵᵢ² ≤ 2u(1 + γ(4))·S; the correction's own evaluation (gᵢ's
 * rounding and the dot product's), 2γ(4)·Σ|ŵᵢ||gᵢ|, where |gᵢ| ≤ u(1 +
 * u)((1 + u)|ŵᵢ| + 2|pᵢ|) (|flᵢ| ≤ u|f̂ᵢ|, |perrᵢ| ≤ u|pᵢ|, |f̂ᵢ| ≤ (1 + u)|ŵᵢ| +
 * |pᵢ|) and Σ|ŵᵢ||pᵢ| ≤ (1 + u)²|a|·M, so 2γ(4)·u(1 + γ(8))·(S + 2|a|M); and
 * δ² (P_SECOND). TP_S and TP_M are the factors of S and of |a|·M. Underflow:
 * with underflow, TwoProduct's a·d = p + perr holds up to 5·2⁻¹⁰⁷⁴ (Ogita,
 * Rump and Oishi 2005, "Accurate sum and dot product", their TwoProduct
 * theorem), so perrᵢ errs by η ≤ 8·2⁻¹⁰⁷⁴, and 2ŵ·δ by 2Σ|ŵᵢ|η ≤ Σ(kŵᵢ² + η²/k) (AM–GM) with k =
 * 2⁻⁷³: 2⁻⁷²·S in TP_S, and 3η²/k, far below 2⁻¹⁰⁷⁴, in UNDERFLOW_1. (A term
 * UNDERFLOW·Σ|ŵᵢ| instead cost a multiplication by a subnormal per ray, which
 * slowed the batch by a fifth: measured.)
 */
/** Tier 1's residual's underflow slack: UNDERFLOW, and one more for TwoProduct's (TP_S). */
const UNDERFLOW_1 = 2 * UNDERFLOW;
const TP_S = 2 * u * (1 + gamma(4)) + 2 * gamma(4) * u * (1 + gamma(8)) + 2 ** -72,
  TP_M = 4 * gamma(4) * u * (1 + gamma(8));
/**
 * Tier 1's residual with f = e − c's rounding left in: |flᵢ| ≤ u|f̂ᵢ| ≤ u(1 + u)(|ŵᵢ| + |pᵢ|) adds
 * 2u(1 + u)·Σ|ŵᵢ|(|pᵢ| + |ŵᵢ|) through 2ŵ·fl, and the correction's evaluation goes.
 */
const P_EPS_RAW = (4 * u + 2 * u * u) * (1 + gamma(4));
/**
 * maxUlps from which tier 1 leaves f's rounding and a·d's uncompensated: its
 * bound grows by about 2u·|a|·|d||w| (a·d's rounding) over |P′|, which at 16
 * ulps and more still certifies nearly every hit of the benchmark's scene,
 * for some 50 fewer operations per hit.
 */
const COMPENSATE_BELOW = 16;
/**
 * Tier 1's residual: the dropped δ², Σδᵢ² ≤ 8u²(1 + u)²·Σ(pᵢ² + ŵᵢ²) (|δᵢ| ≤ u((2 + u)|ŵᵢ| + 2|pᵢ|),
 * compensated or not), Σpᵢ² ≤ a²Â(1 + γ(6)): within γ(8).
 */
const P_SECOND = 8 * u * u * (1 + gamma(8));
/** Tier 1's d·w: the dot product's γ(3) of Σ|dᵢŵᵢ| ≤ M(1 + u). */
const DOT_SUM = gamma(3) * (1 + gamma(1));
/** Tier 1's d·w: Σ|dᵢ|(|flᵢ| + |εᵢ|) ≤ 2u(1 + u)·(|t̂|A + M), the magnitudes within γ(4). */
const DOT_EPS = 2 * u * (1 + u) * (1 + gamma(4));
/** Tier 1's denominator 2(σ d̂·ŵ − errDot) + A·g rounded down: two roundings and the product, γ(4) with room for the factor's own. */
const DEN_DOWN = 1 - gamma(4);
/** Tier 2: the cross term 2ŵ·ŵl's own three products and two sums: γ(3)·2Σ|ŵᵢŵlᵢ|. */
const CROSS_DD = 2 * gamma(3);
/** Tier 2's P′/2 = ŵ·d: γ(3) of Σ|ŵᵢdᵢ|, and one u for the magnitudes' products: γ(4). */
const DP_DOT = gamma(4);
/** Tier 2's P′: the dropped ŵl·d and δ·d, their magnitudes' two roundings: 1 + γ(2). */
const DP_LO = 1 + gamma(2);
/** Tier 2's bracket on x: fl(1/A) within u, and the products and difference: γ(6). */
const Q_RATIO = gamma(6);
/** Tier 2: the exact A ≤ Â(1 + γ(3)). */
const A_UP = 1 + gamma(3);
/** Tier 2: δ = fl(−P̂·fl(1/P′)), two roundings: γ(2)|δ|. */
const STEP_ROUND = gamma(2);
/** One rounding up (a product of a bound with an exact quantity). */
const ONE_UP = 1 + gamma(1);
/** rel = ε_l/(R − l̂) in two roundings, rounded up. */
const G2_UP = 1 + gamma(2);
/**
 * Tier 2's gap bracket: the computed g = 2·sq·fl(1/A) against 2√discQ/A: A's
 * γ(3) under the root (halved, with the root's u: γ(3)), 1/A's and the
 * product's: γ(5), slackened to γ(10) for discQ's own product.
 */
const GAP_DD = gamma(10);

/** Tier 2's inputs: [t0, σ, –, A, 1/A, gLo, gHi] (module scratch, nothing allocated per ray). */
const RIN = new Float64Array(8);
/** A root's result: [t, E], t NaN when it could not be bounded; tiers 2 and 2b add P̂, its bound, P̂′, its bound, for tests. */
const RT = new Float64Array(6);

/**
 * w's lo parts in tier 2: fl + pl + the TwoSum error, three numbers of at most
 * u|fh|, u|p| and u|ŵ| summed in two roundings: within γ(2)·u·(|ŵ| + |fh| +
 * |p|), slackened to γ(3).
 */
const WLO = u * gamma(3);
/** P's eight lo terms summed in double in tier 2: seven additions, γ(7) of their magnitudes. */
const LO_SUM = gamma(7);

/**
 * Tier 2: one Newton step from t0 = RIN[0] towards the root on side σ = RIN[1],
 * with A = RIN[3], 1/A = RIN[4] and the gap between the roots g ∈ [RIN[5],
 * RIN[6]]. Writes t and its bound E to RT, t NaN when it cannot bound it.
 */
function refine(x: Float64Array, i: number, prim: Float64Array, j: number): void {
  // Inputs from the arrays and from RIN, not as arguments: a call passing
  // doubles boxes each one (measured on the triangle's tier 2: half its cost).
  const ox = x[i],
    oy = x[i + 1],
    oz = x[i + 2],
    dx = x[i + 3],
    dy = x[i + 4],
    dz = x[i + 5];
  const cx = prim[j],
    cy = prim[j + 1],
    cz = prim[j + 2],
    r = prim[j + 3];
  const t0 = RIN[0],
    side = RIN[1],
    A = RIN[3],
    invA = RIN[4],
    gLo = RIN[5],
    gHi = RIN[6];
  RT[0] = NaN;
  if (!(Math.abs(t0) > TAME_LO && Math.abs(t0) < TAME_HI)) return;
  // f = e − c exactly (TwoSum), d and R² split exactly.
  const fhx = ox - cx,
    fhy = oy - cy,
    fhz = oz - cz;
  let w = fhx - ox;
  const flx = ox - (fhx - w) + (-cx - w);
  w = fhy - oy;
  const fly = oy - (fhy - w) + (-cy - w);
  w = fhz - oz;
  const flz = oz - (fhz - w) + (-cz - w);
  let z = SPLIT * dx;
  const dxh = z - (z - dx),
    dxl = dx - dxh;
  z = SPLIT * dy;
  const dyh = z - (z - dy),
    dyl = dy - dyh;
  z = SPLIT * dz;
  const dzh = z - (z - dz),
    dzl = dz - dzh;
  z = SPLIT * r;
  const rh = z - (z - r),
    rl = r - rh;
  const rr = r * r;
  const rrl = rl * rl - (rr - rh * rh - 2 * rh * rl);
  z = SPLIT * t0;
  const th = z - (z - t0),
    tl = t0 - th;
  // w = f + t0·d per component, as wh + wl: fh + p by TwoSum, p = t0·dᵢ by TwoProduct
  // (p + pl exact), and the lo parts fl + pl + the sum's error added in double
  // (three roundings of numbers each within 2u²·(|w| + |fh| + |p|): WLO).
  let p = t0 * dx;
  let pl = tl * dxl - (p - th * dxh - tl * dxh - th * dxl);
  const wx = fhx + p;
  w = wx - fhx;
  const wxl = fhx - (wx - w) + (p - w) + flx + pl;
  const ex = WLO * (Math.abs(wx) + Math.abs(fhx) + Math.abs(p)) + UNDERFLOW;
  p = t0 * dy;
  pl = tl * dyl - (p - th * dyh - tl * dyh - th * dyl);
  const wy = fhy + p;
  w = wy - fhy;
  const wyl = fhy - (wy - w) + (p - w) + fly + pl;
  const ey = WLO * (Math.abs(wy) + Math.abs(fhy) + Math.abs(p)) + UNDERFLOW;
  p = t0 * dz;
  pl = tl * dzl - (p - th * dzh - tl * dzh - th * dzl);
  const wz = fhz + p;
  w = wz - fhz;
  const wzl = fhz - (wz - w) + (p - w) + flz + pl;
  const ez = WLO * (Math.abs(wz) + Math.abs(fhz) + Math.abs(p)) + UNDERFLOW;
  // P = |w|² − R²: the squares wh² by TwoProduct, their sum with R² by TwoSum, the rest in double.
  z = SPLIT * wx;
  let hh = z - (z - wx),
    ll = wx - hh;
  const sx = wx * wx;
  const sxl = ll * ll - (sx - hh * hh - 2 * hh * ll);
  z = SPLIT * wy;
  hh = z - (z - wy);
  ll = wy - hh;
  const sy = wy * wy;
  const syl = ll * ll - (sy - hh * hh - 2 * hh * ll);
  z = SPLIT * wz;
  hh = z - (z - wz);
  ll = wz - hh;
  const sz = wz * wz;
  const szl = ll * ll - (sz - hh * hh - 2 * hh * ll);
  const s1 = sx + sy;
  w = s1 - sx;
  const e1 = sx - (s1 - w) + (sy - w);
  const s2 = s1 + sz;
  w = s2 - s1;
  const e2 = s1 - (s2 - w) + (sz - w);
  const s3 = s2 - rr;
  w = s3 - s2;
  const e3 = s2 - (s3 - w) + (-rr - w);
  const cross = 2 * (wx * wxl + wy * wyl + wz * wzl);
  const P = s3 + (e1 + e2 + e3 + sxl + syl + szl - rrl + cross);
  const lo =
    Math.abs(e1) +
    Math.abs(e2) +
    Math.abs(e3) +
    Math.abs(sxl) +
    Math.abs(syl) +
    Math.abs(szl) +
    Math.abs(rrl) +
    Math.abs(cross);
  // |P − P̂| (w = ŵ + ŵl + δ, |δᵢ| ≤ eᵢ): the last sum u|P̂|; the eight lo terms'
  // sum, LO_SUM of their magnitudes; the cross term's own three products and two
  // sums, γ(3)·2Σ|ŵᵢŵlᵢ|; 2ŵ·δ, dropped, at most 2Σ|ŵᵢ|eᵢ; and (ŵl + δ)², dropped,
  // at most Σ(|ŵlᵢ| + eᵢ)².
  const lx2 = Math.abs(wxl) + ex,
    ly2 = Math.abs(wyl) + ey,
    lz2 = Math.abs(wzl) + ez;
  const errP =
    (u * Math.abs(P) +
      LO_SUM * lo +
      CROSS_DD * (Math.abs(wx * wxl) + Math.abs(wy * wyl) + Math.abs(wz * wzl)) +
      2 * (Math.abs(wx) * ex + Math.abs(wy) * ey + Math.abs(wz) * ez) +
      (lx2 * lx2 + ly2 * ly2 + lz2 * lz2) +
      UNDERFLOW) *
    BOUND_UP;
  // P′ = 2 w·d in double: γ(3) of Σ|ŵᵢdᵢ| for the dot product, and the lo parts and their errors through d.
  const dP = 2 * (wx * dx + wy * dy + wz * dz);
  const errDP =
    (2 *
      (DP_DOT * (Math.abs(wx * dx) + Math.abs(wy * dy) + Math.abs(wz * dz)) +
        DP_LO * (Math.abs(wxl * dx) + Math.abs(wyl * dy) + Math.abs(wzl * dz)) +
        DP_LO * (ex * Math.abs(dx) + ey * Math.abs(dy) + ez * Math.abs(dz))) +
      UNDERFLOW) *
    BOUND_UP;
  // (P̂, P̂′ and their bounds, for tests: sphereRefineRoot.)
  RT[2] = P;
  RT[3] = errP;
  RT[4] = dP;
  RT[5] = errDP;
  // The start's side: P′ < 0 before the midpoint (the smaller root), > 0 after.
  if (!(side * dP > 4 * errDP)) return;
  const adP = Math.abs(dP);
  const dLo = adP - errDP;
  // x = t0 − root: P′/A = 2x − g (smaller root) or 2x + g (larger), so |x| ≤ bracket/2.
  // (invA = fl(1/A) is within u of 1/A; with the products and the difference: γ(6).)
  const qLo = dLo * invA * (1 - Q_RATIO),
    qHi = (adP + errDP) * invA * (1 + Q_RATIO);
  const xb = 0.5 * Math.max(Math.abs(qHi - gLo), Math.abs(gHi - qLo)) * BOUND_UP;
  if (!(4 * xb < gLo)) return;
  // One division: δ = −P·(1/P′) (two roundings, counted as γ(2)|δ|), and 1/(|P′| − errP′)
  // ≤ |1/P′|(1 + u)/(1 − ε) ≤ |1/P′|(1 + 2ε + 2u) for ε = errP′/|P′| < ¼ (the side test above).
  const inv = 1 / dP;
  const delta = -P * inv;
  // t = fl(t0 + δ) and its rounding error, exactly (TwoSum).
  const t = t0 + delta;
  w = t - t0;
  const tErr = t0 - (t - w) + (delta - w);
  const ainvLo = Math.abs(inv) * (1 + 2 * (errDP / adP) + 2 * u);
  // Newton's own remainder A x²/P′, then P's and P′'s errors through the step, δ's rounding,
  // and the step's own rounding |tErr| (exact).
  const E =
    ((A * A_UP * xb * xb + errP + Math.abs(delta) * errDP) * ainvLo + STEP_ROUND * Math.abs(delta)) * BOUND_UP +
    Math.abs(tErr) * ONE_UP +
    UNDERFLOW;
  RT[0] = t + 0;
  RT[1] = E;
}

/**
 * Tier 2 alone, for tests of its certificate: one Newton step from t0
 * towards the root on side σ of ray x[i..] and sphere p[j..], with A (d·d as
 * computed), 1/A and the bracket [gLo, gHi] on the gap between the roots, into
 * out (6 numbers) as [t, E, P̂(t₀), its bound, P̂′(t₀), its bound] (t NaN when
 * it cannot bound it; all NaN for a t0 outside the tame range).
 */
export function sphereRefineRoot(
  x: Float64Array,
  i: number,
  p: Float64Array,
  j: number,
  t0: number,
  side: 1 | -1,
  A: number,
  gLo: number,
  gHi: number,
  out: Float64Array,
): void {
  RIN[0] = t0;
  RIN[1] = side;
  RIN[3] = A;
  RIN[4] = 1 / A;
  RIN[5] = gLo;
  RIN[6] = gHi;
  RT.fill(NaN);
  refine(x, i, p, j);
  for (let k = 0; k < 6; k++) out[k] = RT[k];
}

/**
 * Tier 2b (refineNear): the root nearest the origin, stable's C/q, when tiers
 * 1 and 2 leave it undecided. A ray leaving the surface — a shadow ray from a
 * hit point, tMin 0 — has that root within rounding of 0: |C| is a few ulps of
 * R², and tier 2's residual |f + t̂d|² − R², good to ~u²·R², bounds t* only to
 * ~12u|t*| (too wide at 4 ulps; nor does it tell t* = 0 from t* ≠ 0), so those
 * rays went to BigInt. Here P(t) = C + 2h·t + A·t² (h = d·f) with C formed
 * exactly: f = fh + fl (TwoSum), fhᵢ², 2fhᵢflᵢ and R² by TwoProduct; the four
 * of size R² summed by TwoSum without error, the eleven of size u·R² (those
 * sums' errors, the squares' lo parts, 2fh·fl's hi parts) by a TwoSum cascade
 * whose errors, and the six terms of size u²R², are summed in double
 * (Ogita, Rump and Oishi 2005, "Accurate sum and dot product", Sum2): |C −
 * (Ĉ + Ĉr)| ≤ γ(17)·(Σ|errors| + Σ|small terms|) + u·Σflᵢ², some u³·R², far
 * below u·|C| however near the surface the origin is (|C| ≥ u²·R²-ish: the
 * exact C of doubles is a multiple of their squared spacing, or 0). h the same
 * way to ~u²·Σ|dᵢfᵢ|. From t₀ = Ĉ/q one Newton step; with σ·P′(t₀) > 0
 * certain (t₀ on its root's side of the midpoint), P(t₀) = A·x·(t₀ − t₂) and
 * |t₀ − t₂| ≥ |P′(t₀)|/(2A) give |x| ≤ X = 2|P(t₀)|/|P′(t₀)| for x = t₀ − t*,
 * and the step lands within A·X²/|P′| of t*, plus P's and P′'s evaluation
 * errors over |P′| and the step's roundings (as in tier 2). E is then about
 * half an ulp of t plus u²|t|: it certifies t at maxUlps 1, and a miss
 * (t + E < tMin, here both roots < 0 ≤ tMin: a certain C > 0 and h > 0) or a
 * hit just after 0. An origin exactly on the surface (C = 0, t* = 0 a root)
 * is never certified here (E > 0 = |t|, and t* = tMin = 0 is exact's
 * business): exact decides, as it must (a root at tMin is a hit).
 */
/** C's and h's TwoSum cascades: the summed errors and small terms, 16 additions (17 with the bound's own): γ(17). */
const NEAR_SUM = gamma(17);
/** P's lo part: five addends in four additions, γ(4); A·t₀² from Â (γ(3)) in two products: γ(6). */
const NEAR_LO = gamma(4),
  NEAR_AT2 = gamma(6);
/** P′/2 = fl(ĥ + fl(ĥr + fl(Â·t₀))): two additions, γ(2) of ĥ's parts; Â's γ(3), the product and the two additions for Â·t₀: γ(6). */
const NEAR_DH = gamma(2),
  NEAR_DAT = gamma(6);
/**
 * Underflow slack for this tier: in the subnormal range additions are exact
 * and a product errs by at most 2⁻¹⁰⁷⁵ absolute; the tier's ~200 products
 * (TwoProducts' partial products included) stay below 512, and their errors
 * enter each bound unamplified or through |t₀| (counted: eh·|t₀|).
 */
const UNDERFLOW_NEAR = 512 * 2 ** -1074;

/** Tier 2b's cascade terms of size u·R² (module scratch). */
const CT = new Float64Array(10);

/**
 * Tier 2b: one Newton step on P(t) = C + 2h·t + A·t² towards the root on
 * side σ = RIN[1] from t₀ = Ĉ/q (q = RIN[2], stable's q: only the start, E
 * does not depend on it). Writes t and its bound E to RT, t NaN when it
 * cannot bound it.
 */
function refineNear(x: Float64Array, i: number, prim: Float64Array, j: number): void {
  const ox = x[i],
    oy = x[i + 1],
    oz = x[i + 2],
    dx = x[i + 3],
    dy = x[i + 4],
    dz = x[i + 5];
  const cx = prim[j],
    cy = prim[j + 1],
    cz = prim[j + 2],
    r = prim[j + 3];
  const side = RIN[1],
    q = RIN[2];
  RT[0] = NaN;
  // f = e − c exactly, fh + fl (TwoSum).
  const fhx = ox - cx,
    fhy = oy - cy,
    fhz = oz - cz;
  let w = fhx - ox;
  const flx = ox - (fhx - w) + (-cx - w);
  w = fhy - oy;
  const fly = oy - (fhy - w) + (-cy - w);
  w = fhz - oz;
  const flz = oz - (fhz - w) + (-cz - w);
  // Halves (Veltkamp) of fh, fl, d and R: their products are exact.
  let z = SPLIT * fhx;
  const fxh = z - (z - fhx),
    fxl = fhx - fxh;
  z = SPLIT * fhy;
  const fyh = z - (z - fhy),
    fyl = fhy - fyh;
  z = SPLIT * fhz;
  const fzh = z - (z - fhz),
    fzl = fhz - fzh;
  z = SPLIT * flx;
  const gxh = z - (z - flx),
    gxl = flx - gxh;
  z = SPLIT * fly;
  const gyh = z - (z - fly),
    gyl = fly - gyh;
  z = SPLIT * flz;
  const gzh = z - (z - flz),
    gzl = flz - gzh;
  z = SPLIT * dx;
  const dxh = z - (z - dx),
    dxl = dx - dxh;
  z = SPLIT * dy;
  const dyh = z - (z - dy),
    dyl = dy - dyh;
  z = SPLIT * dz;
  const dzh = z - (z - dz),
    dzl = dz - dzh;
  z = SPLIT * r;
  const rh = z - (z - r),
    rl = r - rh;
  // Size R²: fhᵢ² and R² (TwoProduct hi parts), summed exactly: acc + e1 + e2 + e3.
  const Sx = fhx * fhx,
    sx = fxl * fxl - (Sx - fxh * fxh - 2 * fxh * fxl);
  const Sy = fhy * fhy,
    sy = fyl * fyl - (Sy - fyh * fyh - 2 * fyh * fyl);
  const Sz = fhz * fhz,
    sz = fzl * fzl - (Sz - fzh * fzh - 2 * fzh * fzl);
  const rr = r * r,
    rrl = rl * rl - (rr - rh * rh - 2 * rh * rl);
  let acc = Sx + Sy;
  w = acc - Sx;
  const e1 = Sx - (acc - w) + (Sy - w);
  let b = acc;
  acc = b + Sz;
  w = acc - b;
  const e2 = b - (acc - w) + (Sz - w);
  b = acc;
  acc = b - rr;
  w = acc - b;
  const e3 = b - (acc - w) + (-rr - w);
  // 2fhᵢ·flᵢ = Pᵢ + pᵢ exactly (TwoProduct).
  const Px = fhx * flx,
    px = fxl * gxl - (Px - fxh * gxh - fxl * gxh - fxh * gxl);
  const Py = fhy * fly,
    py = fyl * gyl - (Py - fyh * gyh - fyl * gyh - fyh * gyl);
  const Pz = fhz * flz,
    pz = fzl * gzl - (Pz - fzh * gzh - fzl * gzh - fzh * gzl);
  // Size u·R²: the cascade (TwoSum into acc); its errors go to lo (in double), with their magnitudes.
  CT[0] = e1;
  CT[1] = e2;
  CT[2] = e3;
  CT[3] = sx;
  CT[4] = sy;
  CT[5] = sz;
  CT[6] = -rrl;
  CT[7] = 2 * Px;
  CT[8] = 2 * Py;
  CT[9] = 2 * Pz;
  let lo = 0,
    mag = 0;
  for (let k = 0; k < 10; k++) {
    const term = CT[k];
    b = acc;
    acc = b + term;
    w = acc - b;
    const err = b - (acc - w) + (term - w);
    lo += err;
    mag += Math.abs(err);
  }
  // Size u²·R²: 2pᵢ exact, flᵢ² rounded (u·flᵢ² each, counted).
  const qx = flx * flx,
    qy = fly * fly,
    qz = flz * flz;
  lo += 2 * px + 2 * py + 2 * pz + qx + qy + qz;
  mag += 2 * (Math.abs(px) + Math.abs(py) + Math.abs(pz)) + qx + qy + qz;
  // C = Cs + Cr (+ eC): the cascade renormalised (TwoSum), |Cr| ≤ u|Cs|.
  const Cs = acc + lo;
  w = Cs - acc;
  const Cr = acc - (Cs - w) + (lo - w);
  const eC = (NEAR_SUM * mag + u * (qx + qy + qz)) * BOUND_UP + UNDERFLOW_NEAR;
  // h = d·f: dᵢ·fhᵢ by TwoProduct, dᵢ·flᵢ in double (u·|dᵢflᵢ| each); the three hi parts by TwoSum.
  const Hx = dx * fhx,
    hx = dxl * fxl - (Hx - dxh * fxh - dxl * fxh - dxh * fxl);
  const Hy = dy * fhy,
    hy = dyl * fyl - (Hy - dyh * fyh - dyl * fyh - dyh * fyl);
  const Hz = dz * fhz,
    hz = dzl * fzl - (Hz - dzh * fzh - dzl * fzh - dzh * fzl);
  const Gx = dx * flx,
    Gy = dy * fly,
    Gz = dz * flz;
  let ha = Hx + Hy;
  w = ha - Hx;
  const h1 = Hx - (ha - w) + (Hy - w);
  b = ha;
  ha = b + Hz;
  w = ha - b;
  const h2 = b - (ha - w) + (Hz - w);
  const hlo = h1 + h2 + hx + hy + hz + Gx + Gy + Gz;
  const G = Math.abs(Gx) + Math.abs(Gy) + Math.abs(Gz);
  const hmag = Math.abs(h1) + Math.abs(h2) + Math.abs(hx) + Math.abs(hy) + Math.abs(hz) + G;
  const hs = ha + hlo;
  w = hs - ha;
  const hr = ha - (hs - w) + (hlo - w);
  const eh = (NEAR_SUM * hmag + u * G) * BOUND_UP + UNDERFLOW_NEAR;
  // The start, C/q with C to full precision; tame, so that no product below overflows.
  const t0 = Cs / q + 0;
  if (!(Math.abs(t0) < TAME_HI)) return;
  const A = dx * dx + dy * dy + dz * dz;
  // P(t₀) = C + 2h·t₀ + A·t₀²: 2hs·t₀ = 2(m + ml) exactly (TwoProduct), the rest in double.
  z = SPLIT * t0;
  const th = z - (z - t0),
    tl = t0 - th;
  z = SPLIT * hs;
  const hsh = z - (z - hs),
    hsl = hs - hsh;
  const m = hs * t0,
    ml = hsl * tl - (m - hsh * th - hsl * th - hsh * tl);
  const m2 = 2 * m;
  const s = Cs + m2;
  w = s - Cs;
  const es = Cs - (s - w) + (m2 - w);
  const hrt = 2 * (hr * t0);
  const at0 = A * t0;
  const at2 = at0 * t0;
  const P = s + (es + Cr + 2 * ml + hrt + at2);
  // |P − P̂|: C's and h's (through 2|t₀|) errors, 2hr·t₀'s product, A·t₀²'s γ(6), the lo sum's γ(4), the last sum's u.
  const at = Math.abs(t0);
  const errP =
    (eC +
      2 * at * eh +
      u * Math.abs(hrt) +
      NEAR_AT2 * at2 +
      NEAR_LO * (Math.abs(es) + Math.abs(Cr) + 2 * Math.abs(ml) + Math.abs(hrt) + at2) +
      u * Math.abs(P)) *
      BOUND_UP +
    UNDERFLOW_NEAR;
  // P′ = 2(h + A·t₀).
  const dP = 2 * (hs + (hr + at0));
  const errDP =
    2 * (eh + NEAR_DH * (Math.abs(hs) + Math.abs(hr)) + NEAR_DAT * Math.abs(at0)) * BOUND_UP + UNDERFLOW_NEAR;
  RT[2] = P;
  RT[3] = errP;
  RT[4] = dP;
  RT[5] = errDP;
  // t₀ on its root's side of the midpoint, certainly (and |P′| known within a quarter).
  if (!(side * dP > 4 * errDP)) return;
  const adP = Math.abs(dP);
  const xb = ((2 * (Math.abs(P) + errP)) / (adP - errDP)) * BOUND_UP;
  // One step, δ = −P̂·(1/P̂′), and t = fl(t₀ + δ) with its rounding exactly (TwoSum).
  const inv = 1 / dP;
  const delta = -P * inv;
  const t = t0 + delta;
  w = t - t0;
  const tErr = t0 - (t - w) + (delta - w);
  const ainvLo = Math.abs(inv) * (1 + 2 * (errDP / adP) + 2 * u);
  const E =
    ((A * A_UP * xb * xb + errP + Math.abs(delta) * errDP) * ainvLo + STEP_ROUND * Math.abs(delta)) * BOUND_UP +
    Math.abs(tErr) * ONE_UP +
    UNDERFLOW_NEAR;
  RT[0] = t + 0;
  RT[1] = E;
}

/**
 * Tier 2b alone, for tests of its certificate: the root on side σ of ray
 * x[i..] and sphere p[j..] (a line that meets it: real roots) from the start
 * Ĉ/q, into out (6 numbers) as [t, E, P̂(t₀), its bound, P̂′(t₀), its bound]
 * (t NaN when it cannot bound it). Any finite q ≠ 0 is a valid start.
 */
export function sphereNearRoot(
  x: Float64Array,
  i: number,
  p: Float64Array,
  j: number,
  side: 1 | -1,
  q: number,
  out: Float64Array,
): void {
  RIN[1] = side;
  RIN[2] = q;
  RT.fill(NaN);
  refineNear(x, i, p, j);
  for (let k = 0; k < 6; k++) out[k] = RT[k];
}

// Which tier decided, as the kernel records it per root.
const TIER_DOUBLE = 0,
  TIER_DD = 1;

/**
 * The division-free clear-miss filter: v = A·f − h·d = A·l, and v̂ᵢ =
 * fl(fl(Â f̂ᵢ) − fl(ĥ dᵢ)) is within γ(5)(A|f̂ᵢ| + H|dᵢ|) + u|v̂ᵢ| of vᵢ (Â's γ(3)
 * and f̂'s u, ĥ's γ(4), each product's rounding; H = Σ|dᵢf̂ᵢ| ≤ |d||f̂|), so |v̂ −
 * v| ≤ PERP_V·A|f̂| + u|v̂| with PERP_V = 2γ(5). |l| > R is then certain when
 * |v̂|(1 − u) > A(R + PERP_V·F), F ≥ |f̂|; squared, Q = fl(Σv̂ᵢ²) ≥ |v̂|²(1 −
 * γ(3)), A ≤ Â(1 + γ(3)), and the right side's and the left's roundings (F's
 * four, the sum, two products, the square): Q·V_MISS_SCALE > fl((Â(R +
 * PERP_V·F))²).
 */
const PERP_V = 2 * gamma(5);
const V_MISS_SCALE = ((1 - u) ** 2 * (1 - gamma(3)) * (1 - gamma(10))) / (1 + gamma(3)) ** 2;
/** F = (ff + 1)/2·(1 + γ(4)) ≥ |f̂| (AM–GM and |f̂|² ≤ ff(1 + γ(4))), times PERP_V. */
const PERP_V_CHEAP = PERP_V * (1 + gamma(4)) * 0.5;
/** Rays per block: the filter's survivors are listed, then decided one by one. */
const BLOCK = 256;
const SURVIVORS = new Int32Array(BLOCK);
const SLOW = new Int32Array(BLOCK);
/** lowParts' result: f's and a·d's rounding per component (module scratch; 0 when tier 1 does not compensate). */
const LOW = new Float64Array(3);
/**
 * residualBound's factor of S, its terms summed: the squares' sum (P_SQUARES),
 * δ²'s (P_SECOND), and what compensation leaves (TP_S) or the roundings
 * themselves (P_EPS_RAW). Summed in double, the constant may round down by
 * one u, within BOUND_UP's count.
 */
const tier1Eps = (compensate: boolean) => P_SQUARES + P_SECOND + (compensate ? TP_S : P_EPS_RAW);
/**
 * The smallest maxUlps for which pass 2 (tier 1 without a branch) runs. It
 * pays where tier 1 certifies most hits; below, the hits it refuses have their
 * tier-1 arithmetic done twice. Tier 1 (compensated) certifies 30% of the
 * benchmark scene's hits at 1 ulp, 71% at 2, 96% at 4; robust/stable with the
 * pass and without (measured, one process each): 0.18 and 0.20 at 1 ulp, 0.27
 * and 0.26 at 2, 0.36 and 0.31 at 3.
 */
const FAST_FROM = 2;
/**
 * The kernel's parameters for sphereOne, set once per call by sphereRobust:
 * [tMin, tMax, acceptance factor, compensate (1 or 0), tier 1's epsS, epsM]
 * (doubles passed as arguments would be boxed).
 */
const PARAMS = new Float64Array(6);
/**
 * The last sphereRobust call's counts, for tests of its passes: [rays, pass 1's
 * survivors (not certainly missed), hits certified by pass 2]. Written once
 * per block of BLOCK rays, not per ray.
 */
const COUNTS = new Int32Array(3);
/** [rays, pass 1's survivors, pass 2's certified hits] of the last sphereRobust call. */
export function sphereRobustCounts(): [number, number, number] {
  return [COUNTS[0], COUNTS[1], COUNTS[2]];
}

export function sphereRobust(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  s?: SphereSteps,
  maxUlps: number = DEFAULT_MAX_ULPS,
): number {
  PARAMS[0] = tMin;
  PARAMS[1] = tMax;
  PARAMS[2] = acceptFactor(checkMaxUlps(maxUlps));
  const compensate = maxUlps < COMPENSATE_BELOW;
  PARAMS[3] = compensate ? 1 : 0;
  PARAMS[4] = tier1Eps(compensate);
  PARAMS[5] = compensate ? TP_M : P_EPS_RAW;
  const accept = PARAMS[2],
    epsS = PARAMS[4],
    epsM = PARAMS[5];
  // Not compensating, tier 1's residual takes no correction (residualBound adds 2ŵ·LOW).
  if (!compensate) LOW.fill(0);
  // A trace (steps) runs the full path, the filter skipped.
  const all = s !== undefined ? 1 : 0;
  const fast = maxUlps >= FAST_FROM;
  let hits = 0;
  COUNTS[0] = n;
  COUNTS[1] = 0;
  COUNTS[2] = 0;
  for (let base = 0; base < n; base += BLOCK) {
    const end = Math.min(n, base + BLOCK);
    let count = 0;
    // Pass 1, branch-free: a ray survives unless its line certainly passes outside
    // (NaN or ∞ inputs compare false and survive, for sphereOne to reject).
    for (let k = base, i = 6 * base, j = 4 * base; k < end; k++, i += 6, j += 4) {
      const dx = rays[i + 3],
        dy = rays[i + 4],
        dz = rays[i + 5];
      const fx = rays[i] - spheres[j],
        fy = rays[i + 1] - spheres[j + 1],
        fz = rays[i + 2] - spheres[j + 2];
      const r = spheres[j + 3];
      const A = dx * dx + dy * dy + dz * dz;
      const h = dx * fx + dy * fy + dz * fz;
      const ff = fx * fx + fy * fy + fz * fz;
      const vx = A * fx - h * dx,
        vy = A * fy - h * dy,
        vz = A * fz - h * dz;
      const Q = vx * vx + vy * vy + vz * vz;
      const reach = A * (r + PERP_V_CHEAP * (ff + 1));
      out[k] = Infinity;
      SURVIVORS[count] = k;
      count += bit(!(Q * V_MISS_SCALE > reach * reach)) | all;
    }
    COUNTS[1] += count;
    // A trace: sphereOne on every ray (it fills the steps). Below FAST_FROM ulps, too.
    if (all === 1 || !fast) {
      for (let c = 0; c < count; c++) hits += sphereOne(rays, spheres, out, SURVIVORS[c], s);
      continue;
    }
    // Pass 2, without a branch: tier 1 on the survivors' front root (ĥ < 0, stable's
    // C/q), every value as sphereOne computes it, so a ray certified here has the t
    // sphereOne gives it (robust-certificates.test.ts holds the two together at the
    // acceptance threshold). The rest (not tame, near tangency, a miss, the origin
    // inside or past the sphere, a bound too wide) go on to sphereOne, which
    // overwrites out[k]. A branch per survivor cost more than the arithmetic it
    // saves (the benchmark's scene, maxUlps 64: robust/stable 0.42 with sphereOne
    // per survivor, 0.46 with this pass taking a branch, 0.51–0.54 without).
    let slow = 0;
    for (let c = 0; c < count; c++) {
      const k = SURVIVORS[c];
      const i = 6 * k,
        j = 4 * k;
      const dx = rays[i + 3],
        dy = rays[i + 4],
        dz = rays[i + 5];
      const r = spheres[j + 3];
      const fx = rays[i] - spheres[j],
        fy = rays[i + 1] - spheres[j + 1],
        fz = rays[i + 2] - spheres[j + 2];
      const A = dx * dx + dy * dy + dz * dz;
      const h = dx * fx + dy * fy + dz * fz;
      const ff = fx * fx + fy * fy + fz * fz;
      const rr = r * r;
      const tame =
        bit(A > TAME_LO) & bit(A < TAME_HI) & bit(ff < TAME_HI) & bit(rr > TAME_LO) & bit(rr < TAME_HI) & bit(r > 0);
      const kk = h / A;
      const lx = fx - kk * dx,
        ly = fy - kk * dy,
        lz = fz - kk * dz;
      const l = Math.sqrt(lx * lx + ly * ly + lz * lz);
      const el = PERP_F_CHEAP * (ff + 1) + PERP_L * l;
      const discQ = A * (r - l) * (r + l);
      const sq = Math.sqrt(discQ);
      const q = sq - h;
      const C = ff - rr;
      const agLo = 2 * sq * GAP_LO;
      const a = C / q + 0;
      if (compensate) lowParts(rays, i, spheres, j, a);
      const e = residualBound(a, -1, fx, fy, fz, dx, dy, dz, A, rr, agLo, epsS, epsM);
      // NaN (the line passes outside: √ of a negative) compares false: not certified.
      const cert =
        tame &
        bit(Math.abs(r - l) > GAP_MARGIN * el) &
        bit(l < r) &
        bit(h < 0) &
        bit(a - e > tMin) &
        bit(a + e < tMax) &
        bit(e <= accept * (Math.abs(a) - e));
      out[k] = a;
      SLOW[slow] = k;
      slow += cert ^ 1;
      hits += cert;
    }
    COUNTS[2] += count - slow;
    // Pass 3: the undecided, one by one.
    for (let c = 0; c < slow; c++) hits += sphereOne(rays, spheres, out, SLOW[c], s);
  }
  return hits;
}

/**
 * Tier 1's compensated residual (TP_S): LOW[i] = gᵢ = fl(flᵢ + perrᵢ) for ray i
 * and sphere j at the root a, flᵢ f = e − c's rounding (Knuth's TwoSum) and
 * perrᵢ a·dᵢ's (Dekker's TwoProduct with Veltkamp's split; exact for the tame
 * magnitudes tier 1 takes, |a| < 2⁹⁹⁶, but for underflow: TP_S). Called by residualBound's
 * callers, not by it: inside it, residualBound grew past what V8 inlines
 * (measured: the batch's pass 2 ran 3× slower), and a double passed to a call
 * V8 does not inline is boxed.
 */
function lowParts(rays: Float64Array, i: number, spheres: Float64Array, j: number, a: number): void {
  let z = SPLIT * a;
  const ah = z - (z - a),
    al = a - ah;
  for (let c = 0; c < 3; c++) {
    const e = rays[i + c],
      n = -spheres[j + c],
      d = rays[i + 3 + c];
    const f = e + n,
      b = f - e;
    z = SPLIT * d;
    const h = z - (z - d),
      l = d - h,
      p = a * d;
    LOW[c] = e - (f - b) + (n - b) + (al * l - (p - ah * h - al * h - ah * l));
  }
}

/**
 * Tier 1's certificate for stable's root a on side σ (module comment, tier 1):
 * E with |a − t*| ≤ E, or NaN when σ·d·w does not put a on its root's side of
 * the midpoint; agLo > 0 (the caller's to check). ŵ = fl(f̂ + fl(a·d)), so w = f + a·d = ŵ + fl + ε with |εᵢ| ≤
 * u(|fl(a·dᵢ)| + |ŵᵢ|); P = |w|² − R² and d·w from it. With `compensate`
 * f = e − c's rounding and a·d's are added back (LOW, from lowParts: TP_S),
 * else counted (P_EPS_RAW). Small enough for V8 to inline into both callers, so
 * its arguments are not boxed (measured: the batch's pass 2 as fast as with
 * the lines written out; with f's TwoSum inside, too large to inline, it
 * ran 1.5× slower). Check with node --trace-turbo-inlining after a change.
 */
function residualBound(
  a: number,
  side: number,
  fx: number,
  fy: number,
  fz: number,
  dx: number,
  dy: number,
  dz: number,
  A: number,
  rr: number,
  agLo: number,
  epsS: number,
  epsM: number,
): number {
  const wx = fx + a * dx,
    wy = fy + a * dy,
    wz = fz + a * dz;
  const S = wx * wx + wy * wy + wz * wz;
  const Pm = S - rr;
  const P = Pm + 2 * (wx * LOW[0] + wy * LOW[1] + wz * LOW[2]);
  const mx = dx * wx,
    my = dy * wy,
    mz = dz * wz;
  const sd = side * (mx + my + mz);
  const M = Math.abs(mx) + Math.abs(my) + Math.abs(mz);
  const at = Math.abs(a);
  // |P − P̂|: R²'s rounding u·rr, the subtraction's and the last sum's; epsS·S
  // (tier1Eps: the squares' sum, δ²'s S part, and what compensation leaves or
  // the roundings themselves) and epsM·|a|M (Σ|ŵᵢ||pᵢ| ≤ |a|·M); δ²'s other
  // part, P_SECOND·a²A; underflow, UNDERFLOW_1.
  const errP =
    (u * (rr + Math.abs(Pm) + Math.abs(P)) + epsS * S + epsM * (at * M) + P_SECOND * (at * at * A) + UNDERFLOW_1) *
    BOUND_UP;
  // |d·w − fl(Σmᵢ)| ≤ DOT_SUM·M + DOT_EPS·(|a|A + M).
  const errDot = (DOT_SUM * M + DOT_EPS * (at * A + M) + UNDERFLOW) * BOUND_UP;
  // σ·d·w > 0 puts a on its root's side of the midpoint, and then |x| = 2|P|/(σP′ + A·g)
  // for x = a − t*, the denominator at least 2(σ d̂·ŵ − errDot) + A·g.
  // (0/0, not the global NaN: V8 boxes a global read in either branch, measured in the kernels.)
  return sd > errDot ? ((2 * (Math.abs(P) + errP)) / ((2 * (sd - errDot) + agLo) * DEN_DOWN)) * BOUND_UP : 0 / 0;
}

/** Ray k against sphere k, robust (tiers 1–3 above), with PARAMS; writes out[k] and returns 1 for a hit. */
function sphereOne(rays: Float64Array, spheres: Float64Array, out: Float64Array, k: number, s?: SphereSteps): number {
  const i = 6 * k,
    j = 4 * k;
  const tMin = PARAMS[0],
    tMax = PARAMS[1],
    accept = PARAMS[2];
  const compensate = PARAMS[3] === 1;
  const epsS = PARAMS[4],
    epsM = PARAMS[5];
  const steps = s !== undefined;
  const dx = rays[i + 3],
    dy = rays[i + 4],
    dz = rays[i + 5];
  const r = spheres[j + 3];
  const fx = rays[i] - spheres[j],
    fy = rays[i + 1] - spheres[j + 1],
    fz = rays[i + 2] - spheres[j + 2];
  const A = dx * dx + dy * dy + dz * dz;
  const h = dx * fx + dy * fy + dz * fz;
  const ff = fx * fx + fy * fy + fz * fz;
  const rr = r * r;
  // The inputs valid and tame at once: an infinite or NaN coordinate makes A, |f|²
  // or R² infinite or NaN, and every comparison with NaN is false; r > 0 is the
  // rest of validity. Outside, exact decides (and says invalid input misses).
  const tame = A > TAME_LO && A < TAME_HI && ff < TAME_HI && rr > TAME_LO && rr < TAME_HI && r > 0;
  let t = Infinity;
  let E = NaN;
  let tier = TIER_DOUBLE;
  let toExact = !tame;
  let t0 = NaN,
    t1 = NaN;
  let l = NaN,
    discQ = NaN;
  if (tame) {
    const kk = h / A;
    const lx = fx - kk * dx,
      ly = fy - kk * dy,
      lz = fz - kk * dz;
    l = Math.sqrt(lx * lx + ly * ly + lz * lz);
    discQ = A * (r - l) * (r + l);
    // ε_l with F = (ff + 1)/2 when R − l̂ clears it GAP_MARGIN times (then it decides the
    // line and brackets the gap), else with |f| itself.
    let el = PERP_F_CHEAP * (ff + 1) + PERP_L * l;
    if (!(Math.abs(r - l) > GAP_MARGIN * el)) el = PERP_F_ROOT * Math.sqrt(ff) + PERP_L * l;
    if (!(Math.abs(r - l) > el)) toExact = true;
    else if (l < r) {
      // Stable's roots: q = −(h + sign(h)√discQ) never cancels; the smaller root is one
      // division (AC ≤ q², so C/q ≤ q/A when q > 0), the larger formed only when needed.
      const sq = Math.sqrt(discQ);
      const q = h >= 0 ? -(h + sq) : sq - h;
      const C = ff - rr;
      // A·g from tier 1's bracket when R − l̂ clears GAP_MARGIN·ε_l, else 0 (then tier 1
      // certifies nothing: tier 2 brackets g itself).
      const agLo = r - l > GAP_MARGIN * el ? 2 * sq * GAP_LO : 0;
      // The smaller root, then the larger only when the smaller is before tMin.
      for (let side = -1; side <= 1; side += 2) {
        const start = (side < 0 === h >= 0 ? q / A : C / q) + 0;
        let a = start;
        // (agLo = 0: no bracket on the gap, tier 1 certifies nothing.)
        if (compensate) lowParts(rays, i, spheres, j, start);
        let e = agLo > 0 ? residualBound(start, side, fx, fy, fz, dx, dy, dz, A, rr, agLo, epsS, epsM) : 0 / 0;
        // Tier 2 only when tier 1's bound decides nothing.
        if (!(e <= accept * (Math.abs(a) - e) || a + e < tMin || a - e > tMax)) {
          // Tier 2's bracket on the gap from the tighter ε_l: the cheap F = (ff + 1)/2 is
          // far above |f| off the unit scale (at |f| = 10⁶ it is 5·10¹¹), and a bracket
          // made from it is too wide to certify t there (measured: on the benchmark's
          // scene scaled by 10⁶, exact decided two thirds of the hits, robust ran at 0.04×
          // stable's throughput). Both forms bound |l̂ − |l||; tier 2 takes the smaller.
          prepRefine(A, sq, Math.min(el, PERP_F_ROOT * Math.sqrt(ff) + PERP_L * l), r, l);
          RIN[0] = start;
          RIN[1] = side;
          refine(rays, i, spheres, j);
          a = RT[0];
          e = RT[1];
          tier = TIER_DD;
        }
        // The root nearest the origin (stable's C/q) when neither tier decided it: tier 2b.
        if (
          side > 0 === h >= 0 &&
          !(a - e > tMax || a + e < tMin || (a - e > tMin && a + e < tMax && e <= accept * (Math.abs(a) - e)))
        ) {
          RIN[1] = side;
          RIN[2] = q;
          refineNear(rays, i, spheres, j);
          a = RT[0];
          e = RT[1];
          tier = TIER_DD;
        }
        if (side < 0) t0 = a;
        else t1 = a;
        if (a !== a) toExact = true;
        else if (a - e > tMax) {
          // this root beyond tMax, and the larger with it: a miss
        } else if (a + e < tMin) {
          // before tMin: the larger root decides (after it, a miss)
          if (side < 0) continue;
        } else if (a - e > tMin && a + e < tMax && e <= accept * (Math.abs(a) - e)) {
          t = a;
          E = e;
        } else toExact = true;
        break;
      }
      // A trace shows both roots; the larger one, when it did not decide, as stable computed it.
      if (steps && t1 !== t1) t1 = (h >= 0 ? C / q : q / A) + 0;
    }
    // else: certified miss, the line passes outside
  }
  if (toExact) {
    // Tier 3: exact (fills the steps with exact's numbers); a correctly rounded t is
    // within half an ulp of the root.
    t = sphereExactOne(rays, i, spheres, j, tMin, tMax, s);
    if (steps) {
      s.decidedBy = 'exact';
      s.tBound = t === Infinity ? NaN : roundedBound(t);
    }
  } else if (steps) {
    s.decidedBy = tier === TIER_DD ? 'double-double' : 'double';
    s.tBound = t === Infinity ? NaN : E;
    s.A = A;
    s.B = 2 * h;
    s.C = ff - rr;
    s.discriminant = 4 * discQ;
    s.perpDistance = l;
    s.t0 = t0;
    s.t1 = t1;
  }
  out[k] = t;
  return t === Infinity ? 0 : 1;
}

/**
 * Tier 2's inputs beside t0 and σ: A, 1/A and the gap's bracket. The gap
 * g = 2√((R − |l|)(R + |l|)/A) moves by at most a factor 1 ± ε_l/(R − l̂) with
 * |l|; the computed g = 2·sq·(1/A) carries γ(5) more (A's γ(3) under the root
 * and 1/A's and the product's roundings), slackened to γ(10).
 */
function prepRefine(A: number, sq: number, el: number, r: number, l: number): void {
  const invA = 1 / A;
  const g = 2 * sq * invA;
  const rel = (el / (r - l)) * G2_UP;
  RIN[3] = A;
  RIN[4] = invA;
  RIN[5] = g * (1 - rel) * (1 - GAP_DD);
  RIN[6] = g * (1 + rel) * (1 + GAP_DD);
}

/** The spacing of the doubles just above |t| (2⁻¹⁰⁷⁴ among the subnormals): one ulp of t. */
export function ulpOf(t: number): number {
  const a = Math.abs(t);
  if (!(a < Infinity)) return NaN;
  if (a < 2 ** -1022) return 2 ** -1074;
  // 2^⌊log₂ a⌋, corrected for Math.log2's rounding at the binade's ends (it
  // returns 1024 just below 2^1024).
  let p = 2 ** Math.min(Math.floor(Math.log2(a)), 1023);
  if (p > a) p /= 2;
  else if (p < 2 ** 1023 && 2 * p <= a) p *= 2;
  return p * 2 ** -52;
}

/**
 * The bound of a correctly rounded t: half an ulp, or the smallest subnormal
 * where half of one is not a double.
 */
export const roundedBound = (t: number) => Math.max(0.5 * ulpOf(t), 2 ** -1074);
