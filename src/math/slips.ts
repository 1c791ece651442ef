// "Common slips": what a hand-written derivation that makes a classic mistake
// would compute for the current ray, beside the right value. Each slip takes
// the traces the page already has (or the raw inputs) and returns numbers;
// the page only shows them.

import type { Ray, Sphere, SphereTrace, Triangle, TriangleTrace } from './types';

export interface Slips {
  /** n = (c − p)/R, the inward normal (wrong sign); NaN on a miss. */
  inwardNormal: { x: number; y: number; z: number };
  /**
   * t with −R² pulled out of the root: (−d·f − √((d·f)² − (d·d)(f·f)) + R²)/(d·d).
   * By Cauchy–Schwarz (d·f)² ≤ (d·d)(f·f), so the root's argument is never
   * positive: the slip finds no hit except for rays through the centre.
   */
  rootArgWithoutR2: number;
  tWithoutR2: number;
  /**
   * Cramer's t without its minus sign: +[f(ak − jb) + e(jc − al) + d(bl − kc)]/M,
   * rounded as the cramer kernel rounds it (times 1/M), so it is −tPlane
   * exactly whenever M ≠ 0.
   */
  tWrongSign: number;
  /** The inside test written with α in place of γ: β ≥ 0, α ≥ 0, β + α ≤ 1. */
  insideWithAlpha: boolean;
  /** The right inside test on the same β, γ (t range aside). */
  insideRight: boolean;
  /**
   * The verdict of the cramer test transcribed without its M = 0 guard, and
   * otherwise the same test: it rejects with `if (culled || β < 0 || γ < 0 ||
   * β + γ > 1 || t < tMin || t > tMax) miss`. With M = 0 every quotient is ±∞
   * or NaN, NaN fails every comparison, and it can report a hit. With M ≠ 0
   * the guard does nothing, so the verdict is the guarded one (the cramer
   * trace's hit): a difference beside it is the guard's doing alone.
   */
  unguardedHit: boolean;
}

export function createSlips(): Slips {
  return {
    inwardNormal: { x: NaN, y: NaN, z: NaN },
    rootArgWithoutR2: NaN,
    tWithoutR2: NaN,
    tWrongSign: NaN,
    insideWithAlpha: false,
    insideRight: false,
    unguardedHit: false,
  };
}

/**
 * Fills `out` from the sphere trace (any method), the cramer triangle trace
 * (its a..l and M, traced with the same tMin, tMax and culling) and the
 * inputs. Allocates nothing.
 */
export function computeSlips(
  ray: Ray,
  sphere: Sphere,
  _triangle: Triangle,
  st: SphereTrace,
  cramer: TriangleTrace,
  tMin: number,
  out: Slips,
  tMax = Number.MAX_VALUE,
): Slips {
  const R = sphere.radius;
  const c = sphere.center;
  out.inwardNormal.x = st.hit ? (c.x - st.point.x) / R : NaN;
  out.inwardNormal.y = st.hit ? (c.y - st.point.y) / R : NaN;
  out.inwardNormal.z = st.hit ? (c.z - st.point.z) / R : NaN;
  const e = ray.origin,
    d = ray.direction;
  const fx = e.x - c.x,
    fy = e.y - c.y,
    fz = e.z - c.z;
  const A = d.x * d.x + d.y * d.y + d.z * d.z;
  const h = d.x * fx + d.y * fy + d.z * fz;
  const ff = fx * fx + fy * fy + fz * fz;
  out.rootArgWithoutR2 = h * h - A * ff;
  out.tWithoutR2 = (-h - (Math.sqrt(out.rootArgWithoutR2) - R * R)) / A;
  const { a, b, c: cc, d: dd, e: ee, f, g, h: hh, i, j, k, l, M } = cramer;
  // The kernel's products and its one reciprocal (triangle.ts), unguarded:
  // 1/0 is ±∞ where the kernel takes NaN.
  const akjb = a * k - j * b,
    jcal = j * cc - a * l,
    blkc = b * l - k * cc;
  const invM = 1 / M;
  out.tWrongSign = (f * akjb + ee * jcal + dd * blkc) * invM;
  const beta = cramer.beta,
    gamma = cramer.gamma,
    alpha = cramer.alpha;
  out.insideRight = beta >= 0 && gamma >= 0 && beta + gamma <= 1;
  out.insideWithAlpha = beta >= 0 && alpha >= 0 && beta + alpha <= 1;
  if (M === 0) {
    // What the transcription computes where the guard would have said miss.
    // Culling rejects M > 0 only, so it never fires here.
    const ub = (j * (ee * i - hh * f) + k * (g * f - dd * i) + l * (dd * hh - ee * g)) * invM;
    const ug = (i * akjb + hh * jcal + g * blkc) * invM;
    const ut = -(f * akjb + ee * jcal + dd * blkc) * invM;
    out.unguardedHit = !(ub < 0 || ug < 0 || ub + ug > 1 || ut < tMin || ut > tMax);
  } else out.unguardedHit = cramer.hit;
  return out;
}
