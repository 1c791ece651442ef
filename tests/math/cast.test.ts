// castRays: each ray's nearest hit is the one traceSphere/traceTriangle report
// on that ray, bit for bit (t, which primitive, β, γ), for every method ×
// precision with a kernel; hand-worked pixels; bad input never hits.
import { describe, expect, test } from 'vitest';
import {
  castCombinations,
  castRays,
  createCastHits,
  createCastScratch,
  createSphereTrace,
  createTriangleTrace,
  traceSphere,
  traceTriangle,
  type CastHits,
  type CastOptions,
  type CastScene,
} from '../../src/math';
import { robustBarycentricCount } from '../../src/math/cast';
import {
  DEFAULT_HEIGHT,
  DEFAULT_WIDTH,
  cameraBasis,
  createCamera,
  fillPixelRays,
  sceneMiddle,
} from '../../src/eye/camera';
import { prng } from '../../src/bench/scene';
import { defaultState } from '../../src/state/state';
import { show } from './helpers';
import { scaled } from '../profile';

/** Every method × precision that has a batch kernel (robust has no float32 one). */
const COMBOS = castCombinations();

const sTrace = createSphereTrace();
const tTrace = createTriangleTrace();

/** The nearest hit of ray k by tracing every primitive, lower index first on ties. */
function byTrace(rays: Float64Array, k: number, scene: CastScene, o: CastOptions) {
  const i = 6 * k;
  const ray = {
    origin: { x: rays[i], y: rays[i + 1], z: rays[i + 2] },
    direction: { x: rays[i + 3], y: rays[i + 4], z: rays[i + 5] },
  };
  let t = Infinity,
    prim = -1,
    beta = NaN,
    gamma = NaN;
  const nS = scene.spheres.length / 4;
  const opts = { precision: o.precision, tMin: o.tMin, tMax: o.tMax };
  for (let q = 0; q < nS; q++) {
    const s = scene.spheres.subarray(4 * q, 4 * q + 4);
    const tr = traceSphere(
      ray,
      { center: { x: s[0], y: s[1], z: s[2] }, radius: s[3] },
      { ...opts, method: o.sphereMethod },
      sTrace,
    );
    if (tr.hit && tr.t < t) {
      t = tr.t;
      prim = q;
    }
  }
  for (let q = 0; q < scene.triangles.length / 9; q++) {
    const p = scene.triangles.subarray(9 * q, 9 * q + 9);
    const tr = traceTriangle(
      ray,
      { a: { x: p[0], y: p[1], z: p[2] }, b: { x: p[3], y: p[4], z: p[5] }, c: { x: p[6], y: p[7], z: p[8] } },
      { ...opts, method: o.triangleMethod, cullBackfaces: o.cullBackfaces },
      tTrace,
    );
    if (tr.hit && tr.t < t) {
      t = tr.t;
      prim = nS + q;
      beta = tr.beta;
      gamma = tr.gamma;
    }
  }
  return { t, prim, beta, gamma };
}

/** Asserts every ray's cast result equals the traces' bit for bit; returns how many hit each primitive kind. */
function expectSameAsTraces(rays: Float64Array, scene: CastScene, hits: CastHits, o: CastOptions, label: string) {
  const n = rays.length / 6;
  let mismatches = 0;
  let first = '';
  let sphereHits = 0,
    triangleHits = 0;
  const nS = scene.spheres.length / 4;
  for (let k = 0; k < n; k++) {
    const want = byTrace(rays, k, scene, o);
    const ok =
      Object.is(hits.t[k], want.t) &&
      hits.primitive[k] === want.prim &&
      Object.is(hits.beta[k], want.beta) &&
      Object.is(hits.gamma[k], want.gamma);
    if (!ok) {
      if (mismatches++ === 0)
        first = `${label} ray ${k} ${show([...rays.subarray(6 * k, 6 * k + 6)])}: cast ${show({
          t: hits.t[k],
          prim: hits.primitive[k],
          beta: hits.beta[k],
          gamma: hits.gamma[k],
        })} trace ${show(want)}`;
    }
    if (want.prim >= nS) triangleHits++;
    else if (want.prim >= 0) sphereHits++;
  }
  expect(mismatches, first).toBe(0);
  return { sphereHits, triangleHits };
}

function defaultImage() {
  const s = defaultState();
  // The mutation profile casts a 64 × 36 image of the same view (1/16 of the rays).
  const cam = cameraBasis(createCamera(), s.e, sceneMiddle(s.center, s.a, s.b, s.c, { x: 0, y: 0, z: 0 }), {
    width: scaled(DEFAULT_WIDTH, 64),
    height: scaled(DEFAULT_HEIGHT, 36),
  });
  const rays = new Float64Array(6 * cam.width * cam.height);
  fillPixelRays(cam, rays);
  const scene: CastScene = {
    spheres: new Float64Array([s.center.x, s.center.y, s.center.z, s.radius]),
    triangles: new Float64Array([s.a.x, s.a.y, s.a.z, s.b.x, s.b.y, s.b.z, s.c.x, s.c.y, s.c.z]),
  };
  return { rays, scene };
}

describe('castRays equals the traces, bit for bit', () => {
  const img = defaultImage();
  const hits = createCastHits(img.rays.length / 6);
  test.each(COMBOS)('default image of the default scene: %s + %s, %s', (sm, tm, p) => {
    const o: CastOptions = { sphereMethod: sm, triangleMethod: tm, precision: p };
    const count = castRays(img.rays, img.scene, hits, o);
    const { sphereHits, triangleHits } = expectSameAsTraces(img.rays, img.scene, hits, o, `${sm}/${tm}/${p}`);
    expect(count).toBe(sphereHits + triangleHits);
    // The default view shows both primitives (the triangle partly behind the sphere).
    expect(sphereHits).toBeGreaterThan(scaled(5000, 300));
    expect(triangleHits).toBeGreaterThan(scaled(50, 3));
  });

  /**
   * Seeded random scenes: 3 spheres and 3 triangles within ±4, rays from a box
   * around them aimed at random primitives' points (so most hit, some several
   * primitives), a few aimed past them; tMin, tMax and culling vary per scene.
   */
  function randomScene(seed: number) {
    const rnd = prng(seed);
    const u = (a: number, b: number) => a + (b - a) * rnd();
    const spheres = new Float64Array(12),
      triangles = new Float64Array(27);
    for (let q = 0; q < 3; q++) spheres.set([u(-4, 4), u(-4, 4), u(-4, 4), u(0.3, 2)], 4 * q);
    for (let q = 0; q < 27; q++) triangles[q] = u(-4, 4);
    const n = 600;
    const rays = new Float64Array(6 * n);
    for (let k = 0; k < n; k++) {
      const e = [u(-9, 9), u(-9, 9), u(-9, 9)];
      let p: number[];
      const pick = Math.floor(rnd() * 7);
      if (pick < 3) p = [0, 1, 2].map((j) => spheres[4 * pick + j] + u(-1, 1) * spheres[4 * pick + 3]);
      else if (pick < 6) {
        const b = rnd(),
          g = rnd() * (1 - b);
        const j0 = 9 * (pick - 3);
        p = [0, 1, 2].map(
          (j) =>
            triangles[j0 + j] +
            b * (triangles[j0 + 3 + j] - triangles[j0 + j]) +
            g * (triangles[j0 + 6 + j] - triangles[j0 + j]),
        );
      } else p = [u(-20, 20), u(-20, 20), u(-20, 20)];
      rays.set([...e, p[0] - e[0], p[1] - e[1], p[2] - e[2]], 6 * k);
    }
    const options = [
      {},
      { tMin: 0.5 },
      { tMax: 1.2 },
      { cullBackfaces: true },
      { tMin: 0.3, tMax: 2, cullBackfaces: true },
    ][seed % 5];
    return { rays, scene: { spheres, triangles }, options };
  }

  test.each(COMBOS)('seeded random scenes: %s + %s, %s', (sm, tm, p) => {
    let sphereHits = 0,
      triangleHits = 0;
    const scratch = createCastScratch();
    for (let seed = 1; seed <= 10; seed++) {
      const r = randomScene(seed);
      const hits = createCastHits(r.rays.length / 6);
      const o: CastOptions = { sphereMethod: sm, triangleMethod: tm, precision: p, scratch, ...r.options };
      castRays(r.rays, r.scene, hits, o);
      const c = expectSameAsTraces(r.rays, r.scene, hits, o, `seed ${seed} ${sm}/${tm}/${p}`);
      sphereHits += c.sphereHits;
      triangleHits += c.triangleHits;
    }
    // The scenes exercise every primitive kind (a scene with no hits would prove nothing).
    expect(sphereHits).toBeGreaterThan(1000);
    expect(triangleHits).toBeGreaterThan(1000);
  });
});

describe("robust's β, γ: the certified path reproduces robust's own numbers", () => {
  // robust reports exact's β, γ correctly rounded (BigInt, ~14 µs a ray); castRays certifies
  // the same doubles in double-double with Ziv's rounding test and falls back to robust's
  // steps path when it cannot. Scenes chosen to stress it: ordinary, slivers 1e-9 wide,
  // scale 1e6, offsets 1e7, and weights whose exact β, γ are 0, ½, ¼, ⅓ (ties and edges).
  test('bit for bit against traceTriangle on 30,000 hits, and certified for most', () => {
    const rnd = prng(5);
    let hitsSeen = 0,
      bad = 0,
      first = '';
    const before = { ...robustBarycentricCount };
    for (let sc = 0; sc < 60; sc++) {
      const kind = sc % 5;
      const S = kind === 2 ? 1e6 : 1,
        off = kind === 3 ? 1e7 : 0;
      const tri = new Float64Array(9);
      for (let i = 0; i < 9; i++) tri[i] = off + (rnd() - 0.5) * 8 * S;
      if (kind === 1)
        for (let i = 0; i < 3; i++) tri[6 + i] = tri[i] + (tri[3 + i] - tri[i]) * 0.5 + (rnd() - 0.5) * 1e-9;
      const n = 500;
      const rays = new Float64Array(6 * n);
      const e = [0, 1, 2].map(() => off + (rnd() - 0.5) * 30 * S);
      for (let k = 0; k < n; k++) {
        let b = rnd(),
          g = rnd() * (1 - b);
        if (kind === 4)
          [b, g] = [
            [0, 0.5],
            [0.5, 0.25],
            [0.25, 0.5],
            [1 / 3, 1 / 3],
          ][k % 4];
        const p = [0, 1, 2].map((j) => tri[j] + b * (tri[3 + j] - tri[j]) + g * (tri[6 + j] - tri[j]));
        rays.set([...e, p[0] - e[0], p[1] - e[1], p[2] - e[2]], 6 * k);
      }
      const hits = createCastHits(n);
      const scene = { spheres: new Float64Array(0), triangles: tri };
      castRays(rays, scene, hits, { triangleMethod: 'robust' });
      const tr = {
        a: { x: tri[0], y: tri[1], z: tri[2] },
        b: { x: tri[3], y: tri[4], z: tri[5] },
        c: { x: tri[6], y: tri[7], z: tri[8] },
      };
      for (let k = 0; k < n; k++) {
        if (hits.primitive[k] !== 0) continue;
        hitsSeen++;
        const want = traceTriangle(
          {
            origin: { x: e[0], y: e[1], z: e[2] },
            direction: { x: rays[6 * k + 3], y: rays[6 * k + 4], z: rays[6 * k + 5] },
          },
          tr,
          { method: 'robust' },
          tTrace,
        );
        if (!Object.is(want.beta, hits.beta[k]) || !Object.is(want.gamma, hits.gamma[k])) {
          if (bad++ === 0)
            first = `scene ${sc} ray ${k}: trace ${want.beta}, ${want.gamma}; cast ${hits.beta[k]}, ${hits.gamma[k]}`;
        }
      }
    }
    expect(bad, first).toBe(0);
    expect(hitsSeen).toBeGreaterThan(25000);
    const certified = robustBarycentricCount.certified - before.certified,
      fallback = robustBarycentricCount.fallback - before.fallback;
    expect(certified + fallback).toBe(hitsSeen);
    // The fast path does the work; robust's own path takes the edges and the undecidable.
    expect(certified).toBeGreaterThan(0.85 * hitsSeen);
    expect(fallback).toBeGreaterThan(100);
  });
});

describe("robust's β next to a power of two (the gap below ½ is half the gap above)", () => {
  // a = 0, b = x̂, c = ŷ: on the plane z = 0, β = x and γ = y. From e = (½, ¼, 1) along
  // d = (δ, 0, −1) the ray meets the plane at t = 1, where β = ½ + δ exactly. Doubles
  // near ½: 2⁻⁵⁴ apart below it, 2⁻⁵³ above; δ in units of 2⁻⁵⁶:
  test.each([
    [-3, 0.5 - 2 ** -54], // below the midpoint ½ − 2·2⁻⁵⁶: the double below ½
    [-2, 0.5], // the midpoint itself: ties to even, ½
    [-1, 0.5],
    [3, 0.5], // above ½ the midpoint is ½ + 4·2⁻⁵⁶
    [5, 0.5 + 2 ** -53],
  ])('δ = %d·2⁻⁵⁶: β = %d', (k, want) => {
    const rays = new Float64Array([0.5, 0.25, 1, k * 2 ** -56, 0, -1]);
    const h = createCastHits(1);
    castRays(rays, { spheres: new Float64Array(0), triangles: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) }, h, {
      triangleMethod: 'robust',
    });
    expect(h.beta[0]).toBe(want);
    expect(h.gamma[0]).toBe(0.25);
    const tr = traceTriangle(
      { origin: { x: 0.5, y: 0.25, z: 1 }, direction: { x: k * 2 ** -56, y: 0, z: -1 } },
      { a: { x: 0, y: 0, z: 0 }, b: { x: 1, y: 0, z: 0 }, c: { x: 0, y: 1, z: 0 } },
      { method: 'robust' },
    );
    expect(tr.beta).toBe(want);
  });
});

describe('hand-worked pixels', () => {
  // e = (0, 0, 5); unit sphere at the origin; the triangle a = (−4, −4, −3),
  // b = (8, −4, −3), c = (−4, 8, −3) in the plane z = −3, front towards +z, with
  // β = (x + 4)/12 and γ = (y + 4)/12 there. Centroid (0, 0, −3), so the middle
  // of the scene is (0, 0, −1.5) and the camera looks down −z: f = (0, 0, −1),
  // r = (−f_z, 0, f_x) = (1, 0, 0), v = r × f = (0, 1, 0).
  // A 5 × 3 image with tan(fov/2) = 0.3: half width 0.3·5/3 = 0.5, so columns
  // 0…4 have s_x = (2(i + ½)/5 − 1)·0.5 = −0.4, −0.2, 0, 0.2, 0.4 and row 1 has s_y = 0.
  const e = { x: 0, y: 0, z: 5 };
  const center = { x: 0, y: 0, z: 0 };
  const a = { x: -4, y: -4, z: -3 },
    b = { x: 8, y: -4, z: -3 },
    c = { x: -4, y: 8, z: -3 };
  const fovDeg = (2 * Math.atan(0.3) * 180) / Math.PI;
  const cam = cameraBasis(createCamera(), e, sceneMiddle(center, a, b, c, { x: 0, y: 0, z: 0 }), {
    width: 5,
    height: 3,
    fovDeg,
  });
  const rays = new Float64Array(6 * 15);
  fillPixelRays(cam, rays);
  const scene: CastScene = {
    spheres: new Float64Array([0, 0, 0, 1]),
    triangles: new Float64Array([a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]),
  };
  const hits = createCastHits(15);
  castRays(rays, scene, hits);

  test('the centre pixel (2, 1) looks straight down −z and meets the sphere at t = 4', () => {
    // d = f + 0·r + 0·v = (0, 0, −1) exactly (s_x = s_y = 0).
    expect([...rays.subarray(6 * 7, 6 * 7 + 6)]).toEqual([0, 0, 5, 0, 0, -1]);
    // A = 1, B = 2·(0, 0, −1)·(0, 0, 5) = −10, C = 25 − 1 = 24,
    // B² − 4AC = 100 − 96 = 4, t = (10 − 2)/2 = 4; the triangle, at t = 8, is behind it.
    expect(hits.t[7]).toBe(4);
    expect(hits.primitive[7]).toBe(0);
    expect(hits.beta[7]).toBeNaN();
  });

  test('pixel (3, 1): d = (0.2, 0, −1) grazes inside the sphere, t = 60/13', () => {
    // A = 1.04, B = −10, C = 24, B² − 4AC = 100 − 99.84 = 0.16, √ = 0.4,
    // t = (10 − 0.4)/2.08 = 60/13 = 4.615…
    expect(hits.primitive[8]).toBe(0);
    expect(hits.t[8]).toBeCloseTo(60 / 13, 12);
  });

  test('pixel (0, 1): d = (−0.4, 0, −1) misses the sphere and meets the triangle at t = 8, β = 1/15, γ = 1/3', () => {
    // |l|² = |e|² − (d·e)²/(d·d) = 25 − 25/1.16 = 3.45 > 1: no sphere.
    // z = 5 − t = −3 at t = 8: x = −3.2, y = 0, β = 0.8/12 = 1/15, γ = 4/12 = 1/3.
    expect(hits.primitive[5]).toBe(1);
    expect(hits.t[5]).toBeCloseTo(8, 12);
    expect(hits.beta[5]).toBeCloseTo(1 / 15, 12);
    expect(hits.gamma[5]).toBeCloseTo(1 / 3, 12);
  });

  test('pixel (4, 0): d = (0.4, 0.2, −1) misses both (β + γ = 0.6 + 0.467 > 1 at the plane)', () => {
    // s_y = (1 − 2·½/3)·0.3 = 0.2; at t = 8: x = 3.2, y = 1.6: β = 7.2/12, γ = 5.6/12.
    expect(hits.primitive[4]).toBe(-1);
    expect(hits.t[4]).toBe(Infinity);
    expect(hits.beta[4]).toBeNaN();
  });

  test('ties go to the lower index: a triangle touching the sphere where the ray meets both', () => {
    // Plane z = 1 touches the unit sphere at (0, 0, 1); from (0, 0, 5) along −z both are at t = 4.
    const tie: CastScene = {
      spheres: new Float64Array([0, 0, 0, 1]),
      triangles: new Float64Array([-1, -1, 1, 2, -1, 1, -1, 2, 1]),
    };
    const h = createCastHits(1);
    castRays(new Float64Array([0, 0, 5, 0, 0, -1]), tie, h);
    expect(h.t[0]).toBe(4);
    expect(h.primitive[0]).toBe(0);
    // Two copies of one sphere: the first wins.
    castRays(
      new Float64Array([0, 0, 5, 0, 0, -1]),
      { spheres: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1]), triangles: new Float64Array(0) },
      h,
    );
    expect(h.primitive[0]).toBe(0);
  });
});

describe('bad input never hits', () => {
  const scene: CastScene = {
    spheres: new Float64Array([0, 0, 0, 1]),
    triangles: new Float64Array([-1, -1, -3, 2, -1, -3, -1, 2, -3]),
  };
  // Each ray would hit the sphere at t = 4 if it were valid.
  test.each([
    ['NaN origin', [NaN, 0, 5, 0, 0, -1]],
    ['infinite origin', [0, 0, Infinity, 0, 0, -1]],
    ['zero direction', [0, 0, 5, 0, 0, 0]],
    ['NaN direction', [0, 0, 5, 0, NaN, -1]],
  ])('%s', (_, ray) => {
    const h = createCastHits(1);
    expect(castRays(new Float64Array(ray), scene, h)).toBe(0);
    expect(h.primitive[0]).toBe(-1);
    expect(h.t[0]).toBe(Infinity);
  });
  test.each([
    ['radius 0', [0, 0, 0, 0]],
    ['negative radius', [0, 0, 0, -1]],
    ['NaN centre', [NaN, 0, 0, 1]],
  ])('sphere with %s', (_, s) => {
    const h = createCastHits(1);
    // Only the (hidden) triangle remains: the ray from (0, 0, 5) meets its plane at t = 8.
    castRays(new Float64Array([0, 0, 5, 0, 0, -1]), { spheres: new Float64Array(s), triangles: scene.triangles }, h);
    expect(h.primitive[0]).toBe(1);
    expect(h.t[0]).toBe(8);
  });
  test.each([
    ['degenerate (collinear)', [0, 0, -3, 1, 1, -3, 2, 2, -3]],
    ['repeated vertex', [0, 0, -3, 0, 0, -3, 1, 0, -3]],
    ['NaN vertex', [0, 0, -3, NaN, 0, -3, 0, 1, -3]],
  ])('triangle %s', (_, t) => {
    const h = createCastHits(1);
    expect(
      castRays(
        new Float64Array([0.1, 0.2, 5, 0, 0, -1]),
        { spheres: new Float64Array(0), triangles: new Float64Array(t) },
        h,
      ),
    ).toBe(0);
    expect(h.primitive[0]).toBe(-1);
  });
  test('a bad range misses everywhere', () => {
    const h = createCastHits(1);
    expect(castRays(new Float64Array([0, 0, 5, 0, 0, -1]), scene, h, { tMin: 2, tMax: 1 })).toBe(0);
    expect(castRays(new Float64Array([0, 0, 5, 0, 0, -1]), scene, h, { tMin: NaN })).toBe(0);
    expect(h.primitive[0]).toBe(-1);
  });
  test.each([
    [{ sphereMethod: 'exact' }],
    [{ triangleMethod: 'exact' }],
    [{ sphereMethod: 'nope' }],
    [{ precision: 'float16' }],
    [{ sphereMethod: 'robust', precision: 'float32' }],
    [{ triangleMethod: 'robust', precision: 'float32' }],
  ])('%j is a RangeError', (o) => {
    expect(() => castRays(new Float64Array(6), scene, createCastHits(1), o as CastOptions)).toThrow(RangeError);
  });
});

describe('scratch', () => {
  test('kept while the scene stays, redone when it changes (any coordinate)', () => {
    const scratch = createCastScratch();
    const rays = new Float64Array([0, 0, 5, 0, 0, -1, 0.5, 0, 5, 0, 0, -1]);
    const h = createCastHits(2);
    const s1: CastScene = { spheres: new Float64Array([0, 0, 0, 1]), triangles: new Float64Array(0) };
    castRays(rays, s1, h, { scratch });
    expect(h.t[1]).toBeCloseTo(5 - Math.sqrt(0.75), 14);
    const copy = scratch.sphereCopies[0];
    // The same scene again: the same copy, not reallocated.
    castRays(rays, s1, h, { scratch });
    expect(scratch.sphereCopies[0]).toBe(copy);
    // Move the sphere: every ray must see the new one, not the cached copy.
    for (const [i, val] of [
      [0, 0.25],
      [3, 2],
    ] as const) {
      const s2: CastScene = { spheres: s1.spheres.slice(), triangles: new Float64Array(0) };
      s2.spheres[i] = val;
      castRays(rays, s2, h, { scratch });
      const fresh = createCastHits(2);
      castRays(rays, s2, fresh, { scratch: createCastScratch() });
      expect([...h.t]).toEqual([...fresh.t]);
    }
  });

  test("a later sphere's copy is checked against its own coordinates, not its neighbour's", () => {
    // Sphere 1 (base 4 in the packed list) changes only its radius, 2 → 3. Its old
    // copy (5, 1, 0, 2) happens to equal sphere 0's numbers read backwards from
    // index 4 (5, then R0 = 1, cz0 = 0, cy0 = 2): a comparison that read
    // prims[base − q] would keep the stale radius.
    const scratch = createCastScratch();
    const rays = new Float64Array([5, 1, 10, 0, 0, -1]);
    const h = createCastHits(1);
    const before: CastScene = { spheres: new Float64Array([0, 2, 0, 1, 5, 1, 0, 2]), triangles: new Float64Array(0) };
    castRays(rays, before, h, { scratch });
    expect([h.primitive[0], h.t[0]]).toEqual([1, 8]);
    const after: CastScene = { spheres: new Float64Array([0, 2, 0, 1, 5, 1, 0, 3]), triangles: new Float64Array(0) };
    castRays(rays, after, h, { scratch });
    expect([h.primitive[0], h.t[0]]).toEqual([1, 7]);
  });

  test('more rays than last time: the copies grow to cover them', () => {
    const scratch = createCastScratch();
    const scene: CastScene = {
      spheres: new Float64Array([0, 0, 0, 1]),
      triangles: new Float64Array([-1, -1, -3, 2, -1, -3, -1, 2, -3]),
    };
    const one = new Float64Array([0, 0, 5, 0, 0, -1]);
    castRays(one, scene, createCastHits(1), { scratch });
    // Ray 0 meets the sphere at t = 4; rays 1 and 2 pass beside it and meet the triangle at t = 8.
    const three = new Float64Array([0, 0, 5, 0, 0, -1, 1.2, -0.5, 5, 0, 0, -1, -0.5, 1.2, 5, 0, 0, -1]);
    const h = createCastHits(3);
    castRays(three, scene, h, { scratch });
    expect([...h.primitive]).toEqual([0, 1, 1]);
    expect([...h.t]).toEqual([4, 8, 8]);
    // A new scene cast with one ray refreshes one copy; three rays again must not see the old scene's in copies 1, 2.
    const moved: CastScene = {
      spheres: new Float64Array([0, 0, 0, 1]),
      triangles: new Float64Array([-1, -1, -2, 2, -1, -2, -1, 2, -2]),
    };
    castRays(one, moved, createCastHits(1), { scratch });
    castRays(three, moved, h, { scratch });
    const fresh = createCastHits(3);
    castRays(three, moved, fresh, { scratch: createCastScratch() });
    expect([...h.t]).toEqual([...fresh.t]);
    expect(h.t[1]).toBeCloseTo(7, 12);
  });

  test('count casts a prefix and leaves the rest alone', () => {
    const h = createCastHits(3);
    h.t[2] = 123;
    const rays = new Float64Array([0, 0, 5, 0, 0, -1, 0, 0, 5, 0, 0, -1, 0, 0, 5, 0, 0, -1]);
    expect(
      castRays(rays, { spheres: new Float64Array([0, 0, 0, 1]), triangles: new Float64Array(0) }, h, { count: 2 }),
    ).toBe(2);
    expect(h.t[2]).toBe(123);
  });
});

describe('what castRays leaves alone', () => {
  // The unit sphere at the origin and a triangle in the plane z = −3 (a = (−2, −2, −3),
  // b = (2, −2, −3), c = (−2, 2, −3)); rays straight down from z = 5.
  const scene: CastScene = {
    spheres: new Float64Array([0, 0, 0, 1]),
    triangles: new Float64Array([-2, -2, -3, 2, -2, -3, -2, 2, -3]),
  };
  test('a RangeError for the method leaves hits as they were (checked before anything is written)', () => {
    for (const o of [{ sphereMethod: 'exact' }, { triangleMethod: 'exact' }]) {
      const h = createCastHits(1);
      h.t[0] = 7;
      h.primitive[0] = 3;
      expect(() => castRays(new Float64Array([0, 0, 5, 0, 0, -1]), scene, h, o as CastOptions)).toThrow(RangeError);
      expect([h.t[0], h.primitive[0]]).toEqual([7, 3]);
    }
  });
  test('barycentrics: false gives t and the primitive but leaves β, γ NaN', () => {
    // (0.5, −1, 5) misses the sphere (0.25 + 1 > 1) and meets the triangle at t = 8:
    // (0.5, −1) − a = (2.5, 1) = β·(4, 0) + γ·(0, 4), β = 0.625, γ = 0.25.
    const rays = new Float64Array([0.5, -1, 5, 0, 0, -1]);
    const h = createCastHits(1);
    expect(castRays(rays, scene, h, { barycentrics: false })).toBe(1);
    expect([h.t[0], h.primitive[0], h.beta[0], h.gamma[0]]).toEqual([8, 1, NaN, NaN]);
    castRays(rays, scene, h);
    expect([h.beta[0], h.gamma[0]]).toEqual([0.625, 0.25]);
  });
  test('hits longer than the rays: only as many entries as rays are written', () => {
    const h = createCastHits(4);
    h.t.fill(123);
    expect(castRays(new Float64Array([0, 0, 5, 0, 0, -1]), scene, h)).toBe(1);
    expect([...h.t]).toEqual([4, 123, 123, 123]);
  });
  test.each(COMBOS)("a back face, not culled: %s / %s %s gives the trace's β, γ", (sm, tm, precision) => {
    // from below, z = −5 up: the triangle's back face at t = 2, before the sphere
    const rays = new Float64Array([0.5, -1, -5, 0, 0, 1]);
    const h = createCastHits(1);
    const o = { sphereMethod: sm, triangleMethod: tm, precision };
    castRays(rays, scene, h, o);
    const want = byTrace(rays, 0, scene, o);
    expect([h.t[0], h.primitive[0], h.beta[0], h.gamma[0]]).toEqual([want.t, want.prim, want.beta, want.gamma]);
    expect(h.primitive[0]).toBe(1);
  });
});
