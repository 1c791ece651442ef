// Fuzzing the ray–triangle methods: see fuzz-shared.ts for what is checked.
// RAYLAB_FUZZ (default 100000) sets the number of inputs per method; e.g.
// RAYLAB_FUZZ=1000 for a fast profile.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { createTriangleTrace, traceTriangle, ulpDistance, type TriangleMethod } from '../../src/math';
import { triangleTWithin } from '../../src/math/exact';
import { anyMaxUlps, anyVec, checkTriangle, range, RUNS, u } from './fuzz-shared';
import { toRay, toTriangle, triangleCase } from './generators';
import { show } from './helpers';

type Input = [number[], number[], number[], number[], number[]];

describe('fuzz: triangles', () => {
  test.each(['cramer', 'moller-trumbore', 'watertight', 'exact'] as const)(
    `%s: ${RUNS} random inputs`,
    (method: TriangleMethod) => {
      const out = createTriangleTrace(),
        ex = createTriangleTrace();
      let decided = 0;
      fc.assert(
        fc.property(
          fc.oneof(
            { weight: 9, arbitrary: fc.tuple(anyVec, anyVec, anyVec, anyVec, anyVec, fc.constant(false)) },
            {
              weight: 1,
              arbitrary: triangleCase.map((k) => [k.e, k.d, k.a, k.b, k.c, true] as [...Input, boolean]),
            },
          ),
          range,
          fc.boolean(),
          ([e, d, a, b, c, ordinary], [lo, hi], cull) => {
            const msg = show({ method, e, d, a, b, c, lo, hi, cull });
            const ray = toRay(e as never, d as never),
              tri = toTriangle(a as never, b as never, c as never);
            const t = traceTriangle(ray, tri, { method, tMin: lo, tMax: hi, cullBackfaces: cull }, out);
            checkTriangle(t, method, e, d, a, b, c, lo, hi, cull, NaN, msg);
            // The stated bound (the ordinary scene): the verdict matches exact when
            // min(α, β, γ) is further than 256·2⁻⁵³ from 0 and t is clear of the range ends.
            if (ordinary && method !== 'exact' && lo === undefined && hi === undefined) {
              const x = traceTriangle(ray, tri, { method: 'exact', cullBackfaces: cull }, ex);
              if (
                Math.min(Math.abs(x.alpha), Math.abs(x.beta), Math.abs(x.gamma)) > 256 * u &&
                Math.abs(x.tPlane) > 1e-9
              ) {
                decided++;
                expect(t.hit, `verdict vs exact ${msg}`).toBe(x.hit);
              }
            }
          },
        ),
        { seed: 62, numRuns: RUNS },
      );
      if (method !== 'exact') expect(decided).toBeGreaterThan(RUNS / 20);
    },
    600_000,
  );

  test(`robust: ${RUNS} random inputs and maxUlps, verdict identical to exact's everywhere, the exact t within tBound, β and γ within 4·2⁻⁵³`, () => {
    const out = createTriangleTrace(),
      ex = createTriangleTrace();
    const rays = new Float64Array(6),
      prims = new Float64Array(9);
    let hits = 0;
    fc.assert(
      fc.property(
        fc.oneof(
          { weight: 5, arbitrary: fc.tuple(anyVec, anyVec, anyVec, anyVec, anyVec) },
          { weight: 5, arbitrary: triangleCase.map((k) => [k.e, k.d, k.a, k.b, k.c] as Input) },
        ),
        range,
        fc.boolean(),
        anyMaxUlps,
        ([e, d, a, b, c], [lo, hi], cull, maxUlps) => {
          const msg = show({ e, d, a, b, c, lo, hi, cull, maxUlps });
          const ray = toRay(e as never, d as never),
            tri = toTriangle(a as never, b as never, c as never);
          const o = { tMin: lo, tMax: hi, cullBackfaces: cull };
          const t = traceTriangle(ray, tri, { method: 'robust', maxUlps, ...o }, out);
          const x = traceTriangle(ray, tri, { method: 'exact', ...o }, ex);
          checkTriangle(t, 'robust', e, d, a, b, c, lo, hi, cull, maxUlps, msg);
          expect(t.invalid, msg).toBe(x.invalid);
          expect(t.hit, `verdict ${msg}`).toBe(x.hit);
          if (x.hit) {
            hits++;
            rays.set([...e, ...d]);
            prims.set([...a, ...b, ...c]);
            expect(triangleTWithin(rays, 0, prims, 0, t.t, t.tBound), `t* within tBound ${msg}`).toBe(true);
            expect(ulpDistance(t.t, x.t), `t ${msg}`).toBeLessThanOrEqual(maxUlps);
            expect(Math.abs(t.beta - x.beta), msg).toBeLessThanOrEqual(4 * u);
            expect(Math.abs(t.gamma - x.gamma), msg).toBeLessThanOrEqual(4 * u);
          }
        },
      ),
      { seed: 63, numRuns: RUNS },
    );
    expect(hits).toBeGreaterThan(RUNS / 20);
  }, 600_000);
});
