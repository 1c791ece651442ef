// Ray–sphere methods: the one source of their arithmetic, for float64 and
// float32 (build/gen-kernels.ts writes sphere.ts and sphere32.ts from it).
// Each runs over packed arrays — rays (ox, oy, oz, dx, dy, dz per ray) and
// spheres (cx, cy, cz, r) — testing ray k against sphere k for k < n, writes
// the nearest root in [tMin, tMax] or +Infinity to out[k], and returns the
// number of hits. traceSphere calls the same function with n = 1 and a steps
// object, so the page shows the very numbers the batch kernel computes; the
// kernel passes no steps and allocates nothing. The loop lives inside the
// method so that V8 compiles one tight loop per method, with no call per ray.
// d need not be unit length.
//
// Callers pass tMax ≤ Number.MAX_VALUE (the trace and the kernels clamp +∞ to
// it), so an infinite root can never count as a hit. Bad input is a miss, and
// the kernels check only what NaN and ±∞ do not already make one: r > 0 (a
// zero radius would let a rounding error hit a point). Every other bad input
// makes t NaN or ±∞ on every path, and no such t lies in [tMin, tMax]: f =
// e − c infinite gives C = +∞ and B² − 4AC = ∞ − ∞ (stable: h/A or |l|
// infinite); r = +∞ gives roots ∓∞; d = 0, or d·d underflowing to 0, gives
// 1/(2A) = ∞ against −B ∓ √disc = 0 or a B too small to square (textbook), or
// h/A infinite or NaN (stable); d·d = ∞ gives 1/(2A) = 0 against an infinite
// √disc, or h/A NaN. tests/math/invalid.test.ts tries every input position
// with NaN and ±∞, zero and tiny directions, and random spoilt inputs. The
// trace says why with validate.ts's test before it calls the kernel.
//
// Written for V8 (measured against three.js's Ray, src/bench): what the loop
// reads from outside (tMin, tMax, scratch) is copied to locals first; the
// output is picked without a branch (a hit is a coin toss on the benchmark's
// scene, and a mispredicted branch costs more than the arithmetic); the loops
// marked `unroll N` run N rays per pass, interleaved, for the out-of-order core to
// overlap their division and square-root chains (build/gen-kernels.ts writes the copies); the
// loops marked `split steps` are written twice, for a trace as here and for
// the batch without the `if (s !== undefined)` steps, whose values V8 would
// otherwise keep on the stack for every ray (textbook +14%, measured).

import type { SphereKernel } from '../../src/math/registry';
import type { SphereSteps } from '../../src/math/types';
import { F32 } from './markers';

/** Rays per block of stable's two passes (the survivors' indices fit in SURVIVORS). */
const BLOCK = 256;
const SURVIVORS = new Int32Array(BLOCK);
/** The filter's slack on A|f|² (see sphereStable): 64u, twice what the error bound needs. */
const SLACK_F = 2 ** -47;
/** Floors that keep the filter's products clear of underflow (see sphereStable). */
const TINY = 2 ** -900;
const TINY_A = 2 ** -500;
/** The same for float32 (u = 2⁻²⁴, normal range 2⁻¹²⁶ to 2¹²⁸): see sphereStable. */
const SLACK_F_32 = 2 ** -18;
const TINY_32 = 2 ** -60;
const TINY_A_32 = 2 ** -40;

/** Two slots to pick a kernel's output from without a branch: [+Infinity, t] indexed by hit (0 or 1). */
const PICK = new Float64Array([Infinity, 0]);

/** Writes a method's steps for the trace (B and the discriminant as the method formed them; l NaN when it has none). */
export function fillSphere(
  s: SphereSteps,
  A: number,
  B: number,
  C: number,
  disc: number,
  l: number,
  t0: number,
  t1: number,
): void {
  s.A = A;
  s.B = B;
  s.C = C;
  s.discriminant = disc;
  s.perpDistance = l;
  s.t0 = t0;
  s.t1 = t1;
}

/**
 * Textbook: A = d·d, B = 2d·(e − c), C = (e − c)·(e − c) − R², B² − 4AC and
 * t = (−B ∓ √(B² − 4AC))/(2A), exactly as taught.
 *
 * Its known failures are the lesson: B² − 4AC subtracts two nearly equal
 * numbers when the sphere is small and far away (|e − c| ≫ R), so the
 * discriminant loses all its digits and a ray through the middle of the
 * sphere can miss; −B + √disc cancels for the near root. Bound: the computed
 * discriminant is within γ(16)·(B² + 4A(|e − c|² + R²)) of the exact one
 * (u = 2⁻⁵³: about 3 roundings in e − c, 3 in each dot product, 1 each in B²,
 * 4AC and the difference, with slack), so the verdict is right whenever
 * |discriminant| exceeds that; tests/math/properties.test.ts holds it to that.
 * On well-conditioned cases (see sphereStable) t is within 1024 ulps of the
 * correctly rounded root (435 measured over 20,000 cases); on the benchmark's
 * scene, whose rays include near-grazing ones, within 2^16 ulps (24,562
 * measured over 65,536): the near root's −B + √disc cancels. On tiny far
 * spheres and grazing rays it misclassifies, and tests/stability asserts that
 * it still does: that is the lesson. Every figure, per family and precision,
 * is stated once in src/math/bounds.ts and held there by tests/stability.
 */
export const sphereTextbook: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  // split steps
  // unroll 4
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
    const dx = rays[i + 3],
      dy = rays[i + 4],
      dz = rays[i + 5];
    const r = spheres[j + 3];
    const fx = rays[i] - spheres[j];
    const fy = rays[i + 1] - spheres[j + 1];
    const fz = rays[i + 2] - spheres[j + 2];
    const A = dx * dx + dy * dy + dz * dz;
    const B = 2 * (dx * fx + dy * fy + dz * fz);
    const C = fx * fx + fy * fy + fz * fz - r * r;
    const disc = B * B - 4 * A * C;
    // disc < 0 (or NaN): no real root; √ gives NaN and every test below fails.
    const sq = Math.sqrt(disc);
    // Rounding is monotonic and 2A > 0, so t0 ≤ t1 holds as computed.
    // One division, 1/(2A), shared by both roots (each root then has two
    // roundings where (−B ∓ √disc)/(2A) has one; the bound counts them).
    const inv2A = 0.5 / A;
    const t0 = (-B - sq) * inv2A;
    const t1 = (-B + sq) * inv2A;
    // The nearest root ≥ tMin: t0, unless it lies below tMin (the origin
    // inside, or the sphere behind: rare, so this branch predicts well); a
    // NaN t0 stays, and misses.
    const t = t0 < lo ? t1 : t0;
    const hit = +(t >= lo) & +(t <= hi) & +(r > 0);
    if (s !== undefined) fillSphere(s, A, B, C, disc, NaN, t0, t1);
    // t for a hit, +Infinity (sel[0]) for a miss, without a branch.
    out[k] = ((sel[1] = t), sel[hit]);
    hits += hit;
  }
  return hits;
};

/**
 * Stable: the discriminant from the perpendicular distance and the root pair
 * without cancellation (Haines, Günther and Akenine-Möller, "Precision
 * Improvements for Ray/Sphere Intersection", Ray Tracing Gems ch. 7, 2019;
 * pbrt-v4 Sphere::BasicIntersect does the same).
 *
 * With f = e − c and h = d·f (= B/2), the point of the line nearest the centre
 * is c + l with l = f − (h/A)d, and B² − 4AC = 4A(R² − |l|²). |l| is computed
 * from a vector that is already small when the ray passes near the centre, so
 * no digits cancel for a tiny sphere far away; (R − |l|)(R + |l|) is used
 * instead of R² − |l|² because the factored form keeps the relative error at a
 * few u even when |l| ≈ R (a grazing ray).
 *
 * Bound on well-conditioned cases (tests/math/properties.test.ts: coordinates
 * within ±20, R in [0.5, 5], |l| and |e − c| at least 1% away from R): the
 * verdict matches `exact` and t is within 32 ulps of the correctly rounded
 * root (14 measured over 20,000 cases). On the benchmark's scene: exact
 * verdicts, t within 256 ulps (92 measured over 65,536; its near-grazing rays).
 * Near grazing t's condition number grows like 1/√(R − |l|), and far from the
 * sphere C = |f|² − R² still cancels: `robust` certifies those.
 *
 * Hard cases (tests/stability), exact verdicts on every family; t within 8
 * ulps on tiny far spheres (distance/R to 1e12), 4 on offsets to 1e12 and |d|
 * from 1e-150 to 1e150, 64 with the origin inside, 1024 with the origin just
 * outside a huge sphere (C cancels), 2^15 for rays spawned on the surface, and
 * 2^24 on grazing rays (t's conditioning). The figures per family and
 * precision are stated once, in src/math/bounds.ts.
 *
 * Speed: two passes over blocks of BLOCK rays. Pass 1, without a branch or a
 * division, rules out the rays whose line clearly passes outside; pass 2 runs
 * stable's arithmetic on the rest only, where the branches predict well. The
 * filter never rules out a ray pass 2 would hit, so t is pass 2's bit for bit
 * (tests/math/batch.test.ts holds the batch to the trace, which has no
 * filter, on grazing rays at every scale; a slack 16× smaller than the one
 * below fails it). Why, with u the unit roundoff (2⁻⁵³; float32 the same
 * with 2⁻²⁴): take f, A, h as computed and l* = f − (h/A)d exactly. Pass 2
 * misses when fl(R − |l|) < 0, i.e. when its |l| > R, which holds once
 * |l_vec| > R(1 + 2.7u) (the roundings of the squares, their sum and √);
 * and |l_vec| ≥ |l*|(1 − u) − 2.02u|f| (those of kk = h/A and of each
 * f − kk·d). So it misses once |l*|² − R² > 15.8u|f|² (where a line can pass
 * outside at all, R ≤ |l*| ≤ |f|). A(|l*|² − R²) is −(h² − A(|f|² − R²)),
 * and the filter's D = h² − A(ff − rr) is within 13.4u·A|f|² + u|D| of it
 * (h²: twice h's error, ≤ 3u|d||f| with |h| ≤ |d||f|; ff, rr, the difference
 * and the products one rounding each). So D < −64u·A·ff rules a ray out only
 * when pass 2 misses it. The floors (TINY = 2⁻⁹⁰⁰ times A and alone, and
 * A > 2⁻⁵⁰⁰) keep |l|², A(R − |l|) and the discriminant of a ruled-out ray
 * clear of underflow; an overflow makes A·ff infinite, the bound with it,
 * and the ray a survivor. float32 (2⁻¹⁸, 2⁻⁶⁰, 2⁻⁴⁰) computes the filter in
 * float32 as it does pass 2, for its own range (2⁻¹²⁶ to 2¹²⁸).
 */
export const sphereStable: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const lo = tMin,
    hi = tMax,
    sel = PICK,
    surv = SURVIVORS;
  let hits = 0;
  for (let b = 0; b < n; b += BLOCK) {
    const end = Math.min(n, (b + BLOCK) | 0);
    let m = 0;
    // Pass 1 records the rays the filter cannot rule out (see the comment
    // above); the rest miss. A trace computes every step.
    if (s !== undefined) {
      for (let k = b; k < end; k++) surv[m++] = k;
    } else {
      // float32's own constants: its roundings are 2⁻²⁴ and it under- and
      // overflows sooner (see the comment above).
      const slackF = F32 ? SLACK_F_32 : SLACK_F,
        tiny = F32 ? TINY_32 : TINY,
        tinyA = F32 ? TINY_A_32 : TINY_A;
      for (let k = b, i = 6 * b, j = 4 * b; k < end; k++, i += 6, j += 4) {
        const dx = rays[i + 3],
          dy = rays[i + 4],
          dz = rays[i + 5];
        const r = spheres[j + 3];
        const fx = rays[i] - spheres[j];
        const fy = rays[i + 1] - spheres[j + 1];
        const fz = rays[i + 2] - spheres[j + 2];
        const A = dx * dx + dy * dy + dz * dz;
        const h = dx * fx + dy * fy + dz * fz;
        const ff = fx * fx + fy * fy + fz * fz;
        const rr = r * r;
        // h² − A(|f|² − R²) = A(R² − |l|²), the reduced discriminant as
        // textbook forms it, against its error bound.
        const D = h * h - A * (ff - rr);
        const outside = +(D < -(A * ff * slackF + A * tiny + tiny)) & +(A > tinyA);
        out[k] = Infinity;
        {
          // One statement (a block), so an unrolled copy does not split it: m is shared.
          surv[m] = k;
          m += outside ^ 1;
        }
      }
    }
    // Pass 2: stable's arithmetic on the survivors (the trace's path).
    // unroll 4 float64
    for (let q = 0; q < m; q++) {
      const k = surv[q];
      const i = (6 * k) | 0,
        j = (4 * k) | 0;
      const dx = rays[i + 3],
        dy = rays[i + 4],
        dz = rays[i + 5];
      const r = spheres[j + 3];
      const fx = rays[i] - spheres[j];
      const fy = rays[i + 1] - spheres[j + 1];
      const fz = rays[i + 2] - spheres[j + 2];
      const A = dx * dx + dy * dy + dz * dz;
      const h = dx * fx + dy * fy + dz * fz;
      const C = fx * fx + fy * fy + fz * fz - r * r;
      const kk = h / A;
      const lx = fx - kk * dx;
      const ly = fy - kk * dy;
      const lz = fz - kk * dz;
      const l = Math.sqrt(lx * lx + ly * ly + lz * lz);
      // Reduced discriminant h² − AC = (B² − 4AC)/4, from the factored form;
      // negative or NaN: the line passes outside, and every root below is NaN.
      const discQ = A * (r - l) * (r + l);
      const sq = Math.sqrt(discQ);
      // q = −(h + sign(h)·√(h² − AC)) adds two numbers of the same sign, so it
      // never cancels; the roots are q/A and C/q (their product is C/A). The
      // sign of h is the same for nearly every hit (the sphere ahead), so this
      // branch predicts well.
      const qq = h >= 0 ? -(h + sq) : sq - h;
      // q = 0 only when h = 0 and the discriminant is 0: the origin is on the
      // sphere and the ray is tangent there, a double root at t = −h/A = 0.
      // C = 0 (origin on the surface) with q < 0 gives −0; −0 + 0 = +0, so a
      // root at the origin reads 0 as in the other methods.
      const ta = qq === 0 ? 0 : C / qq + 0;
      const tb = qq === 0 ? 0 : qq / A;
      const t0 = ta < tb ? ta : tb;
      const t1 = ta < tb ? tb : ta;
      // The nearest root in [tMin, tMax], as textbook picks it.
      const t = t0 < lo ? t1 : t0;
      const hit = +(t >= lo) & +(t <= hi) & +(r > 0);
      // B = 2h and the discriminant 4·discQ: ×2 and ×4 are exact.
      if (s !== undefined) fillSphere(s, A, 2 * h, C, 4 * discQ, l, t0, t1);
      out[k] = ((sel[1] = t), sel[hit]);
      hits += hit;
    }
  }
  return hits;
};
