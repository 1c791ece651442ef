// Every step value of every float64 and float32 kernel equals the reference
// evaluator's (tests/math/reference.ts: the formulas written once over a
// rounding function), bit for bit: A, B, C, the discriminant, t0, t1, |l|;
// a..l and M; det, β, γ, α, tPlane, the front face and culling; and the
// kernels' t, from the trace and from the batch kernel. On the hand-worked
// cases, on seeded random cases (ordinary, with |d| ≠ 1, and scaled to
// float32's overflow), and on the hard-case families frozen in
// tests/math/frozen/. A rounding removed from or added to a kernel changes
// some of these numbers, so it fails here.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import {
  createSphereTrace,
  createTriangleTrace,
  intersectSpheres,
  intersectTriangles,
  methodsOf,
  precisionsOf,
  traceSphere,
  traceTriangle,
  type Precision,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../../src/math';
import { randomCases, unpack } from './frozen/digest';
import { base, SPHERE_CASES, TRIANGLE_CASES } from './hand-cases';
import { F32, F64, SPHERE_REFS, TRIANGLE_REFS, type SphereInput, type TriangleInput, type V3 } from './reference';

const frozen = unpack(
  (JSON.parse(readFileSync(new URL('./frozen/kernels.json', import.meta.url), 'utf8')) as { families: string })
    .families,
);

/** Methods that have no reference here: their point is exactness (tests/math/exact.test.ts, robust.test.ts). */
const EXACT_METHODS = ['robust', 'exact'];

const variants = (kind: 'sphere' | 'triangle') =>
  methodsOf(kind)
    .filter((m) => !EXACT_METHODS.includes(m))
    .flatMap((m) => precisionsOf(kind, m).map((p) => [m, p] as [string, Precision]));

test('every float64/float32 variant in the registry has a reference', () => {
  expect(variants('sphere').map(([m]) => m in SPHERE_REFS)).not.toContain(false);
  expect(variants('triangle').map(([m]) => m in TRIANGLE_REFS)).not.toContain(false);
  expect(variants('sphere')).toHaveLength(4);
  expect(variants('triangle')).toHaveLength(6);
});

const v3 = (a: Float64Array, j: number): V3 => [a[j], a[j + 1], a[j + 2]];
const vec = (p: V3) => ({ x: p[0], y: p[1], z: p[2] });

/** Packed cases, scaled: positions by `at`, directions by `dir` (float32's overflow lies beyond 3.4e38). */
function scaled(rays: Float64Array, prims: Float64Array, stride: number, at: number, dir: number) {
  const r = rays.map((x, i) => x * (i % 6 < 3 ? at : dir));
  return { rays: r, prims: prims.map((x) => x * at), stride };
}

// ---- spheres ----------------------------------------------------------------

function sphereInputs(): SphereInput[] {
  const out: SphereInput[] = [];
  const add = (rays: Float64Array, spheres: Float64Array, tMin: number) => {
    for (let i = 0; i < rays.length / 6; i++)
      out.push({
        e: v3(rays, 6 * i),
        d: v3(rays, 6 * i + 3),
        c: v3(spheres, 4 * i),
        R: spheres[4 * i + 3],
        tMin,
        tMax: Number.MAX_VALUE,
      });
  };
  const rc = randomCases(3000, 11);
  add(rc.sphereRays, rc.spheres, 0);
  add(rc.sphereRays.subarray(0, 6000), rc.spheres.subarray(0, 4000), 1.5);
  // positions near 2e20 and |d| near 1e18: h, B², C overflow float32 on some
  const big = scaled(rc.sphereRays.subarray(0, 6000), rc.spheres.subarray(0, 4000), 4, 2.5e19, 3e17);
  add(big.rays, big.prims, 0);
  // |d| near 1e18 and R near 10: A·R² straddles float32's largest, 3.4e38, so 4·Δ/4 and B² overflow on some
  const huge = scaled(rc.sphereRays.subarray(0, 6000), rc.spheres.subarray(0, 4000), 4, 3, 2e17);
  add(huge.rays, huge.prims, 0);
  for (const f of frozen.filter((f) => f.kind === 'sphere')) add(f.rays, f.prims, f.tMin);
  for (const k of SPHERE_CASES)
    out.push({
      e: k.e,
      d: k.d,
      c: k.c,
      R: k.R,
      tMin: k.tMin ?? 0,
      tMax: Math.min(k.tMax ?? Infinity, Number.MAX_VALUE),
    });
  return out;
}

const SPHERES = sphereInputs();

describe.each(variants('sphere'))('sphere %s %s: every step equals the reference', (method, precision) => {
  const ref = SPHERE_REFS[method as keyof typeof SPHERE_REFS];
  const ρ = precision === 'float32' ? F32 : F64;
  test(`${SPHERES.length} cases`, () => {
    const tr = createSphereTrace();
    const one = new Float64Array(1);
    let compared = 0,
      hits = 0;
    for (const k of SPHERES) {
      const opts = { method: method as SphereBatchOptions['method'], precision, tMin: k.tMin, tMax: k.tMax };
      traceSphere({ origin: vec(k.e), direction: vec(k.d) }, { center: vec(k.c), radius: k.R }, opts, tr);
      if (tr.invalid !== undefined) continue; // the reference is of valid input (invalid.test.ts has the rest)
      const want = ref(ρ, k);
      const got = {
        A: tr.A,
        B: tr.B,
        C: tr.C,
        discriminant: tr.discriminant,
        t0: tr.t0,
        t1: tr.t1,
        perpDistance: tr.perpDistance,
        t: tr.t,
      };
      if (!Object.keys(want).every((q) => Object.is(want[q as keyof typeof want], got[q as keyof typeof got])))
        expect(got, JSON.stringify(k)).toEqual(want);
      intersectSpheres(new Float64Array([...k.e, ...k.d]), new Float64Array([...k.c, k.R]), one, opts);
      if (!Object.is(one[0], Number.isNaN(want.t) ? Infinity : want.t))
        expect(one[0], `batch ${JSON.stringify(k)}`).toBe(Number.isNaN(want.t) ? Infinity : want.t);
      compared++;
      if (tr.hit) hits++;
    }
    // nearly every case is valid input, and a fair share hit
    expect(compared).toBeGreaterThan(0.9 * SPHERES.length);
    expect(hits).toBeGreaterThan(0.2 * compared);
  });
});

// ---- triangles --------------------------------------------------------------

function triangleInputs(): TriangleInput[] {
  const out: TriangleInput[] = [];
  const add = (rays: Float64Array, tris: Float64Array, tMin: number, max = Infinity) => {
    for (let i = 0; i < Math.min(rays.length / 6, max); i++)
      for (const cull of [false, true])
        out.push({
          e: v3(rays, 6 * i),
          d: v3(rays, 6 * i + 3),
          a: v3(tris, 9 * i),
          b: v3(tris, 9 * i + 3),
          c: v3(tris, 9 * i + 6),
          tMin,
          tMax: Number.MAX_VALUE,
          cull,
        });
  };
  const rc = randomCases(3000, 12);
  add(rc.triangleRays, rc.triangles, 0);
  add(rc.triangleRays, rc.triangles, 1, 500);
  const big = scaled(rc.triangleRays.subarray(0, 3000), rc.triangles.subarray(0, 4500), 9, 2.5e19, 3e17);
  add(big.rays, big.prims, 0);
  // the mesh families are long: their first 1000 cases (shared edges and vertices, zero edge functions)
  for (const f of frozen.filter((f) => f.kind === 'triangle')) add(f.rays, f.prims, 0, 1000);
  for (const k of TRIANGLE_CASES) {
    const [a, b, c] = k.tri ?? base;
    out.push({ e: k.e, d: k.d, a, b, c, tMin: k.tMin ?? 0, tMax: Number.MAX_VALUE, cull: k.cull ?? false });
  }
  return out;
}

const TRIANGLES = triangleInputs();

describe.each(variants('triangle'))('triangle %s %s: every step equals the reference', (method, precision) => {
  const ref = TRIANGLE_REFS[method as keyof typeof TRIANGLE_REFS];
  const ρ = precision === 'float32' ? F32 : F64;
  test(`${TRIANGLES.length} cases`, () => {
    const tr = createTriangleTrace();
    const one = new Float64Array(1);
    let compared = 0,
      hits = 0,
      culled = 0;
    for (const k of TRIANGLES) {
      const opts = {
        method: method as TriangleBatchOptions['method'],
        precision,
        tMin: k.tMin,
        tMax: k.tMax,
        cullBackfaces: k.cull,
      };
      traceTriangle({ origin: vec(k.e), direction: vec(k.d) }, { a: vec(k.a), b: vec(k.b), c: vec(k.c) }, opts, tr);
      if (tr.invalid !== undefined) continue;
      const want = ref(ρ, k);
      const nan = NaN;
      const got = {
        beta: tr.beta,
        gamma: tr.gamma,
        alpha: tr.alpha,
        tPlane: tr.tPlane,
        det: tr.det,
        frontFace: tr.frontFace,
        culled: tr.culled,
        t: tr.t,
        ...(want.cramer
          ? {
              cramer: { a: tr.a, b: tr.b, c: tr.c, d: tr.d, e: tr.e, f: tr.f, g: tr.g, h: tr.h },
              cramer2: { i: tr.i, j: tr.j, k: tr.k, l: tr.l, M: tr.M },
            }
          : {}),
      };
      if (!want.cramer) expect.soft(tr.M).toBe(nan); // Shirley's entries are cramer's alone
      const same = (x: unknown, y: unknown): boolean =>
        typeof x === 'object' && x !== null
          ? Object.keys(x).every((q) => same((x as never)[q], (y as never)[q]))
          : Object.is(x, y);
      if (!same(want, got)) expect(got, JSON.stringify(k)).toEqual(want);
      intersectTriangles(new Float64Array([...k.e, ...k.d]), new Float64Array([...k.a, ...k.b, ...k.c]), one, opts);
      const wantT = Number.isNaN(want.t) ? Infinity : want.t;
      if (!Object.is(one[0], wantT)) expect(one[0], `batch ${JSON.stringify(k)}`).toBe(wantT);
      compared++;
      if (tr.hit) hits++;
      if (tr.culled) culled++;
    }
    expect(compared).toBeGreaterThan(0.9 * TRIANGLES.length);
    expect(hits).toBeGreaterThan(0.1 * compared);
    expect(culled).toBeGreaterThan(0);
  });
});
