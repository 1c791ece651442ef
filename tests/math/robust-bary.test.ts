// robust's fast β, γ (robustTriangle.ts, triangleRobustBarycentrics, which
// the eye's cast calls per hit pixel): the W's it keeps per origin and
// triangle, and its limits.
// - Kept while the origin and triangle stay, formed again when any one of
//   the twelve coordinates changes: after a call for a neighbouring origin or
//   triangle, every result is the one a cold call gives, and robust's
//   trace's β, γ (correctly rounded) bit for bit.
// - Outside its tame range (Σ|coordinates| or Σ|dᵢ| ≥ 10⁵⁰, or NaN) it
//   returns false and leaves the work to robust's own path, even when the
//   stale W's of the call before are tame.
import { describe, expect, test } from 'vitest';
import { prng } from '../../src/bench/scene';
import { createTriangleTrace, traceTriangle } from '../../src/math';
import { triangleRobustBarycentrics } from '../../src/math/robustTriangle';
import { ray, tri, v } from './helpers';

const P = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);
const out = new Float64Array(2);
/** A triangle and one origin far from the cached ones: a call with it empties the cache. */
const COLD = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
const COLD_RAY = new Float64Array([0.3, 0.3, 5, 0, 0, -1]);

/** β, γ or null (not certified), right after a call for (prevRay, prevTri). */
function after(prevRay: Float64Array, prevTri: Float64Array, r: Float64Array, p: Float64Array) {
  triangleRobustBarycentrics(prevRay, 0, prevTri, out);
  return triangleRobustBarycentrics(r, 0, p, out) ? [out[0], out[1]] : null;
}

describe("robust's fast β, γ: the W's kept per origin and triangle", () => {
  test('a change of any one of the twelve coordinates forms them again (the result = a cold call = the trace)', () => {
    const rnd = prng(31);
    const tr = createTriangleTrace();
    let certified = 0;
    for (let n = 0; n < 40; n++) {
      const p = new Float64Array(9).map(() => (rnd() - 0.5) * 8);
      const o = [0, 1, 2].map(() => (rnd() - 0.5) * 30);
      // a ray through a point inside the triangle
      const b = rnd() * 0.5,
        g = rnd() * 0.5;
      const hit = [0, 1, 2].map((j) => p[j] + b * (p[3 + j] - p[j]) + g * (p[6 + j] - p[j]));
      const r = new Float64Array([...o, hit[0] - o[0], hit[1] - o[1], hit[2] - o[2]]);
      for (let c = 0; c < 12; c++) {
        // the neighbour: the same but one coordinate moved by 1/8
        const r0 = r.slice(),
          p0 = p.slice();
        if (c < 3) r0[c] += 0.125;
        else p0[c - 3] += 0.125;
        // cold, each; then in turn, each after the other (the W's of the one before kept)
        const cold = after(COLD_RAY, COLD, r, p),
          coldN = after(COLD_RAY, COLD, r0, p0);
        expect(after(r, p, r0, p0), `triangle ${n}, coordinate ${c}, the neighbour after`).toEqual(coldN);
        expect(after(r0, p0, r, p), `triangle ${n}, coordinate ${c}, after the neighbour`).toEqual(cold);
        if (cold === null) continue;
        certified++;
        traceTriangle(ray(P(r, 0), P(r, 3)), tri(P(p, 0), P(p, 3), P(p, 6)), { method: 'robust' }, tr);
        expect([tr.hit, tr.beta, tr.gamma], `triangle ${n}, coordinate ${c}`).toEqual([true, ...cold]);
      }
    }
    expect(certified).toBeGreaterThan(400);
  });
  test('the same origin and triangle again: the kept W’s give the same numbers', () => {
    const p = new Float64Array([0, 0, 0, 3, 0, 0, 0, 3, 0]);
    const r = new Float64Array([1, 0.5, 2, 0.125, 0.25, -1]);
    const first = after(COLD_RAY, COLD, r, p);
    expect(first).not.toBeNull();
    expect(triangleRobustBarycentrics(r, 0, p, out)).toBe(true);
    expect([out[0], out[1]]).toEqual(first);
    // hand-worked: the plane z = 0 at t = 2, p = (1.25, 1, 0), β = 1.25/3, γ = 1/3
    expect(first).toEqual([1.25 / 3, 1 / 3]);
  });
});

describe("robust's fast β, γ outside its tame range: false", () => {
  const p = new Float64Array([0, 0, 0, 3, 0, 0, 0, 3, 0]);
  const r = new Float64Array([1, 0.5, 2, 0.125, 0.25, -1]);
  test.each([
    ['an origin coordinate at 10⁶⁰', new Float64Array([1e60, 0.5, 2, 0.125, 0.25, -1]), p],
    [
      'origin (10⁶⁰, −10⁶⁰, 0): the sum of magnitudes, not of values',
      new Float64Array([1e60, -1e60, 2, 0.125, 0.25, -1]),
      p,
    ],
    ['a vertex at 10⁶⁰', r, new Float64Array([0, 0, 0, 3, 0, 0, 0, 3, 1e60])],
    ['vertices (10⁶⁰, −10⁶⁰): magnitudes', r, new Float64Array([1e60, -1e60, 0, 3, 0, 0, 0, 3, 0])],
    ['a NaN vertex', r, new Float64Array([0, 0, 0, 3, 0, NaN, 0, 3, 0])],
    ['d = (10⁶⁰, 0, −10⁶⁰)', new Float64Array([1, 0.5, 2, 1e60, 0, -1e60]), p],
    ['d = (10⁶⁰, −10⁶⁰, −1): magnitudes', new Float64Array([1, 0.5, 2, 1e60, -1e60, -1]), p],
    ['a NaN direction', new Float64Array([1, 0.5, 2, NaN, 0, -1]), p],
  ])('%s', (_, ray, tri) => {
    // after a tame call for a neighbour (its W's kept), and cold
    expect(after(r, p, ray, tri)).toBeNull();
    expect(after(COLD_RAY, COLD, ray, tri)).toBeNull();
    // and the next tame call is right again
    expect(after(ray, tri, r, p)).toEqual([1.25 / 3, 1 / 3]);
  });
});
