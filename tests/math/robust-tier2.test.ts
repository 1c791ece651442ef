// robust sphere's tier 2 (robust.ts, refine): one Newton step in
// double-double from tier 1's root, for the hits tier 1's bound cannot
// certify (most of them at maxUlps 1). Its result is [t, E] with P̂(t₀),
// P̂′(t₀) and their bounds beside (sphereRefineRoot, the tier alone):
// - each of the six numbers restated from robust.ts's comments, term by term,
//   and equal to the kernel's bit for bit (the restatement sums in the
//   kernel's order), from stable's start and from poorer ones;
// - sound: the root lies within E of t (decided in BigInt, sphereRootWithin);
// - the kernel's own: every hit the trace says tier 2 decided has exactly the
//   t and tBound the restatement gives from tier 1's start and tier 2's
//   bracket on the gap (prepRefine, also restated), on the benchmark's scene
//   and on it scaled by 10³, 10⁶, 10⁹ and 10⁻⁹ (where P̂′ is far from 1, and
//   tier 2 decides as many hits as unscaled);
// - the tame range of t₀ (10⁻¹⁰⁰, 10¹⁰⁰), outside which it bounds nothing;
// - the acceptance factor, m·u·(1 − γ(3)).
import { describe, expect, test } from 'vitest';
import { makeScene } from '../../src/bench/scene';
import { createSphereTrace, traceSphere } from '../../src/math';
import { sphereRootWithin } from '../../src/math/exact';
import { acceptFactor, sphereRefineRoot } from '../../src/math/robust';
import { ray, sphere, SHIFT, split, twoProd, twoSum, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const UP = 1 + gamma(17);
const UNDER = 64 * 2 ** -1074;

/** a² = p + e exactly, the cross terms as one 2·ah·al. */
const twoSquare = (a: number): [number, number] => {
  const p = a * a;
  const [h, l] = split(a);
  return [p, l * l - (p - h * h - 2 * h * l)];
};
const abs = Math.abs;

/**
 * Tier 2 restated: ray x[i..], sphere p[0..4), start t0 on side σ, A, the
 * gap's bracket [gLo, gHi]. Returns [t, E, P̂, errP, P̂′, errP′].
 */
function tier2(
  x: Float64Array,
  i: number,
  p: Float64Array,
  t0: number,
  side: number,
  A: number,
  gLo: number,
  gHi: number,
) {
  const none = [NaN, NaN, NaN, NaN, NaN, NaN];
  if (!(abs(t0) > 1e-100 && abs(t0) < 1e100)) return none;
  const o = [x[i], x[i + 1], x[i + 2]],
    d = [x[i + 3], x[i + 4], x[i + 5]],
    c = [p[0], p[1], p[2]],
    r = p[3];
  // f = e − c exactly (TwoSum), R² exactly (TwoProduct)
  const f = [0, 1, 2].map((k) => twoSum(o[k], -c[k]));
  const [rr, rrl] = twoSquare(r);
  // w = f + t0·d as wh + wl: fh + p by TwoSum, p = t0·dₖ by TwoProduct, the lo parts in double;
  // each within e = u·γ(3)·(|ŵ| + |fh| + |p|) + underflow of the exact w (WLO)
  const W = [0, 1, 2].map((k) => {
    const [pk, pl] = twoProd(t0, d[k]);
    const [wk, err] = twoSum(f[k][0], pk);
    const wl = err + f[k][1] + pl;
    const e = u * gamma(3) * (abs(wk) + abs(f[k][0]) + abs(pk)) + UNDER;
    return { w: wk, wl, e };
  });
  // P = |w|² − R²: the squares by TwoProduct, their sum with R² by TwoSum, the rest in double
  const S = W.map(({ w }) => twoSquare(w));
  const [s1, e1] = twoSum(S[0][0], S[1][0]);
  const [s2, e2] = twoSum(s1, S[2][0]);
  const [s3, e3] = twoSum(s2, -rr);
  const cross = 2 * (W[0].w * W[0].wl + W[1].w * W[1].wl + W[2].w * W[2].wl);
  const P = s3 + (e1 + e2 + e3 + S[0][1] + S[1][1] + S[2][1] - rrl + cross);
  const lo = abs(e1) + abs(e2) + abs(e3) + abs(S[0][1]) + abs(S[1][1]) + abs(S[2][1]) + abs(rrl) + abs(cross);
  // |P − P̂|: the last sum's u|P̂|; the eight lo terms' sum, γ(7) of their magnitudes; the cross
  // term's own products and sums, 2γ(3)·Σ|ŵᵢŵlᵢ|; 2ŵ·δ, at most 2Σ|ŵᵢ|eᵢ; (ŵl + δ)², at most Σ(|ŵlᵢ| + eᵢ)²
  const l2 = W.map(({ wl, e }) => abs(wl) + e);
  const errP =
    (u * abs(P) +
      gamma(7) * lo +
      2 * gamma(3) * (abs(W[0].w * W[0].wl) + abs(W[1].w * W[1].wl) + abs(W[2].w * W[2].wl)) +
      2 * (abs(W[0].w) * W[0].e + abs(W[1].w) * W[1].e + abs(W[2].w) * W[2].e) +
      (l2[0] * l2[0] + l2[1] * l2[1] + l2[2] * l2[2]) +
      UNDER) *
    UP;
  // P′ = 2w·d: γ(4) of Σ|ŵᵢdᵢ|; the lo parts and their errors through d, with two roundings (1 + γ(2))
  const dP = 2 * (W[0].w * d[0] + W[1].w * d[1] + W[2].w * d[2]);
  const errDP =
    (2 *
      (gamma(4) * (abs(W[0].w * d[0]) + abs(W[1].w * d[1]) + abs(W[2].w * d[2])) +
        (1 + gamma(2)) * (abs(W[0].wl * d[0]) + abs(W[1].wl * d[1]) + abs(W[2].wl * d[2])) +
        (1 + gamma(2)) * (W[0].e * abs(d[0]) + W[1].e * abs(d[1]) + W[2].e * abs(d[2]))) +
      UNDER) *
    UP;
  const mid = [NaN, NaN, P, errP, dP, errDP];
  // the start on its root's side of the midpoint, certainly
  if (!(side * dP > 4 * errDP)) return mid;
  // |x| = |t0 − root| ≤ xb from P′/A = 2x ∓ g, with 1/A's and the products' γ(6)
  const adP = abs(dP),
    invA = 1 / A;
  const qLo = (adP - errDP) * invA * (1 - gamma(6)),
    qHi = (adP + errDP) * invA * (1 + gamma(6));
  const xb = 0.5 * Math.max(abs(qHi - gLo), abs(gHi - qLo)) * UP;
  if (!(4 * xb < gLo)) return mid;
  const inv = 1 / dP,
    delta = -P * inv;
  const [t, tErr] = twoSum(t0, delta);
  const ainv = abs(inv) * (1 + 2 * (errDP / adP) + 2 * u);
  // Newton's remainder A·x²/P′, P's and P′'s errors through the step, δ's two roundings, the step's own
  const E =
    ((A * (1 + gamma(3)) * xb * xb + errP + abs(delta) * errDP) * ainv + gamma(2) * abs(delta)) * UP +
    abs(tErr) * (1 + gamma(1)) +
    UNDER;
  return [t + 0, E, P, errP, dP, errDP];
}

/**
 * Tier 1's numbers for ray x[i..] and sphere p[0..4) as the kernel forms them:
 * A, h, stable's q and C, l̂, and tier 2's bracket on the gap (prepRefine).
 */
function tier1(x: Float64Array, i: number, p: Float64Array) {
  const [dx, dy, dz] = [x[i + 3], x[i + 4], x[i + 5]];
  const r = p[3];
  const fx = x[i] - p[0],
    fy = x[i + 1] - p[1],
    fz = x[i + 2] - p[2];
  const A = dx * dx + dy * dy + dz * dz;
  const h = dx * fx + dy * fy + dz * fz;
  const ff = fx * fx + fy * fy + fz * fz;
  const rr = r * r;
  const kk = h / A;
  const lx = fx - kk * dx,
    ly = fy - kk * dy,
    lz = fz - kk * dz;
  const l = Math.sqrt(lx * lx + ly * ly + lz * lz);
  const discQ = A * (r - l) * (r + l);
  // ε_l: PERP_F·F + PERP_L·l̂, F = (ff + 1)/2 when R − l̂ clears 64 of it, else √ff (with its root's rounding)
  let el = gamma(12) * (1 + gamma(4)) * 0.5 * (ff + 1) + gamma(4) * l;
  if (!(abs(r - l) > 64 * el)) el = gamma(12) * (1 + gamma(3)) * Math.sqrt(ff) + gamma(4) * l;
  const sq = Math.sqrt(discQ);
  const q = h >= 0 ? -(h + sq) : sq - h;
  const C = ff - rr;
  // g = 2·sq/A within a factor 1 ± (ε_l/(R − l̂))(1 + γ(2)), and γ(10) for its own roundings,
  // with the smaller of the two ε_l (the cheap one is far above |f| off the unit scale)
  const invA = 1 / A;
  const g = 2 * sq * invA;
  const elT = Math.min(el, gamma(12) * (1 + gamma(3)) * Math.sqrt(ff) + gamma(4) * l);
  const rel = (elT / (r - l)) * (1 + gamma(2));
  const gLo = g * (1 - rel) * (1 - gamma(10)),
    gHi = g * (1 + rel) * (1 + gamma(10));
  /** The start on side σ: the smaller root (σ = −1) or the larger, stable's. */
  const start = (side: number) => (side < 0 === h >= 0 ? q / A : C / q) + 0;
  return { A, h, l, r, el, gLo, gHi, start, decidable: abs(r - l) > el && l < r };
}

const at = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

/**
 * The benchmark's scene with every position and radius scaled by s (directions
 * kept), and with `shift` origins and centres moved by (1/3, −1/7, 1/11). The
 * scene's coordinates are fixed point, so f = e − c is exact on every ray;
 * shifted, they are full doubles and f rounds (f's TwoSum error in play).
 */
function scaledScene(n: number, s: number, shift = false) {
  const sc = makeScene(n);
  const rays = sc.sphereRays.slice(),
    spheres = sc.spheres.map((x) => x * s);
  const o = shift ? SHIFT : [0, 0, 0];
  for (let k = 0; k < n; k++)
    for (let c = 0; c < 3; c++) {
      rays[6 * k + c] = rays[6 * k + c] * s + o[c];
      spheres[4 * k + c] += o[c];
    }
  return { n, rays, spheres };
}

/** The kernel's six numbers against the restatement's, bit for bit (NaN where it gives NaN). */
function same(got: Float64Array, want: number[], msg: string) {
  for (let k = 0; k < 6; k++)
    if (want[k] !== want[k]) expect(got[k], `${msg} [${k}]`).toBeNaN();
    else expect(got[k], `${msg} [${k}]`).toBe(want[k]);
}

describe("tier 2's bound, restated", () => {
  test.each([false, true])(
    "the benchmark's scene (shifted: %s), both roots, from stable's start and poorer ones: as stated, and sound",
    (shift) => {
      const sc = scaledScene(2000, 1, shift);
      const out = new Float64Array(6);
      let tested = 0,
        bounded = 0,
        poor = 0;
      for (let k = 0; k < sc.n; k++) {
        const i = 6 * k;
        const sp = sc.spheres.subarray(4 * k, 4 * k + 4);
        const t1 = tier1(sc.rays, i, sp);
        if (!t1.decidable) continue;
        for (const side of [-1, 1] as const) {
          const s0 = t1.start(side);
          // stable's start, then starts off by 2⁻³⁰ to 2⁻⁸ (relative): Newton's remainder grows, E with it;
          // and by ±½, where |w|² and R² no longer cancel exactly (the TwoSums' errors are in play) and
          // the step is mostly refused (P̂, P̂′ and their bounds are still formed)
          for (const rel of [0, 2 ** -30, -(2 ** -20), 2 ** -12, -(2 ** -8), 0.5, -0.5]) {
            const t0 = s0 * (1 + rel);
            sphereRefineRoot(sc.rays, i, sp, 0, t0, side, t1.A, t1.gLo, t1.gHi, out);
            const want = tier2(sc.rays, i, sp, t0, side, t1.A, t1.gLo, t1.gHi);
            same(out, want, `case ${k} side ${side} start ${rel}`);
            if (out[0] === out[0]) {
              expect(sphereRootWithin(sc.rays, i, sp, 0, side, out[0], out[1]), `case ${k} side ${side}`).toBe(true);
              bounded++;
              if (rel !== 0) poor++;
            }
            tested++;
          }
        }
      }
      expect(tested).toBeGreaterThan(5000);
      // the starts within 2⁻⁸ are bounded, nearly all; the poor ones among them too
      expect(bounded).toBeGreaterThan((0.9 * tested * 5) / 7);
      expect(poor).toBeGreaterThan((0.7 * tested * 4) / 7);
    },
  );

  test('t₀ outside (10⁻¹⁰⁰, 10¹⁰⁰): nothing bounded, all six NaN; just inside: bounded', () => {
    // a unit sphere at the origin, the ray along x from −2: roots t = 1 and 3, g = 2 exactly
    const rays = new Float64Array([-2, 0, 0, 1, 0, 0]),
      sp = new Float64Array([0, 0, 0, 1]);
    const out = new Float64Array(6);
    for (const t0 of [1e-100, -1e-100, 1e-101, 1e100, -1e100, 1e101, 0, Infinity, NaN]) {
      sphereRefineRoot(rays, 0, sp, 0, t0, -1, 1, 2 * (1 - 1e-9), 2 * (1 + 1e-9), out);
      for (let k = 0; k < 6; k++) expect(out[k], `t0 ${t0} [${k}]`).toBeNaN();
    }
    // the smallest start above 10⁻¹⁰⁰ is far from the root (x ≈ 1): the step is not certified, but P̂ is formed
    sphereRefineRoot(rays, 0, sp, 0, 1e-100 * (1 + 2 * u), -1, 1, 2 * (1 - 1e-9), 2 * (1 + 1e-9), out);
    expect(out[2]).toBe(3);
    // from 1 + 2⁻³⁰, one step lands on 1 within E, E a fraction of an ulp
    sphereRefineRoot(rays, 0, sp, 0, 1 + 2 ** -30, -1, 1, 2 * (1 - 1e-9), 2 * (1 + 1e-9), out);
    expect(out[0]).toBe(1);
    expect(out[1]).toBeLessThan(u);
    expect(sphereRootWithin(rays, 0, sp, 0, -1, out[0], out[1])).toBe(true);
  });
  test('a sphere of radius 10⁹: P̂′ ≈ 2·10⁹ and its bound ≈ 10⁻⁶, the start on its side; one step lands on the root', () => {
    // R = 10⁹ about the origin, e = (−2·10⁹, 0, 0), d = (1, 0, 0): roots 10⁹ and 3·10⁹, g = 2·10⁹
    const rays = new Float64Array([-2e9, 0, 0, 1, 0, 0]),
      sp = new Float64Array([0, 0, 0, 1e9]);
    const out = new Float64Array(6);
    const t0 = 1e9 * (1 + 2 ** -30);
    sphereRefineRoot(rays, 0, sp, 0, t0, -1, 1, 2e9 * (1 - 1e-9), 2e9 * (1 + 1e-9), out);
    same(out, tier2(rays, 0, sp, t0, -1, 1, 2e9 * (1 - 1e-9), 2e9 * (1 + 1e-9)), 'R = 1e9');
    expect(out[4]).toBeLessThan(-1.9e9);
    expect(out[5]).toBeGreaterThan(1e-7);
    expect(out[0]).toBe(1e9);
    expect(out[1]).toBeLessThan(0.5 * 2 ** -23); // under half an ulp of 10⁹ (2⁻²³)
    expect(sphereRootWithin(rays, 0, sp, 0, -1, out[0], out[1])).toBe(true);
  });
  test('a start with |δ| > |t₀| (roots 0.5 and 10, t₀ = 0.1 … 0.45): the step and its rounding as stated', () => {
    // R = 4.75 about (5.25, 0, 0), e = 0, d = (1, 0, 0); g = 9.5
    const rays = new Float64Array([0, 0, 0, 1, 0, 0]),
      sp = new Float64Array([5.25, 0, 0, 4.75]);
    const out = new Float64Array(6);
    for (const t0 of [0.1, 0.2, 0.3, 0.45]) {
      sphereRefineRoot(rays, 0, sp, 0, t0, -1, 1, 9.5 * (1 - 1e-9), 9.5 * (1 + 1e-9), out);
      same(out, tier2(rays, 0, sp, t0, -1, 1, 9.5 * (1 - 1e-9), 9.5 * (1 + 1e-9)), `t0 ${t0}`);
      expect(Number.isFinite(out[0]), `t0 ${t0}`).toBe(true);
      expect(sphereRootWithin(rays, 0, sp, 0, -1, out[0], out[1]), `t0 ${t0}`).toBe(true);
    }
  });

  test.each([
    ['as it is', 1, 400, false],
    ['scaled by 10³', 1e3, 400, false],
    // (P̂′ ≈ 2·10⁹; before tier 2 took the tighter ε_l, it decided only some 20 of the 800 hits
    // here and 5 at 10⁶, exact the rest)
    ['scaled by 10⁶', 1e6, 400, false],
    ['scaled by 10⁹', 1e9, 400, false],
    ['scaled by 10⁻⁹', 1e-9, 400, false],
    ['shifted by (1/3, −1/7, 1/11), so that f = e − c rounds', 1, 400, true],
  ] as const)(
    "the benchmark's scene %s: every hit the trace says tier 2 decided (maxUlps 1) has the tier's t and E, and the root within E",
    (_, scale, atLeast, shift) => {
      const sc = scaledScene(2000, scale, shift);
      const tr = createSphereTrace();
      const accept = acceptFactor(1);
      let byTier2 = 0,
        dd = 0;
      for (let k = 0; k < sc.n; k++) {
        const i = 6 * k;
        const sp = sc.spheres.subarray(4 * k, 4 * k + 4);
        traceSphere(
          ray(at(sc.rays, i), at(sc.rays, i + 3)),
          sphere(at(sp, 0), sp[3]),
          { method: 'robust', maxUlps: 1 },
          tr,
        );
        if (!tr.hit || tr.decidedBy !== 'double-double') continue;
        dd++;
        const t1 = tier1(sc.rays, i, sp);
        expect(t1.decidable, `case ${k}`).toBe(true);
        // the root it decided: the smaller unless that one lies before tMin = 0
        for (const side of [-1, 1] as const) {
          const [t, E] = tier2(sc.rays, i, sp, t1.start(side), side, t1.A, t1.gLo, t1.gHi);
          if (t !== t || t + E < 0) continue;
          // tier 2 decided it when its bound passes the acceptance rule (else tier 2b or exact did)
          if (t - E > 0 && E <= accept * (abs(t) - E)) {
            expect(tr.t, `case ${k}`).toBe(t);
            expect(tr.tBound, `case ${k}`).toBe(E);
            expect(sphereRootWithin(sc.rays, i, sp, 0, side, t, E), `case ${k}`).toBe(true);
            byTier2++;
          }
          break;
        }
      }
      // at 1 ulp tier 1 certifies about 30% of the hits; tier 2 most of the rest
      expect(byTier2).toBeGreaterThan(atLeast);
      expect(byTier2).toBeGreaterThanOrEqual(0.9 * dd);
    },
  );

  test('the acceptance factor m·u·(1 − γ(3)): below m·u by enough for three roundings of E ≤ factor·(|t| − E)', () => {
    for (const m of [1, 2.5, 4, 16, 64, 1e6]) {
      const f = acceptFactor(m);
      expect(f, `maxUlps ${m}`).toBe(m * u * (1 - gamma(3)));
      // the factor's own rounding, the difference's and the product's: f·(1 + u)³ ≤ m·u
      expect(f * (1 + u) ** 3, `maxUlps ${m}`).toBeLessThanOrEqual(m * u);
    }
    expect(acceptFactor(Infinity)).toBe(Infinity);
  });
});
