// castRays: the nearest hit of each ray over a small scene — a flat list of
// spheres and triangles in the batch layouts (cx, cy, cz, r per sphere; ax, …,
// cz per triangle). The scene the page casts has one sphere and one triangle,
// so there is no acceleration structure: every ray meets every primitive
// (docs/architecture.md, "Model only what a scene needs").
//
// It runs the batch kernels (intersectSpheres/intersectTriangles, from the
// registry: an unknown method or precision is their RangeError), which test
// ray k against primitive k, so each primitive is laid out once per ray in
// scratch (by doubling copies: a memmove, not a loop) and kept there while the
// scene stays the same — a drag of e or d casts new rays against the same
// copies. The kernels' t is bit for bit the trace's t (batch.ts), so the
// nearest hit is the one traceSphere/traceTriangle would report.
//
// β and γ are the method's own numbers, the values its trace shows: for each
// ray whose nearest hit is a triangle, the method's kernel runs on that ray
// alone with a steps object (n = 1), the call traceTriangle makes. Only
// triangle pixels pay for it; the batch kernels stay the fast path for the
// rest. Measured per triangle pixel: ~0.05–0.2 µs for cramer … watertight
// (float32 too; a whole traceTriangle call costs 0.2–1 µs). robust's steps
// path computes exact's correctly rounded β, γ in BigInt (~14 µs: 100 ms for
// an image the triangle fills), so for robust the same doubles are certified
// without BigInt first (exactBarycentrics, below), robust's own path taking
// the rest. src/eye/bench.ts reports what each costs an image.

import { intersectSpheres, intersectTriangles, type SphereBatchOptions, type TriangleBatchOptions } from './batch';
import { hasPrecision, kernelOf, methodsOf, PRECISIONS, type TriangleKernel } from './registry';
import { createTriangleTrace } from './trace';
import type { Precision, SphereMethod, TriangleMethod, TriangleSteps } from './types';
import { resolveRange } from './validate';

/** The methods castRays can cast with: those with a batch kernel (exact has none). */
export type CastSphereMethod = Exclude<SphereMethod, 'exact'>;
export type CastTriangleMethod = Exclude<TriangleMethod, 'exact'>;

/** A scene as packed arrays: 4 numbers per sphere, 9 per triangle. */
export interface CastScene {
  spheres: Float64Array;
  triangles: Float64Array;
}

/** Per ray: the nearest hit. */
export interface CastHits {
  /** The nearest t in [tMin, tMax]; +Infinity for a miss (the kernels' convention). */
  t: Float64Array;
  /** Which primitive: 0 … S−1 the spheres, S … S+T−1 the triangles; −1 for none. */
  primitive: Int32Array;
  /** β and γ of a triangle hit, as the method computed them; NaN otherwise (or when not asked for). */
  beta: Float64Array;
  gamma: Float64Array;
}

export interface CastOptions {
  sphereMethod?: CastSphereMethod;
  triangleMethod?: CastTriangleMethod;
  precision?: Precision;
  tMin?: number;
  tMax?: number;
  cullBackfaces?: boolean;
  /** Fill beta and gamma (default true); shadow rays need only t and which primitive. */
  barycentrics?: boolean;
  /** Cast only the first `count` rays (default: as many as rays and hits hold). */
  count?: number;
  /** Caller-held scratch; by default one module-level scratch is shared. */
  scratch?: CastScratch;
}

/** Scratch for castRays: grown when the ray count or the scene grows, reused otherwise. */
export interface CastScratch {
  /** One buffer per primitive, that primitive repeated once per ray (the kernels' layout). */
  sphereCopies: Float64Array[];
  triangleCopies: Float64Array[];
  /** How many rays each copy holds, valid while its first entry equals the scene's (checked per call). */
  sphereCopied: number[];
  triangleCopied: number[];
  /** One primitive's t per ray. */
  t: Float64Array;
  /** One ray, one triangle, one t and a steps object: the n = 1 call that gives β and γ. */
  ray: Float64Array;
  prim: Float64Array;
  t1: Float64Array;
  steps: TriangleSteps;
}

export function createCastScratch(): CastScratch {
  return {
    sphereCopies: [],
    triangleCopies: [],
    sphereCopied: [],
    triangleCopied: [],
    t: new Float64Array(0),
    ray: new Float64Array(6),
    prim: new Float64Array(9),
    t1: new Float64Array(1),
    steps: createTriangleTrace(),
  };
}

/** Hit arrays for n rays. */
export function createCastHits(n: number): CastHits {
  return {
    t: new Float64Array(n),
    primitive: new Int32Array(n),
    beta: new Float64Array(n),
    gamma: new Float64Array(n),
  };
}

const shared = createCastScratch();
const range = [0, 0];
const sphereOptions: SphereBatchOptions = {};
const triangleOptions: TriangleBatchOptions = {};

/**
 * Makes copies[index] hold primitive `index` of `prims` (stride numbers each)
 * repeated n times. Kept from the last call when the values are the same
 * (compared as numbers: a NaN never matches, so it is simply copied again).
 */
function layOut(
  prims: Float64Array,
  index: number,
  stride: number,
  n: number,
  copies: Float64Array[],
  copied: number[],
): Float64Array {
  let buf = copies[index];
  if (buf === undefined || buf.length < n * stride) {
    // Grow to the ray count (allocation only when the count grows).
    buf = copies[index] = new Float64Array(n * stride);
    copied[index] = 0;
  }
  const base = index * stride;
  let same = copied[index] >= n;
  for (let q = 0; q < stride && same; q++) same = buf[q] === prims[base + q];
  if (!same) {
    for (let q = 0; q < stride; q++) buf[q] = prims[base + q];
    // Doubling copies: log₂ n memmoves instead of n·stride scalar writes.
    const total = n * stride;
    for (let len = stride; len < total; len *= 2) buf.copyWithin(len, 0, Math.min(len, total - len));
    copied[index] = n;
  }
  return buf;
}

/**
 * Every sphere method × triangle method × precision castRays can cast with
 * (both with a batch kernel in that precision), float64 first, from the registry.
 */
export function castCombinations(): [CastSphereMethod, CastTriangleMethod, Precision][] {
  const out: [CastSphereMethod, CastTriangleMethod, Precision][] = [];
  for (const p of PRECISIONS)
    for (const sm of methodsOf('sphere', { batch: true }))
      for (const tm of methodsOf('triangle', { batch: true }))
        if (hasPrecision('sphere', sm, p) && hasPrecision('triangle', tm, p))
          out.push([sm as CastSphereMethod, tm as CastTriangleMethod, p]);
  return out;
}

/**
 * The kernels castRays runs (the registry's lookup, registry.ts): an unknown
 * method or precision, exact (no batch kernel), or robust in float32 throws a
 * RangeError naming the choices.
 */
function checkMethods(sphereMethod: string, triangleMethod: string, precision: string): TriangleKernel {
  kernelOf('sphere', sphereMethod, precision, true);
  return kernelOf('triangle', triangleMethod, precision, true);
}

/**
 * Casts each ray (ox, oy, oz, dx, dy, dz) against every sphere and triangle of
 * the scene; writes the nearest hit to `hits` and returns how many rays hit.
 * Ties go to the lower primitive index. Bad input (NaN, zero d, a negative
 * radius, a degenerate triangle) never hits, as in the kernels; an unknown
 * method or precision throws a RangeError.
 */
export function castRays(rays: Float64Array, scene: CastScene, hits: CastHits, options: CastOptions = {}): number {
  const sphereMethod = options.sphereMethod ?? 'stable';
  const triangleMethod = options.triangleMethod ?? 'watertight';
  const precision = options.precision ?? 'float64';
  const triangleKernel = checkMethods(sphereMethod, triangleMethod, precision);
  const s = options.scratch ?? shared;
  const n = Math.max(
    0,
    Math.min(
      Math.floor(rays.length / 6),
      hits.t.length,
      hits.primitive.length,
      hits.beta.length,
      hits.gamma.length,
      options.count ?? Infinity,
    ),
  );
  const nS = Math.floor(scene.spheres.length / 4);
  const nT = Math.floor(scene.triangles.length / 9);
  const t = hits.t,
    prim = hits.primitive;
  t.fill(Infinity, 0, n);
  prim.fill(-1, 0, n);
  hits.beta.fill(NaN, 0, n);
  hits.gamma.fill(NaN, 0, n);
  if (n === 0) return 0;
  if (s.t.length < n) s.t = new Float64Array(n);
  const tk = s.t;

  sphereOptions.method = sphereMethod;
  sphereOptions.precision = precision;
  sphereOptions.tMin = options.tMin;
  sphereOptions.tMax = options.tMax;
  for (let q = 0; q < nS; q++) {
    const copy = layOut(scene.spheres, q, 4, n, s.sphereCopies, s.sphereCopied);
    if (intersectSpheres(rays, copy, tk, sphereOptions) === 0) continue;
    for (let k = 0; k < n; k++)
      if (tk[k] < t[k]) {
        t[k] = tk[k];
        prim[k] = q;
      }
  }
  triangleOptions.method = triangleMethod;
  triangleOptions.precision = precision;
  triangleOptions.tMin = options.tMin;
  triangleOptions.tMax = options.tMax;
  triangleOptions.cullBackfaces = options.cullBackfaces === true;
  for (let q = 0; q < nT; q++) {
    const copy = layOut(scene.triangles, q, 9, n, s.triangleCopies, s.triangleCopied);
    if (intersectTriangles(rays, copy, tk, triangleOptions) === 0) continue;
    for (let k = 0; k < n; k++)
      if (tk[k] < t[k]) {
        t[k] = tk[k];
        prim[k] = nS + q;
      }
  }

  let count = 0;
  for (let k = 0; k < n; k++) count += prim[k] >= 0 ? 1 : 0;
  if (options.barycentrics !== false && nT > 0)
    fillBarycentrics(rays, scene.triangles, nS, n, hits, s, options, triangleKernel);
  return count;
}

/**
 * β, γ of each triangle hit: the method's core on that ray alone, n = 1 with a
 * steps object — the very call traceTriangle makes (trace.ts), so the numbers
 * are the ones its trace shows (tests/math/cast.test.ts holds them bit for bit).
 * The kernel already found the hit, so the input passed the trace's checks.
 */
function fillBarycentrics(
  rays: Float64Array,
  tris: Float64Array,
  nS: number,
  n: number,
  hits: CastHits,
  s: CastScratch,
  options: CastOptions,
  core: TriangleKernel,
): void {
  // β and γ do not depend on the range (every method computes them before it decides),
  // but the call is the trace's: [tMin, tMax] resolved as it resolves them.
  if (!resolveRange(options.tMin, options.tMax, range)) return;
  const cull = options.cullBackfaces === true;
  const robust = options.triangleMethod === 'robust';
  const ray = s.ray,
    prim = s.prim,
    steps = s.steps,
    t1 = s.t1;
  let loaded = -1;
  for (let k = 0; k < n; k++) {
    const q = hits.primitive[k] - nS;
    if (q < 0) continue;
    if (q !== loaded) {
      for (let i = 0; i < 9; i++) prim[i] = tris[9 * q + i];
      loaded = q;
    }
    // robust: its β, γ are exact's, correctly rounded; certified here without BigInt when possible.
    if (robust) {
      if (exactBarycentrics(rays, 6 * k, prim, BG)) {
        hits.beta[k] = BG[0];
        hits.gamma[k] = BG[1];
        robustBarycentricCount.certified++;
        continue;
      }
      robustBarycentricCount.fallback++;
    }
    for (let i = 0; i < 6; i++) ray[i] = rays[6 * k + i];
    core(ray, prim, t1, 1, range[0], range[1], cull, steps);
    hits.beta[k] = steps.beta;
    hits.gamma[k] = steps.gamma;
  }
}

// ---------------------------------------------------------------------------
// robust's β and γ, fast. robust's steps path (robustTriangle.ts) reports
// exact's β = βN/det and γ = γN/det correctly rounded (ties to even), computed
// in BigInt (~14 µs a ray), with exact.ts's
//   βN = s·(d × e2),  γN = d·(s × e1),  det = e1·(d × e2),   s = e − a, e1 = b − a, e2 = c − a.
// By the triple product's symmetries all three are linear in d for a fixed
// origin and triangle:
//   βN = d·Wβ, Wβ = e2 × s;   γN = d·Wγ, Wγ = s × e1;   det = d·WD, WD = e2 × e1,
// and every pixel ray of the eye shares its origin. So the W's are formed once
// per origin and triangle to ~106 bits (s, e1, e2 exact as double-doubles by
// TwoSum; products by Dekker/Veltkamp TwoProduct; sums by Ogita–Rump–Oishi's
// Sum2, "Accurate sum and dot product", SISC 2005), and per ray three dot
// products and a double-double quotient give β with a counted error bound E
// (pbrt's γ(n) vocabulary, u = 2⁻⁵³). Ziv's rounding test then certifies the
// correct rounding: when the interval [q − E, q + E] around the quotient lies
// strictly between the two midpoints around the nearest double m, m is the
// correctly rounded exact β — the very number robust's trace shows. When it
// cannot certify (E too large: det or βN nearly cancelled; β within E of a
// midpoint, e.g. exactly half-way; β = 0 on an edge; magnitudes near over- or
// underflow), robust's own steps path decides. tests/math/cast.test.ts holds
// the results to traceTriangle's bit for bit.

const u = 2 ** -53;
/** pbrt's γ(n) = n·u/(1 − n·u). */
const gam = (n: number) => (n * u) / (1 - n * u);
/** The rounding of each bound's own evaluation, with room. */
const KB = 1 + 16 * u;
/** Absolute slack: an underflowing rounding errs by at most 2⁻¹⁰⁷⁵ (far below this). */
const TINY = 1e-300;
/** Inputs below this magnitude keep every product of three finite (1e50³ = 1e150). */
const TAME = 1e50;
/** Veltkamp's splitting constant 2^27 + 1. */
const SPLIT = 134217729;

/** How many robust β, γ pairs the certified path gave, and how many went to robust's own steps path (for tests and the bench). */
export const robustBarycentricCount = { certified: 0, fallback: 0 };

/** β, γ out of exactBarycentrics. */
const BG = new Float64Array(2);
/** The origin and triangle the W's were formed for; NaN: none yet. */
const KEY = new Float64Array(12).fill(NaN);
/** Wβ, Wγ, WD: per vector 3 hi parts, their Veltkamp halves (3 + 3), 3 lo parts, 3 error bounds (15 numbers). */
const WV = new Float64Array(45);
let wOk = false;

/** x as hi + lo, both written to DD (module scratch). */
const DD = new Float64Array(2);
function twoSum(a: number, b: number): void {
  const s = a + b;
  const w = s - a;
  DD[0] = s;
  DD[1] = a - (s - w) + (b - w);
}

/** The difference p − q as an exact double-double into XS[i], XS[i + 3] (hi, lo). */
function diff(out: Float64Array, i: number, p: number, q: number): void {
  twoSum(p, -q);
  out[i] = DD[0];
  out[i + 3] = DD[1];
}

/** s, e1, e2 as double-doubles: [sh(3), sl(3), e1h(3), e1l(3), e2h(3), e2l(3)]. */
const XS = new Float64Array(18);
/** Terms of one sum (at most 9). */
const TERMS = new Float64Array(9);

/** Σ TERMS[0..n) as hi + lo into DD (exact sum of the two), returning the bound on |hi + lo − Σ|: γ(n−1)²Σ|terms| (Sum2). */
function sum2(n: number): number {
  let s = TERMS[0],
    e = 0,
    abs = Math.abs(TERMS[0]);
  for (let i = 1; i < n; i++) {
    const x = TERMS[i];
    const t = s + x;
    const w = t - s;
    e += s - (t - w) + (x - w);
    s = t;
    abs += Math.abs(x);
  }
  twoSum(s, e);
  const g = gam(n - 1);
  return g * g * abs * KB;
}

/**
 * One component of W = Z × X from double-doubles: Z_j X_k − Z_k X_j, into WV at
 * `at` (hi, its halves, lo, error bound). Each product of double-doubles
 * (ah + al)(bh + bl) = TwoProduct(ah, bh) + fl(ah·bl + al·bh), dropping al·bl:
 * within 6u²|ah·bh| (|al| ≤ u|ah|, |bl| ≤ u|bh| after TwoSum).
 */
function crossPart(zj: number, xk: number, zk: number, xj: number, at: number, comp: number): void {
  // zj etc. are offsets into XS of a hi part; the lo part is 3 further.
  let n = 0;
  let extra = 0;
  for (let side = 0; side < 2; side++) {
    const ah = XS[side === 0 ? zj : zk],
      al = XS[(side === 0 ? zj : zk) + 3];
    const bh = XS[side === 0 ? xk : xj],
      bl = XS[(side === 0 ? xk : xj) + 3];
    const sg = side === 0 ? 1 : -1;
    const p = ah * bh;
    let z = SPLIT * ah;
    const ahh = z - (z - ah),
      ahl = ah - ahh;
    z = SPLIT * bh;
    const bhh = z - (z - bh),
      bhl = bh - bhh;
    const pe = ahl * bhl - (p - ahh * bhh - ahl * bhh - ahh * bhl);
    TERMS[n++] = sg * p;
    TERMS[n++] = sg * pe;
    TERMS[n++] = sg * (ah * bl + al * bh);
    extra += Math.abs(p);
  }
  const errSum = sum2(n);
  const h = DD[0],
    l = DD[1];
  const z = SPLIT * h;
  const hh = z - (z - h);
  WV[at + comp] = h;
  WV[at + 3 + comp] = hh;
  WV[at + 6 + comp] = h - hh;
  WV[at + 9 + comp] = l;
  WV[at + 12 + comp] = (6 * u * u * extra * (1 + 4 * u) + errSum) * KB + TINY;
}

/** Forms Wβ = e2 × s, Wγ = s × e1, WD = e2 × e1 for origin (ox, oy, oz) and triangle prim; false when not tame. */
function formW(ox: number, oy: number, oz: number, prim: Float64Array): boolean {
  let big = Math.abs(ox) + Math.abs(oy) + Math.abs(oz);
  for (let i = 0; i < 9; i++) big += Math.abs(prim[i]);
  // NaN fails too.
  if (!(big < TAME)) return false;
  diff(XS, 0, ox, prim[0]); // s = e − a
  diff(XS, 1, oy, prim[1]);
  diff(XS, 2, oz, prim[2]);
  for (let i = 0; i < 3; i++) {
    diff(XS, 6 + i, prim[3 + i], prim[i]); // e1 = b − a
    diff(XS, 12 + i, prim[6 + i], prim[i]); // e2 = c − a
  }
  // (Z × X) = (Z_y X_z − Z_z X_y, Z_z X_x − Z_x X_z, Z_x X_y − Z_y X_x); XS offsets: s 0, e1 6, e2 12.
  crossInto(12, 0, 0); // Wβ = e2 × s
  crossInto(0, 6, 15); // Wγ = s × e1
  crossInto(12, 6, 30); // WD = e2 × e1
  return true;
}

function crossInto(Z: number, X: number, at: number): void {
  crossPart(Z + 1, X + 2, Z + 2, X + 1, at, 0);
  crossPart(Z + 2, X, Z, X + 2, at, 1);
  crossPart(Z, X + 1, Z + 1, X, at, 2);
}

/** d·W for W at `at` in WV, as hi + lo into DD; returns the bound on its distance to the exact d·W*. */
function dotW(dx: number, dy: number, dz: number, dh: Float64Array, at: number): number {
  let n = 0;
  let lo = 0,
    far = 0;
  for (let i = 0; i < 3; i++) {
    const di = i === 0 ? dx : i === 1 ? dy : dz;
    const wh = WV[at + i];
    const p = di * wh;
    const dhh = dh[i],
      dhl = di - dhh;
    const whh = WV[at + 3 + i],
      whl = WV[at + 6 + i];
    TERMS[n++] = p;
    TERMS[n++] = dhl * whl - (p - dhh * whh - dhl * whh - dhh * whl);
    const q = di * WV[at + 9 + i];
    TERMS[n++] = q;
    lo += Math.abs(q);
    far += Math.abs(di) * WV[at + 12 + i];
  }
  const errSum = sum2(n);
  // Sum2's γ(8)² is in errSum; each q is one rounding; W's own error reaches d·W through |d|.
  return (errSum + u * lo + far) * KB + TINY;
}

const DH = new Float64Array(3);
const F = new Float64Array(1);
const W32 = new Uint32Array(F.buffer);
/** Which 32-bit word holds the sign and exponent (little- or big-endian). */
const HIW = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1 ? 1 : 0;

/**
 * (Nh + Nl)/(Dh + Dl) correctly rounded when Ziv's test certifies it, else NaN;
 * EN, ED bound the numerator's and the denominator's distance to the exact ones.
 */
function roundedQuotient(Nh: number, Nl: number, EN: number, Dh: number, Dl: number, ED: number): number {
  const aD = Math.abs(Dh);
  if (!(aD * (1 - u) > 4 * ED)) return NaN;
  // Double-double division: q1 = Nh/Dh, the remainder r = Ñ − q1·D̃ (Nh − p is exact by
  // Sterbenz, p being fl(q1·Dh) ≈ Nh), q2 = r/Dh.
  const q1 = Nh / Dh;
  const p = q1 * Dh;
  let z = SPLIT * q1;
  const qh = z - (z - q1),
    ql = q1 - qh;
  z = SPLIT * Dh;
  const Dhh = z - (z - Dh),
    Dhl = Dh - Dhh;
  const pe = ql * Dhl - (p - qh * Dhh - ql * Dhh - qh * Dhl);
  const r0 = Nh - p;
  const qDl = q1 * Dl;
  const r = r0 - pe + Nl - qDl;
  const q2 = r / Dh;
  // |q1 + q2 − Ñ/D̃|: r's three roundings and the product's, over |Dh|; r/Dh against r/D̃ (|Dl| ≤ u|Dh|); q2's rounding.
  const errQ =
    ((gam(4) * (Math.abs(r0) + Math.abs(pe) + Math.abs(Nl) + Math.abs(qDl)) + 3 * u * Math.abs(r)) / aD +
      2 * u * Math.abs(q2)) *
    KB;
  // |Ñ/D̃ − N*/D*| ≤ (EN + |Ñ/D̃|·ED)/(|D̃| − ED), with |Ñ/D̃| ≤ |q1|(1 + 4u) and |D̃| ≥ |Dh|(1 − u).
  const E = ((EN + Math.abs(q1) * (1 + 4 * u) * ED) / (aD * (1 - u) - ED) + errQ) * KB;
  twoSum(q1, q2);
  const m = DD[0],
    res = DD[1];
  const am = Math.abs(m);
  // Normal results only (a subnormal or zero β: let robust decide).
  if (!(am >= 2 ** -1000 && am < 2 ** 1000)) return NaN;
  // ulp(m) from its exponent; the gap below is half as wide when m is a power of two.
  F[0] = am;
  const pow2 = W32[1 - HIW] === 0 && (W32[HIW] & 0xfffff) === 0;
  W32[HIW] &= 0x7ff00000;
  W32[1 - HIW] = 0;
  const ulp = F[0] * 2 ** -52;
  // Towards zero the gap is ulp/2 at a power of two; away from zero always ulp.
  const halfAway = ulp / 2,
    halfToward = pow2 ? ulp / 4 : ulp / 2;
  // res measured away from zero: the exact value lies in (m + res − E, m + res + E) (times sign m).
  const ra = m > 0 ? res : -res;
  if (ra + E < halfAway && ra - E > -halfToward) return m;
  return NaN;
}

/**
 * robust's β, γ for ray i (at rays[i..i + 6)) and the triangle in prim, into
 * out, certified equal to exact's correctly rounded values; false when it
 * cannot certify (then robust's own steps path must decide).
 */
function exactBarycentrics(rays: Float64Array, i: number, prim: Float64Array, out: Float64Array): boolean {
  const ox = rays[i],
    oy = rays[i + 1],
    oz = rays[i + 2];
  if (!(KEY[0] === ox && KEY[1] === oy && KEY[2] === oz && sameTriangle(prim))) {
    KEY[0] = ox;
    KEY[1] = oy;
    KEY[2] = oz;
    for (let q = 0; q < 9; q++) KEY[3 + q] = prim[q];
    wOk = formW(ox, oy, oz, prim);
  }
  if (!wOk) return false;
  const dx = rays[i + 3],
    dy = rays[i + 4],
    dz = rays[i + 5];
  // NaN fails too.
  if (!(Math.abs(dx) + Math.abs(dy) + Math.abs(dz) < TAME)) return false;
  let z = SPLIT * dx;
  DH[0] = z - (z - dx);
  z = SPLIT * dy;
  DH[1] = z - (z - dy);
  z = SPLIT * dz;
  DH[2] = z - (z - dz);
  const ED = dotW(dx, dy, dz, DH, 30);
  const Dh = DD[0],
    Dl = DD[1];
  const EB = dotW(dx, dy, dz, DH, 0);
  const beta = roundedQuotient(DD[0], DD[1], EB, Dh, Dl, ED);
  if (beta !== beta) return false;
  const EG = dotW(dx, dy, dz, DH, 15);
  const gamma = roundedQuotient(DD[0], DD[1], EG, Dh, Dl, ED);
  if (gamma !== gamma) return false;
  out[0] = beta;
  out[1] = gamma;
  return true;
}

function sameTriangle(prim: Float64Array): boolean {
  for (let q = 0; q < 9; q++) if (KEY[3 + q] !== prim[q]) return false;
  return true;
}
