// Fuzzing the ray–sphere methods: see fuzz-shared.ts for what is checked.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { createSphereTrace, traceSphere, ulpDistance } from '../../src/math';
import { anyDouble, anyVec, checkSphereShape, range, RUNS, sphereCertified } from './fuzz-shared';
import { sphereCase, toRay, toSphere } from './generators';
import { show } from './helpers';

describe('fuzz: spheres', () => {
  test.each(['textbook', 'stable', 'exact'] as const)(
    `%s: ${RUNS} random inputs`,
    (method) => {
      const out = createSphereTrace(),
        ex = createSphereTrace();
      let certified = 0;
      fc.assert(
        fc.property(
          fc.oneof(
            { weight: 9, arbitrary: fc.tuple(anyVec, anyVec, anyVec, anyDouble) },
            {
              weight: 1,
              arbitrary: sphereCase.map((k) => [k.e, k.d, k.c, k.R] as [number[], number[], number[], number]),
            },
          ),
          range,
          ([e, d, c, R], [lo, hi]) => {
            const msg = show({ method, e, d, c, R, lo, hi });
            const ray = toRay(e as never, d as never),
              sph = toSphere(c as never, R);
            const t = traceSphere(ray, sph, { method, tMin: lo, tMax: hi }, out);
            const tMin = lo ?? 0,
              tMax = hi ?? Infinity;
            checkSphereShape(t, tMin, tMax, msg);
            if (method !== 'exact') {
              const x = traceSphere(ray, sph, { method: 'exact', tMin: lo, tMax: hi }, ex);
              if (sphereCertified(method, t, x, e, c, R, tMin, tMax)) {
                certified++;
                expect(t.hit, `verdict vs exact ${msg}`).toBe(x.hit);
              }
            }
          },
        ),
        { seed: 61, numRuns: RUNS },
      );
      if (method !== 'exact') expect(certified).toBeGreaterThan(RUNS / 20);
    },
    600_000,
  );

  test(`robust: ${RUNS} random inputs, verdict identical to exact's everywhere, t within 4 ulps`, () => {
    const out = createSphereTrace(),
      ex = createSphereTrace();
    let hits = 0;
    fc.assert(
      fc.property(
        fc.oneof(
          { weight: 5, arbitrary: fc.tuple(anyVec, anyVec, anyVec, anyDouble) },
          {
            weight: 5,
            arbitrary: sphereCase.map((k) => [k.e, k.d, k.c, k.R] as [number[], number[], number[], number]),
          },
        ),
        range,
        ([e, d, c, R], [lo, hi]) => {
          const msg = show({ e, d, c, R, lo, hi });
          const ray = toRay(e as never, d as never),
            sph = toSphere(c as never, R);
          const t = traceSphere(ray, sph, { method: 'robust', tMin: lo, tMax: hi }, out);
          const x = traceSphere(ray, sph, { method: 'exact', tMin: lo, tMax: hi }, ex);
          checkSphereShape(t, lo ?? 0, hi ?? Infinity, msg);
          expect(t.invalid, msg).toBe(x.invalid);
          expect(t.hit, `verdict ${msg}`).toBe(x.hit);
          if (x.hit) {
            hits++;
            expect(ulpDistance(t.t, x.t), `t ${msg}`).toBeLessThanOrEqual(4);
            expect(t.root, msg).toBe(x.root);
          }
        },
      ),
      { seed: 64, numRuns: RUNS },
    );
    expect(hits).toBeGreaterThan(RUNS / 20);
  }, 600_000);
});
