// robust triangle's tier 2 (robustTriangle.ts, planeT): t where the ray meets
// the plane of a, b, c, from t₀ = n̂·(a − e)/(n̂·d) and one Newton step on the
// plane's residual, with e1, e2 and a − e exact as double-doubles (TwoSum), the
// normal to ~106 bits (TwoProduct) and the residual summed by Dot2. Its t and
// bound E restated here from robustTriangle.ts's comments, term by term and in
// the kernel's order: every hit the trace says tier 2 decided has exactly that
// t and tBound, and t* lies within E (decided in BigInt). On the benchmark's
// scene, whose coordinates are fixed point (so every edge and a − e is exact
// and the TwoSums' errors are 0), and on it shifted by (1/3, −1/7, 1/11) (they
// round) and scaled by 10³ and 10⁻³.
import { describe, expect, test } from 'vitest';
import { makeScene, prng } from '../../src/bench/scene';
import { createTriangleTrace, traceTriangle } from '../../src/math';
import { triangleTWithin } from '../../src/math/exact';
import { trianglePlaneT } from '../../src/math/robustTriangle';
import { ray, SHIFT, tri, twoProd, twoSum, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const UP = 1 + gamma(17);
const UNDER = 64 * 2 ** -1074;
const abs = Math.abs;

// The bounds' constants as robustTriangle.ts states them.
/** n̂ + n_l against the exact normal, per component: 4u·γ(7) + 6u² of |p| + |q|. */
const NORMAL_DD = 4 * u * gamma(7) + 6 * u * u;
/** n̂·d against (n̂ + n_l)·d: γ(5). */
const DEN_DD = gamma(5);
/** ρ's lo part: u·γ(2) of |ρ̂| + |p| + |q|. */
const RHO_LO = u * gamma(2);
/** Dot2's evaluation: F_NR of Σ|n̂ᵢρ̂ᵢ|, F_NRL of Σ|n̂ᵢρ_lᵢ|; ρ's error through n̂ + n_l: 1 + γ(2). */
const F_NR = u * (4 * gamma(6) + gamma(3)) * (1 + gamma(3)),
  F_NRL = gamma(6) + gamma(3) + u,
  RHO_THROUGH_N = 1 + gamma(2);

/** Tier 2 restated for ray x[i..] and triangle p[j..]: [t, E], NaN where it bounds nothing. */
function tier2(x: Float64Array, i: number, p: Float64Array, j: number): [number, number] {
  const o = [x[i], x[i + 1], x[i + 2]],
    d = [x[i + 3], x[i + 4], x[i + 5]];
  const a = [p[j], p[j + 1], p[j + 2]],
    b = [p[j + 3], p[j + 4], p[j + 5]],
    c = [p[j + 6], p[j + 7], p[j + 8]];
  // e1 = b − a, e2 = c − a, q = a − e, each exact as hi + lo (TwoSum)
  const e1 = [0, 1, 2].map((k) => twoSum(b[k], -a[k]));
  const e2 = [0, 1, 2].map((k) => twoSum(c[k], -a[k]));
  const q = [0, 1, 2].map((k) => twoSum(a[k], -o[k]));
  // n = e1 × e2: component k from the pair (y, z) → x and so on: p = e1_y·e2_z, q = e1_z·e2_y (TwoProduct),
  // p − q by TwoSum, the correction c = sl + (pl − ql) + (the lo parts' four cross terms), n̂ + n_l by TwoSum
  const N = [
    [1, 2],
    [2, 0],
    [0, 1],
  ].map(([y, z]) => {
    const [pp, pl] = twoProd(e1[y][0], e2[z][0]);
    const [qq, ql] = twoProd(e1[z][0], e2[y][0]);
    const [sh, sl] = twoSum(pp, -qq);
    const corr =
      sl + (pl - ql) + (e1[y][1] * e2[z][0] + e1[y][0] * e2[z][1] - e1[z][1] * e2[y][0] - e1[z][0] * e2[y][1]);
    const [n, nl] = twoSum(sh, corr);
    return { n, nl, dn: NORMAL_DD * (abs(pp) + abs(qq)) + UNDER };
  });
  const [nx, ny, nz] = N.map((k) => k.n);
  const none: [number, number] = [NaN, NaN];
  // n·d in double, within γ(5)·Σ|n̂ᵢdᵢ| (and the underflow slack); its sign certain and |n·d| > 10⁻¹⁰⁰
  const den = nx * d[0] + ny * d[1] + nz * d[2];
  const errDen = DEN_DD * (abs(nx * d[0]) + abs(ny * d[1]) + abs(nz * d[2])) + UNDER;
  if (!(abs(den) > 4 * errDen) || !(abs(den) > 1e-100)) return none;
  const inv = 1 / den;
  const t0 = (nx * q[0][0] + ny * q[1][0] + nz * q[2][0]) * inv;
  if (!(abs(t0) < 1e100)) return none;
  // ρ = t₀d − q: t₀dₖ by TwoProduct, minus q's hi by TwoSum; the lo parts (+ pl − q_l) in double
  const R = [0, 1, 2].map((k) => {
    const [pk, pl] = twoProd(t0, d[k]);
    const [r, err] = twoSum(pk, -q[k][0]);
    return { r, rl: err + pl - q[k][1], er: RHO_LO * (abs(r) + abs(pk) + abs(q[k][0])) + UNDER };
  });
  // f = (n̂ + n_l)·(ρ̂ + ρ_l) by Dot2: n̂ᵢρ̂ᵢ by TwoProduct and their sum by TwoSum, the lo terms in double
  const F = [0, 1, 2].map((k) => twoProd(N[k].n, R[k].r));
  const [s1, s1l] = twoSum(F[0][0], F[1][0]);
  const [s2, s2l] = twoSum(s1, F[2][0]);
  const f =
    s2 +
    (s2l +
      s1l +
      F[0][1] +
      F[1][1] +
      F[2][1] +
      (nx * R[0].rl + ny * R[1].rl + nz * R[2].rl) +
      (N[0].nl * R[0].r + N[1].nl * R[1].r + N[2].nl * R[2].r));
  const anr = abs(F[0][0]) + abs(F[1][0]) + abs(F[2][0]);
  const anrl = abs(nx * R[0].rl) + abs(ny * R[1].rl) + abs(nz * R[2].rl);
  const errF =
    (u * abs(f) +
      F_NR * anr +
      F_NRL * anrl +
      RHO_THROUGH_N * (abs(nx) * R[0].er + abs(ny) * R[1].er + abs(nz) * R[2].er) +
      UNDER) *
    UP;
  // the step δ = −f̂·(1/den) (two roundings, γ(2)|δ|), t = fl(t₀ + δ) with its rounding exactly (TwoSum)
  const delta = -f * inv;
  const [t, tErr] = twoSum(t0, delta);
  // 1/(|n·d| − errDen) ≤ |1/den|(1 + 2ε(1 + 2u) + 2u), ε = errDen/|den| < ¼
  const ainv = abs(inv) * (1 + 2 * errDen * abs(inv) * (1 + 2 * u) + 2 * u);
  const errDelta = gamma(2) * abs(delta) + (errF + abs(delta) * errDen) * ainv;
  // the plane's own shift: |δn·(p − a)|/|n·d| with |p − a| ≤ max(|e1ᵢ|, |e2ᵢ|) per component
  const W = [0, 1, 2].map((k) => Math.max(abs(e1[k][0]), abs(e2[k][0])));
  const errPlane = (N[0].dn * W[0] + N[1].dn * W[1] + N[2].dn * W[2]) * ainv;
  return [t + 0, (errDelta + errPlane) * UP + abs(tErr) * (1 + gamma(1)) + UNDER];
}

/** The benchmark's triangles and rays, every position scaled by s and then moved by s·shift. */
function scene(n: number, s: number, shift: number[]) {
  const sc = makeScene(n);
  const rays = sc.triangleRays.slice(),
    tris = sc.triangles.slice();
  for (let k = 0; k < n; k++)
    for (let c = 0; c < 3; c++) {
      rays[6 * k + c] = (rays[6 * k + c] + shift[c]) * s;
      for (let v = 0; v < 3; v++) tris[9 * k + 3 * v + c] = (tris[9 * k + 3 * v + c] + shift[c]) * s;
    }
  return { n, rays, tris };
}

const at = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

describe("robust triangle's tier 2, restated", () => {
  test.each([
    ['as it is, maxUlps 1', 1, [0, 0, 0], 1],
    ['as it is, maxUlps 4', 1, [0, 0, 0], 4],
    ['shifted by (1/3, −1/7, 1/11), maxUlps 1', 1, SHIFT, 1],
    ['shifted by (1/3, −1/7, 1/11), maxUlps 4', 1, SHIFT, 4],
    ['shifted and scaled by 10³, maxUlps 1', 1e3, SHIFT, 1],
    ['shifted and scaled by 10⁻³, maxUlps 1', 1e-3, SHIFT, 1],
  ] as const)(
    "the benchmark's scene %s: every hit tier 2 decided has the restated t and E, and t* within E",
    (_, s, shift, m) => {
      const sc = scene(3000, s, [...shift]);
      const tr = createTriangleTrace();
      let byTier2 = 0,
        hits = 0,
        rounded = 0;
      for (let k = 0; k < sc.n; k++) {
        const i = 6 * k,
          j = 9 * k;
        traceTriangle(
          ray(at(sc.rays, i), at(sc.rays, i + 3)),
          tri(at(sc.tris, j), at(sc.tris, j + 3), at(sc.tris, j + 6)),
          { method: 'robust', maxUlps: m },
          tr,
        );
        if (!tr.hit) continue;
        hits++;
        if (tr.decidedBy !== 'double-double') continue;
        const [t, E] = tier2(sc.rays, i, sc.tris, j);
        expect(tr.t, `case ${k}`).toBe(t);
        expect(tr.tBound, `case ${k}`).toBe(E);
        expect(triangleTWithin(sc.rays, i, sc.tris, j, t, E), `case ${k}`).toBe(true);
        byTier2++;
        // a − e rounds here (its TwoSum error is in play)
        const qx = sc.tris[j] - sc.rays[i];
        if (qx + sc.rays[i] !== sc.tris[j] || sc.tris[j] - qx !== sc.rays[i]) rounded++;
      }
      // measured: tier 1 keeps about a quarter of the hits at 1 ulp and three quarters at 4; tier 2 the rest
      expect(byTier2).toBeGreaterThan((m === 1 ? 0.5 : 0.1) * hits);
      if (shift[0] === 0) expect(rounded).toBe(0);
      else expect(rounded).toBeGreaterThan(0.5 * byTier2);
    },
    60_000,
  );
});

describe("robust triangle's tier 2 alone (trianglePlaneT)", () => {
  const out = new Float64Array(2);
  /** The kernel's [t, E] against the restatement's, bit for bit (both NaN where it bounds nothing). */
  function same(x: Float64Array, i: number, p: Float64Array, j: number, msg: string) {
    trianglePlaneT(x, i, p, j, out);
    const [t, E] = tier2(x, i, p, j);
    if (t !== t) {
      expect(out[0], msg).toBeNaN();
      expect(out[1], msg).toBeNaN();
    } else {
      expect(out[0], msg).toBe(t);
      expect(out[1], msg).toBe(E);
    }
    return t === t;
  }

  test.each([
    ['as it is', 1, [0, 0, 0]],
    ['shifted by (1/3, −1/7, 1/11)', 1, SHIFT],
    ['shifted and scaled by 10⁶', 1e6, SHIFT],
  ] as const)('every ray of the benchmark’s scene %s, hit or miss: as restated, and t* within E', (_, s, shift) => {
    const sc = scene(2000, s, [...shift]);
    let bounded = 0;
    for (let k = 0; k < sc.n; k++)
      if (same(sc.rays, 6 * k, sc.tris, 9 * k, `case ${k}`)) {
        expect(triangleTWithin(sc.rays, 6 * k, sc.tris, 9 * k, out[0], out[1]), `case ${k}`).toBe(true);
        bounded++;
      }
    expect(bounded).toBeGreaterThan(1900);
  });

  test('roots t₀ lands on exactly (small integers, axis-aligned planes): the step is 0 and its rounding too, so E is made of the other terms', () => {
    // the plane z = 3 (or x = 3, y = 3) met by rays from small integer origins: n̂·(a − e)/(n̂·d) is the exact root,
    // f̂ = 0, δ = 0 and tErr = 0; E = (errF·ainv + errPlane)(1 + γ(17)) + slack, every term in play
    const rnd = prng(7);
    let tested = 0;
    for (let k = 0; k < 300; k++) {
      const ax = k % 3;
      const P = (x: number, y: number, z: number) => {
        const q = [x, y, z];
        return [q[(3 - ax) % 3], q[(4 - ax) % 3], q[(5 - ax) % 3]];
      };
      const o = P(Math.floor(8 * rnd()) - 4, Math.floor(8 * rnd()) - 4, -Math.floor(4 * rnd()));
      const d = P(Math.floor(5 * rnd()) - 2, Math.floor(5 * rnd()) - 2, 1 + Math.floor(3 * rnd()));
      const x = new Float64Array([...o, ...d]);
      const p = new Float64Array([...P(-9, -8, 3), ...P(11, -7, 3), ...P(-6, 12, 3)]);
      expect(same(x, 0, p, 0, `case ${k}`), `case ${k}`).toBe(true);
      // t₀ is the exact root: t is t₀ and E a fraction of an ulp, the root within it
      expect(out[0] * d[(ax + 2) % 3]).toBe(3 - o[(ax + 2) % 3]);
      expect(out[1]).toBeLessThan(u * out[0]);
      expect(triangleTWithin(x, 0, p, 0, out[0], out[1]), `case ${k}`).toBe(true);
      tested++;
    }
    expect(tested).toBe(300);
  });

  test('n̂·d not certain (rays nearly parallel to the plane x + y = 1, d = (1, −(1 − ε), 0)): NaN up to ε = 2⁻⁴⁸, bounded from 2⁻⁴⁶', () => {
    // the triangle (1, 0, 0), (0, 1, 0), (1, 0, 4) lies in the plane x + y = 1: n ∝ (1, 1, 0)
    const p = new Float64Array([1, 0, 0, 0, 1, 0, 1, 0, 4]);
    for (const [eps, bounded] of [
      [0, false],
      [2 ** -50, false],
      // n = (4, 4, 0): |n̂·d| = 4ε against 4·errDen ≈ 4·γ(5)·8 ≈ 1.8·10⁻¹⁴
      [2 ** -48, false],
      [2 ** -46, true],
      [2 ** -20, true],
      [0.5, true],
    ] as const) {
      const x = new Float64Array([-3, 0, 1, 1, -(1 - eps), 0]);
      expect(same(x, 0, p, 0, `ε ${eps}`), `ε ${eps}`).toBe(bounded);
    }
  });

  test('|n̂·d| at 10⁻¹⁰⁰ or below (a triangle with 10⁻⁵¹ edges, d unit): NaN; |n̂·d| just above: bounded', () => {
    for (const [s, bounded] of [
      [1e-51, false],
      [1e-49, true],
    ] as const) {
      // edges s along x and y about (0, 0, 1): n = (0, 0, s²), n̂·d = s² for d = (0, 0, 1)
      const p = new Float64Array([0, 0, 1, s, 0, 1, 0, s, 1]);
      const x = new Float64Array([s / 4, s / 4, 0, 0, 0, 1]);
      expect(same(x, 0, p, 0, `s ${s}`), `s ${s}`).toBe(bounded);
      if (bounded) expect(out[0]).toBe(1);
    }
  });

  test('|t₀| at 10¹⁰⁰ or beyond (|d| = 10⁻¹⁰⁰, the plane 1 to 100 away): NaN; just below, bounded', () => {
    const p = new Float64Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]);
    for (const [z, bounded] of [
      [-1, false], // t₀ = 10¹⁰⁰ (rounded; at or above it)
      [-100, false],
      [-0.5, true], // t₀ = 5·10⁹⁹
    ] as const) {
      const x = new Float64Array([0, 0, z, 0, 0, 1e-100]);
      expect(same(x, 0, p, 0, `z ${z}`), `z ${z}`).toBe(bounded);
    }
  });
});
