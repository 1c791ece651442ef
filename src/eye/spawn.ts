// Where a shadow ray leaves a surface. Three ways, the lesson of the view:
//
// - 'raw': from the hit point as computed, p = e + t·d, with tMin = 0. p is
//   off the surface by rounding (and by t's error), inside about half the time,
//   so the shadow ray often meets the very surface it leaves: acne.
// - 'epsilon': from p with tMin = SHADOW_EPSILON, the customary fixed bias.
// - 'offset': the hit point's rounding error bounded per coordinate, and the
//   origin moved along the normal just past that box (Wächter and Binder, "A
//   Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems
//   ch. 6, 2019; pbrt-v4's Interaction::OffsetRayOrigin with its error-bounded
//   intersection points, Pharr, Jakob and Humphreys §6.8). The point is first
//   recomputed from the surface itself (projected onto the sphere, or
//   interpolated from the method's β, γ), so its error is a few roundings of
//   its own coordinates, whatever the error of t.
//
// Bounds use pbrt's γ(n) = n·u/(1 − n·u), with u = 2⁻⁵³ in float64 and 2⁻²⁴ in
// float32, where every operation is rounded to float32 (Math.fround), as the
// float32 kernels do; in float32 the surface is the one the float32 kernels
// see, with the scene's coordinates rounded to float32 first.

import type { Precision } from '../math';

/** How a shadow ray leaves the surface. */
export type SpawnMode = 'raw' | 'epsilon' | 'offset';
export const SPAWN_MODES: readonly SpawnMode[] = ['raw', 'epsilon', 'offset'];
/** The eye's shadow setting: none, or shadow rays spawned one of those ways. */
export type ShadowMode = 'off' | SpawnMode;
export const SHADOW_MODES: readonly ShadowMode[] = ['off', ...SPAWN_MODES];

/**
 * tMin for 'epsilon', in units of the shadow ray's d = L − p (the light is at
 * t = 1): 10⁻⁴ of the way to the light, ~10⁻³ in this scene (coordinates ~1–10,
 * the light ~10 away), the size of the fixed biases ray tracers ship (Shirley's
 * Ray Tracing in One Weekend uses 0.001). Far above rounding at this scale
 * (float32's u·|p| ≈ 6·10⁻⁷ at |p| = 10), so it hides the acne here — a guess
 * tuned to one scale: far from the origin rounding outgrows it, and shadows of
 * anything closer than ε to the surface are lost.
 */
export const SHADOW_EPSILON = 1e-4;

/** Unit roundoff of the precision in use. */
export const unitRoundoff = (precision: Precision): number => (precision === 'float32' ? 2 ** -24 : 2 ** -53);

/** pbrt's γ(n) = n·u/(1 − n·u): the relative error bound of n roundings. */
export const gammaN = (n: number, u: number): number => (n * u) / (1 - n * u);

/** A point on a surface with its error bound per coordinate and the unit normal there. */
export interface SurfacePoint {
  x: number;
  y: number;
  z: number;
  /** |computed − some exact point of the surface| ≤ (errX, errY, errZ), per coordinate. */
  errX: number;
  errY: number;
  errZ: number;
  /** The unit geometric normal (outward for a sphere, (b − a) × (c − a) for a triangle). */
  nx: number;
  ny: number;
  nz: number;
}

export function createSurfacePoint(): SurfacePoint {
  return { x: NaN, y: NaN, z: NaN, errX: NaN, errY: NaN, errZ: NaN, nx: NaN, ny: NaN, nz: NaN };
}

const id = (x: number) => x;

/**
 * The point p (p[i..i + 3)) projected onto the sphere (c, R) (sphere[j..j + 4)) in the precision in use,
 * c + w with w = (p − c)·R/|p − c|, and its error bound:
 *   q = p − c exactly as computed; P = c + q·R/|q| is an exact point of the sphere.
 *   w̃ᵢ = fl(qᵢ·fl(R/fl(√fl(q·q)))) is within γ(5)|w̃ᵢ| of qᵢR/|q| (q·q: 3 roundings,
 *   halved by the square root, plus 1; the division; the product — pbrt-v4 counts
 *   the same γ(5) for its sphere), and fl(cᵢ + w̃ᵢ) adds one rounding of the sum,
 *   so |p'ᵢ − Pᵢ| ≤ γ(6)(|cᵢ| + |w̃ᵢ|); γ(7) also covers evaluating the bound.
 * Writes nothing useful for p = c (no direction to project along): NaN.
 */
export function sphereSurfacePoint(
  p: Float64Array,
  i: number,
  sphere: Float64Array,
  j: number,
  precision: Precision,
  out: SurfacePoint,
): SurfacePoint {
  // Arrays in, not doubles: a call passing doubles boxes each one unless inlined.
  const r = precision === 'float32' ? Math.fround : id;
  const u = unitRoundoff(precision);
  const cx = r(sphere[j]),
    cy = r(sphere[j + 1]),
    cz = r(sphere[j + 2]),
    R = r(sphere[j + 3]);
  const qx = r(r(p[i]) - cx),
    qy = r(r(p[i + 1]) - cy),
    qz = r(r(p[i + 2]) - cz);
  const len = r(Math.sqrt(r(r(r(qx * qx) + r(qy * qy)) + r(qz * qz))));
  // len = 0: p is the centre; len = ∞ or NaN: no usable point. NaN propagates.
  const k = len > 0 && len < Infinity ? r(R / len) : NaN;
  const wx = r(qx * k),
    wy = r(qy * k),
    wz = r(qz * k);
  out.x = r(cx + wx);
  out.y = r(cy + wy);
  out.z = r(cz + wz);
  const g = gammaN(7, u);
  out.errX = g * (Math.abs(cx) + Math.abs(wx));
  out.errY = g * (Math.abs(cy) + Math.abs(wy));
  out.errZ = g * (Math.abs(cz) + Math.abs(wz));
  // The outward unit normal, w/R (in doubles: only its direction matters).
  out.nx = wx / R;
  out.ny = wy / R;
  out.nz = wz / R;
  return out;
}

/**
 * The point α·a + β·b + γ·c of the triangle (tri[j..j + 9)) from the method's β = betas[k], γ = gammas[k] (α = 1 − β − γ),
 * in the precision in use, and its error bound:
 *   α̃ = fl(fl(1 − β) − γ) is within γ(2)(1 + |β| + |γ|) of α' = 1 − β − γ, and
 *   P = α'a + βb + γc, weights summing to 1 exactly, lies on the triangle's plane.
 *   p̃ᵢ = fl(fl(fl(α̃aᵢ) + fl(βbᵢ)) + fl(γcᵢ)) is within γ(3)(|α̃aᵢ| + |βbᵢ| + |γcᵢ|)
 *   of α̃aᵢ + βbᵢ + γcᵢ (3 products and 2 sums; pbrt-v4 bounds its barycentric
 *   point the same way), so |p̃ᵢ − Pᵢ| ≤ γ(3)Σ|wⱼpⱼᵢ| + γ(2)(1 + |β| + |γ|)|aᵢ|;
 *   one more rounding in each γ covers evaluating the bound.
 */
export function triangleSurfacePoint(
  betas: Float64Array,
  gammas: Float64Array,
  k: number,
  tri: Float64Array,
  j: number,
  precision: Precision,
  out: SurfacePoint,
): SurfacePoint {
  const r = precision === 'float32' ? Math.fround : id;
  let beta = betas[k],
    gamma = gammas[k];
  const u = unitRoundoff(precision);
  const ax = r(tri[j]),
    ay = r(tri[j + 1]),
    az = r(tri[j + 2]);
  const bx = r(tri[j + 3]),
    by = r(tri[j + 4]),
    bz = r(tri[j + 5]);
  const cx = r(tri[j + 6]),
    cy = r(tri[j + 7]),
    cz = r(tri[j + 8]);
  beta = r(beta);
  gamma = r(gamma);
  const alpha = r(r(1 - beta) - gamma);
  const ux = r(alpha * ax),
    vx = r(beta * bx),
    wx = r(gamma * cx);
  const uy = r(alpha * ay),
    vy = r(beta * by),
    wy = r(gamma * cy);
  const uz = r(alpha * az),
    vz = r(beta * bz),
    wz = r(gamma * cz);
  out.x = r(r(ux + vx) + wx);
  out.y = r(r(uy + vy) + wy);
  out.z = r(r(uz + vz) + wz);
  const g3 = gammaN(4, u),
    g2 = gammaN(3, u) * (1 + Math.abs(beta) + Math.abs(gamma));
  out.errX = g3 * (Math.abs(ux) + Math.abs(vx) + Math.abs(wx)) + g2 * Math.abs(ax);
  out.errY = g3 * (Math.abs(uy) + Math.abs(vy) + Math.abs(wy)) + g2 * Math.abs(ay);
  out.errZ = g3 * (Math.abs(uz) + Math.abs(vz) + Math.abs(wz)) + g2 * Math.abs(az);
  // Unit normal (b − a) × (c − a), in doubles from the rounded vertices (its direction only).
  const e1x = bx - ax,
    e1y = by - ay,
    e1z = bz - az;
  const e2x = cx - ax,
    e2y = cy - ay,
    e2z = cz - az;
  const nx = e1y * e2z - e1z * e2y,
    ny = e1z * e2x - e1x * e2z,
    nz = e1x * e2y - e1y * e2x;
  const nl = Math.hypot(nx, ny, nz);
  out.nx = nx / nl;
  out.ny = ny / nl;
  out.nz = nz / nl;
  return out;
}

// Next representable numbers, by the bits (IEEE 754 numbers of one sign are
// ordered as their bit patterns are). Little- or big-endian, found at load.
const F64 = new Float64Array(1);
const W64 = new Uint32Array(F64.buffer);
const LO = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 0 : 1;
const HI = 1 - LO;
const F32 = new Float32Array(1);
const W32 = new Uint32Array(F32.buffer);

/** The next double towards +∞ (s = 1) or −∞ (s = −1); NaN and the infinity in that direction stay. */
export function nextDouble(x: number, s: 1 | -1): number {
  if (x !== x || x === s * Infinity) return x;
  if (x === 0) return s * Number.MIN_VALUE;
  F64[0] = x;
  // Moving away from zero adds one to the bit pattern's magnitude; towards zero subtracts one.
  if (x > 0 === s > 0) {
    if (W64[LO] === 0xffffffff) {
      W64[LO] = 0;
      W64[HI]++;
    } else W64[LO]++;
  } else if (W64[LO] === 0) {
    W64[LO] = 0xffffffff;
    W64[HI]--;
  } else W64[LO]--;
  return F64[0];
}

/** The next float32 towards +∞ (s = 1) or −∞ (s = −1) from a float32 value x. */
export function nextFloat32(x: number, s: 1 | -1): number {
  if (x !== x || x === s * Infinity) return x;
  if (x === 0) return s * 2 ** -149;
  F32[0] = x;
  if (x > 0 === s > 0) W32[0]++;
  else W32[0]--;
  return F32[0];
}

/**
 * The shadow ray's origin for 'offset' (pbrt-v4's OffsetRayOrigin): the point
 * moved along its normal, turned to the side the ray leaves towards (side = ±1),
 * by δ = Σ|nᵢ|·errᵢ — past every point of the error box, so past the
 * exact surface point the box holds — with each coordinate then rounded one
 * step further away (the sum's own rounding could otherwise bring it back).
 * In float32 the origin is a float32 value, as the float32 kernels read it.
 */
export function offsetOrigin(p: SurfacePoint, side: 1 | -1, precision: Precision, out: Float64Array, i: number): void {
  const nx = side * p.nx,
    ny = side * p.ny,
    nz = side * p.nz;
  const delta = Math.abs(nx) * p.errX + Math.abs(ny) * p.errY + Math.abs(nz) * p.errZ;
  const f32 = precision === 'float32';
  out[i] = away(p.x, delta * nx, f32);
  out[i + 1] = away(p.y, delta * ny, f32);
  out[i + 2] = away(p.z, delta * nz, f32);
}

function away(x: number, off: number, f32: boolean): number {
  if (f32) {
    const y = Math.fround(x + off);
    return off > 0 ? nextFloat32(y, 1) : off < 0 ? nextFloat32(y, -1) : y;
  }
  const y = x + off;
  return off > 0 ? nextDouble(y, 1) : off < 0 ? nextDouble(y, -1) : y;
}
