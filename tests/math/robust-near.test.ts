// robust sphere's tier 2b (robust.ts, refineNear): the root nearest the
// origin, for rays that leave the surface — the eye's shadow rays from the
// hit point as computed (tMin 0), the surface-spawn family. Before it, those
// rays went to exact (BigInt): tier 1's and tier 2's bounds on a root within
// rounding of 0 are wider than the root. Here:
// - on the eye's raw shadow rays (the default scene, and its sphere moved off
//   the origin so that f = e − c rounds) and on surface spawns at tMin 0: the
//   verdict is exact's, a hit's exact root lies within tBound (decided in
//   BigInt), tBound ≤ maxUlps, at maxUlps 1, 4 and 64 — and exact decides
//   none of them (the certificate applies);
// - origins exactly on the surface (C = 0, t = 0 a root): exact's verdict (a
//   root at tMin is a hit), which "C ≥ 0 and B ≥ 0, so a miss" would get
//   wrong; the tier certifies nothing there, exact decides;
// - the tier's decision at its threshold: tMin (or the root) just beyond E
//   certified by tier 2b, just inside it refused (exact decides);
// - its bound E restated from robust.ts's comments, term by term.
import { describe, expect, test } from 'vitest';
import { makeScene } from '../../src/bench/scene';
import { createSphereTrace, traceSphere, ulpDistance, type SphereTrace } from '../../src/math';
import { sphereRootWithin } from '../../src/math/exact';
import { sphereNearRoot } from '../../src/math/robust';
import { createEyeImage, createEyeScratch, renderEye } from '../../src/eye/render';
import { defaultState } from '../../src/state/state';
import { ray, sphere, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);

/** The eye's raw shadow rays leaving the sphere (from the hit point as computed, float64), with the sphere [c, R]. */
function rawShadowRays(center: [number, number, number]) {
  const s = defaultState();
  s.center = v(...center);
  const img = createEyeImage(),
    sc = createEyeScratch();
  renderEye(s, { sphereMethod: 'robust', triangleMethod: 'watertight', precision: 'float64', shadows: 'raw' }, img, sc);
  // the ones leaving the sphere (the rest leave the triangle)
  const rays: number[] = [];
  for (let w = 0; w < img.counts.shadowRays; w++)
    if (sc.hits.primitive[sc.shadowPixel[w]] === 0) rays.push(...sc.shadowRays.subarray(6 * w, 6 * w + 6));
  return { rays: new Float64Array(rays), n: rays.length / 6, sp: new Float64Array([...center, s.radius]) };
}

/** Origins on spheres of radius 0.1–100 about c (the point c + R·w rounded), leaving outward or going back in. */
function surfaceSpawns(n: number, c: [number, number, number]) {
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32) as number;
  const dir = () => {
    const z = 2 * rnd() - 1,
      a = 2 * Math.PI * rnd(),
      s = Math.sqrt(1 - z * z);
    return [s * Math.cos(a), s * Math.sin(a), z];
  };
  const rays = new Float64Array(6 * n),
    sp = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    const R = 10 ** (-1 + 3 * rnd());
    const w = dir(),
      d = dir();
    const out = k % 2 === 0;
    const dot = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
    const s = out === dot > 0 ? 1 : -1;
    rays.set([c[0] + R * w[0], c[1] + R * w[1], c[2] + R * w[2], s * d[0], s * d[1], s * d[2]], 6 * k);
    sp.set([...c, R], 4 * k);
  }
  return { rays, sp, n };
}

const at = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

/** Robust against exact on ray k (sphere at 4·k when perRay, else at 0): the verdict, the bound, and who decided. */
function check(
  rays: Float64Array,
  sp: Float64Array,
  k: number,
  perRay: boolean,
  opts: { tMin: number; tMax: number; maxUlps: number },
  r: SphereTrace,
  x: SphereTrace,
) {
  const j = perRay ? 4 * k : 0;
  const rs = ray(at(rays, 6 * k), at(rays, 6 * k + 3));
  const s = sphere(at(sp, j), sp[j + 3]);
  traceSphere(rs, s, { method: 'robust', ...opts }, r);
  traceSphere(rs, s, { method: 'exact', tMin: opts.tMin, tMax: opts.tMax }, x);
  const msg = `ray ${k} maxUlps ${opts.maxUlps}`;
  expect(r.hit, msg).toBe(x.hit);
  if (r.hit) {
    expect(r.tBoundUlps, msg).toBeLessThanOrEqual(opts.maxUlps);
    expect(sphereRootWithin(rays, 6 * k, sp, j, x.root === 0 ? -1 : 1, r.t, r.tBound), msg).toBe(true);
    expect(ulpDistance(r.t, x.t), msg).toBeLessThanOrEqual(opts.maxUlps);
  }
  return r.decidedBy;
}

describe('tier 2b decides the rays that leave the surface, as exact would', () => {
  test.each([
    ['the default scene (c = 0: f = e exactly)', [0, 0, 0]],
    ['the sphere off the origin (f = e − c rounds)', [0.3, -0.2, -0.1]],
  ] as const)(
    "the eye's raw shadow rays, %s: exact's verdicts, certified bounds, none left to exact",
    (_, c) => {
      const { rays, sp, n } = rawShadowRays([...c]);
      expect(n).toBeGreaterThan(5000);
      // off the origin (c small against R, so e and c differ in sign along each axis for many
      // rays), e − c rounds along every axis on a good share of the rays: C's fl terms matter
      if (c[0] !== 0)
        for (let a = 0; a < 3; a++) {
          let rounds = 0;
          for (let k = 0; k < n; k++) if (rays[6 * k + a] - sp[a] + sp[a] !== rays[6 * k + a]) rounds++;
          expect(rounds, `axis ${a}`).toBeGreaterThan(n / 20);
        }
      const r = createSphereTrace(),
        x = createSphereTrace();
      for (const maxUlps of [1, 4, 64]) {
        const by = { double: 0, 'double-double': 0, exact: 0 };
        let hits = 0;
        // every 3rd ray at maxUlps 4 and 64, every ray at 1 (exact per ray: seconds)
        for (let k = 0; k < n; k += maxUlps === 1 ? 1 : 3) {
          by[check(rays, sp, k, false, { tMin: 0, tMax: 1, maxUlps }, r, x)!]++;
          if (r.hit) hits++;
        }
        // about half the origins lie inside by rounding: the ray meets the sphere just after 0
        expect(hits, `maxUlps ${maxUlps}`).toBeGreaterThan(by['double-double'] / 4);
        expect(by.exact, `maxUlps ${maxUlps}`).toBe(0);
        expect(by['double-double'], `maxUlps ${maxUlps}`).toBeGreaterThan(0.9 * (by.double + by['double-double']));
      }
    },
    120_000,
  );

  test.each([
    ['c = 0', [0, 0, 0]],
    ['c off the origin', [-3.7, 0.61, 12.25]],
  ] as const)(
    'surface spawns at tMin 0, %s: exact verdicts and bounds, exact decides under 1%',
    (_, c) => {
      const { rays, sp, n } = surfaceSpawns(600, [...c]);
      const r = createSphereTrace(),
        x = createSphereTrace();
      for (const maxUlps of [1, 4]) {
        let toExact = 0,
          hits = 0;
        for (let k = 0; k < n; k++) {
          if (check(rays, sp, k, true, { tMin: 0, tMax: Infinity, maxUlps }, r, x) === 'exact') toExact++;
          if (r.hit) hits++;
        }
        // outward spawns inside by rounding hit just after 0, inward ones hit (near 0 or the far side)
        expect(hits).toBeGreaterThan(n / 2);
        expect(toExact, `maxUlps ${maxUlps}`).toBeLessThan(n / 100);
      }
    },
    120_000,
  );
});

describe('origins exactly on the surface (C = 0): t = 0 is a root, exact decides', () => {
  // R = 5 about c = (1, 2, 3), e = c + (3, 4, 0): |e − c|² = 25 = R² exactly.
  const c = v(1, 2, 3),
    e = v(4, 6, 3);
  test.each([
    ['leaving (B > 0), tMin 0: the root 0 is at tMin, a hit at t = 0', v(1, 1, 1), 0, true, 0],
    ['going in (B < 0), tMin 0: a hit at t = 0', v(-1, -1, 0.5), 0, true, 0],
    ['leaving, tMin 2⁻¹⁰⁰: both roots before tMin, a miss', v(1, 1, 1), 2 ** -100, false, Infinity],
  ] as const)('%s', (_, d, tMin, hit, t) => {
    const r = traceSphere(ray(e, d), sphere(c, 5), { method: 'robust', tMin });
    const x = traceSphere(ray(e, d), sphere(c, 5), { method: 'exact', tMin });
    expect(x.hit).toBe(hit);
    expect(r.hit).toBe(hit);
    if (hit) expect([r.t, x.t]).toEqual([t, t]);
    // tier 2b cannot tell C = 0 from a C of either sign within its bound: exact decides
    if (tMin === 0) expect(r.decidedBy).toBe('exact');
    const out = new Float64Array(6);
    const rays = new Float64Array([e.x, e.y, e.z, d.x, d.y, d.z]);
    const sp = new Float64Array([c.x, c.y, c.z, 5]);
    const h = d.x * 3 + d.y * 4;
    sphereNearRoot(rays, 0, sp, 0, h >= 0 ? 1 : -1, -2 * h, out);
    expect(out[0]).toBe(0);
    expect(out[1]).toBeGreaterThan(0);
  });
  test('going in, tMin 2⁻¹⁰⁰: the far root (t = 2·7/2.25), exact and robust agree', () => {
    const d = v(-1, -1, 0.5);
    const r = traceSphere(ray(e, d), sphere(c, 5), { method: 'robust', tMin: 2 ** -100 });
    const x = traceSphere(ray(e, d), sphere(c, 5), { method: 'exact', tMin: 2 ** -100 });
    expect(x.t).toBe(14 / 2.25);
    expect(r.hit).toBe(true);
    expect(ulpDistance(r.t, x.t)).toBeLessThanOrEqual(4);
  });
});

// The tier's decision rule (robust.ts, sphereOne): a root within E of t is before
// tMin when t + E < tMin, after it when t − E > tMin. E is under half an ulp of t
// (below), so the thresholds are the doubles beside t: tMin one double past t
// (beyond E) and the tier decides; tMin = t (within E) and it must refuse, and
// exact decide (tiers 1 and 2, whose bounds are wider, cannot).
describe("tier 2b's decision at its threshold", () => {
  const { rays, sp, n } = rawShadowRays([0.3, -0.2, -0.1]);
  const F = new Float64Array(1),
    I = new BigInt64Array(F.buffer);
  /** The double next to |x| towards 0, with x's sign (x ≠ 0 finite). */
  const towardZero = (x: number) => {
    F[0] = x;
    I[0] -= 1n;
    return F[0];
  };
  /** Tier 2b's [t, E] for the root nearest the origin of shadow ray k, started from −2h (C/q with q ≈ −2h). */
  const near = (k: number) => {
    const i = 6 * k;
    const h =
      (rays[i] - sp[0]) * rays[i + 3] + (rays[i + 1] - sp[1]) * rays[i + 4] + (rays[i + 2] - sp[2]) * rays[i + 5];
    const out = new Float64Array(6);
    sphereNearRoot(rays, i, sp, 0, h >= 0 ? 1 : -1, -2 * h, out);
    return [out[0], out[1]] as const;
  };
  // maxUlps 1: tier 2's bound on these roots (~12 ulps) is never kept, so a certified hit is tier 2b's.
  const opts = (method: 'robust' | 'exact', tMin: number) => ({ method, tMin, tMax: 1, maxUlps: 1 });
  const trace = (k: number, method: 'robust' | 'exact', tMin: number) =>
    traceSphere(ray(at(rays, 6 * k), at(rays, 6 * k + 3)), sphere(at(sp, 0), sp[3]), opts(method, tMin));
  test('roots before 0 (origins outside): tMin the double above t, a certain miss; tMin = t, exact decides', () => {
    let tested = 0;
    for (let k = 0; k < n && tested < 150; k++) {
      const [t, E] = near(k);
      if (!(t < 0)) continue;
      const above = towardZero(t);
      expect(E, `ray ${k}`).toBeLessThan(above - t);
      expect([trace(k, 'robust', above).hit, trace(k, 'robust', above).decidedBy], `ray ${k}`).toEqual([
        false,
        'double-double',
      ]);
      const r = trace(k, 'robust', t);
      expect(r.decidedBy, `ray ${k}`).toBe('exact');
      expect(r.hit).toBe(trace(k, 'exact', t).hit);
      tested++;
    }
    expect(tested).toBe(150);
  });
  test('roots after 0 (origins inside): tMin the double below t, a certain hit with that t and E; tMin = t, exact decides', () => {
    let tested = 0;
    for (let k = 0; k < n && tested < 150; k++) {
      const [t, E] = near(k);
      if (!(t > 0)) continue;
      const below = towardZero(t);
      expect(E, `ray ${k}`).toBeLessThan(t - below);
      const r1 = trace(k, 'robust', below);
      // (the kernel starts from stable's q, not −2h: the same root, E equal but for the last bits)
      expect([r1.hit, r1.decidedBy], `ray ${k}`).toEqual([true, 'double-double']);
      expect(ulpDistance(r1.t, t)).toBeLessThanOrEqual(1);
      expect(Math.abs(r1.tBound - E)).toBeLessThanOrEqual(1e-9 * E);
      const r2 = trace(k, 'robust', t);
      expect(r2.decidedBy, `ray ${k}`).toBe('exact');
      expect(r2.hit).toBe(trace(k, 'exact', t).hit);
      tested++;
    }
    expect(tested).toBe(150);
  });
});

// Tier 2b's E, written out again from robust.ts's comments (Sum2 cascades for C
// and h, P = C + 2ht₀ + At₀², one Newton step): a dropped term or a changed γ(n)
// count moves E by far more than the 1e-12 allowed here.
describe("tier 2b's bound, restated", () => {
  const SPLIT = 2 ** 27 + 1;
  const up = 1 + gamma(17);
  const under = 512 * 2 ** -1074;
  const twoSum = (a: number, b: number) => {
    const s = a + b,
      w = s - a;
    return [s, a - (s - w) + (b - w)];
  };
  const split = (a: number) => {
    const z = SPLIT * a,
      h = z - (z - a);
    return [h, a - h];
  };
  const twoProd = (a: number, b: number) => {
    const p = a * b;
    const [ah, al] = split(a),
      [bh, bl] = split(b);
    return [p, al * bl - (p - ah * bh - al * bh - ah * bl)];
  };
  function E2b(x: Float64Array, i: number, p: Float64Array, side: number, q: number) {
    const o = [x[i], x[i + 1], x[i + 2]],
      d = [x[i + 3], x[i + 4], x[i + 5]],
      c = [p[0], p[1], p[2]],
      R = p[3];
    const f = [0, 1, 2].map((k) => twoSum(o[k], -c[k]));
    // C: the size-R² sum exactly, then the cascade over eleven terms, then the small ones
    const S = f.map(([fh]) => twoProd(fh, fh));
    const RR = twoProd(R, R);
    const [a1, e1] = twoSum(S[0][0], S[1][0]);
    const [a2, e2] = twoSum(a1, S[2][0]);
    const [a3, e3] = twoSum(a2, -RR[0]);
    let acc = a3;
    const Pf = f.map(([fh, fl]) => twoProd(fh, fl));
    let lo = 0,
      mag = 0;
    for (const term of [e1, e2, e3, S[0][1], S[1][1], S[2][1], -RR[1], 2 * Pf[0][0], 2 * Pf[1][0], 2 * Pf[2][0]]) {
      const [s2, err] = twoSum(acc, term);
      acc = s2;
      lo += err;
      mag += Math.abs(err);
    }
    const fl2 = f.map(([, fl]) => fl * fl);
    lo += 2 * Pf[0][1] + 2 * Pf[1][1] + 2 * Pf[2][1] + fl2[0] + fl2[1] + fl2[2];
    mag += 2 * (Math.abs(Pf[0][1]) + Math.abs(Pf[1][1]) + Math.abs(Pf[2][1])) + fl2[0] + fl2[1] + fl2[2];
    const [Cs, Cr] = twoSum(acc, lo);
    const eC = (gamma(17) * mag + u * (fl2[0] + fl2[1] + fl2[2])) * up + under;
    // h = d·f
    const H = [0, 1, 2].map((k) => twoProd(d[k], f[k][0]));
    const G = [0, 1, 2].map((k) => d[k] * f[k][1]);
    const [ha1, h1] = twoSum(H[0][0], H[1][0]);
    const [ha, h2] = twoSum(ha1, H[2][0]);
    const hlo = h1 + h2 + H[0][1] + H[1][1] + H[2][1] + G[0] + G[1] + G[2];
    const aG = Math.abs(G[0]) + Math.abs(G[1]) + Math.abs(G[2]);
    const hmag = Math.abs(h1) + Math.abs(h2) + Math.abs(H[0][1]) + Math.abs(H[1][1]) + Math.abs(H[2][1]) + aG;
    const [hs, hr] = twoSum(ha, hlo);
    const eh = (gamma(17) * hmag + u * aG) * up + under;
    // P(t₀), P′(t₀)
    const t0 = Cs / q;
    const A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const [m, ml] = twoProd(hs, t0);
    const [s, es] = twoSum(Cs, 2 * m);
    const hrt = 2 * (hr * t0);
    const at0 = A * t0,
      at2 = at0 * t0;
    const P = s + (es + Cr + 2 * ml + hrt + at2);
    const errP =
      (eC +
        2 * Math.abs(t0) * eh +
        u * Math.abs(hrt) +
        gamma(6) * at2 +
        gamma(4) * (Math.abs(es) + Math.abs(Cr) + 2 * Math.abs(ml) + Math.abs(hrt) + at2) +
        u * Math.abs(P)) *
        up +
      under;
    const dP = 2 * (hs + (hr + at0));
    const errDP = 2 * (eh + gamma(2) * (Math.abs(hs) + Math.abs(hr)) + gamma(6) * Math.abs(at0)) * up + under;
    if (!(side * dP > 4 * errDP)) return [NaN, NaN, P, errP, dP, errDP];
    const X = ((2 * (Math.abs(P) + errP)) / (Math.abs(dP) - errDP)) * up;
    const inv = 1 / dP,
      delta = -P * inv;
    const [t, tErr] = twoSum(t0, delta);
    const ainv = Math.abs(inv) * (1 + (2 * errDP) / Math.abs(dP) + 2 * u);
    const E =
      ((A * (1 + gamma(3)) * X * X + errP + Math.abs(delta) * errDP) * ainv + gamma(2) * Math.abs(delta)) * up +
      Math.abs(tErr) * (1 + gamma(1)) +
      under;
    return [t + 0, E, P, errP, dP, errDP];
  }
  /** tier 2b's six numbers as restated against the kernel's, bit for bit (the restatement sums in the kernel's order). */
  const same = (got: Float64Array, want: number[], msg: string) => {
    for (let k = 0; k < 6; k++)
      if (want[k] !== want[k]) expect(got[k], `${msg} [${k}]`).toBeNaN();
      else expect(got[k], `${msg} [${k}]`).toBe(want[k]);
  };
  test.each([
    ['c = 0', [0, 0, 0]],
    ['c off the origin', [0.3, -0.2, -0.1]],
  ] as const)("the eye's raw shadow rays, %s: tier 2b's t and E as stated", (_, c) => {
    const { rays, sp, n } = rawShadowRays([...c]);
    const out = new Float64Array(6);
    let tested = 0;
    for (let k = 0; k < n; k += 7) {
      const i = 6 * k;
      const h =
        (rays[i] - sp[0]) * rays[i + 3] + (rays[i + 1] - sp[1]) * rays[i + 4] + (rays[i + 2] - sp[2]) * rays[i + 5];
      const side = h >= 0 ? 1 : -1,
        q = -2 * h;
      sphereNearRoot(rays, i, sp, 0, side, q, out);
      same(out, E2b(rays, i, sp, side, q), `ray ${k}`);
      const [t, E] = E2b(rays, i, sp, side, q);
      if (t !== t) {
        expect(out[0]).toBeNaN();
        continue;
      }
      expect(out[0], `ray ${k}`).toBe(t);
      expect(out[1], `ray ${k}`).toBe(E);
      // E is half an ulp of t and a hair: maxUlps 1 certifies it
      expect(E).toBeLessThan(u * Math.abs(t) * 1.01);
      // Any start is valid (E bounds the step from it); from a poor one (q off by 2⁻³ to 2⁻²⁰),
      // Newton's remainder A·X²/|P′| is what E is made of beside the roundings.
      for (const rel of [2 ** -3, -(2 ** -3), 2 ** -20, 3, -0.75]) {
        sphereNearRoot(rays, i, sp, 0, side, q * (1 + rel), out);
        const [t2, E2] = E2b(rays, i, sp, side, q * (1 + rel));
        expect(out[0], `ray ${k}`).toBe(t2);
        expect(out[1], `ray ${k} start ${rel}`).toBe(E2);
        if (t2 === t2) expect(sphereRootWithin(rays, i, sp, 0, side, t2, E2), `ray ${k} start ${rel}`).toBe(true);
      }
      tested++;
    }
    expect(tested).toBeGreaterThan(500);
  });
  test("the benchmark's scene (roots far from the origin, every term of P's and P′'s bounds in play): as stated, and sound where it bounds t", () => {
    const sc = makeScene(3000);
    const out = new Float64Array(6);
    let tested = 0,
      bounded = 0;
    for (let k = 0; k < sc.n; k++) {
      const i = 6 * k,
        j = 4 * k;
      const rays = sc.sphereRays,
        sp = sc.spheres;
      const rs = ray(at(rays, i), at(rays, i + 3));
      // lines that meet the sphere (real roots), as tier 2b is called
      if (!traceSphere(rs, sphere(at(sp, j), sp[j + 3]), { method: 'exact', tMin: -Infinity }).hit) continue;
      const f = [rays[i] - sp[j], rays[i + 1] - sp[j + 1], rays[i + 2] - sp[j + 2]];
      const h = f[0] * rays[i + 3] + f[1] * rays[i + 4] + f[2] * rays[i + 5];
      const side = h >= 0 ? 1 : -1;
      const spk = sp.subarray(j, j + 4);
      sphereNearRoot(rays, i, spk, 0, side, -2 * h, out);
      same(out, E2b(rays, i, spk, side, -2 * h), `case ${k}`);
      if (out[0] === out[0]) {
        expect(sphereRootWithin(rays, i, spk, 0, side, out[0], out[1]), `case ${k}`).toBe(true);
        bounded++;
      }
      tested++;
    }
    expect(tested).toBeGreaterThan(500);
    expect(bounded).toBeGreaterThan(tested / 2);
  });
  test.each([
    ['leaving', [1, 1, 1]],
    ['going in', [-1, -1, 0.5]],
  ] as const)(
    'an origin exactly on the surface (C = 0, f exact), %s: every error term 0 but the underflow slack, as stated',
    (_, d) => {
      // R = 5 about c = (1, 2, 3), e = c + (3, 4, 0), as above: t₀ = 0, P̂ = 0, and the bounds are
      // made of the underflow slack 512·2⁻¹⁰⁷⁴ alone (eC, eh and each bound's own)
      const rays = new Float64Array([4, 6, 3, ...d]),
        sp = new Float64Array([1, 2, 3, 5]);
      const h = d[0] * 3 + d[1] * 4;
      const side = h >= 0 ? 1 : -1;
      const out = new Float64Array(6);
      sphereNearRoot(rays, 0, sp, 0, side, -2 * h, out);
      const want = E2b(rays, 0, sp, side, -2 * h);
      same(out, want, 'C = 0');
      expect([out[0], out[2]]).toEqual([0, 0]);
      // errP = (eC)·(1 + γ(17)) + slack = 2·slack (the product rounds to eC among the subnormals)
      expect(out[3]).toBe(2 * under);
    },
  );
  test('t₀ = Ĉ/q at 10¹⁰⁰ or beyond: not tame, nothing formed (all six NaN); just below, P̂ is formed', () => {
    // the unit sphere, e = (−2, 0, 0), d = (1, 0, 0): C = 3 exactly
    const rays = new Float64Array([-2, 0, 0, 1, 0, 0]),
      sp = new Float64Array([0, 0, 0, 1]);
    const out = new Float64Array(6);
    let q = 3 / 1e100;
    while (3 / q < 1e100) q = q * (1 - u);
    while (3 / q > 1e100) q = q * (1 + u);
    // (a q whose start is 10¹⁰⁰ exactly, when one exists; else the nearest above)
    for (const qq of [q, q / 2, -q]) {
      sphereNearRoot(rays, 0, sp, 0, -1, qq, out);
      for (let k = 0; k < 6; k++) expect(out[k], `q ${qq} [${k}]`).toBeNaN();
    }
    sphereNearRoot(rays, 0, sp, 0, -1, q * 1.001, out);
    expect(out[2]).toBe(E2b(rays, 0, sp, -1, q * 1.001)[2]);
    expect(Number.isFinite(out[2])).toBe(true);
  });
  test("the eye's raw shadow rays, c a hair off the origin (f = e − c's rounding error fl with some 30 bits, so fh·fl's TwoProduct has every partial product): as stated", () => {
    const { rays, sp, n } = rawShadowRays([1e-9 / 3, -1e-9 / 7, 2e-9 / 9]);
    const out = new Float64Array(6);
    let tested = 0,
      wide = 0;
    for (let k = 0; k < n; k += 5) {
      const i = 6 * k;
      const f = [rays[i] - sp[0], rays[i + 1] - sp[1], rays[i + 2] - sp[2]];
      // fl's low half (Veltkamp, 26 bits) is nonzero: the cross product fh·fl_lo is in play
      const fl = rays[i] - f[0] - sp[0];
      const z = (2 ** 27 + 1) * fl;
      if (fl - (z - (z - fl)) !== 0) wide++;
      const h = f[0] * rays[i + 3] + f[1] * rays[i + 4] + f[2] * rays[i + 5];
      const side = h >= 0 ? 1 : -1;
      sphereNearRoot(rays, i, sp, 0, side, -2 * h, out);
      same(out, E2b(rays, i, sp, side, -2 * h), `ray ${k}`);
      tested++;
    }
    expect(tested).toBeGreaterThan(100);
    expect(wide).toBeGreaterThan(tested / 4);
  });
});
