// robust: as accurate as `exact` everywhere, nearly as fast as `stable` on
// ordinary rays. An adaptive scheme in three tiers, each certifying what it
// returns with a counted error bound (pbrt's γ(n) = n·u/(1 − n·u), u = 2⁻⁵³):
//
// 1. double, the stable path: the line's verdict is certain when
//    |R − |l|| > γ(24)·(|f| + R) (|l|'s error, counted in fuzz-shared.ts);
//    most misses end here.
// 2. double-double (dd.ts: TwoSum, Dekker/Veltkamp TwoProduct — no FMA in
//    JavaScript): the coefficients A, h = d·f and C = f·f − R² to ~106 bits
//    from the error-free f = e − c, then one Newton step on
//    P(t) = At² + 2ht + C from stable's root. For a quadratic the step's error
//    is exactly |P̂ − P|/|P′| + A·δ²/|P′| (+ P′'s own rounding), all counted;
//    the root is kept when that bound is under 2 ulps of t and clear of tMin
//    and tMax, so t is within 2.5 ulps of the correctly rounded root.
// 3. exact (exact.ts) when neither certifies: tangents, grazes tighter than
//    the bounds, roots at tMin, inputs beyond ±1e±100 where the relative
//    bounds stop holding.
//
// Stated bound (tests/stability): the verdict equals exact's and t is within
// 4 ulps of the correctly rounded root on every hard-case family.

import { DD, ddAdd, ddMul, twoProd, twoSum } from './dd';
import { sphereExactOne } from './exact';
import { validBits } from './sphere';
import type { SphereSteps } from './types';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const G24 = gamma(24);
const U2 = u * u;

/** Magnitudes where the relative bounds hold: no underflow or overflow in squares and products. */
const tame = (x: number) => x === 0 || (Math.abs(x) > 1e-100 && Math.abs(x) < 1e100);

/** The current ray's double-double coefficients, for refine() (module scratch: no closure per ray). */
const R = { Ah: 0, Al: 0, hh: 0, hl: 0, Ch: 0, Cl: 0, A: 0, h: 0, hAbs: 0, cAbs: 0, tMin: 0, tMax: 0, certain: true };

/**
 * One Newton step on P(t) = At² + 2ht + C from tt, with P evaluated in
 * double-double; clears R.certain unless the result is provably within 2
 * ulps of the root and clear of tMin and tMax.
 */
function refine(tt: number): number {
  // P(t) = (A t + 2h) t + C in double-double; P'(t) = 2(A t + h) in double.
  ddMul(R.Ah, R.Al, tt, 0);
  ddAdd(DD[0], DD[1], 2 * R.hh, 2 * R.hl);
  ddMul(DD[0], DD[1], tt, 0);
  ddAdd(DD[0], DD[1], R.Ch, R.Cl);
  const P = DD[0] + DD[1];
  const dP = 2 * (R.A * tt + R.h);
  const delta = -P / dP;
  const next = tt + delta;
  // |P̂ − P| ≤ 64u²·(A t² + 2|h|abs|t| + |C|abs), with slack for the ~10 double-double
  // operations; P′'s relative error ≤ γ(6)·(A|t| + |h|abs)/|A t + h|; A δ²/|P′| is the
  // step's own (exact, for a quadratic) remainder.
  const at = Math.abs(tt);
  const errP = 64 * U2 * (R.A * at * at + 2 * R.hAbs * at + R.cAbs);
  const relDP = (gamma(6) * (R.A * at + R.hAbs)) / Math.abs(R.A * tt + R.h);
  const adP = Math.abs(dP);
  const bound = errP / adP + (R.A * delta * delta) / adP + (Math.abs(delta) * relDP) / (1 - relDP);
  const ulp = Math.abs(next) * 2 * u || Number.MIN_VALUE;
  if (!(bound <= 2 * ulp) || !(relDP < 0.5)) R.certain = false;
  if (Math.abs(next - R.tMin) <= bound + ulp || Math.abs(next - R.tMax) <= bound + ulp) R.certain = false;
  return next + 0;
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
    const C = ff - r * r;
    const kk = h / A;
    const lx = fx - kk * dx,
      ly = fy - kk * dy,
      lz = fz - kk * dz;
    const l = Math.sqrt(lx * lx + ly * ly + lz * lz);
    const discQ = A * (r - l) * (r + l);
    const fl = Math.sqrt(ff);
    const ok = validBits(ox, oy, oz, cx, cy, cz, r, A) === 1;
    const tameAll = tame(A) && tame(ff) && tame(r * r) && tame(h) && tame(fl);
    const lineCertain = ok && tameAll && Math.abs(r - l) > G24 * (fl + r);
    let t = Infinity;
    let toExact = false;
    let t0 = NaN,
      t1 = NaN;
    if (!ok) {
      t = Infinity; // invalid input: a miss (the trace says why)
    } else if (lineCertain && !(discQ >= 0)) {
      t = Infinity; // certified miss: the line passes outside
    } else if (lineCertain) {
      // Stable's roots, to start Newton from.
      const sq = Math.sqrt(discQ);
      const q = h >= 0 ? -(h + sq) : sq - h;
      const ta = C / q + 0,
        tb = q / A;
      const lo0 = ta < tb ? ta : tb,
        hi0 = ta < tb ? tb : ta;
      // Tier 2: double-double coefficients from the error-free f = e − c.
      twoSum(ox, -cx);
      const fxh = DD[0],
        fxl = DD[1];
      twoSum(oy, -cy);
      const fyh = DD[0],
        fyl = DD[1];
      twoSum(oz, -cz);
      const fzh = DD[0],
        fzl = DD[1];
      twoProd(dx, dx);
      let Ah = DD[0],
        Al = DD[1];
      twoProd(dy, dy);
      ddAdd(Ah, Al, DD[0], DD[1]);
      Ah = DD[0];
      Al = DD[1];
      twoProd(dz, dz);
      ddAdd(Ah, Al, DD[0], DD[1]);
      Ah = DD[0];
      Al = DD[1];
      ddMul(dx, 0, fxh, fxl);
      let hh = DD[0],
        hl = DD[1];
      ddMul(dy, 0, fyh, fyl);
      ddAdd(hh, hl, DD[0], DD[1]);
      hh = DD[0];
      hl = DD[1];
      ddMul(dz, 0, fzh, fzl);
      ddAdd(hh, hl, DD[0], DD[1]);
      hh = DD[0];
      hl = DD[1];
      ddMul(fxh, fxl, fxh, fxl);
      let Ch = DD[0],
        Cl = DD[1];
      ddMul(fyh, fyl, fyh, fyl);
      ddAdd(Ch, Cl, DD[0], DD[1]);
      Ch = DD[0];
      Cl = DD[1];
      ddMul(fzh, fzl, fzh, fzl);
      ddAdd(Ch, Cl, DD[0], DD[1]);
      Ch = DD[0];
      Cl = DD[1];
      twoProd(r, r);
      ddAdd(Ch, Cl, -DD[0], -DD[1]);
      Ch = DD[0];
      Cl = DD[1];
      R.Ah = Ah;
      R.Al = Al;
      R.hh = hh;
      R.hl = hl;
      R.Ch = Ch;
      R.Cl = Cl;
      R.A = A;
      R.h = h;
      R.hAbs = Math.abs(dx * fx) + Math.abs(dy * fy) + Math.abs(dz * fz);
      R.cAbs = ff + r * r;
      R.tMin = tMin;
      R.tMax = tMax;
      R.certain = true;
      t0 = refine(lo0);
      t1 = refine(hi0);
      if (R.certain) {
        if (t0 >= tMin && t0 <= tMax) t = t0;
        else if (t1 >= tMin && t1 <= tMax) t = t1;
      } else toExact = true;
    } else toExact = true;
    if (toExact) {
      // Tier 3: exact (fills the steps with exact's numbers).
      t = sphereExactOne(rays, i, spheres, j, tMin, tMax, s);
    } else if (s !== undefined) {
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
