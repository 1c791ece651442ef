// The precision issue's hard-case families (src/bench/hardcases.ts), each
// checked against `exact`, method by method and precision by precision. The
// stated bounds are held; the textbook's known failures are asserted to still
// occur, so the lesson stays true; the figures are printed as a table.
import { afterAll, describe, expect, test } from 'vitest';
import {
  intersectSpheres,
  intersectTriangles,
  sphereExact,
  traceTriangle,
  triangleExact,
  ulpDistance,
} from '../../src/math';
import { makeScene } from '../../src/bench/scene';
import { measure, sphereFamilies, triangleFamilies, type FamilyStats } from '../../src/bench/hardcases';

const N = 400;
const spheres = sphereFamilies(N);
const triangles = triangleFamilies(N);
const fam = (id: string) => [...spheres, ...triangles].find((f) => f.id === id)!;
const table: FamilyStats[] = [];
const run = (id: string, method: string, precision: 'float64' | 'float32' = 'float64') => {
  const s = measure(fam(id), method, precision);
  table.push(s);
  return s;
};

afterAll(() => {
  const row = (s: FamilyStats) =>
    `${s.family.padEnd(14)} ${s.method.padEnd(16)} ${s.precision}  cases ${String(s.cases).padStart(4)}  misclassified ${String(s.misclassified).padStart(4)}  cracks ${String(s.cracks).padStart(3)}  t ulps median/p99/max ${s.ulpMedian}/${s.ulpP99}/${s.ulpMax}  β,γ u ${s.baryMax}`;
  console.log(table.map(row).join('\n'));
});

describe('spheres', () => {
  test('robust: on every sphere family the verdict is exact’s and t within 4 ulps of the correctly rounded root', () => {
    for (const f of spheres) {
      const s = run(f.id, 'robust');
      expect(s.misclassified, f.id).toBe(0);
      if (!Number.isNaN(s.ulpMax)) expect(s.ulpMax, f.id).toBeLessThanOrEqual(4);
    }
  });
  test('stable, float64: tiny far spheres, offsets and |d| from 1e-150 to 1e150 — exact verdicts, t within 8 ulps', () => {
    for (const id of ['tiny-far', 'offset', 'scaled-d']) {
      const s = run(id, 'stable');
      expect(s.misclassified, id).toBe(0);
      expect(s.ulpMax, id).toBeLessThanOrEqual(8);
    }
  });
  test('stable, float64: origin inside within 128 ulps; huge spheres close by keep the verdict (t: robust’s job)', () => {
    const inside = run('inside', 'stable');
    expect(inside.misclassified).toBe(0);
    expect(inside.ulpMax).toBeLessThanOrEqual(128);
    const huge = run('huge-near', 'stable');
    expect(huge.misclassified).toBe(0);
    // C = |f|² − R² cancels when the origin is near a huge sphere: stated, not hidden
    expect(huge.ulpMax).toBeLessThanOrEqual(2048);
  });
  test('stable, float64: a spawned ray with tMin > 0 never re-hits its own point; sphere behind never hits', () => {
    expect(run('surface-spawn', 'stable').misclassified).toBe(0);
    expect(run('behind', 'stable').misclassified).toBe(0);
    expect(run('behind', 'textbook').misclassified).toBe(0);
  });
  test('textbook, float64: the known failure on tiny far spheres and grazing rays still occurs (the lesson)', () => {
    const far = run('tiny-far', 'textbook');
    expect(far.misclassified).toBeGreaterThan(0);
    expect(far.ulpMax).toBeGreaterThan(1e6);
    expect(run('grazing', 'textbook').misclassified).toBeGreaterThan(0);
    // where nothing cancels, textbook is fine
    expect(run('offset', 'textbook').misclassified).toBe(0);
    expect(run('inside', 'textbook').misclassified).toBe(0);
  });
  test('grazing rays: stable keeps the verdict across R(1 ± 10⁻ᵏ), k = 1..15; t loses digits as the graze tightens', () => {
    const g = run('grazing', 'stable');
    expect(g.misclassified).toBe(0);
    expect(g.ulpMedian).toBeGreaterThan(1); // conditioning ~ 1/√(R − |l|): stated in the comment
  });
  test('float32: what a shader sees — textbook fails far more, stable holds where float32 can represent the scene', () => {
    const tb = run('tiny-far', 'textbook', 'float32');
    const st = run('tiny-far', 'stable', 'float32');
    expect(tb.misclassified).toBeGreaterThan(0);
    // the inputs themselves, rounded to float32, move a tiny far sphere: both fail, and the table says how often
    expect(st.misclassified).toBeGreaterThan(0);
    const inside = run('inside', 'stable', 'float32');
    expect(inside.misclassified).toBe(0);
    expect(inside.ulpMax).toBeLessThanOrEqual(64);
    for (const id of ['huge-near', 'grazing', 'surface-spawn', 'offset', 'scaled-d']) run(id, 'stable', 'float32');
    for (const id of ['huge-near', 'grazing', 'surface-spawn', 'inside', 'offset', 'scaled-d'])
      run(id, 'textbook', 'float32');
  });
});

describe('triangles', () => {
  const methods = ['cramer', 'moller-trumbore', 'watertight'] as const;
  test('watertight: no cracks in closed meshes at shared edges and vertices, float64 and float32', () => {
    for (const id of ['fan-edges', 'ico-edges', 'ico-vertices'])
      for (const p of ['float64', 'float32'] as const) expect(run(id, 'watertight', p).cracks, `${id} ${p}`).toBe(0);
  });
  test('cramer and Möller–Trumbore crack on the fan’s shared edges (why watertight exists)', () => {
    expect(run('fan-edges', 'cramer').cracks).toBeGreaterThan(0);
    expect(run('fan-edges', 'moller-trumbore').cracks).toBeGreaterThan(0);
    for (const id of ['ico-edges', 'ico-vertices']) for (const m of ['cramer', 'moller-trumbore']) run(id, m);
  });
  test('nearly parallel rays (1e-9 rad): every method and precision keeps the verdict, t within 8 ulps', () => {
    for (const m of methods)
      for (const p of ['float64', 'float32'] as const) {
        const s = run('near-parallel', m, p);
        expect(s.misclassified, `${m} ${p}`).toBe(0);
        expect(s.ulpMax, `${m} ${p}`).toBeLessThanOrEqual(8);
      }
  });
  test('rays within 1e-12 of an edge: the verdict matches exact wherever the point is 2⁻⁴⁴ or more from an edge', () => {
    const f = triangles.find((x) => x.id === 'near-edge')!;
    const n = f.exact.length;
    const p = (a: Float64Array, j: number) => ({ x: a[j], y: a[j + 1], z: a[j + 2] });
    let decided = 0;
    for (let i = 0; i < n; i++) {
      const ray = { origin: p(f.rays, 6 * i), direction: p(f.rays, 6 * i + 3) };
      const tri = { a: p(f.triangles, 9 * i), b: p(f.triangles, 9 * i + 3), c: p(f.triangles, 9 * i + 6) };
      const ex = traceTriangle(ray, tri, { method: 'exact' });
      if (Math.min(Math.abs(ex.alpha), Math.abs(ex.beta), Math.abs(ex.gamma)) < 2 ** -44) continue;
      decided++;
      for (const m of methods) expect(traceTriangle(ray, tri, { method: m }).hit, `${m} case ${i}`).toBe(ex.hit);
    }
    expect(decided).toBeGreaterThan(n / 4);
    for (const m of methods) for (const pr of ['float64', 'float32'] as const) run('near-edge', m, pr);
  });
  test('slivers and needles: measured, not bounded (robust’s job); watertight float64 keeps 99% of verdicts', () => {
    for (const m of methods) for (const p of ['float64', 'float32'] as const) run('sliver', m, p);
    expect(run('sliver', 'watertight').misclassified).toBeLessThanOrEqual(N / 100);
  });
});

describe('triangles: robust', () => {
  test('on every triangle family: the verdict is exact’s (no cracks), t within 4 ulps, β and γ within 4·2⁻⁵³', () => {
    for (const f of triangles) {
      const s = run(f.id, 'robust');
      expect(s.misclassified, f.id).toBe(0);
      expect(s.cracks, f.id).toBe(0);
      if (!Number.isNaN(s.ulpMax)) expect(s.ulpMax, f.id).toBeLessThanOrEqual(4);
      if (!Number.isNaN(s.baryMax)) expect(s.baryMax, f.id).toBeLessThanOrEqual(4);
    }
  });
  test('large offsets (1e3–1e12): watertight keeps most verdicts, robust all of them', () => {
    for (const m of ['cramer', 'moller-trumbore', 'watertight'] as const) run('tri-offset', m);
    expect(run('tri-offset', 'watertight').misclassified).toBeLessThanOrEqual(N / 50);
  });
});

describe('robust at the edge of its certificates', () => {
  test('the ordinary scene (20,000 rays each): verdicts exact’s, t within 4 ulps, spheres and triangles', () => {
    const sc = makeScene(20000);
    const a = new Float64Array(sc.n),
      b = new Float64Array(sc.n);
    for (const kind of ['sphere', 'triangle'] as const) {
      if (kind === 'sphere') {
        intersectSpheres(sc.sphereRays, sc.spheres, a, { method: 'robust' });
        sphereExact(sc.sphereRays, sc.spheres, b, sc.n, 0, Number.MAX_VALUE);
      } else {
        intersectTriangles(sc.triangleRays, sc.triangles, a, { method: 'robust' });
        triangleExact(sc.triangleRays, sc.triangles, b, sc.n, 0, Number.MAX_VALUE, false);
      }
      let hits = 0;
      for (let i = 0; i < sc.n; i++) {
        expect(a[i] === Infinity, `${kind} ${i}`).toBe(b[i] === Infinity);
        if (b[i] !== Infinity) {
          hits++;
          expect(ulpDistance(a[i], b[i]), `${kind} ${i}`).toBeLessThanOrEqual(4);
        }
      }
      expect(hits).toBeGreaterThan(sc.n / 5);
    }
  });
  test('rays k ulps either side of a shared edge and a vertex (k = 0..64): robust agrees with exact on each', () => {
    const tri = { a: { x: 0.1, y: -0.3, z: 1.7 }, b: { x: 2.3, y: 0.2, z: 1.1 }, c: { x: 0.4, y: 1.9, z: 0.9 } };
    const e = { x: 0.7, y: 0.4, z: 9 };
    let decided = 0;
    for (const s of [0, 0.37, 1]) {
      // a point on edge a–b, then nudged k ulps in x and y, either way
      const px = tri.a.x + s * (tri.b.x - tri.a.x),
        py = tri.a.y + s * (tri.b.y - tri.a.y),
        pz = tri.a.z + s * (tri.b.z - tri.a.z);
      for (let k = -64; k <= 64; k++) {
        const q = { x: px + k * 2 ** -52 * Math.abs(px), y: py - k * 2 ** -52 * Math.abs(py), z: pz };
        const ray = { origin: e, direction: { x: q.x - e.x, y: q.y - e.y, z: q.z - e.z } };
        const x = traceTriangle(ray, tri, { method: 'exact' });
        const r = traceTriangle(ray, tri, { method: 'robust' });
        expect(r.hit, `s ${s} k ${k}`).toBe(x.hit);
        if (x.hit) expect(ulpDistance(r.t, x.t), `s ${s} k ${k}`).toBeLessThanOrEqual(4);
        decided++;
      }
    }
    expect(decided).toBe(3 * 129);
  });
});
