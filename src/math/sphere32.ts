// GENERATED from build/kernels/sphere.ts by build/gen-kernels.ts (npm run gen:kernels):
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

import { fillSphere } from './sphere';
import type { SphereKernel } from './registry';

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const BLOCK = 256;

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const SURVIVORS = new Int32Array(BLOCK);

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const SLACK_F_32 = 2 ** -18;

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const TINY_32 = 2 ** -60;

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const TINY_A_32 = 2 ** -40;

/** undefined in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
const PICK = new Float64Array([Infinity, 0]);

/** sphereTextbook in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
export const sphereTextbook32: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const fr = Math.fround; // read once, outside the loop
  const lo = tMin,
    hi = tMax,
    sel = PICK;
  let hits = 0;
  if (s !== undefined) {
    // With steps (a trace), as written; without, the same loop without the steps (split by build/gen-kernels.ts).
    for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
      const dx = fr(rays[i + 3]),
        dy = fr(rays[i + 4]),
        dz = fr(rays[i + 5]);
      const r = fr(spheres[j + 3]);
      const fx = fr(fr(rays[i]) - fr(spheres[j]));
      const fy = fr(fr(rays[i + 1]) - fr(spheres[j + 1]));
      const fz = fr(fr(rays[i + 2]) - fr(spheres[j + 2]));
      const A = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
      const B = fr(2 * fr(fr(fr(dx * fx) + fr(dy * fy)) + fr(dz * fz)));
      const C = fr(fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz)) - fr(r * r));
      const disc = fr(fr(B * B) - fr(fr(4 * A) * C));
      // disc < 0 (or NaN): no real root; √ gives NaN and every test below fails.
      const sq = fr(Math.sqrt(disc));
      // Rounding is monotonic and 2A > 0, so t0 ≤ t1 holds as computed.
      // One division, 1/(2A), shared by both roots (each root then has two
      // roundings where (−B ∓ √disc)/(2A) has one; the bound counts them).
      const inv2A = fr(0.5 / A);
      const t0 = fr(fr(-B - sq) * inv2A);
      const t1 = fr(fr(-B + sq) * inv2A);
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
  } else {
    let k = 0,
      i = 0,
      j = 0;
    // 4 at a time (unrolled by build/gen-kernels.ts), then the rest
    for (; k + 3 < n; k += 4, i += 24, j += 16) {
      const dx = fr(rays[i + 3]),
        dy = fr(rays[i + 4]),
        dz = fr(rays[i + 5]);
      const dx_1 = fr(rays[i + 9]),
        dy_1 = fr(rays[i + 10]),
        dz_1 = fr(rays[i + 11]);
      const dx_2 = fr(rays[i + 15]),
        dy_2 = fr(rays[i + 16]),
        dz_2 = fr(rays[i + 17]);
      const dx_3 = fr(rays[i + 21]),
        dy_3 = fr(rays[i + 22]),
        dz_3 = fr(rays[i + 23]);
      const r = fr(spheres[j + 3]);
      const r_1 = fr(spheres[j + 7]);
      const r_2 = fr(spheres[j + 11]);
      const r_3 = fr(spheres[j + 15]);
      const fx = fr(fr(rays[i]) - fr(spheres[j]));
      const fx_1 = fr(fr(rays[i + 6]) - fr(spheres[j + 4]));
      const fx_2 = fr(fr(rays[i + 12]) - fr(spheres[j + 8]));
      const fx_3 = fr(fr(rays[i + 18]) - fr(spheres[j + 12]));
      const fy = fr(fr(rays[i + 1]) - fr(spheres[j + 1]));
      const fy_1 = fr(fr(rays[i + 7]) - fr(spheres[j + 5]));
      const fy_2 = fr(fr(rays[i + 13]) - fr(spheres[j + 9]));
      const fy_3 = fr(fr(rays[i + 19]) - fr(spheres[j + 13]));
      const fz = fr(fr(rays[i + 2]) - fr(spheres[j + 2]));
      const fz_1 = fr(fr(rays[i + 8]) - fr(spheres[j + 6]));
      const fz_2 = fr(fr(rays[i + 14]) - fr(spheres[j + 10]));
      const fz_3 = fr(fr(rays[i + 20]) - fr(spheres[j + 14]));
      const A = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
      const A_1 = fr(fr(fr(dx_1 * dx_1) + fr(dy_1 * dy_1)) + fr(dz_1 * dz_1));
      const A_2 = fr(fr(fr(dx_2 * dx_2) + fr(dy_2 * dy_2)) + fr(dz_2 * dz_2));
      const A_3 = fr(fr(fr(dx_3 * dx_3) + fr(dy_3 * dy_3)) + fr(dz_3 * dz_3));
      const B = fr(2 * fr(fr(fr(dx * fx) + fr(dy * fy)) + fr(dz * fz)));
      const B_1 = fr(2 * fr(fr(fr(dx_1 * fx_1) + fr(dy_1 * fy_1)) + fr(dz_1 * fz_1)));
      const B_2 = fr(2 * fr(fr(fr(dx_2 * fx_2) + fr(dy_2 * fy_2)) + fr(dz_2 * fz_2)));
      const B_3 = fr(2 * fr(fr(fr(dx_3 * fx_3) + fr(dy_3 * fy_3)) + fr(dz_3 * fz_3)));
      const C = fr(fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz)) - fr(r * r));
      const C_1 = fr(fr(fr(fr(fx_1 * fx_1) + fr(fy_1 * fy_1)) + fr(fz_1 * fz_1)) - fr(r_1 * r_1));
      const C_2 = fr(fr(fr(fr(fx_2 * fx_2) + fr(fy_2 * fy_2)) + fr(fz_2 * fz_2)) - fr(r_2 * r_2));
      const C_3 = fr(fr(fr(fr(fx_3 * fx_3) + fr(fy_3 * fy_3)) + fr(fz_3 * fz_3)) - fr(r_3 * r_3));
      const disc = fr(fr(B * B) - fr(fr(4 * A) * C));
      const disc_1 = fr(fr(B_1 * B_1) - fr(fr(4 * A_1) * C_1));
      const disc_2 = fr(fr(B_2 * B_2) - fr(fr(4 * A_2) * C_2));
      const disc_3 = fr(fr(B_3 * B_3) - fr(fr(4 * A_3) * C_3));
      // disc < 0 (or NaN): no real root; √ gives NaN and every test below fails.
      const sq = fr(Math.sqrt(disc));
      const sq_1 = fr(Math.sqrt(disc_1));
      const sq_2 = fr(Math.sqrt(disc_2));
      const sq_3 = fr(Math.sqrt(disc_3));
      // Rounding is monotonic and 2A > 0, so t0 ≤ t1 holds as computed.
      // One division, 1/(2A), shared by both roots (each root then has two
      // roundings where (−B ∓ √disc)/(2A) has one; the bound counts them).
      const inv2A = fr(0.5 / A);
      const inv2A_1 = fr(0.5 / A_1);
      const inv2A_2 = fr(0.5 / A_2);
      const inv2A_3 = fr(0.5 / A_3);
      const t0 = fr(fr(-B - sq) * inv2A);
      const t0_1 = fr(fr(-B_1 - sq_1) * inv2A_1);
      const t0_2 = fr(fr(-B_2 - sq_2) * inv2A_2);
      const t0_3 = fr(fr(-B_3 - sq_3) * inv2A_3);
      const t1 = fr(fr(-B + sq) * inv2A);
      const t1_1 = fr(fr(-B_1 + sq_1) * inv2A_1);
      const t1_2 = fr(fr(-B_2 + sq_2) * inv2A_2);
      const t1_3 = fr(fr(-B_3 + sq_3) * inv2A_3);
      // The nearest root ≥ tMin: t0, unless it lies below tMin (the origin
      // inside, or the sphere behind: rare, so this branch predicts well); a
      // NaN t0 stays, and misses.
      const t = t0 < lo ? t1 : t0;
      const t_1 = t0_1 < lo ? t1_1 : t0_1;
      const t_2 = t0_2 < lo ? t1_2 : t0_2;
      const t_3 = t0_3 < lo ? t1_3 : t0_3;
      const hit = +(t >= lo) & +(t <= hi) & +(r > 0);
      const hit_1 = +(t_1 >= lo) & +(t_1 <= hi) & +(r_1 > 0);
      const hit_2 = +(t_2 >= lo) & +(t_2 <= hi) & +(r_2 > 0);
      const hit_3 = +(t_3 >= lo) & +(t_3 <= hi) & +(r_3 > 0);

      // t for a hit, +Infinity (sel[0]) for a miss, without a branch.
      out[k] = ((sel[1] = t), sel[hit]);
      out[k + 1] = ((sel[1] = t_1), sel[hit_1]);
      out[k + 2] = ((sel[1] = t_2), sel[hit_2]);
      out[k + 3] = ((sel[1] = t_3), sel[hit_3]);
      hits += hit;
      hits += hit_1;
      hits += hit_2;
      hits += hit_3;
    }
    for (; k < n; k++, i += 6, j += 4) {
      const dx = fr(rays[i + 3]),
        dy = fr(rays[i + 4]),
        dz = fr(rays[i + 5]);
      const r = fr(spheres[j + 3]);
      const fx = fr(fr(rays[i]) - fr(spheres[j]));
      const fy = fr(fr(rays[i + 1]) - fr(spheres[j + 1]));
      const fz = fr(fr(rays[i + 2]) - fr(spheres[j + 2]));
      const A = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
      const B = fr(2 * fr(fr(fr(dx * fx) + fr(dy * fy)) + fr(dz * fz)));
      const C = fr(fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz)) - fr(r * r));
      const disc = fr(fr(B * B) - fr(fr(4 * A) * C));
      // disc < 0 (or NaN): no real root; √ gives NaN and every test below fails.
      const sq = fr(Math.sqrt(disc));
      // Rounding is monotonic and 2A > 0, so t0 ≤ t1 holds as computed.
      // One division, 1/(2A), shared by both roots (each root then has two
      // roundings where (−B ∓ √disc)/(2A) has one; the bound counts them).
      const inv2A = fr(0.5 / A);
      const t0 = fr(fr(-B - sq) * inv2A);
      const t1 = fr(fr(-B + sq) * inv2A);
      // The nearest root ≥ tMin: t0, unless it lies below tMin (the origin
      // inside, or the sphere behind: rare, so this branch predicts well); a
      // NaN t0 stays, and misses.
      const t = t0 < lo ? t1 : t0;
      const hit = +(t >= lo) & +(t <= hi) & +(r > 0);
      // t for a hit, +Infinity (sel[0]) for a miss, without a branch.
      out[k] = ((sel[1] = t), sel[hit]);
      hits += hit;
    }
  }
  return hits;
};

/** sphereStable in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
export const sphereStable32: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const fr = Math.fround; // read once, outside the loop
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
      const slackF = SLACK_F_32,
        tiny = TINY_32,
        tinyA = TINY_A_32;
      for (let k = b, i = 6 * b, j = 4 * b; k < end; k++, i += 6, j += 4) {
        const dx = fr(rays[i + 3]),
          dy = fr(rays[i + 4]),
          dz = fr(rays[i + 5]);
        const r = fr(spheres[j + 3]);
        const fx = fr(fr(rays[i]) - fr(spheres[j]));
        const fy = fr(fr(rays[i + 1]) - fr(spheres[j + 1]));
        const fz = fr(fr(rays[i + 2]) - fr(spheres[j + 2]));
        const A = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
        const h = fr(fr(fr(dx * fx) + fr(dy * fy)) + fr(dz * fz));
        const ff = fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz));
        const rr = fr(r * r);
        // h² − A(|f|² − R²) = A(R² − |l|²), the reduced discriminant as
        // textbook forms it, against its error bound.
        const D = fr(fr(h * h) - fr(A * fr(ff - rr)));
        const outside = +(D < -fr(fr(fr(fr(A * ff) * slackF) + fr(A * tiny)) + tiny)) & +(A > tinyA);
        out[k] = Infinity;
        {
          // One statement (a block), so an unrolled copy does not split it: m is shared.
          surv[m] = k;
          m += outside ^ 1;
        }
      }
    }
    // Pass 2: stable's arithmetic on the survivors (the trace's path).
    for (let q = 0; q < m; q++) {
      const k = surv[q];
      const i = (6 * k) | 0,
        j = (4 * k) | 0;
      const dx = fr(rays[i + 3]),
        dy = fr(rays[i + 4]),
        dz = fr(rays[i + 5]);
      const r = fr(spheres[j + 3]);
      const fx = fr(fr(rays[i]) - fr(spheres[j]));
      const fy = fr(fr(rays[i + 1]) - fr(spheres[j + 1]));
      const fz = fr(fr(rays[i + 2]) - fr(spheres[j + 2]));
      const A = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
      const h = fr(fr(fr(dx * fx) + fr(dy * fy)) + fr(dz * fz));
      const C = fr(fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz)) - fr(r * r));
      const kk = fr(h / A);
      const lx = fr(fx - fr(kk * dx));
      const ly = fr(fy - fr(kk * dy));
      const lz = fr(fz - fr(kk * dz));
      const l = fr(Math.sqrt(fr(fr(fr(lx * lx) + fr(ly * ly)) + fr(lz * lz))));
      // Reduced discriminant h² − AC = (B² − 4AC)/4, from the factored form;
      // negative or NaN: the line passes outside, and every root below is NaN.
      const discQ = fr(fr(A * fr(r - l)) * fr(r + l));
      const sq = fr(Math.sqrt(discQ));
      // q = −(h + sign(h)·√(h² − AC)) adds two numbers of the same sign, so it
      // never cancels; the roots are q/A and C/q (their product is C/A). The
      // sign of h is the same for nearly every hit (the sphere ahead), so this
      // branch predicts well.
      const qq = h >= 0 ? -fr(h + sq) : fr(sq - h);
      // q = 0 only when h = 0 and the discriminant is 0: the origin is on the
      // sphere and the ray is tangent there, a double root at t = −h/A = 0.
      // C = 0 (origin on the surface) with q < 0 gives −0; −0 + 0 = +0, so a
      // root at the origin reads 0 as in the other methods.
      const ta = qq === 0 ? 0 : fr(C / qq) + 0;
      const tb = qq === 0 ? 0 : fr(qq / A);
      const t0 = ta < tb ? ta : tb;
      const t1 = ta < tb ? tb : ta;
      // The nearest root in [tMin, tMax], as textbook picks it.
      const t = t0 < lo ? t1 : t0;
      const hit = +(t >= lo) & +(t <= hi) & +(r > 0);
      // B = 2h and the discriminant 4·discQ: ×2 and ×4 are exact.
      if (s !== undefined) fillSphere(s, A, fr(2 * h), C, fr(4 * discQ), l, t0, t1);
      out[k] = ((sel[1] = t), sel[hit]);
      hits += hit;
    }
  }
  return hits;
};
