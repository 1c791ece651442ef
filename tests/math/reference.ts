// The reference evaluators: each method written once, as plain scalar code
// straight from its formulas, over a rounding function ρ — the identity for
// float64 (every double operation is already rounded to double) and
// Math.fround for float32 (each float32 operation is the double one rounded
// once more: exact, since double has 53 ≥ 2·24 + 2 bits). Every input is
// read through ρ and every +, −, ×, ÷ and √ is rounded by ρ, in the order the
// formulas are written (left to right: a·b + c·d + e·f is (ab + cd) + ef).
// Nothing here is shared with the kernels (src/math/*, generated from
// build/kernels/): tests/math/reference.test.ts holds every step value of
// every kernel to these, bit for bit.

export type Round = (x: number) => number;
export type V3 = [number, number, number];

export const F64: Round = (x) => x;
export const F32: Round = Math.fround;

/** The arithmetic of one precision: each operation rounded by ρ. */
function ops(ρ: Round) {
  const add = (a: number, b: number) => ρ(a + b);
  const sub = (a: number, b: number) => ρ(a - b);
  const mul = (a: number, b: number) => ρ(a * b);
  const div = (a: number, b: number) => ρ(a / b);
  const sqrt = (a: number) => ρ(Math.sqrt(a));
  const vsub = (u: V3, v: V3): V3 => [sub(u[0], v[0]), sub(u[1], v[1]), sub(u[2], v[2])];
  const dot = (u: V3, v: V3) => add(add(mul(u[0], v[0]), mul(u[1], v[1])), mul(u[2], v[2]));
  const cross = (u: V3, v: V3): V3 => [
    sub(mul(u[1], v[2]), mul(u[2], v[1])),
    sub(mul(u[2], v[0]), mul(u[0], v[2])),
    sub(mul(u[0], v[1]), mul(u[1], v[0])),
  ];
  const read = (u: V3): V3 => [ρ(u[0]), ρ(u[1]), ρ(u[2])];
  return { add, sub, mul, div, sqrt, vsub, dot, cross, read };
}

/** The nearest of t0 ≤ t1 in [tMin, tMax], or NaN. */
function nearest(t0: number, t1: number, tMin: number, tMax: number): number {
  if (t0 >= tMin && t0 <= tMax) return t0;
  if (t1 >= tMin && t1 <= tMax) return t1;
  return NaN;
}

export interface SphereRef {
  A: number;
  B: number;
  C: number;
  discriminant: number;
  t0: number;
  t1: number;
  perpDistance: number;
  /** The nearest root in [tMin, tMax]; NaN for a miss. */
  t: number;
}

export interface SphereInput {
  e: V3;
  d: V3;
  c: V3;
  R: number;
  tMin: number;
  tMax: number;
}

/**
 * Textbook: A = d·d, B = 2 d·f, C = f·f − R² with f = e − c,
 * Δ = B² − 4AC, t = (−B ∓ √Δ)·(1/(2A)) (one reciprocal shared by both roots).
 */
export function textbookRef(ρ: Round, k: SphereInput): SphereRef {
  const o = ops(ρ);
  const d = o.read(k.d),
    R = ρ(k.R);
  const f = o.vsub(o.read(k.e), o.read(k.c));
  const A = o.dot(d, d);
  const B = o.mul(2, o.dot(d, f));
  const C = o.sub(o.dot(f, f), o.mul(R, R));
  const disc = o.sub(o.mul(B, B), o.mul(o.mul(4, A), C));
  const sq = o.sqrt(disc); // NaN when Δ < 0: no real root
  const inv2A = o.div(0.5, A);
  const t0 = o.mul(o.sub(-B, sq), inv2A);
  const t1 = o.mul(o.add(-B, sq), inv2A);
  return { A, B, C, discriminant: disc, t0, t1, perpDistance: NaN, t: nearest(t0, t1, k.tMin, k.tMax) };
}

/**
 * Stable (Ray Tracing Gems ch. 7): h = d·f, l = f − (h/A)d, Δ/4 = A(R − |l|)(R + |l|),
 * q = −(h + sign(h)√(Δ/4)), roots C/q and q/A (t0 = t1 = 0 when q = 0).
 */
export function stableRef(ρ: Round, k: SphereInput): SphereRef {
  const o = ops(ρ);
  const d = o.read(k.d),
    R = ρ(k.R);
  const f = o.vsub(o.read(k.e), o.read(k.c));
  const A = o.dot(d, d);
  const h = o.dot(d, f);
  const C = o.sub(o.dot(f, f), o.mul(R, R));
  const kk = o.div(h, A);
  const lv: V3 = [o.sub(f[0], o.mul(kk, d[0])), o.sub(f[1], o.mul(kk, d[1])), o.sub(f[2], o.mul(kk, d[2]))];
  const l = o.sqrt(o.dot(lv, lv));
  const discQ = o.mul(o.mul(A, o.sub(R, l)), o.add(R, l));
  let t0 = NaN,
    t1 = NaN;
  if (discQ >= 0) {
    const sq = o.sqrt(discQ);
    const q = h >= 0 ? -o.add(h, sq) : o.sub(sq, h);
    if (q === 0) t0 = t1 = 0;
    else {
      const ta = o.div(C, q) + 0; // a root at the origin reads +0
      const tb = o.div(q, A);
      // the two in order (a NaN, from float32 overflow, goes to t1)
      t0 = ta < tb ? ta : tb;
      t1 = ta < tb ? tb : ta;
    }
  }
  const B = o.mul(2, h),
    disc = o.mul(4, discQ);
  return { A, B, C, discriminant: disc, t0, t1, perpDistance: l, t: nearest(t0, t1, k.tMin, k.tMax) };
}

export interface TriangleInput {
  e: V3;
  d: V3;
  a: V3;
  b: V3;
  c: V3;
  tMin: number;
  tMax: number;
  cull: boolean;
}

export interface TriangleRef {
  beta: number;
  gamma: number;
  alpha: number;
  tPlane: number;
  det: number;
  frontFace: boolean;
  culled: boolean;
  /** tPlane when the ray hits inside [tMin, tMax]; NaN for a miss. */
  t: number;
  /** Shirley's a..l and M (cramer only). */
  cramer?: { a: number; b: number; c: number; d: number; e: number; f: number; g: number; h: number };
  cramer2?: { i: number; j: number; k: number; l: number; M: number };
}

/** β, γ, α and tPlane as a trace reports them: −0 as +0. */
const pos = (x: number) => x + 0;

/** Closed triangle: β ≥ 0, γ ≥ 0, β + γ ≤ 1 and t in range (NaN fails every test). */
function closedHit(o: ReturnType<typeof ops>, beta: number, gamma: number, t: number, k: TriangleInput) {
  return beta >= 0 && gamma >= 0 && o.add(beta, gamma) <= 1 && t >= k.tMin && t <= k.tMax;
}

/**
 * Cramer's rule, Shirley & Marschner §4.4.2: a..c = a − b, d..f = a − c,
 * g..i = d, j..l = a − e; M = a(ei − hf) + b(gf − di) + c(dh − eg),
 * β = [j(ei − hf) + k(gf − di) + l(dh − eg)]/M, γ = [i(ak − jb) + h(jc − al) + g(bl − kc)]/M,
 * t = −[f(ak − jb) + e(jc − al) + d(bl − kc)]/M, the division as one reciprocal 1/M;
 * M = 0 is a miss. M > 0 is a back face.
 */
export function cramerRef(ρ: Round, k: TriangleInput): TriangleRef {
  const o = ops(ρ);
  const A = o.read(k.a),
    Bv = o.read(k.b),
    Cv = o.read(k.c),
    E = o.read(k.e),
    D = o.read(k.d);
  const [a, b, c] = o.vsub(A, Bv);
  const [d, e, f] = o.vsub(A, Cv);
  const [g, h, i] = D;
  const [j, kk, l] = o.vsub(A, E);
  const eihf = o.sub(o.mul(e, i), o.mul(h, f));
  const gfdi = o.sub(o.mul(g, f), o.mul(d, i));
  const dheg = o.sub(o.mul(d, h), o.mul(e, g));
  const M = o.add(o.add(o.mul(a, eihf), o.mul(b, gfdi)), o.mul(c, dheg));
  const akjb = o.sub(o.mul(a, kk), o.mul(j, b));
  const jcal = o.sub(o.mul(j, c), o.mul(a, l));
  const blkc = o.sub(o.mul(b, l), o.mul(kk, c));
  const invM = M === 0 ? NaN : o.div(1, M);
  const beta = o.mul(o.add(o.add(o.mul(j, eihf), o.mul(kk, gfdi)), o.mul(l, dheg)), invM);
  const gamma = o.mul(o.add(o.add(o.mul(i, akjb), o.mul(h, jcal)), o.mul(g, blkc)), invM);
  const t = o.mul(-o.add(o.add(o.mul(f, akjb), o.mul(e, jcal)), o.mul(d, blkc)), invM);
  const culled = k.cull && M > 0;
  return {
    beta: pos(beta),
    gamma: pos(gamma),
    alpha: pos(o.sub(o.sub(1, beta), gamma)),
    tPlane: pos(t),
    det: M,
    frontFace: M < 0,
    culled,
    t: !culled && closedHit(o, beta, gamma, t, k) ? pos(t) : NaN,
    cramer: { a, b, c, d, e, f, g, h },
    cramer2: { i, j, k: kk, l, M },
  };
}

/**
 * Möller–Trumbore: e1 = b − a, e2 = c − a, P = d × e2, det = e1·P,
 * s = e − a, Q = s × e1; β = (s·P)/det, γ = (d·Q)/det, t = (e2·Q)/det with
 * one reciprocal 1/det; det = 0 is a miss, det < 0 a back face.
 */
export function mollerTrumboreRef(ρ: Round, k: TriangleInput): TriangleRef {
  const o = ops(ρ);
  const a = o.read(k.a),
    D = o.read(k.d);
  const e1 = o.vsub(o.read(k.b), a),
    e2 = o.vsub(o.read(k.c), a);
  const P = o.cross(D, e2);
  const det = o.dot(e1, P);
  const s = o.vsub(o.read(k.e), a);
  const Q = o.cross(s, e1);
  const inv = det === 0 ? NaN : o.div(1, det);
  const beta = o.mul(o.dot(s, P), inv);
  const gamma = o.mul(o.dot(D, Q), inv);
  const t = o.mul(o.dot(e2, Q), inv);
  const culled = k.cull && det < 0;
  return {
    beta: pos(beta),
    gamma: pos(gamma),
    alpha: pos(o.sub(o.sub(1, beta), gamma)),
    tPlane: pos(t),
    det,
    frontFace: det > 0,
    culled,
    t: !culled && closedHit(o, beta, gamma, t, k) ? pos(t) : NaN,
  };
}

/**
 * Watertight (Woop, Benthin and Wald 2013): kz = argmax |d| (first of x, y, z
 * on ties), kx, ky the next two cyclically, swapped when d_kz is not ≥ 0;
 * S = (d_kx/d_kz, d_ky/d_kz, 1/d_kz); vertices relative to e, sheared:
 * A' = (A_kx − Sx A_kz, A_ky − Sy A_kz); U = C'x B'y − C'y B'x,
 * V = A'x C'y − A'y C'x, W = B'x A'y − B'y A'x; if any is exactly 0 all three
 * are formed in double and rounded once (the paper's fallback; a no-op in
 * float64). Outside when their signs are mixed; det = U + V + W,
 * t = (U·Sz A_kz + V·Sz B_kz + W·Sz C_kz)/det, α, β, γ = U, V, W over det.
 */
export function watertightRef(ρ: Round, k: TriangleInput): TriangleRef {
  const o = ops(ρ);
  const E = o.read(k.e),
    D = o.read(k.d);
  const ad = D.map(Math.abs);
  const kz = ad[0] >= ad[1] && ad[0] >= ad[2] ? 0 : ad[1] >= ad[2] ? 1 : 2;
  let kx = (kz + 1) % 3,
    ky = (kz + 2) % 3;
  if (!(D[kz] >= 0)) [kx, ky] = [ky, kx];
  const Sx = o.div(D[kx], D[kz]),
    Sy = o.div(D[ky], D[kz]),
    Sz = o.div(1, D[kz]);
  const rel = (p: V3) => o.vsub(o.read(p), E);
  const [Ar, Br, Cr] = [rel(k.a), rel(k.b), rel(k.c)];
  const shear = (p: V3): [number, number] => [o.sub(p[kx], o.mul(Sx, p[kz])), o.sub(p[ky], o.mul(Sy, p[kz]))];
  const [Ax, Ay] = shear(Ar),
    [Bx, By] = shear(Br),
    [Cx, Cy] = shear(Cr);
  let U = o.sub(o.mul(Cx, By), o.mul(Cy, Bx));
  let V = o.sub(o.mul(Ax, Cy), o.mul(Ay, Cx));
  let W = o.sub(o.mul(Bx, Ay), o.mul(By, Ax));
  if (U === 0 || V === 0 || W === 0) {
    U = ρ(Cx * By - Cy * Bx);
    V = ρ(Ax * Cy - Ay * Cx);
    W = ρ(Bx * Ay - By * Ax);
  }
  const outside = (U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0);
  const det = o.add(o.add(U, V), W);
  const inv = det === 0 ? NaN : o.div(1, det);
  const T = o.add(o.add(o.mul(U, o.mul(Sz, Ar[kz])), o.mul(V, o.mul(Sz, Br[kz]))), o.mul(W, o.mul(Sz, Cr[kz])));
  const t = o.mul(T, inv);
  const culled = k.cull && det < 0;
  return {
    beta: pos(o.mul(V, inv)),
    gamma: pos(o.mul(W, inv)),
    alpha: pos(o.mul(U, inv)),
    tPlane: pos(t),
    det,
    frontFace: det > 0,
    culled,
    t: !outside && !culled && t >= k.tMin && t <= k.tMax ? pos(t) : NaN,
  };
}

export const SPHERE_REFS = { textbook: textbookRef, stable: stableRef } as const;
export const TRIANGLE_REFS = {
  cramer: cramerRef,
  'moller-trumbore': mollerTrumboreRef,
  watertight: watertightRef,
} as const;
