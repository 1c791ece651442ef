// The batch kernels give bit for bit the t that traceSphere/traceTriangle
// give (same functions, same input checks), count hits, and honour options.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  traceSphere,
  traceTriangle,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../../src/math';
import { prng } from '../../src/bench/scene';

const coord = fc.double({ min: -8, max: 8, noNaN: true });
const N = 400;

// Every method × precision the registry gives a batch kernel.
const sphereBatch = batchCombinations('sphere').map((c) => [c.method, c.precision] as const);
const triangleBatch = batchCombinations('triangle').map((c) => [c.method, c.precision] as const);

test('every method with a batch kernel is here, float32 where it exists', () => {
  expect(sphereBatch.length).toBe(5);
  expect(triangleBatch.length).toBe(7);
});

describe.each(sphereBatch)('intersectSpheres (%s, %s)', (m, precision) => {
  const method = m as SphereBatchOptions['method'];
  test('matches traceSphere exactly, ray by ray', () => {
    fc.assert(
      fc.property(
        fc.array(coord, { minLength: 10 * N, maxLength: 10 * N }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        (xs, tMin) => {
          const rays = new Float64Array(6 * N);
          const spheres = new Float64Array(4 * N);
          for (let i = 0; i < N; i++) {
            rays.set(xs.slice(10 * i, 10 * i + 6), 6 * i);
            spheres.set(xs.slice(10 * i + 6, 10 * i + 9), 4 * i);
            spheres[4 * i + 3] = Math.abs(xs[10 * i + 9]) + 0.5;
          }
          const out = new Float64Array(N);
          const hits = intersectSpheres(rays, spheres, out, { method, precision, tMin });
          let count = 0;
          for (let i = 0; i < N; i++) {
            const r = rays.subarray(6 * i, 6 * i + 6),
              s = spheres.subarray(4 * i, 4 * i + 4);
            const tr = traceSphere(
              { origin: { x: r[0], y: r[1], z: r[2] }, direction: { x: r[3], y: r[4], z: r[5] } },
              { center: { x: s[0], y: s[1], z: s[2] }, radius: s[3] },
              { method, precision, tMin },
            );
            if (tr.hit) count++;
            expect(out[i], `ray ${i}: ${[...r]} sphere ${[...s]}`).toBe(tr.hit ? tr.t : Infinity);
          }
          expect(hits).toBe(count);
          expect(count).toBeGreaterThan(0);
        },
      ),
      { seed: 1, numRuns: 5 },
    );
  });
});

describe.each(triangleBatch)('intersectTriangles (%s, %s)', (m, precision) => {
  const method = m as TriangleBatchOptions['method'];
  test.each([false, true])('matches traceTriangle exactly (cull %s)', (cullBackfaces) => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 15 * N, maxLength: 15 * N }), (xs) => {
        const rays = new Float64Array(6 * N);
        const tris = new Float64Array(9 * N);
        for (let i = 0; i < N; i++) {
          rays.set(xs.slice(15 * i, 15 * i + 6), 6 * i);
          tris.set(xs.slice(15 * i + 6, 15 * i + 15), 9 * i);
        }
        const out = new Float64Array(N);
        const hits = intersectTriangles(rays, tris, out, { method, precision, cullBackfaces });
        let count = 0;
        for (let i = 0; i < N; i++) {
          const r = rays.subarray(6 * i, 6 * i + 6),
            t = tris.subarray(9 * i, 9 * i + 9);
          const p = (a: Float64Array, j: number) => ({ x: a[j], y: a[j + 1], z: a[j + 2] });
          const tr = traceTriangle(
            { origin: p(r, 0), direction: p(r, 3) },
            { a: p(t, 0), b: p(t, 3), c: p(t, 6) },
            { method, precision, cullBackfaces },
          );
          if (tr.hit) count++;
          expect(out[i], `ray ${i}: ${[...r]} triangle ${[...t]}`).toBe(tr.hit ? tr.t : Infinity);
        }
        expect(hits).toBe(count);
        expect(count).toBeGreaterThan(0);
      }),
      { seed: 2, numRuns: 5 },
    );
  });
});

test('the count is the smallest the arrays hold, and out beyond it is untouched', () => {
  const rays = new Float64Array([0, 0, 5, 0, 0, -1, 0, 0, 5, 0, 0, -1]);
  const spheres = new Float64Array([0, 0, 0, 1]); // one sphere for two rays
  const out = new Float64Array([7, 7, 7]);
  expect(intersectSpheres(rays, spheres, out)).toBe(1);
  expect([...out]).toEqual([4, 7, 7]);
  // one ray for two spheres, and one ray for two triangles: the rays set the count
  const ray = new Float64Array([0, 0, 5, 0, 0, -1]);
  const two = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1]);
  const out2 = new Float64Array([7, 7, 7]);
  expect(intersectSpheres(ray, two, out2)).toBe(1);
  expect([...out2]).toEqual([4, 7, 7]);
  const tris = new Float64Array([-1, -1, 0, 2, -1, 0, -1, 2, 0, -1, -1, 0, 2, -1, 0, -1, 2, 0]);
  const out3 = new Float64Array([7, 7, 7]);
  expect(intersectTriangles(ray, tris, out3)).toBe(1);
  expect([...out3]).toEqual([5, 7, 7]);
});

test('tMin / tMax are honoured by the kernels', () => {
  const rays = new Float64Array([0, 0, 5, 0, 0, -1]);
  const spheres = new Float64Array([0, 0, 0, 1]);
  const out = new Float64Array(1);
  intersectSpheres(rays, spheres, out, { tMin: 5 });
  expect(out[0]).toBe(6);
  expect(intersectSpheres(rays, spheres, out, { tMax: 3 })).toBe(0);
  expect(out[0]).toBe(Infinity);
});

// stable's first pass rules out, without a division, rays whose line clearly
// passes outside the sphere (sphere.ts): it must never rule out one the full
// arithmetic hits. Grazing rays at |l|/R = 1 ± 10⁻ᵏ, spheres from tiny to huge
// and far to near, |d| from 1e-30 to 1e30: the batch kernel (with the filter)
// equals the trace (which computes every step, no filter), ray by ray.
describe.each(['float64', 'float32'] as const)('stable %s: the filter never drops a hit', (precision) => {
  test('grazing rays at every scale', () => {
    const rnd = prng(31);
    const N = 20000;
    const rays = new Float64Array(6 * N),
      spheres = new Float64Array(4 * N);
    for (let q = 0; q < N; q++) {
      // float64 also at extreme scales (radius and |d| from 1e-150 to 1e150)
      const wide = precision === 'float64' && q % 4 === 0;
      const R = wide ? 10 ** (-150 + 300 * rnd()) : 10 ** (-6 + 12 * rnd());
      const dist = R * 10 ** (6 * rnd()); // distance from the centre along the line, in units of R
      const k = 1 + Math.floor(16 * rnd());
      const side = rnd() < 0.5 ? -1 : 1;
      const off = R * (1 + side * 10 ** -k); // the line's distance from the centre
      const c = [(rnd() - 0.5) * 100, (rnd() - 0.5) * 100, (rnd() - 0.5) * 100].map((x) => (wide ? x * R : x));
      // an orthonormal pair from a random direction
      const a = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
      const al = Math.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2);
      const u = a.map((x) => x / al);
      const p = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
      const w = [u[1] * p[2] - u[2] * p[1], u[2] * p[0] - u[0] * p[2], u[0] * p[1] - u[1] * p[0]];
      const wl = Math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2);
      const v = w.map((x) => x / wl);
      const scale = wide ? 10 ** (-150 + 300 * rnd()) : 10 ** (-30 + 60 * rnd());
      const e = [0, 1, 2].map((i) => c[i] + off * v[i] - dist * u[i]);
      rays.set([...e, ...u.map((x) => x * scale)], 6 * q);
      spheres.set([...c, R], 4 * q);
    }
    const out = new Float64Array(N);
    const hits = intersectSpheres(rays, spheres, out, { method: 'stable', precision });
    let count = 0,
      differ = 0;
    for (let q = 0; q < N; q++) {
      const r = rays.subarray(6 * q, 6 * q + 6),
        s = spheres.subarray(4 * q, 4 * q + 4);
      const tr = traceSphere(
        { origin: { x: r[0], y: r[1], z: r[2] }, direction: { x: r[3], y: r[4], z: r[5] } },
        { center: { x: s[0], y: s[1], z: s[2] }, radius: s[3] },
        { method: 'stable', precision },
      );
      if (tr.hit) count++;
      if (!Object.is(out[q], tr.hit ? tr.t : Infinity)) differ++;
    }
    expect(differ).toBe(0);
    expect(hits).toBe(count);
    // grazing from both sides: a fair share hit, a fair share miss
    expect(count).toBeGreaterThan(0.2 * N);
    expect(count).toBeLessThan(0.8 * N);
  });
});
