// The exact reference. Every finite double is a dyadic rational m·2^k, so a
// ray, a sphere or a triangle scaled by one common power of two becomes
// integers, and every polynomial the intersectors evaluate becomes an exact
// BigInt. Verdicts (the discriminant's sign, the edge tests, the t range) are
// decided exactly; t, β, γ are correctly rounded to the nearest double
// (ties to even). Slow by design: it is the ruler the other methods are
// measured with, and the page's live error readout.

import type { SphereSteps, TriangleSteps } from './types';
import { OK, sphereInputCode, triangleInputCode } from './validate';

const F64 = new Float64Array(1);
const U64 = new BigUint64Array(F64.buffer);

/** A finite double as [m, k] with x = m·2^k exactly (m a BigInt, k ≥ −1074). */
export function decompose(x: number): [bigint, number] {
  F64[0] = x;
  const bits = U64[0];
  const neg = bits >> 63n === 1n;
  const be = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & 0xfffffffffffffn;
  // be = 0: subnormal (or zero), no hidden bit and exponent −1022.
  const m = be === 0 ? frac : frac | 0x10000000000000n;
  const k = (be === 0 ? 1 : be) - 1075;
  return [neg ? -m : m, k];
}

/** The numbers `xs` as integers X_i = x_i·2^(−shift) for one common shift. */
export function toIntegers(xs: readonly number[]): { ints: bigint[]; shift: number } {
  const parts = xs.map(decompose);
  let shift = Infinity;
  for (const [m, k] of parts) if (m !== 0n && k < shift) shift = k;
  if (shift === Infinity) shift = 0;
  const ints = parts.map(([m, k]) => m << BigInt(k - shift));
  return { ints, shift };
}

/** Number of bits of a non-negative BigInt (0 for 0). */
export function bitLength(n: bigint): number {
  if (n === 0n) return 0;
  const hex = n.toString(16);
  const lead = parseInt(hex[0], 16);
  return (hex.length - 1) * 4 + (32 - Math.clz32(lead));
}

/** m·2^e as a double, for an integer |m| ≤ 2^53 whose value is representable. */
function ldexp(m: number, e: number): number {
  // Two steps, each exact: the first keeps the value normal, the second lands
  // on the representable result (the caller guarantees it is one).
  if (e > 1023) return m * 2 ** 1023 * 2 ** (e - 1023);
  if (e < -1022) return m * 2 ** -1022 * 2 ** (e + 1022);
  return m * 2 ** e;
}

/** n/d correctly rounded to the nearest double, ties to even (d ≠ 0). */
export function ratToDouble(n: bigint, d: bigint): number {
  if (d === 0n) return NaN;
  if (n === 0n) return 0;
  const neg = n < 0n !== d < 0n;
  if (n < 0n) n = -n;
  if (d < 0n) d = -d;
  // n/d lies in [2^(bn−bd−1), 2^(bn−bd+1)); pick e so the quotient has 54 or 55 bits.
  let e = bitLength(n) - bitLength(d) - 54;
  // Subnormal results keep their bits at 2^−1074 and above.
  if (e < -1074 - 1) e = -1074 - 1;
  const num = e >= 0 ? n : n << BigInt(-e);
  const den = e >= 0 ? d << BigInt(e) : d;
  const q = num / den;
  const rem = num - q * den;
  // Now value = (q + rem/den)·2^e with q < 2^55. Keep 53 bits (or fewer when
  // subnormal): drop the low `drop` bits of q, with rem as the sticky part.
  const qBits = bitLength(q);
  let drop = Math.max(qBits - 53, 0);
  if (e + drop < -1074) drop = -1074 - e;
  const mask = (1n << BigInt(drop)) - 1n;
  const low = q & mask;
  let m = q >> BigInt(drop);
  const half = drop > 0 ? 1n << BigInt(drop - 1) : 0n;
  const sticky = rem !== 0n;
  let roundUp = false;
  if (drop > 0) {
    if (low > half || (low === half && sticky)) roundUp = true;
    else if (low === half && !sticky) roundUp = (m & 1n) === 1n;
  }
  if (roundUp) m += 1n;
  const exp = e + drop;
  // Overflow: the rounded value reaches 2^1024.
  if (bitLength(m) + exp > 1024) return neg ? -Infinity : Infinity;
  const v = ldexp(Number(m), exp);
  return neg ? -v : v;
}

/** An integer times 2^k correctly rounded. */
export function scaledToDouble(n: bigint, k: number): number {
  return k >= 0 ? ratToDouble(n << BigInt(k), 1n) : ratToDouble(n, 1n << BigInt(-k));
}

/** ⌊√n⌋ for n ≥ 0 (Newton's method on BigInts). */
export function isqrt(n: bigint): bigint {
  if (n < 0n) throw new RangeError('isqrt of a negative number');
  if (n < 2n) return n;
  // Start above the root: 2^⌈bits/2⌉ > √n, and Newton decreases monotonically.
  let x = 1n << BigInt((bitLength(n) + 1) >> 1);
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

/** A double τ as the fraction tn/td with td a power of two (τ finite). */
function dyadic(x: number): [bigint, bigint] {
  const [m, k] = decompose(x);
  return k >= 0 ? [m << BigInt(k), 1n] : [m, 1n << BigInt(-k)];
}

function sign(x: bigint): number {
  return x > 0n ? 1 : x < 0n ? -1 : 0;
}

/**
 * sign((−h + σ√D)/A − τ) for A > 0, D ≥ 0, σ = ±1, τ a finite double or the
 * fraction [tn, td] (td > 0): is the root σ at, after or before τ? Exact:
 * compare σ√D with W = Aτ + h.
 */
function compareRoot(h: bigint, A: bigint, D: bigint, sigma: 1 | -1, tau: number | [bigint, bigint]): number {
  const [tn, td] = typeof tau === 'number' ? dyadic(tau) : tau;
  const W = A * tn + h * td; // (Aτ + h)·td
  const X = D * td * td; // D·td²
  if (sigma === 1) return W < 0n ? 1 : sign(X - W * W);
  return W > 0n ? -1 : sign(W * W - X);
}

/** Correctly rounded (−h + σ√D)/A for A > 0, D ≥ 0 (Ziv's strategy when √D is irrational). */
function roundRoot(h: bigint, A: bigint, D: bigint, sigma: 1 | -1): number {
  const r = isqrt(D);
  if (r * r === D) return ratToDouble(-h + BigInt(sigma) * r, A);
  // √D is irrational, so the root is never a double nor a tie: bound √D·2^k
  // between S and S + 1, round both ends of the root's interval, and refine
  // until they round to the same double (rounding is monotonic).
  let k = 128 + bitLength(A);
  for (;;) {
    const scale = 1n << BigInt(k);
    const S = isqrt(D << BigInt(2 * k));
    const base = -h * scale;
    const lo = sigma === 1 ? base + S : base - S - 1n;
    const hi = sigma === 1 ? base + S + 1n : base - S;
    const den = A * scale;
    const a = ratToDouble(lo, den);
    const b = ratToDouble(hi, den);
    if (a === b) return a;
    k *= 2;
  }
}

/**
 * Exact ray–sphere test on the doubles given. Returns the correctly rounded
 * nearest root in [tMin, tMax] (decided exactly) or +Infinity; the steps are
 * the exact A, B, C, B² − 4AC, t0, t1, |l| each rounded once.
 */
export function sphereExact(
  rays: Float64Array,
  spheres: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  s?: SphereSteps,
): number {
  let hits = 0;
  for (let k = 0; k < n; k++) {
    const t = sphereExactOne(rays, 6 * k, spheres, 4 * k, tMin, tMax, s);
    out[k] = t;
    if (t !== Infinity) hits++;
  }
  return hits;
}

export function sphereExactOne(
  x: Float64Array,
  i: number,
  p: Float64Array,
  j: number,
  tMin: number,
  tMax: number,
  s?: SphereSteps,
): number {
  const ox = x[i],
    oy = x[i + 1],
    oz = x[i + 2],
    dx = x[i + 3],
    dy = x[i + 4],
    dz = x[i + 5];
  const cx = p[j],
    cy = p[j + 1],
    cz = p[j + 2],
    r = p[j + 3];
  // Bad input is a miss (the trace reports why before calling).
  if (sphereInputCode(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, true) !== OK) {
    if (s !== undefined) s.A = s.B = s.C = s.discriminant = s.t0 = s.t1 = s.perpDistance = NaN;
    return Infinity;
  }
  const { ints, shift } = toIntegers([ox, oy, oz, dx, dy, dz, cx, cy, cz, r]);
  const [Ox, Oy, Oz, Dx, Dy, Dz, Cx, Cy, Cz, R] = ints;
  const fx = Ox - Cx,
    fy = Oy - Cy,
    fz = Oz - Cz;
  const A = Dx * Dx + Dy * Dy + Dz * Dz;
  const h = Dx * fx + Dy * fy + Dz * fz;
  const ff = fx * fx + fy * fy + fz * fz;
  const C = ff - R * R;
  const D = h * h - A * C; // (B² − 4AC)/4
  if (s !== undefined) {
    // Each integer of degree 2 carries the scale 2^(2·shift).
    s.A = scaledToDouble(A, 2 * shift);
    s.B = scaledToDouble(2n * h, 2 * shift);
    s.C = scaledToDouble(C, 2 * shift);
    s.discriminant = scaledToDouble(4n * D, 4 * shift);
    // |l|² = ff − h²/A = (A·ff − h²)/A in units of 2^(2·shift).
    // Rounded twice (the quotient, then the square root): faithful, for display.
    const l2num = A * ff - h * h;
    const l2 = shift >= 0 ? ratToDouble(l2num << BigInt(2 * shift), A) : ratToDouble(l2num, A << BigInt(-2 * shift));
    s.perpDistance = A === 0n ? NaN : Math.sqrt(l2);
  }
  // A = 0 (zero direction) is rejected before any method runs; guard anyway.
  if (A === 0n || D < 0n) {
    if (s !== undefined) s.t0 = s.t1 = NaN;
    return Infinity;
  }
  const t0 = roundRoot(h, A, D, -1);
  const t1 = roundRoot(h, A, D, 1);
  if (s !== undefined) {
    s.t0 = t0;
    s.t1 = t1;
  }
  for (const sigma of [-1, 1] as const) {
    if (compareRoot(h, A, D, sigma, tMin) < 0) continue;
    if (compareRoot(h, A, D, sigma, tMax) > 0) continue;
    return sigma === -1 ? t0 : t1;
  }
  return Infinity;
}

/** t − E and t + E as exact fractions (t, E finite doubles). */
function interval(t: number, E: number): [[bigint, bigint], [bigint, bigint]] {
  const [tn, td] = dyadic(t);
  const [en, ed] = dyadic(E);
  const den = td * ed;
  return [
    [tn * ed - en * td, den],
    [tn * ed + en * td, den],
  ];
}

/**
 * Is the exact root σ (−1 the smaller, +1 the larger) of ray x[i..] and
 * sphere p[j..] within E of t, |t − t*| ≤ E, decided exactly? False when the
 * roots are not real or the input is invalid. (For tests of robust's
 * certificates.)
 */
export function sphereRootWithin(
  x: Float64Array,
  i: number,
  p: Float64Array,
  j: number,
  sigma: 1 | -1,
  t: number,
  E: number,
): boolean {
  if (!Number.isFinite(t) || !(E >= 0) || !Number.isFinite(E)) return false;
  const xs = [x[i], x[i + 1], x[i + 2], x[i + 3], x[i + 4], x[i + 5], p[j], p[j + 1], p[j + 2], p[j + 3]];
  if (sphereInputCode(xs[0], xs[1], xs[2], xs[3], xs[4], xs[5], xs[6], xs[7], xs[8], xs[9], true) !== OK) return false;
  const [Ox, Oy, Oz, Dx, Dy, Dz, Cx, Cy, Cz, R] = toIntegers(xs).ints;
  const fx = Ox - Cx,
    fy = Oy - Cy,
    fz = Oz - Cz;
  const A = Dx * Dx + Dy * Dy + Dz * Dz;
  const h = Dx * fx + Dy * fy + Dz * fz;
  const D = h * h - A * (fx * fx + fy * fy + fz * fz - R * R);
  if (D < 0n) return false;
  const [lo, hi] = interval(t, E);
  return compareRoot(h, A, D, sigma, lo) >= 0 && compareRoot(h, A, D, sigma, hi) <= 0;
}

/**
 * Is the exact t where ray x[i..] meets the plane of triangle p[j..] within E
 * of t, decided exactly? False when parallel or invalid.
 */
export function triangleTWithin(x: Float64Array, i: number, p: Float64Array, j: number, t: number, E: number): boolean {
  if (!Number.isFinite(t) || !(E >= 0) || !Number.isFinite(E)) return false;
  const xs: number[] = [];
  for (let k = 0; k < 6; k++) xs.push(x[i + k]);
  for (let k = 0; k < 9; k++) xs.push(p[j + k]);
  if (xs.some((v) => !Number.isFinite(v))) return false;
  const [Ox, Oy, Oz, Dx, Dy, Dz, Ax, Ay, Az, Bx, By, Bz, Cx, Cy, Cz] = toIntegers(xs).ints;
  const e1x = Bx - Ax,
    e1y = By - Ay,
    e1z = Bz - Az;
  const e2x = Cx - Ax,
    e2y = Cy - Ay,
    e2z = Cz - Az;
  const nx = e1y * e2z - e1z * e2y,
    ny = e1z * e2x - e1x * e2z,
    nz = e1x * e2y - e1y * e2x;
  // t* = n·(a − e)/(n·d); the shift is common to numerator and denominator.
  let num = nx * (Ax - Ox) + ny * (Ay - Oy) + nz * (Az - Oz);
  let den = nx * Dx + ny * Dy + nz * Dz;
  if (den === 0n) return false;
  if (den < 0n) {
    num = -num;
    den = -den;
  }
  const [[ln, ld], [hn, hd]] = interval(t, E);
  // lo ≤ num/den ≤ hi, denominators positive.
  return ln * den <= num * ld && num * hd <= hn * den;
}

/** Is (b − a) × (c − a) exactly the zero vector? (collinear or repeated vertices) */
export function triangleDegenerateExact(
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
): boolean {
  const [Ax, Ay, Az, Bx, By, Bz, Cx, Cy, Cz] = toIntegers([ax, ay, az, bx, by, bz, cx, cy, cz]).ints;
  const e1x = Bx - Ax,
    e1y = By - Ay,
    e1z = Bz - Az;
  const e2x = Cx - Ax,
    e2y = Cy - Ay,
    e2z = Cz - Az;
  return e1y * e2z - e1z * e2y === 0n && e1z * e2x - e1x * e2z === 0n && e1x * e2y - e1y * e2x === 0n;
}

/**
 * Exact ray–triangle test on the doubles given. The verdict (inside, on the
 * boundary — a hit — or outside; t in [tMin, tMax]; the face) is exact; β, γ,
 * α and t are each correctly rounded. Returns t or +Infinity.
 */
export function triangleExact(
  rays: Float64Array,
  tris: Float64Array,
  out: Float64Array,
  n: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  let hits = 0;
  for (let k = 0; k < n; k++) {
    const t = triangleExactOne(rays, 6 * k, tris, 9 * k, tMin, tMax, cull, s);
    out[k] = t;
    if (t !== Infinity) hits++;
  }
  return hits;
}

export function triangleExactOne(
  x: Float64Array,
  i: number,
  p: Float64Array,
  j: number,
  tMin: number,
  tMax: number,
  cull: boolean,
  s?: TriangleSteps,
): number {
  const ox = x[i],
    oy = x[i + 1],
    oz = x[i + 2],
    dx = x[i + 3],
    dy = x[i + 4],
    dz = x[i + 5];
  const ax = p[j],
    ay = p[j + 1],
    az = p[j + 2],
    bx = p[j + 3],
    by = p[j + 4],
    bz = p[j + 5];
  const cx = p[j + 6],
    cy = p[j + 7],
    cz = p[j + 8];
  // Bad input is a miss: non-finite numbers, zero direction, or an exactly degenerate triangle.
  if (
    triangleInputCode(ox, oy, oz, dx, dy, dz, ax, ay, az, bx, by, bz, cx, cy, cz, false) !== OK ||
    triangleDegenerateExact(ax, ay, az, bx, by, bz, cx, cy, cz)
  ) {
    if (s !== undefined) {
      s.beta = s.gamma = s.alpha = s.tPlane = s.det = NaN;
      s.frontFace = s.culled = false;
      s.a = s.b = s.c = s.d = s.e = s.f = s.g = s.h = s.i = s.j = s.k = s.l = s.M = NaN;
    }
    return Infinity;
  }
  const { ints, shift } = toIntegers([ox, oy, oz, dx, dy, dz, ax, ay, az, bx, by, bz, cx, cy, cz]);
  const [Ox, Oy, Oz, Dx, Dy, Dz, Ax, Ay, Az, Bx, By, Bz, Cx, Cy, Cz] = ints;
  const e1x = Bx - Ax,
    e1y = By - Ay,
    e1z = Bz - Az;
  const e2x = Cx - Ax,
    e2y = Cy - Ay,
    e2z = Cz - Az;
  // P = d × e2, det = e1·P = −d·n: Cramer's rule in exact integers.
  const px = Dy * e2z - Dz * e2y;
  const py = Dz * e2x - Dx * e2z;
  const pz = Dx * e2y - Dy * e2x;
  const det = e1x * px + e1y * py + e1z * pz;
  const sx = Ox - Ax,
    sy = Oy - Ay,
    sz = Oz - Az;
  const qx = sy * e1z - sz * e1y;
  const qy = sz * e1x - sx * e1z;
  const qz = sx * e1y - sy * e1x;
  const betaN = sx * px + sy * py + sz * pz;
  const gammaN = Dx * qx + Dy * qy + Dz * qz;
  const tN = e2x * qx + e2y * qy + e2z * qz;
  const alphaN = det - betaN - gammaN;
  const culled = cull && det < 0n;
  if (s !== undefined) {
    const ok = det !== 0n;
    s.beta = ok ? ratToDouble(betaN, det) : NaN;
    s.gamma = ok ? ratToDouble(gammaN, det) : NaN;
    s.alpha = ok ? ratToDouble(alphaN, det) : NaN;
    s.tPlane = ok ? ratToDouble(tN, det) : NaN;
    // det is of degree 3, so it carries the scale 2^(3·shift).
    s.det = scaledToDouble(det, 3 * shift);
    s.frontFace = det > 0n;
    s.culled = culled;
    s.a = s.b = s.c = s.d = s.e = s.f = s.g = s.h = s.i = s.j = s.k = s.l = s.M = NaN;
  }
  // det = 0: the ray is parallel to the plane (or the triangle is degenerate).
  if (det === 0n || culled) return Infinity;
  const sd = BigInt(sign(det));
  if (betaN * sd < 0n || gammaN * sd < 0n || alphaN * sd < 0n) return Infinity;
  // t = tN/det against τ = n/2^k: compare tN·2^k with n·det, signs by det.
  const [mn, md] = dyadic(tMin);
  if ((tN * md - mn * det) * sd < 0n) return Infinity;
  const [xn, xd] = dyadic(tMax);
  if ((tN * xd - xn * det) * sd > 0n) return Infinity;
  return ratToDouble(tN, det);
}
