// robust triangle's tier 1 (robustTriangle.ts, triangleOne): t from one
// Newton step off the plane's t₀, and its bound E = (errDelta + errPlane)·
// BOUND_UP + |tErr|·(1 + γ(1)) + 64·2⁻¹⁰⁷⁴, restated here term by term in the
// kernel's order from the statements in robustTriangle.ts (each constant as
// its γ(n) expression), and held bit for bit to every hit the trace says tier
// 1 decided: t and tBound. Compensating (maxUlps < 32: a − e by TwoSum, t₀
// split) and not, on the benchmark's scene and on it shifted by
// (1/3, −1/7, 1/11), where a − e and the edges round (on the plain scene
// every coordinate is fixed point and a − e is exact, so the TwoSum error
// terms would be 0 on every ray). A dropped or changed term of errF,
// errDelta, errPlane or E changes tBound's bits on some of these hits.
import { describe, expect, test } from 'vitest';
import { makeScene } from '../../src/bench/scene';
import { createTriangleTrace, traceTriangle } from '../../src/math';
import { ray, SHIFT, split, tri, twoSum, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const P = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

// The statements' constants (robustTriangle.ts): BOUND_UP = 1 + γ(17) (a bound of at most 15
// roundings), 64·2⁻¹⁰⁷⁴ of underflow slack, STEP_ROUND = γ(2), ONE_UP = 1 + γ(1), NORMAL_1 = γ(5),
// PA_RHO = 1 + 4u, PA_TH = 2⁻²⁴u (compensated) or 2u(1 + 4u), DEN_1 = γ(4), RES_NR = γ(6),
// RES_ND = 2u(2⁻²⁶ + 2u)(1 + γ(4)) compensated or 2u(1 + 2u)(1 + γ(4)).
const UP = 1 + gamma(17),
  UF = 64 * 2 ** -1074,
  STEP = gamma(2),
  ONE = 1 + gamma(1),
  N1C = gamma(5),
  RHO = 1 + 4 * u,
  DEN1 = gamma(4),
  NR = gamma(6);
const ND = (comp: boolean) =>
  comp ? 2 * u * (2 ** -26 + 2 * u) * (1 + gamma(4)) : 2 * u * (1 + 2 * u) * (1 + gamma(4));
const TH = (comp: boolean) => (comp ? 2 ** -24 * u : 2 * u * (1 + 4 * u));

/** Tier 1's [t, E] for ray r (origin o, direction d) and triangle (a, b, c), restated. */
function tier1(r: Float64Array, p: Float64Array, comp: boolean): [number, number] {
  const [ox, oy, oz, dx, dy, dz] = r;
  const [ax, ay, az] = [p[0], p[1], p[2]];
  const qs = [twoSum(ax, -ox), twoSum(ay, -oy), twoSum(az, -oz)];
  const [qx, qy, qz] = qs.map((q) => q[0]);
  const [qxl, qyl, qzl] = comp ? qs.map((q) => q[1]) : [0, 0, 0];
  const e1 = [p[3] - ax, p[4] - ay, p[5] - az],
    e2 = [p[6] - ax, p[7] - ay, p[8] - az];
  const pr = [e1[1] * e2[2], e1[2] * e2[1], e1[2] * e2[0], e1[0] * e2[2], e1[0] * e2[1], e1[1] * e2[0]];
  const [nx, ny, nz] = [pr[0] - pr[1], pr[2] - pr[3], pr[4] - pr[5]];
  const m = [nx * dx, ny * dy, nz * dz];
  const den = m[0] + m[1] + m[2];
  const NDs = Math.abs(m[0]) + Math.abs(m[1]) + Math.abs(m[2]);
  const errDen = DEN1 * NDs + UF;
  const inv = 1 / den;
  const t0 = (nx * qx + ny * qy + nz * qz) * inv;
  const [th, dxh, dyh, dzh] = comp ? [split(t0)[0], split(dx)[0], split(dy)[0], split(dz)[0]] : [t0, dx, dy, dz];
  const rx = th * dxh - qx + (th * (dx - dxh) - qxl),
    ry = th * dyh - qy + (th * (dy - dyh) - qyl),
    rz = th * dzh - qz + (th * (dz - dzh) - qzl);
  const f = [nx * rx, ny * ry, nz * rz];
  const fs = f[0] + f[1] + f[2];
  const NRs = Math.abs(f[0]) + Math.abs(f[1]) + Math.abs(f[2]);
  const an = Math.abs(nx) + Math.abs(ny) + Math.abs(nz);
  const ath = Math.abs(th);
  const errF = (NR * NRs + ND(comp) * ath * NDs) * UP + UF * (1 + an);
  const delta = -fs * inv;
  const [t, tErr] = twoSum(th, delta);
  const ainv = Math.abs(inv) * (1 + 2 * errDen * Math.abs(inv) * (1 + 2 * u) + 2 * u);
  const errDelta = STEP * Math.abs(delta) + (errF + Math.abs(delta) * errDen) * ainv;
  const Ns = [Math.abs(pr[0]) + Math.abs(pr[1]), Math.abs(pr[2]) + Math.abs(pr[3]), Math.abs(pr[4]) + Math.abs(pr[5])];
  const cN = N1C * ONE * ainv;
  const K = cN * (Ns[0] * Math.abs(dx) + Ns[1] * Math.abs(dy) + Ns[2] * Math.abs(dz));
  const errPlane =
    (cN * (Ns[0] * Math.abs(rx) + Ns[1] * Math.abs(ry) + Ns[2] * Math.abs(rz)) * RHO +
      K * (Math.abs(delta) + errDelta + TH(comp) * ath)) *
    (1 + 2 * K);
  const E = (errDelta + errPlane) * UP + Math.abs(tErr) * ONE + UF;
  return [t + 0, E];
}

describe("robust triangle's tier 1, restated", () => {
  const shifted = (sc: ReturnType<typeof makeScene>) => {
    const rays = sc.triangleRays.slice(),
      tris = sc.triangles.slice();
    for (let k = 0; k < sc.n; k++)
      for (let c = 0; c < 3; c++) {
        rays[6 * k + c] += SHIFT[c];
        for (let q = 0; q < 3; q++) tris[9 * k + 3 * q + c] += SHIFT[c];
      }
    return { ...sc, triangleRays: rays, triangles: tris };
  };
  test.each([
    [4, false, 150],
    [16, false, 200],
    [32, false, 200],
    [64, false, 200],
    [4, true, 150],
    [16, true, 200],
    [32, true, 200],
    [64, true, 200],
  ])(
    'maxUlps %i: t and tBound of every hit tier 1 decides, bit for bit (shifted: %s, over %i hits of 800 rays)',
    (maxUlps, shift, atLeast) => {
      const sc = shift ? shifted(makeScene(800)) : makeScene(800);
      const r = createTriangleTrace();
      const comp = maxUlps < 32;
      let n = 0,
        rounds = 0;
      for (let k = 0; k < sc.n; k++) {
        const rays = sc.triangleRays.subarray(6 * k, 6 * k + 6),
          p = sc.triangles.subarray(9 * k, 9 * k + 9);
        traceTriangle(ray(P(rays, 0), P(rays, 3)), tri(P(p, 0), P(p, 3), P(p, 6)), { method: 'robust', maxUlps }, r);
        if (!r.hit || r.decidedBy !== 'double') continue;
        const [t, E] = tier1(rays, p, comp);
        expect([r.t, r.tBound], `case ${k}`).toEqual([t, E]);
        n++;
        if (twoSum(p[0], -rays[0])[1] !== 0 || twoSum(p[1], -rays[1])[1] !== 0) rounds++;
      }
      // (measured: 175 at 4, 217–225 at 16–64; the rest go to tier 2 or miss)
      expect(n).toBeGreaterThan(atLeast);
      // shifted, a − e rounds on most hits (so compensation's low parts are not 0); plain, on none
      if (shift) expect(rounds).toBeGreaterThan(0.5 * n);
      else expect(rounds).toBe(0);
    },
  );
});

describe("robust triangle's tier 1 outside its limits: it does not decide", () => {
  // Tier 1 needs |n̂·d| > 10⁻¹⁰⁰ and |t₀| < 10¹⁰⁰ (and n̂·d's sign certain, |n̂·d| > 4·errDen):
  // outside, its t is NaN and tier 2 or exact decides. Its relative bound would still hold on
  // these scaled scenes, so only the limits keep it out. Each scene beside a twin inside the
  // limits that tier 1 decides.
  const scaled = (sp: number, sd: number) => {
    const sc = makeScene(200);
    const rays = sc.triangleRays.slice(),
      tris = sc.triangles.slice();
    for (let k = 0; k < rays.length; k++) rays[k] *= k % 6 < 3 ? sp : sd;
    for (let k = 0; k < tris.length; k++) tris[k] *= sp;
    return { n: sc.n, rays, tris };
  };
  test.each([
    // |n̂·d| ~ |e1||e2||d| ~ 10⁻¹²⁰: below 10⁻¹⁰⁰
    ['the scene scaled by 10⁻⁴⁰ (|n̂·d| under 10⁻¹⁰⁰)', scaled(1e-40, 1e-40), scaled(1e-30, 1e-30)],
    // |n̂| ~ 10⁶⁰, |d| ~ 10⁻⁸⁰: |n̂·d| ~ 10⁻²⁰, t ~ 10³⁰/10⁻⁸⁰ = 10¹¹⁰
    ['positions × 10³⁰, directions × 10⁻⁸⁰ (|t₀| over 10¹⁰⁰)', scaled(1e30, 1e-80), scaled(1e30, 1e-60)],
  ])('%s', (_, out, twin) => {
    const r = createTriangleTrace();
    const count = (s: typeof out) => {
      const by: Record<string, number> = {};
      for (let k = 0; k < s.n; k++) {
        const rays = s.rays.subarray(6 * k, 6 * k + 6),
          p = s.tris.subarray(9 * k, 9 * k + 9);
        traceTriangle(
          ray(P(rays, 0), P(rays, 3)),
          tri(P(p, 0), P(p, 3), P(p, 6)),
          { method: 'robust', maxUlps: 64 },
          r,
        );
        if (r.hit) by[r.decidedBy ?? 'none'] = (by[r.decidedBy ?? 'none'] ?? 0) + 1;
      }
      return by;
    };
    const o = count(out),
      t = count(twin);
    expect(o.double ?? 0).toBe(0);
    expect((o['double-double'] ?? 0) + (o.exact ?? 0)).toBeGreaterThan(40);
    expect(t.double ?? 0).toBeGreaterThan(40);
  });
});
