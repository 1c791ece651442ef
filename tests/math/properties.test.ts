// Property tests (fast-check, seeded, bounded): geometric invariants, and every
// method against `exact` within the bound its comment states.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  sphereStable,
  sphereTextbook,
  traceSphere,
  traceTriangle,
  triangleCramer,
  triangleMollerTrumbore,
  triangleWatertight,
  type SphereMethod,
  type TriangleMethod,
} from '../../src/math';
import {
  gridVec,
  sphereCase,
  toRay,
  toSphere,
  toTriangle,
  triangleCase,
  type SphereCase,
  type TriangleCase,
  type V3,
} from './generators';
import { show, ulps } from './helpers';
import { CONDITIONED } from '../../src/math/bounds';
import { scaled } from '../profile';

// Cases per property (a quarter of them in the mutation profile, tests/profile.ts).
const RUNS = scaled(400, 100);
const RUNS_BOUND = scaled(1000, 250);
const FAN_RUNS = scaled(2000, 500);
const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u); // pbrt's γ(n)
const gamma16 = gamma(16);
const cross3 = (x: number[], y: number[]) => [
  x[1] * y[2] - x[2] * y[1],
  x[2] * y[0] - x[0] * y[2],
  x[0] * y[1] - x[1] * y[0],
];
const dot3 = (x: number[], y: number[]) => x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
const sphereMethods: SphereMethod[] = ['textbook', 'stable', 'exact'];
const triangleMethods: TriangleMethod[] = ['cramer', 'moller-trumbore', 'watertight', 'robust', 'exact'];

const traceS = (k: SphereCase, method: SphereMethod, tMin?: number) =>
  traceSphere(toRay(k.e, k.d), toSphere(k.c, k.R), { method, tMin });
const traceT = (k: TriangleCase, method: TriangleMethod) =>
  traceTriangle(toRay(k.e, k.d), toTriangle(k.a, k.b, k.c), { method });

/** The well-conditioned cases: not within 1% of grazing, origin not within 1% of R of the surface. */
function wellConditioned(k: SphereCase): boolean {
  const ex = traceS(k, 'exact');
  const f = Math.hypot(k.e[0] - k.c[0], k.e[1] - k.c[1], k.e[2] - k.c[2]);
  return Math.abs(ex.perpDistance - k.R) >= 0.01 * k.R && Math.abs(f - k.R) >= 0.01 * k.R;
}

describe('sphere properties', () => {
  test.each(sphereMethods)('%s: a hit lies on the sphere and n is the unit outward normal', (method) => {
    fc.assert(
      fc.property(sphereCase, (k) => {
        const tr = traceS(k, method);
        if (!tr.hit) return;
        const p = tr.point;
        const r = Math.hypot(p.x - k.c[0], p.y - k.c[1], p.z - k.c[2]);
        // p = e + t·d carries t's error times |d| plus 3 roundings; |e|, |c| ≤ 30.
        const scale = 64 + Math.abs(tr.t) * Math.hypot(...k.d);
        const tol = method === 'textbook' ? 2 ** -30 * scale : 2 ** -44 * scale;
        expect(Math.abs(r - k.R), show(k)).toBeLessThanOrEqual(tol);
        expect(Math.abs(Math.hypot(tr.normal.x, tr.normal.y, tr.normal.z) - 1), show(k)).toBeLessThanOrEqual(
          tol / k.R + 8 * u,
        );
        // outward: n points from the centre to p
        expect(
          (p.x - k.c[0]) * tr.normal.x + (p.y - k.c[1]) * tr.normal.y + (p.z - k.c[2]) * tr.normal.z,
        ).toBeGreaterThan(0);
      }),
      { seed: 11, numRuns: RUNS },
    );
  });

  test.each(sphereMethods)('%s: translating the scene by grid vectors leaves t unchanged, bit for bit', (method) => {
    // On a 2⁻¹⁶ grid within ±2⁸ every e + T, c + T and their difference is exact,
    // so every method sees the same e − c and must return the same t.
    fc.assert(
      fc.property(gridVec, gridVec, gridVec, gridVec, fc.integer({ min: 1, max: 64 }), (e, d, c, T, r) => {
        const R = r / 8;
        const k: SphereCase = { e, d, c, R };
        const moved: SphereCase = { e: e.map((x, i) => x + T[i]) as V3, d, c: c.map((x, i) => x + T[i]) as V3, R };
        const a = traceS(k, method),
          b = traceS(moved, method);
        expect(b.hit, show({ k, T })).toBe(a.hit);
        expect(b.t, show({ k, T })).toBe(a.t);
      }),
      { seed: 12, numRuns: RUNS },
    );
  });

  test.each(sphereMethods)('%s: scaling d by 2^k divides t by 2^k exactly', (method) => {
    fc.assert(
      fc.property(sphereCase, fc.integer({ min: -8, max: 8 }), (k, p) => {
        const s = 2 ** p;
        const a = traceS(k, method);
        const b = traceS({ ...k, d: k.d.map((x) => x * s) as V3 }, method);
        expect(b.hit, show({ k, s })).toBe(a.hit);
        if (a.hit) expect(b.t, show({ k, s })).toBe(a.t / s);
      }),
      { seed: 13, numRuns: RUNS },
    );
  });

  test('stable: scaling d by any k in [0.1, 10] divides t by k within the method bound', () => {
    fc.assert(
      fc.property(sphereCase.filter(wellConditioned), fc.double({ min: 0.1, max: 10, noNaN: true }), (k, s) => {
        const a = traceS(k, 'stable');
        const b = traceS({ ...k, d: k.d.map((x) => x * s) as V3 }, 'stable');
        expect(b.hit, show({ k, s })).toBe(a.hit);
        if (a.hit) expect(Math.abs(b.t * s - a.t), show({ k, s })).toBeLessThanOrEqual(64 * u * Math.abs(a.t) + 1e-300);
      }),
      { seed: 14, numRuns: RUNS },
    );
  });

  test(`stable: verdict matches exact and t within ${CONDITIONED.stableTUlps} ulps (its stated bound)`, () => {
    let hits = 0;
    fc.assert(
      fc.property(sphereCase.filter(wellConditioned), fc.constantFrom(0, 2 ** -20), (k, tMin) => {
        const ex = traceS(k, 'exact', tMin),
          st = traceS(k, 'stable', tMin);
        expect(st.hit, show(k)).toBe(ex.hit);
        if (ex.hit) {
          hits++;
          expect(ulps(st.t, ex.t), show(k)).toBeLessThanOrEqual(CONDITIONED.stableTUlps);
          expect(ulps(st.t0, ex.t0), show(k)).toBeLessThanOrEqual(CONDITIONED.stableTUlps);
          expect(ulps(st.t1, ex.t1), show(k)).toBeLessThanOrEqual(CONDITIONED.stableTUlps);
        }
      }),
      { seed: 15, numRuns: RUNS_BOUND },
    );
    expect(hits).toBeGreaterThan(RUNS_BOUND / 10);
  });

  test(`textbook: verdict matches exact wherever its discriminant bound certifies it; t within ${CONDITIONED.textbookTUlps} ulps`, () => {
    let certified = 0;
    fc.assert(
      fc.property(sphereCase, (k) => {
        const ex = traceS(k, 'exact'),
          tb = traceS(k, 'textbook');
        const f2 = (k.e[0] - k.c[0]) ** 2 + (k.e[1] - k.c[1]) ** 2 + (k.e[2] - k.c[2]) ** 2;
        const bound = gamma(16) * (tb.B * tb.B + 4 * tb.A * (f2 + k.R * k.R));
        // the discriminant's sign is certain, so the line's verdict is; the t
        // range is safe when the roots are away from tMin = 0
        const rootsAwayFromZero = ex.discriminant < 0 || (Math.abs(ex.t0) > 1e-6 && Math.abs(ex.t1) > 1e-6);
        if (Math.abs(tb.discriminant) > bound && rootsAwayFromZero) {
          certified++;
          expect(tb.hit, show(k)).toBe(ex.hit);
          expect(Math.sign(tb.discriminant), show(k)).toBe(Math.sign(ex.discriminant));
        }
        if (wellConditioned(k) && ex.hit)
          expect(ulps(tb.t, ex.t), show(k)).toBeLessThanOrEqual(CONDITIONED.textbookTUlps);
      }),
      { seed: 16, numRuns: RUNS_BOUND },
    );
    expect(certified).toBeGreaterThan(0.9 * RUNS_BOUND);
  });

  test.each([
    ['textbook', sphereTextbook],
    ['stable', sphereStable],
  ] as const)('%s: passing steps changes nothing', (_name, fn) => {
    fc.assert(
      fc.property(sphereCase, ({ e, d, c, R }) => {
        const steps = { A: 0, B: 0, C: 0, discriminant: 0, t0: 0, t1: 0, perpDistance: 0 };
        const x = new Float64Array([...e, ...d]),
          p = new Float64Array([...c, R]);
        const o1 = new Float64Array(1),
          o2 = new Float64Array(1);
        fn(x, p, o1, 1, 0, Number.MAX_VALUE);
        fn(x, p, o2, 1, 0, Number.MAX_VALUE, steps);
        const a = o1[0],
          b = o2[0];
        expect(b).toBe(a);
      }),
      { seed: 17, numRuns: RUNS },
    );
  });
});

// cramer, moller-trumbore and watertight on the well-conditioned cases (src/math/bounds.ts)
const BETA_BOUND = Math.max(...Object.values(CONDITIONED.triangle).map((b) => b.bary)) * u;

describe('triangle properties', () => {
  test.each(triangleMethods)(
    '%s: a hit point p = e + t·d lies on the triangle’s plane, inside it (by its own barycentrics)',
    (method) => {
      // Inside-ness checked from p alone, not from the β, γ the method decided
      // with: p − a = β'e1 + γ'e2 + (off-plane part), so β' = n·((p − a) × e2)/|n|²
      // and γ' = n·(e1 × (p − a))/|n|² with n = e1 × e2.
      let hits = 0;
      fc.assert(
        fc.property(triangleCase, (k) => {
          const tr = traceT(k, method);
          if (!tr.hit) return;
          hits++;
          const p = [0, 1, 2].map((i) => k.e[i] + tr.t * k.d[i]);
          const e1 = [0, 1, 2].map((i) => k.b[i] - k.a[i]),
            e2 = [0, 1, 2].map((i) => k.c[i] - k.a[i]),
            w = [0, 1, 2].map((i) => p[i] - k.a[i]);
          const n = cross3(e1, e2),
            nn = dot3(n, n),
            nl = Math.sqrt(nn);
          const beta = dot3(cross3(w, e2), n) / nn,
            gamma = dot3(cross3(e1, w), n) / nn;
          // p's error: t within the method's tPlane bound (64 ulps at most on
          // these cases, robust and exact 4) times |d|, plus e + t·d's two
          // roundings per coordinate: δp ≤ (64·2⁻⁵²|t||d| + 2u(|e| + |t||d|)).
          const td = Math.abs(tr.t) * Math.hypot(...k.d);
          const dp = 64 * 2 * u * td + 2 * u * (Math.hypot(...k.e) + td);
          // δβ ≤ δp·|e2|/|n| (and |e1| for γ), plus the rounding of this very
          // evaluation: a few u of |w||e2|/|n|, counted as γ(16).
          const tolB = ((dp + gamma16 * Math.hypot(...w)) * Math.hypot(...e2)) / nl,
            tolG = ((dp + gamma16 * Math.hypot(...w)) * Math.hypot(...e1)) / nl;
          const msg = show({ k, t: tr.t });
          expect(Math.abs(dot3(w, n) / nl), `${msg} off the plane`).toBeLessThanOrEqual(
            dp + gamma16 * Math.hypot(...w),
          );
          expect(beta, msg).toBeGreaterThanOrEqual(-tolB);
          expect(gamma, msg).toBeGreaterThanOrEqual(-tolG);
          expect(beta + gamma, msg).toBeLessThanOrEqual(1 + tolB + tolG);
        }),
        { seed: 21, numRuns: RUNS },
      );
      // the generator aims at (β, γ) in [−0.3, 1.3]²: the triangle is 0.5 of that 2.56, about a fifth hit
      expect(hits).toBeGreaterThan(RUNS / 10);
    },
  );

  test.each(triangleMethods)('%s: translating by grid vectors leaves t, β, γ unchanged, bit for bit', (method) => {
    fc.assert(
      fc.property(gridVec, gridVec, gridVec, gridVec, gridVec, gridVec, (e, d, a, b, c, T) => {
        const mv = (p: V3) => p.map((x, i) => x + T[i]) as V3;
        const k = { e, d, a, b, c },
          m = { e: mv(e), d, a: mv(a), b: mv(b), c: mv(c) };
        const x = traceT(k, method),
          y = traceT(m, method);
        const msg = show({ k, T });
        expect(y.hit, msg).toBe(x.hit);
        expect(y.t, msg).toBe(x.t);
        expect(y.beta, msg).toBe(x.beta);
        expect(y.gamma, msg).toBe(x.gamma);
      }),
      { seed: 22, numRuns: RUNS },
    );
  });

  test.each(triangleMethods)('%s: scaling d by 2^k divides t by 2^k, β and γ unchanged', (method) => {
    fc.assert(
      fc.property(triangleCase, fc.integer({ min: -8, max: 8 }), (k, p) => {
        const s = 2 ** p;
        const a = traceT(k, method),
          b = traceT({ ...k, d: k.d.map((x) => x * s) as V3 }, method);
        const msg = show({ k, s });
        expect(b.hit, msg).toBe(a.hit);
        expect(b.tPlane, msg).toBe(a.tPlane / s);
        expect(b.beta, msg).toBe(a.beta);
        expect(b.gamma, msg).toBe(a.gamma);
      }),
      { seed: 23, numRuns: RUNS },
    );
  });

  test.each(triangleMethods)(
    '%s: permuting the vertices permutes (α, β, γ) and flips the face on odd permutations',
    (method) => {
      fc.assert(
        fc.property(triangleCase, (k) => {
          const x = traceT(k, method);
          const cyc = traceT({ ...k, a: k.b, b: k.c, c: k.a }, method); // (a,b,c) → (b,c,a): (α,β,γ) → (β,γ,α)
          const odd = traceT({ ...k, b: k.c, c: k.b }, method); // swap b, c: (α,β,γ) → (α,γ,β)
          const tol = method === 'exact' ? 0 : 2 * BETA_BOUND;
          const msg = show(k);
          expect(Math.abs(cyc.alpha - x.beta), msg).toBeLessThanOrEqual(tol);
          expect(Math.abs(cyc.beta - x.gamma), msg).toBeLessThanOrEqual(tol);
          expect(Math.abs(cyc.gamma - x.alpha), msg).toBeLessThanOrEqual(tol);
          expect(Math.abs(odd.beta - x.gamma), msg).toBeLessThanOrEqual(tol);
          expect(Math.abs(odd.gamma - x.beta), msg).toBeLessThanOrEqual(tol);
          expect(cyc.frontFace, msg).toBe(x.frontFace);
          expect(odd.frontFace, msg).toBe(!x.frontFace);
          if (method === 'exact') {
            expect(cyc.hit).toBe(x.hit);
            expect(odd.hit).toBe(x.hit);
            expect(cyc.t).toBe(x.t);
          }
        }),
        { seed: 24, numRuns: RUNS },
      );
    },
  );

  test.each(['cramer', 'moller-trumbore', 'watertight'] as const)(
    '%s: β, γ and tPlane within the stated bound of exact; the verdict exact’s outside the β, γ margin',
    (method) => {
      const BETA = CONDITIONED.triangle[method].bary * u,
        T_ULPS = CONDITIONED.triangle[method].tUlps;
      let decided = 0;
      fc.assert(
        fc.property(triangleCase, (k) => {
          const ex = traceT(k, 'exact'),
            tr = traceT(k, method);
          const msg = show(k);
          expect(Math.abs(tr.beta - ex.beta), msg).toBeLessThanOrEqual(BETA);
          expect(Math.abs(tr.gamma - ex.gamma), msg).toBeLessThanOrEqual(BETA);
          expect(ulps(tr.tPlane, ex.tPlane), msg).toBeLessThanOrEqual(T_ULPS);
          // α = 1 − β − γ carries both errors and one rounding
          if (Math.min(Math.abs(ex.alpha), Math.abs(ex.beta), Math.abs(ex.gamma)) > 2 * BETA + u) {
            decided++;
            expect(tr.hit, msg).toBe(ex.hit);
          }
        }),
        { seed: 25, numRuns: RUNS_BOUND },
      );
      expect(decided).toBeGreaterThan(0.9 * RUNS_BOUND);
    },
  );

  test.each([
    ['cramer', triangleCramer],
    ['moller-trumbore', triangleMollerTrumbore],
    ['watertight', triangleWatertight],
  ] as const)('%s: passing steps changes nothing', (_name, fn) => {
    fc.assert(
      fc.property(triangleCase, fc.boolean(), ({ e, d, a, b, c }, cull) => {
        const steps = traceT({ e, d, a, b, c }, 'cramer'); // any TriangleSteps-shaped object
        const r = new Float64Array([...e, ...d]),
          p = new Float64Array([...a, ...b, ...c]);
        const o1 = new Float64Array(1),
          o2 = new Float64Array(1);
        fn(r, p, o1, 1, 0, Number.MAX_VALUE, cull);
        fn(r, p, o2, 1, 0, Number.MAX_VALUE, cull, steps);
        const x = o1[0],
          y = o2[0];
        expect(y).toBe(x);
      }),
      { seed: 26, numRuns: RUNS },
    );
  });

  test('watertight: no cracks along shared edges (a fan of 8 triangles around a vertex)', () => {
    // Rays aimed at the spokes the triangles share. A crack is a ray that
    // exact arithmetic says hits some triangle and the method says misses
    // every one; watertight evaluates a shared edge's function from the same
    // two sheared vertices, so it has none.
    const n = 8;
    const ring: V3[] = Array.from({ length: n }, (_, i) => [
      Math.cos((2 * Math.PI * i) / n),
      Math.sin((2 * Math.PI * i) / n),
      0.3 * Math.sin(3 * i),
    ]);
    const hub: V3 = [0.1, -0.05, 0.7];
    let onFan = 0;
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: n - 1 }),
        fc.double({ min: 0, max: 0.95, noNaN: true }),
        vecArb,
        (i, s, o) => {
          const q = ring[i];
          const p: V3 = [hub[0] + s * (q[0] - hub[0]), hub[1] + s * (q[1] - hub[1]), hub[2] + s * (q[2] - hub[2])];
          const e: V3 = [o[0], o[1], 5 + o[2]];
          const d: V3 = [p[0] - e[0], p[1] - e[1], p[2] - e[2]];
          let exact = false,
            method = false;
          for (let j = 0; j < n; j++) {
            const k = { e, d, a: hub, b: ring[j], c: ring[(j + 1) % n] };
            exact ||= traceT(k, 'exact').hit;
            method ||= traceT(k, 'watertight').hit;
          }
          if (exact) onFan++;
          if (exact) expect(method, show({ e, d })).toBe(true);
        },
      ),
      { seed: 27, numRuns: FAN_RUNS },
    );
    expect(onFan).toBeGreaterThan(0.95 * FAN_RUNS);
  });
});

const vecArb = fc.tuple(
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: 0, max: 3, noNaN: true }),
);
