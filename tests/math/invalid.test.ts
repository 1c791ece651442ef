// Bad input for every method and precision (the registry's): no throw, hit
// false, `invalid` says why, and the batch kernels miss on the same inputs.
// Bad options (an unknown method or precision, or a combination that does
// not exist) are programming errors: a RangeError naming the choices.
import { describe, expect, test } from 'vitest';
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  methodsOf,
  precisionsOf,
  REASONS,
  traceSphere,
  traceTriangle,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../../src/math';
import { prng } from '../../src/bench/scene';
import { F64, mollerTrumboreRef, type V3 } from './reference';

/** Every method × precision that exists, for traces. */
const sphereVariants = methodsOf('sphere').flatMap((m) => precisionsOf('sphere', m).map((p) => [m, p] as const));
const triangleVariants = methodsOf('triangle').flatMap((m) => precisionsOf('triangle', m).map((p) => [m, p] as const));
const bad = [NaN, Infinity, -Infinity];

// A valid ray–sphere pair that hits: ox..dz, cx, cy, cz, r.
const goodSphere = [0, 0, 5, 0, 0, -1, 0, 0, 0, 1];
// A valid ray–triangle pair that hits: ox..dz, ax..cz.
const goodTri = [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 0, 0, 0, 1, 0];

function sphereFrom(x: number[]) {
  return {
    ray: { origin: { x: x[0], y: x[1], z: x[2] }, direction: { x: x[3], y: x[4], z: x[5] } },
    sphere: { center: { x: x[6], y: x[7], z: x[8] }, radius: x[9] },
  };
}
function triFrom(x: number[]) {
  const p = (i: number) => ({ x: x[i], y: x[i + 1], z: x[i + 2] });
  return { ray: { origin: p(0), direction: p(3) }, tri: { a: p(6), b: p(9), c: p(12) } };
}

// Every coordinate replaced by every non-finite value.
const sphereNonFinite = goodSphere.flatMap((_, i) =>
  bad.map((b) => ({
    name: `input ${i} = ${b}`,
    x: goodSphere.map((g, j) => (j === i ? b : g)),
    why: /NaN or infinite/,
  })),
);
const sphereOther = [
  { name: 'zero direction', x: [0, 0, 5, 0, 0, 0, 0, 0, 0, 1], why: /zero vector/ },
  { name: 'negative radius', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, -1], why: /positive/ },
  { name: 'zero radius', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, 0], why: /positive/ },
];

test("the variants are the registry's: every method, float32 only where it exists", () => {
  expect(sphereVariants.map((v) => v.join(' '))).toEqual([
    'textbook float64',
    'textbook float32',
    'stable float64',
    'stable float32',
    'robust float64',
    'exact float64',
  ]);
  expect(triangleVariants).toHaveLength(8);
});

describe.each(sphereVariants)('sphere, invalid input (%s, %s)', (method, precision) => {
  test.each([...sphereNonFinite, ...sphereOther])('$name', ({ x, why }) => {
    const { ray, sphere } = sphereFrom(x);
    const tr = traceSphere(ray, sphere, { method, precision });
    expect(tr.hit).toBe(false);
    expect(tr.t).toBeNaN();
    expect(tr.invalid).toMatch(why);
  });
});

test('sphere: d·d outside the double range is invalid for double methods, fine for exact and robust', () => {
  const tiny = sphereFrom([0, 0, 5, 0, 0, -1e-200, 0, 0, 0, 1]);
  expect(traceSphere(tiny.ray, tiny.sphere, { method: 'stable' }).invalid).toMatch(/double range/);
  for (const method of ['exact', 'robust'] as const) {
    const ex = traceSphere(tiny.ray, tiny.sphere, { method });
    expect(ex.invalid).toBeUndefined();
    expect(ex.hit).toBe(true);
    // t = 4 in units of d, d = 1e-200: t = 4e200 correctly rounded
    expect(ex.t).toBe(4e200);
  }
  const rays = new Float64Array([0, 0, 5, 0, 0, -1e-200]),
    spheres = new Float64Array([0, 0, 0, 1]),
    out = new Float64Array(1);
  expect(intersectSpheres(rays, spheres, out, { method: 'robust' })).toBe(1);
  expect(out[0]).toBe(4e200);
});

const triNonFinite = goodTri.flatMap((_, i) =>
  bad.map((b) => ({ name: `input ${i} = ${b}`, x: goodTri.map((g, j) => (j === i ? b : g)), why: /NaN or infinite/ })),
);
const triOther = [
  { name: 'zero direction', x: [0.25, 0.25, 2, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0], why: /zero vector/ },
  { name: 'collinear vertices', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 2, 3, 2, 4, 6], why: /degenerate/ },
  { name: 'a = b', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 1, 0], why: /degenerate/ },
  { name: 'b = c', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1, 0, 0, 1, 0, 0], why: /degenerate/ },
  { name: 'all three equal', x: [0.25, 0.25, 2, 0, 0, -1, 1, 1, 1, 1, 1, 1, 1, 1, 1], why: /degenerate/ },
];

describe.each(triangleVariants)('triangle, invalid input (%s, %s)', (method, precision) => {
  test.each([...triNonFinite, ...triOther])('$name', ({ x, why }) => {
    const { ray, tri } = triFrom(x);
    const tr = traceTriangle(ray, tri, { method, precision });
    expect(tr.hit).toBe(false);
    expect(tr.t).toBeNaN();
    expect(tr.invalid).toMatch(why);
  });
});

test('bad t ranges are invalid', () => {
  const { ray, sphere } = sphereFrom(goodSphere);
  for (const [tMin, tMax] of [
    [NaN, 1],
    [0, NaN],
    [2, 1],
    [Infinity, Infinity],
  ])
    expect(traceSphere(ray, sphere, { tMin, tMax }).invalid).toMatch(/tMin/);
});

const unitTri = { a: { x: 0, y: 0, z: 0 }, b: { x: 1, y: 0, z: 0 }, c: { x: 0, y: 1, z: 0 } };

test('an unknown method or precision, or a combination that does not exist, throws a RangeError naming the choices', () => {
  const { ray, sphere } = sphereFrom(goodSphere);
  const sm = (o: object) => () => traceSphere(ray, sphere, o);
  const tm = (o: object) => () => traceTriangle(ray, unitTri, o);
  expect(sm({ method: 'magic' })).toThrow(RangeError);
  expect(sm({ method: 'magic' })).toThrow(/unknown sphere method 'magic' \(one of textbook, stable, robust, exact\)/);
  expect(sm({ precision: 'float64x' })).toThrow(/unknown precision 'float64x' \(one of float64, float32\)/);
  expect(sm({ method: 'robust', precision: 'float32' })).toThrow(
    /'robust' has no float32 version \(it exists in float64\)/,
  );
  expect(sm({ method: 'exact', precision: 'float32' })).toThrow(RangeError);
  expect(tm({ method: 'robust', precision: 'float32' })).toThrow(/'robust' has no float32 version/);
  expect(tm({ method: 'mollertrumbore' })).toThrow(
    /unknown triangle method 'mollertrumbore' \(one of cramer, moller-trumbore, watertight, robust, exact\)/,
  );
  // a prototype key is not a method, and neither is an object that reads as one
  expect(sm({ method: 'toString' })).toThrow(/unknown sphere method/);
  expect(sm({ method: { toString: () => 'stable' } })).toThrow(RangeError);
  expect(tm({ method: new String('cramer') })).toThrow(RangeError);
  // the registry's lookups: an unknown method has no precisions
  expect(precisionsOf('sphere', 'magic')).toEqual([]);
  expect(precisionsOf('triangle', 'toString')).toEqual([]);
  expect(precisionsOf('sphere', 'stable')).toEqual(['float64', 'float32']);
  const rays = new Float64Array(goodSphere.slice(0, 6)),
    spheres = new Float64Array(goodSphere.slice(6)),
    tris = new Float64Array(goodTri.slice(6)),
    out = new Float64Array(1);
  const bs = (o: object) => () => intersectSpheres(rays, spheres, out, o as SphereBatchOptions);
  const bt = (o: object) => () => intersectTriangles(rays, tris, out, o as TriangleBatchOptions);
  expect(bs({ method: 'stabel' })).toThrow(/unknown sphere method 'stabel' \(one of textbook, stable, robust\)/);
  expect(bs({ method: 'exact' })).toThrow(/no batch kernel: 'exact'/);
  expect(bs({ precision: 'float16' })).toThrow(/unknown precision 'float16'/);
  expect(bs({ method: 'robust', precision: 'float32' })).toThrow(/no float32 version/);
  expect(bt({ method: 'robust', precision: 'float32' })).toThrow(/no float32 version/);
  expect(bt({ method: 'exact' })).toThrow(RangeError);
  expect(bt({ method: 'cramer ' })).toThrow(/unknown triangle method/);
  // the same batch call with a real method hits
  expect(bs({ method: 'stable' })()).toBe(1);
});

test("beyond float32's range: valid as doubles, invalid once rounded to float32", () => {
  const huge = sphereFrom([0, 0, 1e39, 0, 0, -1, 0, 0, 0, 1]);
  expect(traceSphere(huge.ray, huge.sphere, { precision: 'float32' }).invalid).toMatch(/float32 range/);
  expect(traceSphere(huge.ray, huge.sphere).invalid).toBeUndefined();
});

// Inputs valid as doubles that float32 cannot hold: a coordinate beyond
// 3.4e38, d·d underflowing to 0 in float32 (|d| = 1e-25), a radius that
// rounds to 0.
const sphere32 = [
  { name: 'centre beyond float32', x: [0, 0, 5, 0, 0, -1, 0, 0, 1e39, 1], why: /float32 range/ },
  { name: 'd·d underflows', x: [0, 0, 5, 0, 0, -1e-25, 0, 0, 0, 1], why: /float32 range/ },
  { name: 'radius rounds to 0', x: [0, 0, 5, 0, 0, -1, 0, 0, 0, 1e-50], why: /positive/ },
];
const tri32 = [
  { name: 'vertex beyond float32', x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, -1e39, 1, 0, 0, 0, 1, 0], why: /float32 range/ },
  { name: 'direction rounds to 0', x: [0.25, 0.25, 2, 0, 0, -1e-50, 0, 0, 0, 1, 0, 0, 0, 1, 0], why: /zero vector/ },
  {
    name: 'degenerate once rounded',
    // (b − a) × (c − a) = (0, 0, 1e-50): nonzero in doubles, 0 in float32
    x: [0.25, 0.25, 2, 0, 0, -1, 0, 0, 0, 1e-25, 0, 0, 0, 1e-25, 0],
    why: /degenerate/,
  },
  {
    // (b − a) × (c − a) = (0, 0, 1e-46) underflows to 0 in float32 while |d| = 1e20 keeps the
    // determinant normal: without float32's degenerate test the kernels would hit it at t = 0
    name: 'degenerate once rounded, with a hit to lose',
    x: [2.5e-24, 2.5e-24, 1, 0, 0, -1e20, 0, 0, 0, 1e-23, 0, 0, 0, 1e-23, 0],
    why: /degenerate/,
  },
];

describe.each(sphereVariants.filter(([, p]) => p === 'float32'))('float32-only invalid input (%s)', (method) => {
  test.each(sphere32)('$name', ({ x, why }) => {
    const { ray, sphere } = sphereFrom(x);
    expect(traceSphere(ray, sphere, { method }).invalid).toBeUndefined();
    const tr = traceSphere(ray, sphere, { method, precision: 'float32' });
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(why);
  });
});

describe.each(triangleVariants.filter(([, p]) => p === 'float32'))('float32-only invalid input (%s)', (method) => {
  test.each(tri32)('$name', ({ x, why }) => {
    const { ray, tri } = triFrom(x);
    const tr = traceTriangle(ray, tri, { method, precision: 'float32' });
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(why);
  });
});

describe('batch kernels miss on every invalid input', () => {
  test.each(batchCombinations('sphere').map((c) => [c.method, c.precision] as const))(
    'spheres (%s, %s)',
    (method, precision) => {
      const all = [
        ...sphereNonFinite,
        ...sphereOther,
        ...(method === 'robust' ? [] : [{ x: [0, 0, 5, 0, 0, -1e-200, 0, 0, 0, 1] }]),
        ...(precision === 'float32' ? sphere32 : []),
      ];
      const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
      const spheres = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
      const out = new Float64Array(all.length);
      const opts = { method, precision } as SphereBatchOptions;
      expect(intersectSpheres(rays, spheres, out, opts)).toBe(0);
      expect([...out].every((t) => t === Infinity)).toBe(true);
      // each one alone, and beside the valid pair (which hits)
      for (const { x } of all) {
        const r2 = new Float64Array([...x.slice(0, 6), ...goodSphere.slice(0, 6)]),
          s2 = new Float64Array([...x.slice(6), ...goodSphere.slice(6)]),
          o2 = new Float64Array(2);
        expect(intersectSpheres(r2, s2, o2, opts), `${x}`).toBe(1);
        expect(o2[0]).toBe(Infinity);
        expect(o2[1]).toBe(4);
      }
    },
  );
  test.each(batchCombinations('triangle').map((c) => [c.method, c.precision] as const))(
    'triangles (%s, %s)',
    (method, precision) => {
      const all = [...triNonFinite, ...triOther, ...(precision === 'float32' ? tri32 : [])];
      const rays = new Float64Array(all.flatMap(({ x }) => x.slice(0, 6)));
      const tris = new Float64Array(all.flatMap(({ x }) => x.slice(6)));
      const out = new Float64Array(all.length);
      for (const cullBackfaces of [false, true]) {
        const opts = { method, precision, cullBackfaces } as TriangleBatchOptions;
        expect(intersectTriangles(rays, tris, out, opts)).toBe(0);
        expect([...out].every((t) => t === Infinity)).toBe(true);
      }
    },
  );
});

// Seeded random configurations that hit, each spoilt at 1 to 3 random input
// positions with NaN, +∞ or −∞ (or the direction zeroed, or the triangle
// made exactly degenerate): the kernels check only what NaN and ±∞ do not
// already make a miss, so every such input must still miss.
describe('batch kernels miss on randomly spoilt inputs', () => {
  const rnd = prng(99);
  const u = (a: number, b: number) => a + (b - a) * rnd();
  const N = 4000;
  const spoil = (x: number[], from: number) => {
    const y = [...x];
    const kind = rnd();
    if (kind < 0.1) y[3] = y[4] = y[5] = 0;
    else {
      const count = 1 + Math.floor(3 * rnd());
      for (let c = 0; c < count; c++) y[from + Math.floor(rnd() * (y.length - from))] = bad[Math.floor(3 * rnd())];
    }
    return y;
  };
  const sphereCases: number[][] = [],
    triCases: number[][] = [];
  for (let q = 0; q < N; q++) {
    const c = [u(-5, 5), u(-5, 5), u(-5, 5)],
      R = u(0.5, 3);
    const e = [u(-20, 20), u(-20, 20), u(-20, 20)];
    const d = c.map((ck, k) => (ck + u(-0.5, 0.5) * R - e[k]) * u(0.1, 3));
    sphereCases.push(spoil([...e, ...d, ...c, R], 0));
    const a = [u(-5, 5), u(-5, 5), u(-5, 5)];
    const b = a.map((x) => x + u(-3, 3)),
      cc = a.map((x) => x + u(-3, 3));
    const beta = u(0.1, 0.4),
      gamma = u(0.1, 0.4);
    const p = [0, 1, 2].map((k) => a[k] + beta * (b[k] - a[k]) + gamma * (cc[k] - a[k]));
    const o = [u(-20, 20), u(-20, 20), u(-20, 20)];
    let x = [...o, ...p.map((pk, k) => pk - o[k]), ...a, ...b, ...cc];
    if (rnd() < 0.3) {
      // collinear: b − a = s·v and c − a = t·v with v, s, t tenths (not exact in binary), kept when
      // validate.ts's cross product is exactly 0 and the ray aims at the segment: the determinant
      // often rounds to nonzero, and without the degenerate test such a triangle is hit
      const v = [0, 0, 0].map(() => Math.round(u(-8, 8)) / 10);
      const s1 = Math.round(u(1, 9)) / 10,
        s2 = -Math.round(u(1, 9)) / 10;
      const b2 = a.map((ak, k) => ak + s1 * v[k]),
        c2 = a.map((ak, k) => ak + s2 * v[k]);
      const q2 = a.map((ak, k) => ak + 0.01 * (b2[k] - ak) + 0.01 * (c2[k] - ak));
      x = [...o, ...q2.map((qk, k) => qk - o[k]), ...a, ...b2, ...c2];
    } else x = spoil(x, 0);
    triCases.push(x);
  }
  // The cases the trace calls invalid for this method and precision: the batch must miss on each.
  test.each(batchCombinations('sphere').map((c) => [c.method, c.precision] as const))(
    'spheres (%s, %s)',
    (method, precision) => {
      const opts = { method, precision } as SphereBatchOptions;
      const bad = sphereCases.filter((x) => traceSphere(sphereFrom(x).ray, sphereFrom(x).sphere, opts).invalid);
      expect(bad.length).toBeGreaterThan(0.8 * N);
      const out = new Float64Array(bad.length);
      intersectSpheres(
        new Float64Array(bad.flatMap((x) => x.slice(0, 6))),
        new Float64Array(bad.flatMap((x) => x.slice(6))),
        out,
        opts,
      );
      expect(bad.filter((_, q) => out[q] !== Infinity)).toEqual([]);
    },
  );
  test.each(batchCombinations('triangle').map((c) => [c.method, c.precision] as const))(
    'triangles (%s, %s)',
    (method, precision) => {
      const opts = { method, precision } as TriangleBatchOptions;
      const bad = triCases.filter((x) => traceTriangle(triFrom(x).ray, triFrom(x).tri, opts).invalid);
      expect(bad.length).toBeGreaterThan(0.6 * N);
      const out = new Float64Array(bad.length);
      intersectTriangles(
        new Float64Array(bad.flatMap((x) => x.slice(0, 6))),
        new Float64Array(bad.flatMap((x) => x.slice(6))),
        out,
        opts,
      );
      expect(bad.filter((_, q) => out[q] !== Infinity)).toEqual([]);
    },
  );
  test('some degenerate cases would be hit without the degenerate test (the test has teeth)', () => {
    const degenerate = triCases.filter(
      (x) => traceTriangle(triFrom(x).ray, triFrom(x).tri, { method: 'moller-trumbore' }).invalid === REASONS[5],
    );
    expect(degenerate.length).toBeGreaterThan(100);
    // the reference evaluator has no validity test: it hits some of them
    const hitAnyway = degenerate.filter((x) => {
      const [e, d, a, b, c] = [0, 3, 6, 9, 12].map((i) => x.slice(i, i + 3) as V3);
      return !Number.isNaN(mollerTrumboreRef(F64, { e, d, a, b, c, tMin: 0, tMax: Number.MAX_VALUE, cull: false }).t);
    });
    expect(hitAnyway.length).toBeGreaterThan(2);
  });
  test('the unspoilt configurations hit (the test has teeth)', () => {
    // the same generators without spoiling: nearly all hit
    const r2 = prng(98);
    let hitsS = 0;
    for (let q = 0; q < 200; q++) {
      const c = [0, 0, 0].map(() => -5 + 10 * r2()),
        R = 0.5 + 2.5 * r2();
      const e = [0, 0, 0].map(() => -20 + 40 * r2());
      const d = c.map((ck, k) => ck + (r2() - 0.5) * R - e[k]);
      const out = new Float64Array(1);
      hitsS += intersectSpheres(new Float64Array([...e, ...d]), new Float64Array([...c, R]), out);
    }
    expect(hitsS).toBeGreaterThan(190);
  });
});
