// Fuzzing the ray–sphere methods: see fuzz-shared.ts for what is checked.
// RAYLAB_FUZZ (default 100000) sets the number of inputs per method; e.g.
// RAYLAB_FUZZ=1000 for a fast profile.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { createSphereTrace, traceSphere, ulpDistance } from '../../src/math';
import { sphereRootWithin } from '../../src/math/exact';
import { anyDouble, anyMaxUlps, anyVec, checkSphere, range, RUNS, sphereCertified } from './fuzz-shared';
import { sphereCase, toRay, toSphere } from './generators';
import { show } from './helpers';

type Input = [number[], number[], number[], number];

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
            { weight: 1, arbitrary: sphereCase.map((k) => [k.e, k.d, k.c, k.R] as Input) },
          ),
          range,
          ([e, d, c, R], [lo, hi]) => {
            const msg = show({ method, e, d, c, R, lo, hi });
            const ray = toRay(e as never, d as never),
              sph = toSphere(c as never, R);
            const t = traceSphere(ray, sph, { method, tMin: lo, tMax: hi }, out);
            checkSphere(t, method, e, d, c, R, lo, hi, NaN, msg);
            if (method !== 'exact') {
              const x = traceSphere(ray, sph, { method: 'exact', tMin: lo, tMax: hi }, ex);
              if (sphereCertified(method, t, x, e, c, R, lo ?? 0, hi ?? Infinity)) {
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

  test(`robust: ${RUNS} random inputs and maxUlps, verdict identical to exact's everywhere, the exact root within tBound`, () => {
    const out = createSphereTrace(),
      ex = createSphereTrace();
    const rays = new Float64Array(6),
      prims = new Float64Array(4);
    let hits = 0;
    fc.assert(
      fc.property(
        fc.oneof(
          { weight: 5, arbitrary: fc.tuple(anyVec, anyVec, anyVec, anyDouble) },
          { weight: 5, arbitrary: sphereCase.map((k) => [k.e, k.d, k.c, k.R] as Input) },
        ),
        range,
        anyMaxUlps,
        ([e, d, c, R], [lo, hi], maxUlps) => {
          const msg = show({ e, d, c, R, lo, hi, maxUlps });
          const ray = toRay(e as never, d as never),
            sph = toSphere(c as never, R);
          const t = traceSphere(ray, sph, { method: 'robust', tMin: lo, tMax: hi, maxUlps }, out);
          const x = traceSphere(ray, sph, { method: 'exact', tMin: lo, tMax: hi }, ex);
          checkSphere(t, 'robust', e, d, c, R, lo, hi, maxUlps, msg);
          expect(t.invalid, msg).toBe(x.invalid);
          expect(t.hit, `verdict ${msg}`).toBe(x.hit);
          if (x.hit) {
            hits++;
            rays.set([...e, ...d]);
            prims.set([...c, R]);
            expect(
              sphereRootWithin(rays, 0, prims, 0, x.root === 0 ? -1 : 1, t.t, t.tBound),
              `t* within tBound ${msg}`,
            ).toBe(true);
            expect(ulpDistance(t.t, x.t), `t ${msg}`).toBeLessThanOrEqual(maxUlps);
            expect(t.root, msg).toBe(x.root);
          }
        },
      ),
      { seed: 64, numRuns: RUNS },
    );
    expect(hits).toBeGreaterThan(RUNS / 20);
  }, 600_000);
});
