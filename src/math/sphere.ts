// GENERATED from build/kernels/sphere.ts by build/gen-kernels.ts (npm run gen:kernels):
// do not edit; change the template. tests/math/generated.test.ts fails when
// this file is stale.
//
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
// it), so an infinite root can never count as a hit. Bad input is checked on
// hits only (a miss is +Infinity either way), with the same test the trace
// uses to say why.

import { bit, select } from './bits';
import type { SphereKernel } from './registry';
import type { SphereSteps } from './types';

/**
 * The validity test of validate.ts (sphereInputCode === OK) as 0/1 without
 * branches: every input finite, d·d in (0, ∞), r > 0. x·0 is 0 for finite x
 * and NaN otherwise; A·0 === 0 and A > 0 say d is finite, nonzero and d·d
 * neither overflows nor underflows.
 */
export function validBits(
  ox: number,
  oy: number,
  oz: number,
  cx: number,
  cy: number,
  cz: number,
  r: number,
  A: number,
): number {
  const z = ox * 0 + oy * 0 + (oz * 0 + cx * 0) + (cy * 0 + cz * 0 + (A * 0 + r * 0));
  return bit(z === 0) & bit(r > 0) & bit(A > 0);
}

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
 * On the ordinary scene (see sphereStable) t is within 4096 ulps of the
 * correctly rounded root (265 measured over 20,000 cases): the near root's
 * −B + √disc cancels. On tiny far spheres and grazing rays it misclassifies,
 * and tests/stability asserts that it still does: that is the lesson.
 */
export const sphereTextbook: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  let hits = 0;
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
    // The nearest root in [tMin, tMax]: t0 if it is ≥ tMin, else t1.
    // Branch-free (bits.ts): a hit is a coin toss on the benchmark's scene.
    const t = select(bit(t0 >= tMin), t0, t1);
    const hit =
      bit(t >= tMin) &
      bit(t <= tMax) &
      validBits(rays[i], rays[i + 1], rays[i + 2], spheres[j], spheres[j + 1], spheres[j + 2], r, A);
    if (s !== undefined) fillSphere(s, A, B, C, disc, NaN, t0, t1);
    out[k] = select(hit, t, Infinity);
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
 * Bound (tests/math/properties.test.ts, the "ordinary scene": coordinates
 * within ±20, R in [0.5, 5], |l| and |e − c| at least 1% away from R): the
 * verdict matches `exact` and t is within 16 ulps of the correctly rounded
 * root (4 measured over 20,000 cases). Near grazing t's condition number grows
 * like 1/√(R − |l|), and far from the sphere C = |f|² − R² still cancels: the
 * precision issue's `robust` method certifies those.
 *
 * Hard cases (tests/stability): exact verdicts and t within 8 ulps on tiny far
 * spheres (distance/R to 1e12), offsets to 1e12 and |d| from 1e-150 to 1e150;
 * within 128 ulps with the origin inside; exact verdicts but up to 2048 ulps
 * with the origin just outside a huge sphere (C cancels), and on grazing rays
 * (t's conditioning).
 */
export const sphereStable: SphereKernel = function (rays, spheres, out, n, tMin, tMax, s) {
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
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
    const l2 = lx * lx + ly * ly + lz * lz;
    // Without steps to fill, a line that clearly passes outside stops before
    // the square roots: l2 > (1 + 2⁻²³)·fl(R²) gives fl(√l2) > R despite the
    // three roundings involved (each at most 2⁻⁵³), so the full path would
    // miss too; the verdict is the same, only sooner.
    // (float64 only: float32's roundings are 2⁻²⁴, and it computes every step.)
    if (l2 > 1.00000011920928955 * (r * r) && s === undefined) {
      out[k] = Infinity;
      continue;
    }
    const l = Math.sqrt(l2);
    // Reduced discriminant h² − AC = (B² − 4AC)/4, from the factored form.
    const discQ = A * (r - l) * (r + l);
    let t = Infinity;
    let t0 = NaN,
      t1 = NaN;
    // |l| > R (or NaN): the line passes outside the sphere. (A branch here,
    // unlike textbook's branch-free choice: with two square roots and three
    // divisions on the hit path, skipping them on a miss wins; measured.)
    if (discQ >= 0) {
      // q = −(h + sign(h)·√(h² − AC)) adds two numbers of the same sign, so it
      // never cancels; the roots are q/A and C/q (their product is C/A).
      const sq = Math.sqrt(discQ);
      const q = h >= 0 ? -(h + sq) : sq - h;
      if (q === 0) {
        // q = 0 only when h = 0 and the discriminant is 0: the origin is on the
        // sphere and the ray is tangent there, a double root at t = −h/A = 0.
        t0 = t1 = 0;
      } else {
        // C = 0 (origin on the surface) with q < 0 gives −0; −0 + 0 = +0 in IEEE
        // arithmetic, so a root at the origin reads 0 as in the other methods.
        const ta = C / q + 0;
        const tb = q / A;
        t0 = ta < tb ? ta : tb;
        t1 = ta < tb ? tb : ta;
      }
      if (t0 >= tMin && t0 <= tMax) t = t0;
      else if (t1 >= tMin && t1 <= tMax) t = t1;
    }
    // B = 2h and the discriminant 4·discQ: ×2 and ×4 are exact.
    if (s !== undefined) fillSphere(s, A, 2 * h, C, 4 * discQ, l, t0, t1);
    if (
      t !== Infinity &&
      validBits(rays[i], rays[i + 1], rays[i + 2], spheres[j], spheres[j + 1], spheres[j + 2], r, A) === 1
    )
      hits++;
    else t = Infinity;
    out[k] = t;
  }
  return hits;
};
