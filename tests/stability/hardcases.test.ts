// The hard-case families (src/bench/hardcases.ts) beyond the bounds table:
// tests/stability/bounds.test.ts holds every method × precision × family to
// its stated bound (src/math/bounds.ts); this file holds the lessons the page
// teaches — the textbook formula's known failures, the cracks watertight
// exists to close — and the verdict claims that depend on a margin.
import { describe, expect, test } from 'vitest';
import { traceTriangle, ulpDistance } from '../../src/math';
import { boundOf } from '../../src/math/bounds';
import { measure, sphereFamilies, triangleFamilies } from '../../src/bench/hardcases';

// The report's 400 cases a family (cheap: no ordinary scene here).
const N = 400;
const spheres = sphereFamilies(N, 0);
const triangles = triangleFamilies(N, 0);
const fam = (id: string) => [...spheres, ...triangles].find((f) => f.id === id)!;
const run = (id: string, method: string, precision: 'float64' | 'float32' = 'float64') =>
  measure(fam(id), method, precision);

describe('spheres: the lessons', () => {
  test('textbook, float64: tiny far spheres — B² − 4AC cancels, verdicts go wrong and t loses every digit', () => {
    const far = run('tiny-far', 'textbook');
    expect(far.misclassified).toBeGreaterThan(0);
    expect(far.ulpMax).toBeGreaterThan(1e6);
    // stable, on the same cases: every verdict right, t within its bound
    const st = run('tiny-far', 'stable');
    expect(st.misclassified).toBe(0);
    expect(st.ulpMax).toBeLessThanOrEqual(boundOf('sphere', 'stable', 'float64', 'tiny-far')!.t!);
  });

  test('grazing rays R(1 ± 10⁻ᵏ), k = 1..15: textbook misclassifies; stable keeps every verdict, t within its bound', () => {
    expect(run('grazing', 'textbook').misclassified).toBeGreaterThan(0);
    const g = run('grazing', 'stable');
    expect(g.misclassified).toBe(0);
    expect(g.ulpMax).toBeLessThanOrEqual(boundOf('sphere', 'stable', 'float64', 'grazing')!.t!);
  });

  test('float32: the inputs rounded to float32 move a tiny far sphere, so even stable misclassifies there', () => {
    expect(run('tiny-far', 'textbook', 'float32').misclassified).toBeGreaterThan(0);
    expect(run('tiny-far', 'stable', 'float32').misclassified).toBeGreaterThan(0);
  });
});

describe('triangles: the lessons', () => {
  test('cramer and Möller–Trumbore crack on the fan’s shared edges, both precisions; watertight does not', () => {
    for (const p of ['float64', 'float32'] as const) {
      expect(run('fan-edges', 'cramer', p).cracks, p).toBeGreaterThan(0);
      expect(run('fan-edges', 'moller-trumbore', p).cracks, p).toBeGreaterThan(0);
      expect(run('fan-edges', 'watertight', p).cracks, p).toBe(0);
    }
  });

  test('rays within 1e-12 of an edge: the verdict matches exact wherever the point is 2⁻⁴⁴ or more from an edge', () => {
    const f = fam('near-edge');
    const n = f.exact.length;
    const p = (a: Float64Array, j: number) => ({ x: a[j], y: a[j + 1], z: a[j + 2] });
    let decided = 0;
    for (let i = 0; i < n; i++) {
      const ray = { origin: p(f.rays, 6 * i), direction: p(f.rays, 6 * i + 3) };
      const t = f.kind === 'triangle' ? f.triangles : new Float64Array(0);
      const tri = { a: p(t, 9 * i), b: p(t, 9 * i + 3), c: p(t, 9 * i + 6) };
      const ex = traceTriangle(ray, tri, { method: 'exact' });
      if (Math.min(Math.abs(ex.alpha), Math.abs(ex.beta), Math.abs(ex.gamma)) < 2 ** -44) continue;
      decided++;
      for (const m of ['cramer', 'moller-trumbore', 'watertight'] as const)
        expect(traceTriangle(ray, tri, { method: m }).hit, `${m} case ${i}`).toBe(ex.hit);
    }
    expect(decided).toBeGreaterThan(n / 4);
  });
});

describe('robust at the edge of its certificates', () => {
  test('rays k ulps either side of a shared edge and a vertex (k = −64..64): robust agrees with exact on each', () => {
    const tri = { a: { x: 0.1, y: -0.3, z: 1.7 }, b: { x: 2.3, y: 0.2, z: 1.1 }, c: { x: 0.4, y: 1.9, z: 0.9 } };
    const e = { x: 0.7, y: 0.4, z: 9 };
    let hits = 0,
      misses = 0;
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
        if (x.hit) {
          hits++;
          expect(ulpDistance(r.t, x.t), `s ${s} k ${k}`).toBeLessThanOrEqual(4);
        } else misses++;
      }
    }
    // the nudges land on both sides of the edge
    expect(hits).toBeGreaterThan(3 * 20);
    expect(misses).toBeGreaterThan(3 * 20);
  });
});
