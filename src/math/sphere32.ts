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

import { validBits, fillSphere } from './sphere';
import { bit, select } from './bits';
import type { SphereKernel } from './registry';

/** sphereTextbook in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
export const sphereTextbook32: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const fr = Math.fround; // read once, outside the loop
  let hits = 0;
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
    // The nearest root in [tMin, tMax]: t0 if it is ≥ tMin, else t1.
    // Branch-free (bits.ts): a hit is a coin toss on the benchmark's scene.
    const t = select(bit(t0 >= tMin), t0, t1);
    const hit =
      bit(t >= tMin) &
      bit(t <= tMax) &
      validBits(
        fr(rays[i]),
        fr(rays[i + 1]),
        fr(rays[i + 2]),
        fr(spheres[j]),
        fr(spheres[j + 1]),
        fr(spheres[j + 2]),
        r,
        A,
      );
    if (s !== undefined) fillSphere(s, A, B, C, disc, NaN, t0, t1);
    out[k] = select(hit, t, Infinity);
    hits += hit;
  }
  return hits;
};

/** sphereStable in float32: its arithmetic (sphere.ts) with every input and operation rounded to float32. */
export const sphereStable32: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  const fr = Math.fround; // read once, outside the loop
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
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
    const l2 = fr(fr(fr(lx * lx) + fr(ly * ly)) + fr(lz * lz));
    const l = fr(Math.sqrt(l2));
    // Reduced discriminant h² − AC = (B² − 4AC)/4, from the factored form.
    const discQ = fr(fr(A * fr(r - l)) * fr(r + l));
    let t = Infinity;
    let t0 = NaN,
      t1 = NaN;
    // |l| > R (or NaN): the line passes outside the sphere. (A branch here,
    // unlike textbook's branch-free choice: with two square roots and three
    // divisions on the hit path, skipping them on a miss wins; measured.)
    if (discQ >= 0) {
      // q = −(h + sign(h)·√(h² − AC)) adds two numbers of the same sign, so it
      // never cancels; the roots are q/A and C/q (their product is C/A).
      const sq = fr(Math.sqrt(discQ));
      const q = h >= 0 ? -fr(h + sq) : fr(sq - h);
      if (q === 0) {
        // q = 0 only when h = 0 and the discriminant is 0: the origin is on the
        // sphere and the ray is tangent there, a double root at t = −h/A = 0.
        t0 = t1 = 0;
      } else {
        // C = 0 (origin on the surface) with q < 0 gives −0; −0 + 0 = +0 in IEEE
        // arithmetic, so a root at the origin reads 0 as in the other methods.
        const ta = fr(C / q) + 0;
        const tb = fr(q / A);
        t0 = ta < tb ? ta : tb;
        t1 = ta < tb ? tb : ta;
      }
      if (t0 >= tMin && t0 <= tMax) t = t0;
      else if (t1 >= tMin && t1 <= tMax) t = t1;
    }
    // B = 2h and the discriminant 4·discQ: ×2 and ×4 are exact.
    if (s !== undefined) fillSphere(s, A, fr(2 * h), C, fr(4 * discQ), l, t0, t1);
    if (
      t !== Infinity &&
      validBits(
        fr(rays[i]),
        fr(rays[i + 1]),
        fr(rays[i + 2]),
        fr(spheres[j]),
        fr(spheres[j + 1]),
        fr(spheres[j + 2]),
        r,
        A,
      ) === 1
    )
      hits++;
    else t = Infinity;
    out[k] = t;
  }
  return hits;
};
