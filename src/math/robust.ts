// robust sphere: as accurate as `exact` everywhere, and far cheaper on
// ordinary rays. Tiers, each certifying what it returns with a counted error
// bound (pbrt's γ(n) = n·u/(1 − n·u), u = 2⁻⁵³):
//
// 1. double, the stable path: the line's verdict is certain when
//    |R − |l|| > γ(24)·(|f| + R) (|l|'s error, counted in fuzz-shared.ts);
//    most misses end here. The same bound brackets the gap between the roots,
//    g = 2√(R² − |l|²)/|d|.
// 2. one Newton step on P(t) = |f + t d|² − R² from stable's root, with the
//    residual evaluated almost error-free: f = e − c by TwoSum, t·d by
//    Dekker/Veltkamp TwoProduct (JavaScript has no FMA), w = f + t d as a
//    double-double, |w|² − R² summed with TwoSum (Knuth's TwoSum, Dekker's
//    TwoProduct with Veltkamp's 2^27 + 1 split, as in Shewchuk 1997, "Adaptive
//    precision floating-point arithmetic"; written out inline, each factor
//    split once: helpers writing their results to a shared array halved the
//    triangle's tier 2, measured). For a quadratic the step
//    is exact up to A·x²/|P′| (x the start's distance to the root, bounded
//    from P′ = A(2x ∓ g) and the gap's bracket) plus P's and P′'s evaluation
//    errors over |P′|, all counted. t is kept when the total E satisfies
//    E ≤ 3u(|t| − E) (then it is within 4 ulps of the correctly rounded
//    root) and tMin, tMax are clear of it by E. Only the root that decides
//    the verdict is refined (both when a trace wants them).
// 3. exact (exact.ts) when neither certifies: tangents, grazes tighter than
//    the bounds, roots at tMin or tMax, and inputs beyond ±1e±100 (or with
//    d·d outside the double range), where the relative bounds stop holding.
//
// Stated bound (tests/stability, fuzz-spheres): the verdict is exact's on
// every input and t is within 4 ulps of the correctly rounded root.

import { sphereExactOne } from './exact';
import { validBits } from './sphere';
import type { SphereSteps } from './types';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const G24 = gamma(24);
const U2 = u * u;
const K = 1 + 16 * u;
/** Veltkamp's splitting constant 2^27 + 1: x = hi + lo with 26-bit halves whose products are exact. */
const SPLIT = 134217729;

/** Magnitudes where the relative bounds hold: no underflow or overflow in squares and products. */
const tame = (x: number) => x === 0 || (Math.abs(x) > 1e-100 && Math.abs(x) < 1e100);

/** refine()'s inputs [t0, A, 1/A, gLo, gHi] and result [t, E], t NaN when uncertain (module scratch: no allocation per ray). */
const RIN = new Float64Array(5);
const RT = new Float64Array(2);

/**
 * One certified Newton step from t0 towards the root on side `side` (−1 the
 * smaller, +1 the larger), for the ray e + t d and the sphere (c, r), with the
 * gap between the roots g ∈ [gLo, gHi]. Writes t and its bound E to RT, or
 * NaN when it cannot certify.
 */
function refine(x: Float64Array, i: number, prim: Float64Array, j: number, side: number): void {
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
    A = RIN[1],
    invA = RIN[2],
    gLo = RIN[3],
    gHi = RIN[4];
  RT[0] = NaN;
  if (!tame(t0)) return;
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
  // w = f + t0·d per component, as wh + wl (wl within εw of the rest).
  let p = t0 * dx;
  let pl = tl * dxl - (p - th * dxh - tl * dxh - th * dxl);
  const wx = fhx + p;
  w = wx - fhx;
  const wxl = fhx - (wx - w) + (p - w) + flx + pl;
  const ex = 2.01 * U2 * (Math.abs(wx) + Math.abs(fhx) + Math.abs(p)) + 1e-300;
  p = t0 * dy;
  pl = tl * dyl - (p - th * dyh - tl * dyh - th * dyl);
  const wy = fhy + p;
  w = wy - fhy;
  const wyl = fhy - (wy - w) + (p - w) + fly + pl;
  const ey = 2.01 * U2 * (Math.abs(wy) + Math.abs(fhy) + Math.abs(p)) + 1e-300;
  p = t0 * dz;
  pl = tl * dzl - (p - th * dzh - tl * dzh - th * dzl);
  const wz = fhz + p;
  w = wz - fhz;
  const wzl = fhz - (wz - w) + (p - w) + flz + pl;
  const ez = 2.01 * U2 * (Math.abs(wz) + Math.abs(fhz) + Math.abs(p)) + 1e-300;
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
  const errP =
    u * Math.abs(P) +
    13 * u * lo +
    2.02 * (Math.abs(wx) * ex + Math.abs(wy) * ey + Math.abs(wz) * ez) +
    1.01 * (wxl * wxl + wyl * wyl + wzl * wzl + ex * ex + ey * ey + ez * ez) +
    1e-300;
  // P′ = 2 w·d in double.
  const dP = 2 * (wx * dx + wy * dy + wz * dz);
  const errDP =
    2 *
      (4.01 * u * (Math.abs(wx * dx) + Math.abs(wy * dy) + Math.abs(wz * dz)) +
        1.01 * (Math.abs(wxl * dx) + Math.abs(wyl * dy) + Math.abs(wzl * dz)) +
        1.01 * (ex * Math.abs(dx) + ey * Math.abs(dy) + ez * Math.abs(dz))) +
    1e-300;
  // The start's side: P′ < 0 before the midpoint (the smaller root), > 0 after.
  if (!(side * dP > 4 * errDP)) return;
  const adP = Math.abs(dP);
  const dLo = adP - errDP;
  // x = t0 − root: P′/A = 2x − g (smaller root) or 2x + g (larger), so |x| ≤ bracket/2.
  // (invA = fl(1/A) is within u of 1/A: the 6u margins cover it and the products.)
  const qLo = dLo * invA * (1 - 6 * u),
    qHi = (adP + errDP) * invA * (1 + 6 * u);
  const xb = 0.5 * Math.max(Math.abs(qHi - gLo), Math.abs(gHi - qLo)) * K;
  if (!(4 * xb < gLo)) return;
  // One division: δ = −P·(1/P′) (two roundings, counted as 2u|δ|), and 1/(|P′| − errP′)
  // ≤ |1/P′|(1 + u)/(1 − ε) ≤ |1/P′|(1 + 2ε + 2u) for ε = errP′/|P′| < ¼ (the side test above).
  const inv = 1 / dP;
  const delta = -P * inv;
  const t = t0 + delta;
  const ainvLo = Math.abs(inv) * (1 + 2 * (errDP / adP) + 2 * u);
  // Newton's own remainder A x²/P′, then P's and P′'s errors through the step.
  const E =
    ((A * xb * xb + errP + Math.abs(delta) * errDP) * ainvLo + 2 * u * Math.abs(delta) + u * Math.abs(t)) * K + 1e-290;
  if (!(E <= 3 * u * (Math.abs(t) - E))) return;
  RT[0] = t + 0;
  RT[1] = E;
}

export function sphereRobust(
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
    const ox = rays[i],
      oy = rays[i + 1],
      oz = rays[i + 2];
    const dx = rays[i + 3],
      dy = rays[i + 4],
      dz = rays[i + 5];
    const cx = spheres[j],
      cy = spheres[j + 1],
      cz = spheres[j + 2],
      r = spheres[j + 3];
    // Tier 1: stable in double.
    const fx = ox - cx,
      fy = oy - cy,
      fz = oz - cz;
    const A = dx * dx + dy * dy + dz * dz;
    const h = dx * fx + dy * fy + dz * fz;
    const ff = fx * fx + fy * fy + fz * fz;
    const rr = r * r;
    const C = ff - rr;
    const kk = h / A;
    const lx = fx - kk * dx,
      ly = fy - kk * dy,
      lz = fz - kk * dz;
    const l2 = lx * lx + ly * ly + lz * lz;
    // Magnitudes where the relative bounds hold (underflow elsewhere errs by under
    // 1e-300, far below R·γ(24)); else exact decides.
    const scaled = A > 1e-100 && A < 1e100 && ff < 1e100 && rr > 1e-100 && rr < 1e100;
    // A clear miss stops before the square roots: |l̂ − |l|| ≤ γ(24)(|f| + R) ≤ γ(24)(|f|² + 1 + R),
    // and l2 > (R + that)²(1 + 8u) puts fl(√l2), hence |l|, beyond R. (An infinite input
    // may stop here too: it is a miss either way; NaN compares false and goes on.)
    const elCheap = G24 * (ff + 1 + r);
    if (scaled && s === undefined && l2 > (r + elCheap) * (r + elCheap) * (1 + 8 * u)) {
      out[k] = Infinity;
      continue;
    }
    // Every input finite and r > 0 (the kernels' shared validity test; A > 0 is in `scaled`).
    const inRange = scaled && validBits(ox, oy, oz, cx, cy, cz, r, A) === 1;
    let t = Infinity;
    let toExact = !inRange;
    let t0 = NaN,
      t1 = NaN;
    let l = NaN,
      discQ = NaN;
    if (inRange) {
      l = Math.sqrt(l2);
      discQ = A * (r - l) * (r + l);
      // |l|'s bound: the cheap one above when it certifies, else the tighter γ(24)(|f| + R).
      let el = elCheap;
      if (!(Math.abs(r - l) > el)) el = G24 * (Math.sqrt(ff) + r);
      if (!(Math.abs(r - l) > el)) toExact = true;
      else if (l < r) {
        // Stable's roots, to start Newton from.
        const sq = Math.sqrt(discQ);
        const q = h >= 0 ? -(h + sq) : sq - h;
        // AC ≤ q², so C/q ≤ q/A when q > 0 (h < 0) and the reverse when q < 0: the
        // smaller root is one division; the larger is formed only when needed.
        const lo0 = (h >= 0 ? q / A : C / q) + 0;
        // The gap between the roots, g = 2√((R − |l|)(R + |l|)/A) = 2√discQ/A for the
        // exact |l|, bracketed by |l|'s bound: g moves by at most a factor 1 ± el/(R − |l|).
        const invA = 1 / A;
        const g = 2 * sq * invA; // two roundings more than 2√discQ/A: inside the 10u below
        const rel = el / (r - l);
        const gLo = g * (1 - rel) * (1 - 10 * u),
          gHi = g * (1 + rel) * (1 + 10 * u);
        // The smaller root first; the larger only when the smaller is before tMin (or for a trace).
        RIN[0] = lo0;
        RIN[1] = A;
        RIN[2] = invA;
        RIN[3] = gLo;
        RIN[4] = gHi;
        refine(rays, i, spheres, j, -1);
        const a0 = RT[0],
          E0 = RT[1];
        let a1 = NaN,
          E1 = NaN;
        const needHi = s !== undefined || a0 + E0 < tMin;
        if (a0 === a0 && needHi) {
          const hi0 = (h >= 0 ? C / q : q / A) + 0;
          RIN[0] = hi0;
          refine(rays, i, spheres, j, 1);
          a1 = RT[0];
          E1 = RT[1];
        }
        if (a0 !== a0 || (needHi && a1 !== a1)) toExact = true;
        else if (a0 - E0 >= tMin && a0 + E0 <= tMax) t = a0;
        else if (a0 - E0 > tMax) t = Infinity;
        else if (a0 + E0 < tMin) {
          if (a1 - E1 >= tMin && a1 + E1 <= tMax) t = a1;
          else if (!(a1 + E1 < tMin || a1 - E1 > tMax)) toExact = true;
        } else toExact = true;
        t0 = a0;
        t1 = a1;
      }
      // else: certified miss, the line passes outside
    }
    if (toExact) {
      // Tier 3: exact (fills the steps with exact's numbers).
      t = sphereExactOne(rays, i, spheres, j, tMin, tMax, s);
      if (s !== undefined) s.decidedBy = 'exact';
    } else if (s !== undefined) {
      s.decidedBy = t0 === t0 ? 'double-double' : 'double';
      s.A = A;
      s.B = 2 * h;
      s.C = C;
      s.discriminant = 4 * discQ;
      s.perpDistance = l;
      s.t0 = t0;
      s.t1 = t1;
    }
    out[k] = t;
    if (t !== Infinity) hits++;
  }
  return hits;
}
