// Edge cases in every lane of the generated batch loops. The generator unrolls
// each batch loop ×4 (build/gen-kernels.ts, `// unroll 4`) and writes a
// remainder loop, so each line of a template becomes four lanes and a tail:
// a case must reach each of them, not only lane 0. Mutation testing of
// sphere32.ts found lanes 1 and 2 never saw a non-positive radius, and no
// lane saw a root exactly at tMin or tMax (docs/mutation.md). Batches of 11
// identical rays cover two unrolled passes and a tail of three (and, for
// watertight, unrolled ×2, five passes and a tail of one).
import { describe, expect, test } from 'vitest';
import {
  batchCombinations,
  infoOf,
  intersectSpheres,
  intersectTriangles,
  type SphereBatchOptions,
  type TriangleBatchOptions,
  type TriangleOptions,
  traceTriangle,
  vec3,
} from '../../src/math';

const N = 11;

/** N copies of one ray and sphere, through the batch; every t. */
function batch(ray: number[], sphere: number[], options: SphereBatchOptions): number[] {
  const rays = new Float64Array(6 * N),
    spheres = new Float64Array(4 * N),
    out = new Float64Array(N).fill(-1);
  for (let k = 0; k < N; k++) {
    rays.set(ray, 6 * k);
    spheres.set(sphere, 4 * k);
  }
  const hits = intersectSpheres(rays, spheres, out, options);
  expect(hits).toBe([...out].filter((t) => t !== Infinity).length);
  return [...out];
}

const sphereBatch = batchCombinations('sphere').map(
  (c) => [c.method as SphereBatchOptions['method'], c.precision] as const,
);

// e = (0, 0, 5), d = (0, 0, −1) against the unit sphere at the origin: A = 1,
// B = −10, C = 24, B² − 4AC = 4, roots 4 and 6 — exact in float32 and float64.
const e = [0, 0, 5, 0, 0, -1];
const unit = [0, 0, 0, 1];

describe.each(sphereBatch)('sphere %s %s, every lane', (method, precision) => {
  test('a root exactly at tMin is taken, not skipped for the far one', () => {
    expect(batch(e, unit, { method, precision, tMin: 4 })).toEqual(Array(N).fill(4));
  });
  test('a root exactly at tMax is a hit', () => {
    expect(batch(e, unit, { method, precision, tMin: 0, tMax: 4 })).toEqual(Array(N).fill(4));
  });
  test('just inside tMin the far root is taken', () => {
    expect(batch(e, unit, { method, precision, tMin: 4.5 })).toEqual(Array(N).fill(6));
  });
  test('a negative radius misses, though R² is that of a sphere the ray crosses', () => {
    expect(batch(e, [0, 0, 0, -1], { method, precision })).toEqual(Array(N).fill(Infinity));
  });
  test('a zero radius misses, though the ray passes through the centre (B² − 4AC = 0)', () => {
    expect(batch(e, [0, 0, 0, 0], { method, precision })).toEqual(Array(N).fill(Infinity));
  });
  test('tangent at the origin (h = 0, B² − 4AC = 0; stable: q = 0): a hit at t = 0', () => {
    // textbook gives −0 here ((−B − √0)/2A with B = +0); stable's q = 0 case gives +0
    const zero = method === 'textbook' ? -0 : 0;
    expect(batch([1, 0, 0, 0, 0, -1], unit, { method, precision, tMin: 0 })).toEqual(Array(N).fill(zero));
  });
  test('tMax below the near root: a miss, though both roots (4, 6) are real and past tMin', () => {
    expect(batch(e, unit, { method, precision, tMin: 0, tMax: 3.5 })).toEqual(Array(N).fill(Infinity));
  });
  test('the origin on the sphere, the ray leaving it: the root at the origin is +0, not −0', () => {
    // e = (1, 0, 0), d = (1, 0, 0): C = 0, roots −2 and 0. Stable's q = −(h + √·)
    // is −2 < 0, so C/q is −0; the kernels add +0 to read it as +0, as
    // textbook's (−B + √(B² − 4AC))/2A = (−2 + 2)/2 gives it. toEqual tells −0 from +0.
    const t = batch([1, 0, 0, 1, 0, 0], unit, { method, precision, tMin: 0 });
    expect(t).toEqual(Array(N).fill(0));
    expect(t.every((x) => Object.is(x, 0))).toBe(true);
  });
  test("a tangent at the scale of stable's filter floors: a hit at t = 2^(p − a), not ruled out", () => {
    // e = (−2^p, R, 0), d = (2^a, 0, 0), R = 2^(p−2), centre 0: h = −2^(a+p),
    // A = 2^(2a), C = 2^(2p) (R² cancels exactly), so h² − AC = 0 exactly and
    // the double root is −h/A = 2^(p−a). Chosen so that A·|f|²·slack in stable's
    // pass-1 bound (sphere.ts) is below its floor TINY while A exceeds TINY_A:
    // float64 a = −200, p = −228 (A·|f|²·2⁻⁴⁷ ≈ 2⁻⁹⁰³ < 2⁻⁹⁰⁰); float32 a = −10,
    // p = −12 (≈ 2⁻⁶² < 2⁻⁶⁰). The bound's floors, A·TINY + TINY, must then
    // both be added: with one subtracted it turns negative and the filter rules
    // out this ray with D = 0.
    const [a, p] = precision === 'float32' ? [-10, -12] : [-200, -228];
    const R = 2 ** (p - 2);
    const t = batch([-(2 ** p), R, 0, 2 ** a, 0, 0], [0, 0, 0, R], { method, precision, tMin: 0 });
    expect(t).toEqual(Array(N).fill(2 ** (p - a)));
  });
});

/** N copies of one ray and triangle, through the batch; every t. */
function batchTri(ray: number[], tri: number[], options: TriangleBatchOptions): number[] {
  const rays = new Float64Array(6 * N),
    tris = new Float64Array(9 * N),
    out = new Float64Array(N).fill(-1);
  for (let k = 0; k < N; k++) {
    rays.set(ray, 6 * k);
    tris.set(tri, 9 * k);
  }
  const hits = intersectTriangles(rays, tris, out, options);
  expect(hits).toBe([...out].filter((t) => t !== Infinity).length);
  return [...out];
}

const triangleBatch = batchCombinations('triangle').map(
  (c) => [c.method as TriangleBatchOptions['method'], c.precision] as const,
);

// The triangle a = (0, 0, 0), b = (1, 0, 0), c = (0, 1, 0) in the plane z = 0,
// and rays straight down from (x, y, 1), d = (0, 0, −1): t = 1, β = x and
// γ = y, every step exact in float32 and float64 for these x, y.
const T = [0, 0, 0, 1, 0, 0, 0, 1, 0];
const down = (x: number, y: number) => [x, y, 1, 0, 0, -1];
const all = (t: number) => Array(N).fill(t);

describe.each(triangleBatch)('triangle %s %s, every lane', (method, precision) => {
  const o = { method, precision };
  test('inside (β = γ = ¼): a hit at t = 1', () => {
    expect(batchTri(down(0.25, 0.25), T, o)).toEqual(all(1));
  });
  // The edges' midpoints and the vertices (β = 0, γ = 0, β + γ = 1, both 0), met
  // from above (the front face) and from below (the back face: every edge function ≤ 0).
  test.each([
    ['above', 1],
    ['below', -1],
  ])('on the edges and at the vertices, from %s: hits', (_, z) => {
    for (const [x, y] of [
      [0, 0.5],
      [0.5, 0],
      [0.5, 0.5],
      [0, 0],
      [1, 0],
      [0, 1],
    ])
      expect(batchTri([x, y, z, 0, 0, -z], T, o), `(${x}, ${y})`).toEqual(all(1));
  });
  test('just outside each edge (2⁻¹⁰ past it): misses', () => {
    const j = 2 ** -10;
    for (const [x, y] of [
      [-j, 0.5],
      [0.5, -j],
      [0.5 + j, 0.5],
    ])
      expect(batchTri(down(x, y), T, o), `(${x}, ${y})`).toEqual(all(Infinity));
  });
  test('t exactly at tMin and at tMax is a hit; past either, a miss', () => {
    const r = down(0.25, 0.25);
    expect(batchTri(r, T, { ...o, tMin: 1 })).toEqual(all(1));
    expect(batchTri(r, T, { ...o, tMin: 0, tMax: 1 })).toEqual(all(1));
    expect(batchTri(r, T, { ...o, tMin: 1 + 2 ** -10 })).toEqual(all(Infinity));
    expect(batchTri(r, T, { ...o, tMin: 0, tMax: 1 - 2 ** -10 })).toEqual(all(Infinity));
  });
  test('the origin on the triangle, the ray leaving it from either side: t is +0, not −0', () => {
    // t's numerator is ±0 and the determinant's sign decides the quotient's:
    // Möller–Trumbore forms −0 for d = (0, 0, 1) (det = −1, e2·q = +0). Every
    // kernel adds +0 to t before it writes it; t − 0 would leave the −0.
    for (const dz of [1, -1]) {
      const t = batchTri([0.25, 0.25, 0, 0, 0, dz], T, { ...o, tMin: 0 });
      expect(t.map((x) => (Object.is(x, -0) ? '-0' : x))).toEqual(all(0));
    }
  });
  test('culling: of the two rays through the same point from either side, exactly one hits', () => {
    const up = [0.25, 0.25, -1, 0, 0, 1];
    expect(batchTri(up, T, o)).toEqual(all(1));
    const culled = [
      batchTri(down(0.25, 0.25), T, { ...o, cullBackfaces: true }),
      batchTri(up, T, { ...o, cullBackfaces: true }),
    ];
    expect(culled.map((ts) => ts[0] === 1)).toContain(true);
    expect(culled.map((ts) => ts[0] === Infinity)).toContain(true);
    for (const ts of culled) expect(new Set(ts).size, 'the same in every lane').toBe(1);
  });
  test('a ray parallel to the plane, above it or in it (M = 0): misses', () => {
    expect(batchTri([0, 0, 1, 1, 0, 0], T, o)).toEqual(all(Infinity));
    expect(batchTri([-1, 0.25, 0, 1, 0, 0], T, o)).toEqual(all(Infinity));
  });
  test('a degenerate triangle (c = b, or all three on a line): misses', () => {
    expect(batchTri(down(0.25, 0.25), [0, 0, 0, 1, 0, 0, 1, 0, 0], o)).toEqual(all(Infinity));
    expect(batchTri(down(0.25, 0), [0, 0, 0, 1, 0, 0, 0.5, 0, 0], o)).toEqual(all(Infinity));
  });
  test('NaN or ∞ in any input coordinate: misses', () => {
    for (let k = 0; k < 15; k++)
      for (const bad of [NaN, Infinity]) {
        const r = down(0.25, 0.25),
          t = [...T];
        if (k < 6) r[k] = bad;
        else t[k - 6] = bad;
        expect(batchTri(r, t, o), `coordinate ${k} = ${bad}`).toEqual(all(Infinity));
      }
  });
});

/** The triple (x, y, z) of each point in a flat list, its axes rotated k times: (z, x, y) for k = 1. */
const rotate = (v: number[], k: number) => v.map((_, i) => v[i - (i % 3) + (((i % 3) + 3 - k) % 3)]);

describe.each(triangleBatch)('triangle %s %s, every lane, every plane', (method, precision) => {
  const o = { method, precision };
  // T and the ray down onto it with the axes rotated: the triangle in the plane
  // x = 0 (normal along x alone), then y = 0. A validity test that ignored one
  // component of the normal would call these triangles degenerate.
  test.each([1, 2])('the triangle in a coordinate plane (rotation %i): a hit at t = 1', (k) => {
    expect(batchTri(rotate(down(0.25, 0.25), k), rotate(T, k), o)).toEqual(all(1));
  });
  // Triangles in the plane z = 0 whose edges make a wrong normal vanish:
  // edges (1, 1, 0) and (1, −1, 0) give n = (0, 0, −2), but a `+` for the `−`
  // in a component 0 (b₁c₂ + b₂c₁ = 0); edges (1, 2, 0) and (2, 1, 0) give
  // n = (0, 0, −3), but b₁c₂ − b₂/c₁ = 0. T's edges, along the axes, catch
  // neither. Each is rotated into the three coordinate planes and met at
  // β = γ = ¼ by rays whose largest component lies along each axis the ray
  // is not parallel to, and from either side, so watertight's sheared frame
  // (kx, ky, kz, swapped or not) sees the normal along each of its axes. Every value is a small dyadic: t = 1 exactly.
  const EDGES = [
    [0, 0, 0, 1, 1, 0, 1, -1, 0],
    [0, 0, 0, 1, 2, 0, 2, 1, 0],
  ];
  const DIRS = [
    [0, 0, -1],
    [0, 0, 1],
    [2, 0, -1],
    [0, 2, -1],
  ];
  test.each([0, 1, 2])('edges that make a wrong normal vanish, rotated %i times: batch and trace hit at t = 1', (k) => {
    for (const base of EDGES)
      for (const dir of DIRS) {
        const tri = rotate(base, k);
        const target = [0, 1, 2].map((c) => (tri[3 + c] + tri[6 + c]) / 4);
        const d = rotate(dir, k);
        const ray = [...target.map((x, c) => x - d[c]), ...d];
        const what = `triangle ${tri.join(' ')}, ray ${ray.join(' ')}`;
        expect(batchTri(ray, tri, o), what).toEqual(all(1));
        const p = (i: number) => vec3(tri[i], tri[i + 1], tri[i + 2]);
        const tr = traceTriangle(
          { origin: vec3(ray[0], ray[1], ray[2]), direction: vec3(ray[3], ray[4], ray[5]) },
          { a: p(0), b: p(3), c: p(6) },
          o,
        );
        expect([tr.hit, tr.t], what).toEqual([true, 1]);
      }
  });
  // Off the origin: a = (0, 1, 0), b = (1, 1, 0), c = (1, 3, 0), edges (1, 0, 0)
  // and (1, 2, 0), n = (0, 0, 2). A `+` for the `−` in b_y − a_y would make the
  // first edge (1, 2, 0), parallel to the second: a normal of 0, "degenerate".
  // Met from below (d = (0, 0, 1): watertight's frame is x, y, z unswapped) at
  // β = 3/8, γ = 1/4, t = 1.
  test('a triangle off the origin whose edges a wrong b − a would make parallel: a hit at t = 1', () => {
    expect(batchTri([0.625, 1.5, -1, 0, 0, 1], [0, 1, 0, 1, 1, 0, 1, 3, 0], o)).toEqual(all(1));
  });
});

// watertight float32's double fallback (Woop et al.): an edge function that
// rounds to exactly 0 in float32 is recomputed in double, where its sign is
// exact. Here U (the edge b–c) rounds to 0 while V and W do not, and its exact
// sign puts the ray just outside: a miss. Without the fallback, U = 0 reads as
// on the edge, a hit at t ≈ 2. Found by search (random float32 triangles, rays
// through points near b–c; V or W = 0 cases are met by the fuzzing already).
describe('triangle watertight float32, every lane: float32 rounding cases found by search', () => {
  const W32 = { method: 'watertight', precision: 'float32' } as const;
  /** The trace of one packed ray (ox, oy, oz, dx, dy, dz) and triangle (a, b, c). */
  const traceTri = (ray: number[], tri: number[], options: TriangleOptions) =>
    traceTriangle(
      { origin: vec3(ray[0], ray[1], ray[2]), direction: vec3(ray[3], ray[4], ray[5]) },
      { a: vec3(tri[0], tri[1], tri[2]), b: vec3(tri[3], tri[4], tri[5]), c: vec3(tri[6], tri[7], tri[8]) },
      options,
    );
  test('U = 0 in float32, U < 0 in double: a miss in every lane, as the trace', () => {
    const tri = [
      -0.814232349395752, -0.5303730964660645, -0.6008349657058716, -0.385475754737854, 0.06890285015106201,
      -0.43434667587280273, -0.4407057762145996, -0.612363338470459, 0.5187592506408691,
    ];
    const ray = [
      -1.9005426168441772, 0.35270199179649353, 0.3160085082054138, 0.7497048377990723, -0.2384657859802246,
      -0.24007940292358398,
    ];
    expect(batchTri(ray, tri, W32)).toEqual(all(Infinity));
    const tr = traceTri(ray, tri, W32);
    expect(tr.hit).toBe(false);
  });
  // Vertices on a line, rounded to float32: (b − a) × (c − a) rounds to exactly
  // 0 in float32 (degenerate, as validate.ts's float32 check says), while the
  // sheared edge functions come out nonzero and of one sign. Without the
  // validity test a hit at t ≈ 2 (found by search, the ray aimed at b).
  test('degenerate in float32 arithmetic, edge functions of one sign: a miss in every lane, as the trace', () => {
    const tri = [
      -0.1293659210205078, -0.029590606689453125, 0.4093952178955078, 0.00038412242429330945, -0.3226264417171478,
      0.7302432060241699, 0.1372736096382141, -0.6317864656448364, 1.068745732307434,
    ];
    const ray = [
      -1.7979214191436768, 0.597608208656311, -0.7180943489074707, 0.8991527557373047, -0.4601173400878906,
      0.7241687774658203,
    ];
    expect(batchTri(ray, tri, W32)).toEqual(all(Infinity));
    const tr = traceTri(ray, tri, W32);
    expect(tr.hit).toBe(false);
    expect(tr.invalid).toMatch(/^degenerate triangle/);
  });
});

// Three vertices with b − a and c − a parallel in float64 arithmetic:
// (b − a) × (c − a) rounds to exactly 0, so validate.ts calls the triangle
// degenerate. Yet the determinant (M, e1·(d × e2), U + V + W) rounds to a
// nonzero value and β, γ (U, V, W) come out with one sign: without the
// validity test each float64 method would report a hit at t ≈ 1 (found by
// search, the ray aimed at the middle vertex). The doubles themselves are not
// collinear (0.1, −0.9 and −1.9 are not), so a method with exact verdicts sees
// a thin triangle and the ray meeting its vertex b at t = 1. Float64 only:
// rounded to float32 the vertices are no longer parallel in its arithmetic.
const COLLINEAR = [2, 1, 0.1, 1.25, 1.75, -0.9, 0.5, 2.5, -1.9];
const AT_B = [3.3, 2.9, -0.4, -2.05, -1.15, -0.5];

describe.each(triangleBatch.filter(([, p]) => p === 'float64'))(
  'triangle %s %s, a degenerate triangle',
  (method, precision) => {
    test('vertices parallel in float64, the determinant nonzero by rounding: a miss in every lane (exact verdicts: vertex b at t = 1)', () => {
      const exactVerdicts = infoOf('triangle', method as string)?.exactVerdicts;
      expect(exactVerdicts).toBeTypeOf('boolean');
      expect(batchTri(AT_B, COLLINEAR, { method, precision })).toEqual(all(exactVerdicts ? 1 : Infinity));
    });
  },
);

// Watertight's axis kz is where |d| is largest, the first of x, y, z on a tie
// (Woop et al.). Choosing the other tied axis is as valid but changes t's last
// bit on these rays (found by search), so the batch must keep the trace's rule
// in every lane.
const TIES: [string, number[], number[]][] = [
  ['|dx| = |dy|', [-0.5, 0.2, -1.2, 1.7, -1.7, 0.1], [-1.1, -1.2, 1.5, 0.7, 0.4, 0.1, 0.1, 0, -1.8]],
  ['|dx| = |dz|', [2.1, -0.2, -2.5, -0.9, -0.4, 0.9], [-1.9, 0.1, -0.3, 1.2, -2, -0.1, 0.8, -1.7, -1.8]],
  ['|dy| = |dz|', [1.4, -0.6, 2.5, -0.4, 1.2, -1.2], [-1.8, -1, -1.3, 0.9, 0.9, 2, 1.8, -1.5, 0]],
  // Found by search (float32 values): in float32 the z axis would give t one
  // float32 step larger (the cases above give the same float32 t either way).
  [
    '|dx| = |dz|, float32 t differs by axis',
    [
      0.2623431086540222, -0.4922674894332886, 0.18033932149410248, -0.3192410469055176, 0.14975246787071228,
      0.3192410469055176,
    ],
    [
      -0.12742562592029572, -0.8067077398300171, 0.8380881547927856, 0.35508155822753906, 0.72245025634765625,
      -0.3661975860595703, -0.8989295959472656, 0.6905078887939453, 0.9642062187194824,
    ],
  ],
];

describe.each(triangleBatch.filter(([m]) => m === 'watertight'))('triangle %s %s, axis ties', (method, precision) => {
  test.each(TIES)("%s: every lane gives the trace's t, bit for bit", (_, ray, tri) => {
    const p = (k: number) => vec3(tri[k], tri[k + 1], tri[k + 2]);
    const tr = traceTriangle(
      { origin: vec3(ray[0], ray[1], ray[2]), direction: vec3(ray[3], ray[4], ray[5]) },
      { a: p(0), b: p(3), c: p(6) },
      { method, precision },
    );
    expect(tr.hit).toBe(true);
    expect(batchTri(ray, tri, { method, precision })).toEqual(all(tr.t));
  });
});

// The batch tests min(rays, primitives, out.length) pairs (batch.ts). With
// out shorter than the rays, a loop that ran one pair too far would test the
// extra ray: its write past out's end is dropped, but it would count a hit.
describe.each(triangleBatch)('triangle %s %s, out shorter than the rays', (method, precision) => {
  test('N + 1 rays that all hit, out of length N: N hits, out all t = 1', () => {
    const rays = new Float64Array(6 * (N + 1)),
      tris = new Float64Array(9 * (N + 1)),
      out = new Float64Array(N);
    for (let k = 0; k <= N; k++) {
      rays.set(down(0.25, 0.25), 6 * k);
      tris.set(T, 9 * k);
    }
    expect(intersectTriangles(rays, tris, out, { method, precision })).toBe(N);
    expect([...out]).toEqual(all(1));
  });
});

describe.each(sphereBatch)('sphere %s %s, out shorter than the rays', (method, precision) => {
  test('N + 1 rays that all hit, out of length N: N hits, out all t = 4', () => {
    const rays = new Float64Array(6 * (N + 1)),
      spheres = new Float64Array(4 * (N + 1)),
      out = new Float64Array(N);
    for (let k = 0; k <= N; k++) {
      rays.set(e, 6 * k);
      spheres.set(unit, 4 * k);
    }
    expect(intersectSpheres(rays, spheres, out, { method, precision })).toBe(N);
    expect([...out]).toEqual(Array(N).fill(4));
  });
});
