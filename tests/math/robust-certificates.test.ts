// robust's certificates tested as certificates. Each hit's trace carries the
// bound it was accepted with (tBound = E, |t − t*| ≤ E for the exact t*) and
// the tier that decided (decidedBy). Here:
// - on every hard-case family (src/bench/hardcases.ts) and maxUlps 1, 4, 16,
//   64: the verdict is exact's, t* lies within tBound of t (decided exactly,
//   in BigInt: exact.ts sphereRootWithin / triangleTWithin), tBoundUlps ≤
//   maxUlps, and the correctly rounded t is within maxUlps ulps;
// - each tier's certificate at its threshold, written here from the bounds'
//   statements in robust.ts and robustTriangle.ts: inputs on which it is just
//   insufficient (the fast tier must refuse them, the next decide) and just
//   sufficient (the fast tier must accept). A looser acceptance, a dropped
//   term or a changed γ(n) count in those bounds moves a threshold across
//   one of these inputs.
import { describe, expect, test } from 'vitest';
import { sphereFamilies, triangleFamilies } from '../../src/bench/hardcases';
import { makeScene } from '../../src/bench/scene';
import {
  createSphereTrace,
  createTriangleTrace,
  intersectSpheres,
  intersectTriangles,
  traceSphere,
  traceTriangle,
  ulpDistance,
  type SphereTrace,
  type TriangleTrace,
} from '../../src/math';
import { sphereRootWithin, triangleTWithin } from '../../src/math/exact';
import { ray, SHIFT, sphere, tri, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const ULPS = [1, 4, 16, 64];
/** Cases per family traced against exact (the families' first; the ordinary scene has 65,536). */
const CASES = 400;
/** Tracing every case at four maxUlps, exact included: seconds on a busy machine. */
const FAMILY_TIMEOUT = 120_000;
/** The acceptance rule (robust.ts): E ≤ m·u·(1 − γ(3))·(|t| − E). Its threshold m* for a given t and E. */
const threshold = (t: number, E: number) => E / (u * (1 - gamma(3)) * (Math.abs(t) - E));
const P = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

/** The hit's certificate against the exact root: |t − t*| ≤ tBound exactly, tBoundUlps ≤ m, t within m ulps of exact's. */
function checkSphereHit(
  r: SphereTrace,
  x: SphereTrace,
  rays: Float64Array,
  spheres: Float64Array,
  k: number,
  m: number,
  msg: string,
) {
  expect(r.tBound, msg).toBeGreaterThanOrEqual(0);
  expect(r.tBoundUlps, msg).toBeLessThanOrEqual(m);
  expect(
    sphereRootWithin(rays, 6 * k, spheres, 4 * k, x.root === 0 ? -1 : 1, r.t, r.tBound),
    `t* within tBound ${msg}`,
  ).toBe(true);
  expect(ulpDistance(r.t, x.t), msg).toBeLessThanOrEqual(m);
}

function checkTriangleHit(
  r: TriangleTrace,
  x: TriangleTrace,
  rays: Float64Array,
  tris: Float64Array,
  k: number,
  m: number,
  msg: string,
) {
  expect(r.tBound, msg).toBeGreaterThanOrEqual(0);
  expect(r.tBoundUlps, msg).toBeLessThanOrEqual(m);
  expect(triangleTWithin(rays, 6 * k, tris, 9 * k, r.t, r.tBound), `t* within tBound ${msg}`).toBe(true);
  expect(ulpDistance(r.t, x.t), msg).toBeLessThanOrEqual(m);
}

describe('robust sphere: the certificate on every hard-case family, maxUlps 1, 4, 16, 64', () => {
  test.each(sphereFamilies(200).map((f) => [f.id, f] as const))(
    '%s',
    (_, f) => {
      const r = createSphereTrace(),
        x = createSphereTrace();
      // the ordinary scene (65,536 cases) by its first CASES, like the other families
      const n = Math.min(f.exact.length, CASES);
      const out = new Float64Array(f.exact.length);
      const tiers = new Set<string>();
      for (const m of ULPS) {
        intersectSpheres(f.rays, f.spheres, out, { method: 'robust', maxUlps: m, tMin: f.tMin });
        for (let k = 0; k < n; k++) {
          const rs = { origin: P(f.rays, 6 * k), direction: P(f.rays, 6 * k + 3) };
          const sp = { center: P(f.spheres, 4 * k), radius: f.spheres[4 * k + 3] };
          traceSphere(rs, sp, { method: 'robust', maxUlps: m, tMin: f.tMin }, r);
          const msg = `${f.id} case ${k} maxUlps ${m}`;
          expect(r.hit, msg).toBe(f.exact[k] !== Infinity);
          expect(out[k], `kernel = trace ${msg}`).toBe(r.hit ? r.t : Infinity);
          tiers.add(r.decidedBy!);
          if (!r.hit) {
            expect(r.tBound, msg).toBeNaN();
            continue;
          }
          traceSphere(rs, sp, { method: 'exact', tMin: f.tMin }, x);
          checkSphereHit(r, x, f.rays, f.spheres, k, m, msg);
        }
      }
      expect(tiers.size, 'the family reaches a tier').toBeGreaterThan(0);
    },
    FAMILY_TIMEOUT,
  );
});

describe('robust triangle: the certificate on every hard-case family, maxUlps 1, 4, 16, 64', () => {
  test.each(triangleFamilies(100).map((f) => [f.id, f] as const))(
    '%s',
    (_, f) => {
      const r = createTriangleTrace(),
        x = createTriangleTrace();
      const n = Math.min(f.exact.length, CASES);
      const out = new Float64Array(f.exact.length);
      for (const m of ULPS) {
        intersectTriangles(f.rays, f.triangles, out, { method: 'robust', maxUlps: m });
        for (let k = 0; k < n; k++) {
          const rs = { origin: P(f.rays, 6 * k), direction: P(f.rays, 6 * k + 3) };
          const t = { a: P(f.triangles, 9 * k), b: P(f.triangles, 9 * k + 3), c: P(f.triangles, 9 * k + 6) };
          traceTriangle(rs, t, { method: 'robust', maxUlps: m }, r);
          const msg = `${f.id} case ${k} maxUlps ${m}`;
          expect(r.hit, msg).toBe(f.exact[k] !== Infinity);
          expect(out[k], `kernel = trace ${msg}`).toBe(r.hit ? r.t : Infinity);
          if (!r.hit) {
            expect(r.tBound, msg).toBeNaN();
            continue;
          }
          traceTriangle(rs, t, { method: 'exact' }, x);
          checkTriangleHit(r, x, f.rays, f.triangles, k, m, msg);
        }
      }
    },
    FAMILY_TIMEOUT,
  );
});

/** One ray and sphere through the batch kernel (robust at maxUlps m): its t, Infinity for a miss. */
function batchSphereOne(rs: ReturnType<typeof ray>, sp: ReturnType<typeof sphere>, m: number): number {
  const o = rs.origin,
    d = rs.direction,
    c = sp.center;
  const out = new Float64Array(1);
  intersectSpheres(
    new Float64Array([o.x, o.y, o.z, d.x, d.y, d.z]),
    new Float64Array([c.x, c.y, c.z, sp.radius]),
    out,
    {
      method: 'robust',
      maxUlps: m,
    },
  );
  return out[0];
}

/** Hits of the benchmark's scene as traces at maxUlps m, with their ray and primitive. */
function sceneSphereHits(m: number, count: number) {
  const sc = makeScene(4 * count);
  const hits: { rs: ReturnType<typeof ray>; sp: ReturnType<typeof sphere>; t: number; E: number; by: string }[] = [];
  const r = createSphereTrace();
  for (let k = 0; k < sc.n && hits.length < count; k++) {
    const rs = ray(P(sc.sphereRays, 6 * k), P(sc.sphereRays, 6 * k + 3));
    const sp = sphere(P(sc.spheres, 4 * k), sc.spheres[4 * k + 3]);
    traceSphere(rs, sp, { method: 'robust', maxUlps: m }, r);
    if (r.hit) hits.push({ rs, sp, t: r.t, E: r.tBound, by: r.decidedBy! });
  }
  return hits;
}

function sceneTriangleHits(m: number, count: number) {
  const sc = makeScene(6 * count);
  const hits: { rs: ReturnType<typeof ray>; tr: ReturnType<typeof tri>; t: number; E: number; by: string }[] = [];
  const r = createTriangleTrace();
  for (let k = 0; k < sc.n && hits.length < count; k++) {
    const rs = ray(P(sc.triangleRays, 6 * k), P(sc.triangleRays, 6 * k + 3));
    const t = tri(P(sc.triangles, 9 * k), P(sc.triangles, 9 * k + 3), P(sc.triangles, 9 * k + 6));
    traceTriangle(rs, t, { method: 'robust', maxUlps: m }, r);
    if (r.hit) hits.push({ rs, tr: t, t: r.t, E: r.tBound, by: r.decidedBy! });
  }
  return hits;
}

// The acceptance rule at its threshold: just above m* the tier that bounded t
// keeps it (same t, same bound), just below it refuses and the next tier
// decides. A looser acceptance (say 10×) keeps it below m* too.
const JUST = 1e-9;

describe('the acceptance rule at its threshold', () => {
  // (maxUlps below 16 and from 16 on, tier 1 bounds t differently: f = e − c and t·d compensated
  // or not; each regime's threshold is tested within it. Compensated, about a third of the
  // scene's hits certify within 1 ulp, below the range maxUlps may take.)
  test.each([
    [4, 1, 16, 150],
    [64, 16, Infinity, 3],
  ])(
    'sphere tier 1 (double) at maxUlps %i: kept just above m*, refused just below (tier 2 decides)',
    (m, lo, hi, many) => {
      const hits = sceneSphereHits(m, 300).filter(
        (h) => h.by === 'double' && threshold(h.t, h.E) > lo * (1 + 1e-6) && threshold(h.t, h.E) < hi * (1 - 1e-6),
      );
      expect(hits.length).toBeGreaterThan(many);
      const r = createSphereTrace();
      for (const h of hits.slice(0, 60)) {
        const ms = threshold(h.t, h.E);
        traceSphere(h.rs, h.sp, { method: 'robust', maxUlps: ms * (1 + JUST) }, r);
        expect(r.decidedBy).toBe('double');
        expect(r.t).toBe(h.t);
        expect(r.tBound).toBe(h.E);
        // The batch's own tier-1 pass (no trace) decides as the trace does on either side of m*.
        expect(batchSphereOne(h.rs, h.sp, ms * (1 + JUST))).toBe(h.t);
        traceSphere(h.rs, h.sp, { method: 'robust', maxUlps: ms * (1 - JUST) }, r);
        expect(r.decidedBy, `m* = ${ms}`).not.toBe('double');
        expect(r.hit).toBe(true);
        expect(batchSphereOne(h.rs, h.sp, ms * (1 - JUST))).toBe(r.t);
      }
    },
  );

  test('sphere tier 2 (double-double): kept just above m*, refused just below (tier 2b or exact decides)', () => {
    // Tier 2's bound exceeds one ulp only where its bracket on the root is wide: huge spheres
    // seen from just outside and grazing rays.
    const r = createSphereTrace();
    let tested = 0;
    for (const f of sphereFamilies(200).filter((g) => g.id === 'huge-near' || g.id === 'grazing')) {
      for (let k = 0; k < f.exact.length; k++) {
        const rs = ray(P(f.rays, 6 * k), P(f.rays, 6 * k + 3));
        const sp = sphere(P(f.spheres, 4 * k), f.spheres[4 * k + 3]);
        traceSphere(rs, sp, { method: 'robust', maxUlps: 64, tMin: f.tMin }, r);
        if (!r.hit || r.decidedBy !== 'double-double') continue;
        const ms = threshold(r.t, r.tBound);
        if (!(ms > 1 + 1e-6)) continue;
        const { t, tBound } = r;
        traceSphere(rs, sp, { method: 'robust', maxUlps: ms * (1 + JUST), tMin: f.tMin }, r);
        expect(r.decidedBy).toBe('double-double');
        expect([r.t, r.tBound]).toEqual([t, tBound]);
        traceSphere(rs, sp, { method: 'robust', maxUlps: ms * (1 - JUST), tMin: f.tMin }, r);
        // Refused: the next tier decides — tier 2b (the root nearest the origin, also
        // 'double-double', with its own t and bound, within the tighter maxUlps) or exact.
        expect([r.t, r.tBound], `${f.id} ${k}: m* = ${ms}`).not.toEqual([t, tBound]);
        // (read afresh: the narrowing above predates this trace)
        const by: string | undefined = r.decidedBy;
        if (by !== 'exact') {
          expect(by).toBe('double-double');
          expect(r.tBoundUlps).toBeLessThanOrEqual(ms * (1 - JUST));
        }
        expect(r.hit).toBe(true);
        tested++;
      }
    }
    expect(tested).toBeGreaterThan(5);
  });

  // (the triangle's tier 1 compensates a − e and t·d below maxUlps 32: two regimes again)
  test.each([
    [4, 1, 32, 120],
    [64, 32, Infinity, 3],
  ])(
    'triangle tier 1 (double) at maxUlps %i: kept just above m*, refused just below (tier 2 decides)',
    (m, lo, hi, many) => {
      const hits = sceneTriangleHits(m, 300).filter(
        (h) => h.by === 'double' && threshold(h.t, h.E) > lo * (1 + 1e-6) && threshold(h.t, h.E) < hi * (1 - 1e-6),
      );
      expect(hits.length).toBeGreaterThan(many);
      const r = createTriangleTrace();
      for (const h of hits.slice(0, 60)) {
        const ms = threshold(h.t, h.E);
        traceTriangle(h.rs, h.tr, { method: 'robust', maxUlps: ms * (1 + JUST) }, r);
        expect(r.decidedBy).toBe('double');
        expect([r.t, r.tBound]).toEqual([h.t, h.E]);
        traceTriangle(h.rs, h.tr, { method: 'robust', maxUlps: ms * (1 - JUST) }, r);
        expect(r.decidedBy, `m* = ${ms}`).not.toBe('double');
        expect(r.hit).toBe(true);
      }
    },
  );

  test('maxUlps 1: every scene hit still certified, most by tier 2; maxUlps 64: nearly all by tier 1', () => {
    const one = sceneSphereHits(1, 300);
    for (const h of one) expect(h.E / h.t).toBeLessThanOrEqual(u * 1.0000001);
    expect(one.filter((h) => h.by === 'exact').length).toBeLessThan(3);
    const wide = sceneSphereHits(64, 300);
    expect(wide.filter((h) => h.by === 'double').length).toBeGreaterThan(0.99 * wide.length);
    const wideT = sceneTriangleHits(64, 300);
    expect(wideT.filter((h) => h.by === 'double').length).toBeGreaterThan(0.9 * wideT.length);
  });
});

// The line's certificate (robust.ts, PERP_F and PERP_L): stable's l̂ is within
// ε_l = γ(12)·|f̂| + γ(4)·l̂ of |l|, so |R − l̂| > ε_l decides whether the line
// meets the sphere; the kernel tries F = (|f|² + 1)/2 ≥ |f̂| first, then
// √(|f|²)(1 + γ(3)). Rays parallel to z at x = x0 past the unit sphere at the
// origin: l̂ = |x0| exactly, so R − l̂ = 1 − x0 is set to any multiple of u.
// Outside (x0 > 1) the certificate alone decides (a certain miss in double);
// inside, tier 1 bounds t only when R − l̂ > 64·ε_l (GAP_MARGIN), else tier 2.
describe("tier 1's line certificate at its threshold", () => {
  const unit = sphere(v(0, 0, 0), 1);
  // ε_l as stated, with F = √ff(1 + γ(3)): the smaller of the two, the one that decides.
  const epsL = (x0: number, z0: number) => gamma(12) * Math.hypot(x0, z0) * (1 + gamma(3)) + gamma(4) * Math.abs(x0);
  const trace = (x0: number, z0: number, maxUlps = 4) => {
    const r = traceSphere(ray(v(x0, 0, z0), v(0, 0, -1)), unit, { method: 'robust', maxUlps });
    const x = traceSphere(ray(v(x0, 0, z0), v(0, 0, -1)), unit, { method: 'exact' });
    expect(r.perpDistance).toBe(Math.abs(x0));
    expect(r.hit).toBe(x.hit);
    return r;
  };
  // The sphere far away (z0 = 100): ε_l is mostly γ(12)·|f|, and a 1% margin is 12 ulps of x0.
  test.each([
    ['just inside the bound, outside: tier 1 cannot tell, exact decides (a miss)', 0.99, 'exact'],
    ['just beyond the bound, outside: a certain miss in double', 1.01, 'double'],
  ] as const)('%s', (_, factor, by) => {
    const r = trace(1 + factor * epsL(1, 100), 100);
    expect(r.decidedBy).toBe(by);
    expect(r.hit).toBe(false);
  });
  test('with |f| = l̂ (z0 = 0): ε_l = (γ(12)(1 + γ(3)) + γ(4))·l̂ is 16u and a hair for l̂ just under 1, so l̂ − R = 16u is refused and 17u certified', () => {
    // R = 1 − 20u and x0 = R + k·u, both doubles (spacing u below 1); the origin outside, the line missing.
    const R = 1 - 20 * u;
    const at = (k: number) => {
      const r = traceSphere(ray(v(R + k * u, 0, 0), v(0, 0, -1)), sphere(v(0, 0, 0), R), { method: 'robust' });
      expect(r.hit).toBe(false);
      expect(r.perpDistance - R).toBe(k * u);
      return r.decidedBy;
    };
    expect(at(16)).toBe('exact');
    expect(at(17)).toBe('double');
  });
  test.each([
    ['R − l̂ just under 64·ε_l: tier 1 has no bracket on the gap, tier 2 decides', 0.99, 'double-double'],
    ['R − l̂ just over 64·ε_l: tier 1 bounds t (maxUlps ∞ keeps any bound)', 1.01, 'double'],
  ] as const)('%s', (_, factor, by) => {
    const r = trace(1 - factor * 64 * epsL(1, 100), 100, Infinity);
    expect(r.hit).toBe(true);
    expect(r.decidedBy).toBe(by);
  });
});

// The edge functions' certificate (robustTriangle.ts): |Û − U| ≤ u|Û| + err0 with
// err0 = (1 + γ(17))(u·n_S² + 2n_S·E_S + 2E_S²), E_S = u(1 + γ(8))(n_S + M0 + 2z_S),
// and a sign certain when |Û| > err0(1 + 2u). A ray along −z at (0.25, 0.75 − δ) over
// the triangle (0,0,0), (1,0,0), (0,1,0): the shear is exact (S = 0) and the edge
// function of b–c is exactly δ, the others 0.25·… clear of their bounds.
describe("tier 1's edge-sign certificate at its threshold", () => {
  const T = tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0));
  const lim = (x: number, y: number) => {
    // The sheared coordinates are the translated ones (a − e, b − e, c − e), z = 1 each.
    const pts = [
      [0 - x, 0 - y],
      [1 - x, 0 - y],
      [0 - x, 1 - y],
    ];
    const nS = pts.reduce((s, [p, q]) => s + Math.abs(p) + Math.abs(q), 0);
    const zS = 3;
    const M0 = nS + zS;
    const ES = u * (1 + gamma(8)) * (nS + M0 + 2 * zS);
    return (1 + gamma(17)) * (u * nS * nS + 2 * nS * ES + 2 * ES * ES) * (1 + 2 * u);
  };
  test.each([
    ['just inside the bound (inside the triangle): exact decides, a hit', 0.95, 'exact', true],
    ['just beyond it, inside: certain, decided without exact', 1.05, 'not exact', true],
    ['just inside the bound, outside: exact decides, a miss', -0.95, 'exact', false],
    ['just beyond it, outside: a certain miss in double', -1.05, 'double', false],
  ] as const)('%s', (_, factor, by, hit) => {
    const x = 0.25;
    const L = lim(x, 0.75);
    // δ a multiple of 2⁻⁵²: y = 0.75 − δ, U = 1 − x − y = δ exactly.
    const delta = Math.round((factor * L) / 2 ** -52) * 2 ** -52;
    const y = 0.75 - delta;
    expect(1 - x - y).toBe(delta);
    const r = traceTriangle(ray(v(x, y, 1), v(0, 0, -1)), T, { method: 'robust' });
    if (by === 'not exact') expect(r.decidedBy).not.toBe('exact');
    else expect(r.decidedBy).toBe(by);
    expect(r.hit).toBe(hit);
    expect(traceTriangle(ray(v(x, y, 1), v(0, 0, -1)), T, { method: 'exact' }).hit).toBe(hit);
  });
});

// The kernel's pass-1 filter (robust.ts, PERP_V) drops lines whose computed
// distance clears R by its bound. Far spheres grazed from inside within that
// bound: exact hits them, stable's computed distance says outside, and the
// kernel must keep every hit.
describe("the kernel's clear-miss filter keeps exact's hits where the computed distance lies", () => {
  test('spheres of radius 1 about 10⁶ away, rays passing 10⁻¹³ to 10⁻⁹ inside or outside the rim', () => {
    const n = 800;
    const rays = new Float64Array(6 * n),
      spheres = new Float64Array(4 * n);
    for (let k = 0; k < n; k++) {
      // d = (3, 4, 12) (|d| = 13) and the origin offset from the centre's line by (1 − δ) along
      // (0.8, −0.6, 0) ⊥ d: |l| = 1 − δ up to the origin's rounding (~10⁻¹⁰), R = 1.
      const c = [1e6 + 0.37 * k, 3e5 - 7.1 * k, 2e5 + 11.3 * k];
      const delta = (k % 2 ? 1 : -1) * 10 ** (-13 + (4 * (k >> 1)) / (n >> 1));
      const L = 1e6 * (1 + k / n);
      const e = [0, 1, 2].map((i) => c[i] - (L * [3, 4, 12][i]) / 13 + (1 - delta) * [0.8, -0.6, 0][i]);
      rays.set([...e, 3, 4, 12], 6 * k);
      spheres.set([...c, 1], 4 * k);
    }
    const out = new Float64Array(n);
    intersectSpheres(rays, spheres, out, { method: 'robust' });
    let lying = 0;
    const x = createSphereTrace(),
      st = createSphereTrace();
    for (let k = 0; k < n; k++) {
      const rs = ray(P(rays, 6 * k), P(rays, 6 * k + 3));
      const sp = sphere(P(spheres, 4 * k), 1);
      traceSphere(rs, sp, { method: 'exact' }, x);
      traceSphere(rs, sp, { method: 'stable' }, st);
      if (x.hit && st.perpDistance > 1) lying++;
      expect(out[k] !== Infinity, `case ${k}`).toBe(x.hit);
    }
    // the family reaches the filter's margin: hits whose double distance exceeds R
    expect(lying).toBeGreaterThan(5);
  });
});

// Tier 1's E as robust.ts states it, written out again from its comments: for
// stable's root t̂ on side σ, P̂ = fl(fl(S − R²) + 2ŵ·fl) with ŵ = fl(f̂ +
// fl(t̂d)); errP = (γ(4)S + u·rr + u|Pm| + u|P̂| + P_EPS(|t̂|M + S) + 8u²(1 +
// γ(8))(t̂²A + S) + η)(1 + γ(17)); errDot = (γ(3)(1 + u')M + 2u(1 + u)(1 +
// γ(4))(|t̂|A + M) + η)(1 + γ(17)); E = 2(|P̂| + errP)/((2(σd̂·ŵ − errDot) +
// 2√discQ·(63/64)(1 − γ(6)))(1 − γ(4)))·(1 + γ(17)). P_EPS is (2u + 2uγ(3)(1 +
// u))(1 + γ(4)) with f = e − c compensated (maxUlps < 16) and (4u + 2u²)(1 +
// γ(4)) without. Summed in the kernel's order, E must equal the reported
// tBound bit for bit: a dropped term, a changed count or a changed sign fails.
describe("tier 1's bound, restated", () => {
  const eta = 64 * 2 ** -1074;
  const up = 1 + gamma(17);
  function E1(
    rs: ReturnType<typeof ray>,
    sp: ReturnType<typeof sphere>,
    t: number,
    side: number,
    discQ: number,
    compensated: boolean,
  ) {
    const [ox, oy, oz] = [rs.origin.x, rs.origin.y, rs.origin.z];
    const [dx, dy, dz] = [rs.direction.x, rs.direction.y, rs.direction.z];
    const [cx, cy, cz, r] = [sp.center.x, sp.center.y, sp.center.z, sp.radius];
    const two = (a: number, b: number) => {
      const s = a - b,
        w = s - a;
      return a - (s - w) + (-b - w);
    };
    const fx = ox - cx,
      fy = oy - cy,
      fz = oz - cz;
    // t·dᵢ's rounding, exactly (Dekker's TwoProduct, written here with the halves formed independently).
    const split = (x: number) => {
      const z = 134217729 * x;
      const h = z - (z - x);
      return [h, x - h];
    };
    const [th, tl] = split(t);
    const prodErr = (d: number) => {
      const [dh, dl] = split(d);
      return tl * dl - (t * d - th * dh - tl * dh - th * dl);
    };
    const [flx, fly, flz] = compensated
      ? [two(ox, cx) + prodErr(dx), two(oy, cy) + prodErr(dy), two(oz, cz) + prodErr(dz)]
      : [0, 0, 0];
    const wx = fx + t * dx,
      wy = fy + t * dy,
      wz = fz + t * dz;
    const S = wx * wx + wy * wy + wz * wz,
      rr = r * r,
      Pm = S - rr;
    const Ph = compensated ? Pm + 2 * (wx * flx + wy * fly + wz * flz) : Pm;
    const m = [dx * wx, dy * wy, dz * wz];
    const sd = side * (m[0] + m[1] + m[2]);
    const M = Math.abs(m[0]) + Math.abs(m[1]) + Math.abs(m[2]);
    const A = dx * dx + dy * dy + dz * dz;
    const at = Math.abs(t);
    // Compensated: 2ŵ·ε (2u(1 + γ(4))·S) and the correction's evaluation (2γ(4)·u(1 + γ(8))·(S + 2|t|M));
    // not: both roundings of ŵ and f's, (4u + 2u²)(1 + γ(4))·(|t|M + S).
    // (and TwoProduct's underflow: 2⁻⁷²·S and one more 64·2⁻¹⁰⁷⁴)
    const cS = 2 * u * (1 + gamma(4)) + 2 * gamma(4) * u * (1 + gamma(8)) + 2 ** -72,
      cM = 4 * gamma(4) * u * (1 + gamma(8)),
      raw = (4 * u + 2 * u * u) * (1 + gamma(4));
    // In the kernel's order, the constants of S folded as robust.ts folds them (tier1Eps):
    // epsS = γ(4) + δ²'s 8u²(1 + γ(8)) + (cS or raw), epsM = cM or raw.
    const second = 8 * u * u * (1 + gamma(8));
    const epsS = gamma(4) + second + (compensated ? cS : raw),
      epsM = compensated ? cM : raw;
    const errP =
      (u * (rr + Math.abs(Pm) + Math.abs(Ph)) + epsS * S + epsM * (at * M) + second * (at * at * A) + 2 * eta) * up;
    const errDot = (gamma(3) * (1 + gamma(1)) * M + 2 * u * (1 + u) * (1 + gamma(4)) * (at * A + M) + eta) * up;
    const gapLo = (1 - 1 / 64) * (1 - gamma(6));
    const agLo = 2 * Math.sqrt(discQ) * gapLo;
    return ((2 * (Math.abs(Ph) + errP)) / ((2 * (sd - errDot) + agLo) * (1 - gamma(4)))) * up;
  }
  // The benchmark's coordinates are fixed point (a + (b − a)·k/2³², |x| ≤ 20), so f = e − c is
  // exact on every ray and f's rounding, half of what compensation adds back, is 0 there. Shifted
  // by (1/3, −1/7, 1/11), origins and centres are full doubles and f rounds (on 1,131 of the
  // 1,800 components of the 600 rays, measured).
  const shifted = (sc: ReturnType<typeof makeScene>) => {
    const rays = sc.sphereRays.slice(),
      spheres = sc.spheres.slice();
    const o = SHIFT;
    for (let k = 0; k < sc.n; k++)
      for (let c = 0; c < 3; c++) {
        rays[6 * k + c] += o[c];
        spheres[4 * k + c] += o[c];
      }
    return { ...sc, sphereRays: rays, spheres };
  };
  // (in this order: a call that does not compensate, at 16 and 64, after one that does)
  test.each([
    [1, 50, false],
    [4, 150, false],
    [16, 150, false],
    [64, 150, false],
    [1, 50, true],
    [4, 150, true],
    [16, 150, true],
    [64, 150, true],
  ])('maxUlps %i: the reported tBound of every hit tier 1 decides, bit for bit (shifted: %s)', (m, atLeast, shift) => {
    const sc = shift ? shifted(makeScene(600)) : makeScene(600);
    const r = createSphereTrace();
    let n = 0,
      rounds = 0;
    for (let k = 0; k < sc.n; k++) {
      const rs = ray(P(sc.sphereRays, 6 * k), P(sc.sphereRays, 6 * k + 3));
      const sp = sphere(P(sc.spheres, 4 * k), sc.spheres[4 * k + 3]);
      traceSphere(rs, sp, { method: 'robust', maxUlps: m }, r);
      if (!r.hit || r.decidedBy !== 'double') continue;
      const E = E1(rs, sp, r.t, r.root === 0 ? -1 : 1, r.discriminant / 4, m < 16);
      expect(r.tBound, `case ${k}`).toBe(E);
      n++;
      const fx = rs.origin.x - sp.center.x;
      if (fx + sp.center.x !== rs.origin.x || rs.origin.x - fx !== sp.center.x) rounds++;
    }
    expect(n).toBeGreaterThan(atLeast);
    if (shift) expect(rounds).toBeGreaterThan(0.5 * n);
    else expect(rounds).toBe(0);
  });
  test("a non-compensating call (maxUlps 64) after a compensating hit (4) reads none of the compensation's low parts", () => {
    // Tier 1 compensates below 16 ulps (f's and t·d's roundings, in module scratch); at 64 it must
    // take them as 0, whatever the call before left there. The shifted scene, so that f rounds.
    const sc = shifted(makeScene(200));
    const r = createSphereTrace();
    const at = (k: number) =>
      [
        ray(P(sc.sphereRays, 6 * k), P(sc.sphereRays, 6 * k + 3)),
        sphere(P(sc.spheres, 4 * k), sc.spheres[4 * k + 3]),
      ] as const;
    let n = 0;
    for (let k = 0; k + 1 < sc.n; k++) {
      const [rs, sp] = at(k);
      traceSphere(rs, sp, { method: 'robust', maxUlps: 64 }, r);
      if (!r.hit || r.decidedBy !== 'double') continue;
      const E = E1(rs, sp, r.t, r.root === 0 ? -1 : 1, r.discriminant / 4, false);
      expect(r.tBound, `case ${k}`).toBe(E);
      // the next ray, compensated (a hit leaves its low parts behind), then this one again at 64
      const [rs2, sp2] = at(k + 1);
      traceSphere(rs2, sp2, { method: 'robust', maxUlps: 4 }, r);
      if (!r.hit) continue;
      traceSphere(rs, sp, { method: 'robust', maxUlps: 64 }, r);
      expect(r.tBound, `case ${k} after ${k + 1}`).toBe(E);
      n++;
    }
    expect(n).toBeGreaterThan(30);
  });
});
