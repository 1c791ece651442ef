// robust sphere's batch path (robust.ts, sphereRobust) against its trace.
// The batch runs three passes: pass 1, a branch-free clear-miss filter; pass
// 2, tier 1 on the front root without a branch, for maxUlps ≥ FAST_FROM (2);
// pass 3, sphereOne (the trace's path) for the rest. Here:
// - the batch gives the trace's t bit for bit, at maxUlps 1, 2, 4, 16 and 64,
//   on every hard-case family, and on inputs each just outside one of the
//   tame limits (10⁻¹⁰⁰ < A, R² < 10¹⁰⁰, |f|² < 10¹⁰⁰), where exact decides
//   and pass 2 must not certify stable's root; and across [tMin, tMax]
//   windows that cut the front root off;
// - pass 1 keeps exactly the rays its stated filter keeps (restated here),
//   and pass 2 certifies exactly the hits the trace says tier 1 decided on
//   the front root (the benchmark's scene): a pass that certifies fewer
//   gives the same t but sends the rays to the slow path, which only these
//   counts can see (sphereRobustCounts).
import { describe, expect, test } from 'vitest';
import { sphereFamilies } from '../../src/bench/hardcases';
import { makeScene, prng } from '../../src/bench/scene';
import { createSphereTrace, intersectSpheres, traceSphere } from '../../src/math';
import { sphereRobustCounts } from '../../src/math/robust';
import { ray, sphere, v } from './helpers';

const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);
const ULPS = [1, 2, 4, 16, 64];
const P = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);

/** Batch against trace, ray by ray and bit for bit (Infinity for a miss); returns the trace's hit count. */
function agree(rays: Float64Array, spheres: Float64Array, m: number, tMin: number, tMax: number, msg: string) {
  const n = spheres.length / 4;
  const out = new Float64Array(n);
  const opts = { method: 'robust' as const, maxUlps: m, tMin, tMax };
  const hits = intersectSpheres(rays, spheres, out, opts);
  const tr = createSphereTrace();
  let count = 0;
  for (let k = 0; k < n; k++) {
    traceSphere(ray(P(rays, 6 * k), P(rays, 6 * k + 3)), sphere(P(spheres, 4 * k), spheres[4 * k + 3]), opts, tr);
    if (tr.hit) count++;
    expect(out[k], `${msg}, ray ${k}`).toBe(tr.hit ? tr.t : Infinity);
  }
  expect(hits, msg).toBe(count);
  return count;
}

const unit = (x: number[]) => {
  const l = Math.hypot(x[0], x[1], x[2]);
  return x.map((c) => c / l);
};

/**
 * n rays aimed inside spheres, then with direction, position and radius
 * scales (sd, sp, sr): a sphere of radius R·sr at distance D·sp from the
 * origin (D in [3, 8], R in [0.5, 1]), the ray's direction times sd.
 */
function aimed(n: number, seed: number, sd: number, sp: number, sr: number) {
  const rnd = prng(seed);
  const rays = new Float64Array(6 * n),
    spheres = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    const dir = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
    const D = 3 + 5 * rnd(),
      R = 0.5 + 0.5 * rnd();
    const c = dir.map((x) => x * D);
    // a point within 0.9R of the centre, off the line: the ray's aim
    const off = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]).map((x) => x * 0.9 * R * rnd());
    const d = unit([c[0] + off[0], c[1] + off[1], c[2] + off[2]]);
    rays.set([0, 0, 0, d[0] * sd, d[1] * sd, d[2] * sd], 6 * k);
    spheres.set([c[0] * sp, c[1] * sp, c[2] * sp, R * sr], 4 * k);
  }
  return { rays, spheres };
}

/** n rays from inside a sphere of radius R about the origin (within 0.05R of the centre). */
function inside(n: number, seed: number, R: number) {
  const rnd = prng(seed);
  const rays = new Float64Array(6 * n),
    spheres = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    const e = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]).map((x) => x * 0.05 * R * rnd());
    const d = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
    rays.set([...e, ...d], 6 * k);
    spheres.set([0, 0, 0, R], 4 * k);
  }
  return { rays, spheres };
}

describe('robust sphere: the batch gives the trace’s t, bit for bit', () => {
  test.each(sphereFamilies(150, 1500).map((f) => [f.id, f] as const))(
    'family %s, maxUlps 1, 2, 4, 16, 64',
    (id, f) => {
      // (the 'behind' family has no hit: every sphere is behind the ray)
      for (const m of ULPS) agree(f.rays, f.spheres, m, f.tMin, Number.MAX_VALUE, `${id} maxUlps ${m}`);
    },
    120_000,
  );

  // Each just outside one tame limit, the others inside: exact decides (sphereOne), and pass 2's
  // tier 1 — whose bound would pass for most of them — must leave them alone. Stable's root
  // differs from exact's in the last bits on a good share of them, so a pass that certified
  // them would show.
  test.each([
    ['A below 10⁻¹⁰⁰ (|d| = 10⁻⁵¹)', aimed(300, 11, 1e-51, 1, 1)],
    ['A above 10¹⁰⁰ (|d| = 10⁵¹)', aimed(300, 12, 1e51, 1, 1)],
    // (R < 1 before scaling: R² stays below 10¹⁰⁰, |f|² ≥ 9·10¹⁰⁰)
    ['|f|² above 10¹⁰⁰, R² tame (the scene scaled by 10⁵⁰)', aimed(300, 13, 1, 1e50, 1e50)],
    // (no lower limit on |f|²: 9·10⁻¹⁰⁰ and more is tame)
    ['R² below 10⁻¹⁰⁰, |f|² tame (the scene scaled by 10⁻⁵⁰)', aimed(300, 14, 1, 1e-50, 1e-50)],
  ] as const)('%s: the trace’s t at every maxUlps', (name, { rays, spheres }) => {
    let hits = 0;
    for (const m of ULPS) hits += agree(rays, spheres, m, 0, Infinity, `${name} maxUlps ${m}`);
    expect(hits).toBe(ULPS.length * 300);
  });

  test.each([
    ['A below 10⁻¹⁰⁰', () => aimed(100, 21, 1e-51, 1, 1), 0],
    ['A above 10¹⁰⁰', () => aimed(100, 22, 1e51, 1, 1), 0],
    ['|f|² above 10¹⁰⁰', () => aimed(100, 23, 1, 1e50, 1e50), 0],
    ['R² below 10⁻¹⁰⁰', () => aimed(100, 24, 1, 1e-50, 1e-50), 0],
    ['R² above 10¹⁰⁰ (origin inside)', () => inside(100, 25, 1e51), -1e300],
  ] as const)('%s: outside the tame range exact decides every hit (the rule in robust.ts)', (_, make, tMin) => {
    const { rays, spheres } = make();
    const tr = createSphereTrace();
    for (const m of ULPS)
      for (let k = 0; k < 100; k++) {
        traceSphere(
          ray(P(rays, 6 * k), P(rays, 6 * k + 3)),
          sphere(P(spheres, 4 * k), spheres[4 * k + 3]),
          { method: 'robust', maxUlps: m, tMin },
          tr,
        );
        expect(tr.hit, `maxUlps ${m}, ray ${k}`).toBe(true);
        expect(tr.decidedBy, `maxUlps ${m}, ray ${k}`).toBe('exact');
      }
  });

  test('R² above 10¹⁰⁰ with the origin inside (|f|² tame) and tMin = −10³⁰⁰: the back root is the hit, as the trace says', () => {
    const { rays, spheres } = inside(200, 15, 1e51);
    let hits = 0;
    for (const m of ULPS) hits += agree(rays, spheres, m, -1e300, Infinity, `maxUlps ${m}`);
    expect(hits).toBe(ULPS.length * 200);
  });

  test('R² just above 10¹⁰⁰, the origin inside near the surface (|f|² just below, C = |f|² − R² cancels 10–50×), tMin −10³⁰⁰: as the trace says', () => {
    // Stable's root is then some ulps off (tier 1 certifies it at 16 or 64 ulps where the inputs are
    // tame); here exact decides, and gives another t.
    const rnd = prng(18);
    const n = 300,
      R = 1.01e50;
    const rays = new Float64Array(6 * n),
      spheres = new Float64Array(4 * n);
    for (let k = 0; k < n; k++) {
      const e = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]).map((x) => x * R * (0.95 + 0.04 * rnd()));
      const d = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
      rays.set([...e, ...d], 6 * k);
      spheres.set([0, 0, 0, R], 4 * k);
      expect(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).toBeLessThan(1e100);
    }
    expect(R * R).toBeGreaterThan(1e100);
    for (const m of ULPS) agree(rays, spheres, m, -1e300, Infinity, `maxUlps ${m}`);
  });

  test('near tangency (the line 1 to 64 times tier 1’s cheap ε_l inside the rim): as the trace says (exact decides them all, measured)', () => {
    const rnd = prng(19);
    const n = 400;
    const rays = new Float64Array(6 * n),
      spheres = new Float64Array(4 * n);
    for (let k = 0; k < n; k++) {
      const R = 0.5 + rnd(),
        D = 3 + 3 * rnd();
      const dir = unit([rnd() - 0.5, rnd() - 0.5, rnd() - 0.5]);
      const c = dir.map((x) => x * D);
      // ε_l ≈ γ(12)(|f|² + 1)/2 ≈ 7·10⁻¹⁶(D² + R² + 1): the line passes 1 to 64 ε_l inside
      const el = 7e-16 * (D * D + R * R + 1);
      const b = R - el * 2 ** (6 * rnd());
      const [p, q] = [
        unit([dir[1], -dir[0], 0]),
        unit([dir[0] * dir[2], dir[1] * dir[2], -(dir[0] ** 2 + dir[1] ** 2)]),
      ];
      // origin b·w (w ⊥ dir), direction dir: the line passes b from the centre D·dir
      const a = 2 * Math.PI * rnd();
      const w = p.map((x, i) => Math.cos(a) * x + Math.sin(a) * q[i]);
      rays.set([...w.map((x) => b * x), ...dir], 6 * k);
      spheres.set([...c, R], 4 * k);
    }
    let hits = 0;
    for (const m of ULPS) hits += agree(rays, spheres, m, 0, Infinity, `maxUlps ${m}`);
    expect(hits).toBeGreaterThan(ULPS.length * n * 0.5);
  });

  test.each([
    ['tMin 0: from inside, the front root is behind', 0, Infinity],
    ['tMin −10³⁰⁰: the front root counts', -1e300, Infinity],
    ['tMax 0.2: the far root is past the window', -1e300, 0.2],
  ] as const)('origins inside unit spheres, %s', (name, tMin, tMax) => {
    const { rays, spheres } = inside(300, 16, 1);
    for (const m of ULPS) agree(rays, spheres, m, tMin, tMax, `${name} maxUlps ${m}`);
  });

  test.each([
    ['tMin past the front root for some (tMin 5)', 5, Infinity],
    ['tMax before the front root for some (tMax 5)', 0, 5],
    ['tMin just below the front root of the first ray', 'front-', Infinity],
  ] as const)('the scene’s rays, %s', (_, lo, tMax) => {
    const { rays, spheres } = aimed(300, 17, 1, 1, 1);
    let tMin = lo as number;
    if (lo === 'front-') {
      const out = new Float64Array(1);
      intersectSpheres(rays.subarray(0, 6), spheres.subarray(0, 4), out, { method: 'robust', maxUlps: 1 });
      tMin = out[0] * (1 - 1e-15);
    }
    for (const m of ULPS) agree(rays, spheres, m, tMin, tMax, `maxUlps ${m}`);
  });

  test('a non-compensating call (maxUlps 64) right after a compensating one (4) and the reverse: each as traced', () => {
    // Tier 1 compensates below 16 ulps (its low parts in module scratch); a call that does not must not
    // read what the one before left there.
    const sc = makeScene(600);
    for (const m of [4, 64, 1, 64, 16, 2]) agree(sc.sphereRays, sc.spheres, m, 0, Infinity, `maxUlps ${m}`);
  });
});

describe('robust sphere: what each batch pass does (sphereRobustCounts)', () => {
  // Pass 1 keeps a ray unless Q·V_MISS_SCALE > (A(R + PERP_V_CHEAP·(ff + 1)))², restated here
  // from robust.ts's comment: v = A·f − h·d (= A·l), Q = |v̂|², PERP_V = 2γ(5).
  const PERP_V = 2 * gamma(5);
  const V_MISS_SCALE = ((1 - u) ** 2 * (1 - gamma(3)) * (1 - gamma(10))) / (1 + gamma(3)) ** 2;
  const PERP_V_CHEAP = PERP_V * (1 + gamma(4)) * 0.5;
  function kept(rays: Float64Array, spheres: Float64Array) {
    let n = 0;
    for (let k = 0; k < spheres.length / 4; k++) {
      const i = 6 * k,
        j = 4 * k;
      const [dx, dy, dz] = [rays[i + 3], rays[i + 4], rays[i + 5]];
      const fx = rays[i] - spheres[j],
        fy = rays[i + 1] - spheres[j + 1],
        fz = rays[i + 2] - spheres[j + 2];
      const r = spheres[j + 3];
      const A = dx * dx + dy * dy + dz * dz;
      const h = dx * fx + dy * fy + dz * fz;
      const ff = fx * fx + fy * fy + fz * fz;
      const vx = A * fx - h * dx,
        vy = A * fy - h * dy,
        vz = A * fz - h * dz;
      const Q = vx * vx + vy * vy + vz * vz;
      const reach = A * (r + PERP_V_CHEAP * (ff + 1));
      if (!(Q * V_MISS_SCALE > reach * reach)) n++;
    }
    return n;
  }

  /** The trace's hits decided by tier 1 ('double') on the front root from outside (ĥ < 0, root 0). */
  function tier1Front(rays: Float64Array, spheres: Float64Array, m: number) {
    const tr = createSphereTrace();
    let n = 0;
    for (let k = 0; k < spheres.length / 4; k++) {
      const i = 6 * k,
        j = 4 * k;
      traceSphere(
        ray(P(rays, i), P(rays, i + 3)),
        sphere(P(spheres, j), spheres[j + 3]),
        { method: 'robust', maxUlps: m },
        tr,
      );
      const h =
        rays[i + 3] * (rays[i] - spheres[j]) +
        rays[i + 4] * (rays[i + 1] - spheres[j + 1]) +
        rays[i + 5] * (rays[i + 2] - spheres[j + 2]);
      if (tr.hit && tr.decidedBy === 'double' && tr.root === 0 && h < 0) n++;
    }
    return n;
  }

  test('pass 1 keeps exactly the rays the stated filter keeps, and every hit (the benchmark’s scene, a grazing family)', () => {
    const sc = makeScene(3000);
    const grazing = sphereFamilies(400).find((f) => f.id === 'grazing')!;
    for (const [rays, spheres] of [
      [sc.sphereRays, sc.spheres],
      [grazing.rays, grazing.spheres],
    ]) {
      const n = spheres.length / 4;
      const out = new Float64Array(n);
      const hits = intersectSpheres(rays, spheres, out, { method: 'robust', maxUlps: 4 });
      const [all, survivors] = sphereRobustCounts();
      expect(all).toBe(n);
      expect(survivors).toBe(kept(rays, spheres));
      expect(survivors).toBeGreaterThanOrEqual(hits);
      // it filters: most of the scene's misses (about 60% of its rays) go here
      expect(survivors).toBeLessThan(n);
    }
    // on the scene the filter keeps the hits and nothing else (measured: 1588 of 4000 either way)
    const out = new Float64Array(sc.n);
    const hits = intersectSpheres(sc.sphereRays, sc.spheres, out, { method: 'robust', maxUlps: 4 });
    expect(sphereRobustCounts()[1]).toBe(hits);
  });

  test.each([2, 4, 16, 64])(
    'maxUlps %i: pass 2 certifies exactly the hits the trace says tier 1 decided on the front root (the benchmark’s scene)',
    (m) => {
      const sc = makeScene(3000);
      const out = new Float64Array(sc.n);
      const hits = intersectSpheres(sc.sphereRays, sc.spheres, out, { method: 'robust', maxUlps: m });
      const [, , certified] = sphereRobustCounts();
      expect(certified).toBe(tier1Front(sc.sphereRays, sc.spheres, m));
      // measured: 71% of the hits at 2 ulps, 96% at 4, 99% at 64
      expect(certified).toBeGreaterThan((m === 2 ? 0.6 : 0.9) * hits);
    },
  );

  test('maxUlps 1 (below FAST_FROM): pass 2 does not run, every survivor goes to sphereOne', () => {
    const sc = makeScene(1000);
    const out = new Float64Array(sc.n);
    intersectSpheres(sc.sphereRays, sc.spheres, out, { method: 'robust', maxUlps: 1 });
    const [all, survivors, certified] = sphereRobustCounts();
    expect([all, certified]).toEqual([1000, 0]);
    expect(survivors).toBeGreaterThan(0);
    // with a trace (steps), every ray takes the full path: the filter keeps them all
    traceSphere(ray(v(0, 0, -5), v(0, 0, 1)), sphere(v(0, 0, 0), 1), { method: 'robust', maxUlps: 4 });
    expect(sphereRobustCounts()).toEqual([1, 1, 0]);
  });

  test('a scene of 600 rays spans three blocks of 256: the counts add up over them', () => {
    const sc = makeScene(600);
    const out = new Float64Array(sc.n);
    const hits = intersectSpheres(sc.sphereRays, sc.spheres, out, { method: 'robust', maxUlps: 64 });
    const [all, survivors, certified] = sphereRobustCounts();
    expect(all).toBe(600);
    expect(survivors).toBe(kept(sc.sphereRays, sc.spheres));
    expect(certified).toBe(tier1Front(sc.sphereRays, sc.spheres, 64));
    expect(certified).toBeLessThanOrEqual(hits);
  });
});
