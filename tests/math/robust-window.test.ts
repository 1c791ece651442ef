// robust sphere (robust.ts, sphereOne) and robust triangle where the window
// [tMin, tMax] decides, and the trace's numbers a test had not held: the
// larger root t1 and ulpOf.
// - The window's ends a few ulps from a root, on either side: the verdict is
//   exact's (with the same window), t* within tBound, batch = trace. The
//   hard-case families never put a root within E of tMin or tMax, so a tier's
//   window test could compare the wrong way and still pass them.
// - A root that tier 1's bound puts wholly before tMin or after tMax is
//   decided there: neither tier 2 nor tier 2b is run for it (decidedBy stays
//   'double'). Those roots are chosen so that tier 1 could not certify t
//   itself (the front root of an origin 10⁻¹² outside the surface: its
//   relative bound is some 10⁻⁴), so only the window tests decide them.
// - t1 when the smaller root decided is stable's larger root, (C/q or q/A),
//   hand-worked; when the larger root decided, it is that root's t.
// - ulpOf against the spacing of the doubles read from their bits.
import { describe, expect, test, vi } from 'vitest';
import { makeScene, prng } from '../../src/bench/scene';
import {
  createSphereTrace,
  createTriangleTrace,
  intersectSpheres,
  intersectTriangles,
  traceSphere,
  traceTriangle,
  type SphereTrace,
} from '../../src/math';
import { sphereRootWithin, triangleTWithin } from '../../src/math/exact';
import { roundedBound, ulpOf } from '../../src/math/robust';
import { ray, SHIFT, sphere, tri, v } from './helpers';

const P = (a: Float64Array, j: number) => v(a[j], a[j + 1], a[j + 2]);
const F = new Float64Array(1);
const B = new BigInt64Array(F.buffer);
/** The next double above x ≥ 0 (finite), from its bits. */
const nextUp = (x: number) => {
  F[0] = x;
  B[0] += 1n;
  return F[0];
};
/** x moved k doubles along the line of doubles (x > 0, finite). */
const step = (x: number, k: number) => {
  F[0] = x;
  B[0] += BigInt(k);
  return F[0];
};

describe('ulpOf: the spacing of the doubles just above |t|, from their bits', () => {
  const ref = (t: number) => {
    const a = Math.abs(t);
    return a === Number.MAX_VALUE ? 2 ** 971 : nextUp(a) - a;
  };
  test('powers of two and their neighbours, every binade; the subnormals; the ends of the range', () => {
    const xs: number[] = [0, 2 ** -1074, 3 * 2 ** -1074, 2 ** -1040, 2 ** -1022 - 2 ** -1074, Number.MAX_VALUE];
    for (let k = -1022; k <= 1023; k++) {
      const p = 2 ** k;
      xs.push(p, step(p, 1), step(p, -1), step(p, 7), 1.5 * p);
    }
    const rnd = prng(11);
    for (let n = 0; n < 2000; n++) xs.push((1 + rnd()) * 2 ** Math.floor(-1074 + 2098 * rnd()));
    for (const x of xs) {
      expect(ulpOf(x), `ulpOf(${x})`).toBe(ref(x));
      expect(ulpOf(-x), `ulpOf(${-x})`).toBe(ref(x));
      expect(roundedBound(x), `roundedBound(${x})`).toBe(Math.max(ref(x) / 2, 2 ** -1074));
    }
  });
  test.each([
    ['below', -1e-9],
    ['above', 1e-9],
  ])('with a Math.log2 that errs %s the true value by 10⁻⁹ (an engine other than V8), the same spacing', (_, err) => {
    // V8's log2 is exact at the powers of two and never crosses one, so ulpOf's corrections for
    // a log2 that rounds across a binade's end run only here.
    const log2 = Math.log2;
    const spy = vi.spyOn(Math, 'log2').mockImplementation((x: number) => log2(x) + err);
    try {
      for (let k = -1021; k <= 1023; k += 1) {
        const p = 2 ** k;
        for (const x of [p, step(p, 1), step(p, -1), 1.5 * p]) expect(ulpOf(x), `ulpOf(${x})`).toBe(ref(x));
      }
      expect(ulpOf(Number.MAX_VALUE)).toBe(2 ** 971);
    } finally {
      spy.mockRestore();
    }
  });
  test('infinite or NaN: NaN (no ulp), and roundedBound NaN with it', () => {
    for (const x of [Infinity, -Infinity, NaN]) {
      expect(ulpOf(x)).toBeNaN();
      expect(roundedBound(x)).toBeNaN();
    }
  });
});

describe("the trace's larger root t1", () => {
  const tr = createSphereTrace();
  test.each([
    // origin (0, 0, 5) moving away from the unit sphere: h = 5 > 0, roots −6 and −4; tMin −100 lets
    // the smaller decide. q = −(h + √(h² − A·C)) = −6, t1 = C/q = 24/−6 = −4.
    ['h > 0', v(0, 0, 5), v(0, 0, 1), 1, -6, -4],
    // origin at the centre of a sphere of radius 2: h = 0, q = −√(0 + 4) = −2, t0 = q/A = −2, t1 = C/q = −4/−2 = 2.
    ['h = 0', v(0, 0, 0), v(1, 0, 0), 2, -2, 2],
    // origin (0, 0, −5) moving towards it: h = −5, q = √1 + 5 = 6, t0 = C/q = 4, t1 = q/A = 6.
    ['h < 0', v(0, 0, -5), v(0, 0, 1), 1, 4, 6],
    // |d| = 2: A = 4, h = −10, q = √(100 − 96) + 10 = 12, t0 = C/q = 2, t1 = q/A = 3.
    ['h < 0, |d| = 2', v(0, 0, -5), v(0, 0, 2), 1, 2, 3],
    // origin on the sphere moving out: h = 1, C = 0, q = −2, t0 = q/A = −2, and t1 = C/q = 0/−2 = −0,
    // shown as +0 (the kernel adds +0).
    ['origin on the sphere', v(0, 0, 1), v(0, 0, 1), 1, -2, 0],
  ] as const)('%s: the smaller root decides, t1 is stable’s larger root (hand-worked)', (_, e, d, R, t0, t1) => {
    for (const maxUlps of [1, 4, 64]) {
      traceSphere(ray(e, d), sphere(v(0, 0, 0), R), { method: 'robust', maxUlps, tMin: -100 }, tr);
      expect([tr.hit, tr.root, tr.t, tr.t0, tr.t1]).toEqual([true, 0, t0, t0, t1]);
      expect(Object.is(tr.t1, t1), `t1 ${tr.t1}`).toBe(true);
      expect(tr.decidedBy).not.toBe('exact');
    }
  });
  test('origins inside spheres, tMin 0: the larger root decides, and t1 is its t (tier 2 refines it at maxUlps 1)', () => {
    const rnd = prng(5);
    let refined = 0;
    for (let k = 0; k < 300; k++) {
      const c = v(rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4);
      const R = 0.5 + rnd();
      const e = v(c.x + (rnd() - 0.5) * R, c.y + (rnd() - 0.5) * R, c.z + (rnd() - 0.5) * R);
      const d = v(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
      for (const maxUlps of [1, 64]) {
        traceSphere(ray(e, d), sphere(c, R), { method: 'robust', maxUlps }, tr);
        expect([tr.hit, tr.root], `case ${k}`).toEqual([true, 1]);
        expect(tr.t1, `case ${k}`).toBe(tr.t);
        if (tr.decidedBy === 'double-double') refined++;
      }
    }
    expect(refined).toBeGreaterThan(100);
  });
});

/** The benchmark's sphere rays (the plain scene, and shifted so that e − c rounds) that hit, with both exact roots. */
function hitsWithRoots(shift: boolean, count: number) {
  const sc = makeScene(4 * count);
  const x = createSphereTrace();
  const out: { rays: Float64Array; spheres: Float64Array; t0: number; t1: number }[] = [];
  for (let k = 0; k < sc.n && out.length < count; k++) {
    const rays = sc.sphereRays.slice(6 * k, 6 * k + 6),
      spheres = sc.spheres.slice(4 * k, 4 * k + 4);
    if (shift)
      for (let c = 0; c < 3; c++) {
        rays[c] += SHIFT[c];
        spheres[c] += SHIFT[c];
      }
    traceSphere(ray(P(rays, 0), P(rays, 3)), sphere(P(spheres, 0), spheres[3]), { method: 'exact', tMin: -1e300 }, x);
    if (x.hit && x.t0 > 0) out.push({ rays, spheres, t0: x.t0, t1: x.t1 });
  }
  return out;
}

describe('the window’s ends a few ulps from a root: the verdict is exact’s', () => {
  const OFFSETS = [-16, -4, -2, -1, 0, 1, 2, 4, 16];
  test.each([false, true])('shifted %s: tMin and tMax at each root ± 0 to 16 ulps, maxUlps 1, 4 and 64', (shift) => {
    const cases = hitsWithRoots(shift, 40);
    expect(cases.length).toBe(40);
    const r = createSphereTrace(),
      x = createSphereTrace();
    const out = new Float64Array(1);
    let decided = 0,
      straddled = 0;
    for (const [n, c] of cases.entries()) {
      const rs = ray(P(c.rays, 0), P(c.rays, 3)),
        sp = sphere(P(c.spheres, 0), c.spheres[3]);
      for (const root of [c.t0, c.t1])
        for (const k of OFFSETS) {
          const w = step(root, k);
          for (const [tMin, tMax] of [
            [w, Infinity],
            [-1e300, w],
            [c.t0 / 2, w],
          ])
            for (const maxUlps of [1, 4, 64]) {
              const msg = `case ${n}, root ${root}, window [${tMin}, ${tMax}], maxUlps ${maxUlps}`;
              traceSphere(rs, sp, { method: 'exact', tMin, tMax }, x);
              traceSphere(rs, sp, { method: 'robust', maxUlps, tMin, tMax }, r);
              expect(r.hit, msg).toBe(x.hit);
              const hits = intersectSpheres(c.rays, c.spheres, out, { method: 'robust', maxUlps, tMin, tMax });
              expect([hits, out[0]], msg).toEqual(r.hit ? [1, r.t] : [0, Infinity]);
              if (!r.hit) continue;
              expect(r.root, msg).toBe(x.root);
              expect(
                sphereRootWithin(c.rays, 0, c.spheres, 0, r.root === 0 ? -1 : 1, r.t, r.tBound),
                `t* within tBound, ${msg}`,
              ).toBe(true);
              if (r.decidedBy === 'exact') decided++;
              else if (r.t - r.tBound <= tMin || r.t + r.tBound >= tMax) straddled++;
            }
        }
    }
    // The ends within E of a root: exact decides many (the tiers refuse a root whose interval
    // holds an end), and no hit the tiers decided has its interval across an end.
    expect(decided).toBeGreaterThan(100);
    expect(straddled).toBe(0);
  });
});

describe('a root tier 1 puts wholly outside the window is decided by tier 1', () => {
  // Origins δ = 10⁻¹² to 10⁻¹⁰ outside random spheres, aimed inward: the front root is near δ and
  // tier 1's bound on it (some 10⁻¹⁶ absolute) is far above 64 ulps of it, so tier 1 cannot
  // certify its t, but it does put it wholly before tMin = half the back root, or wholly after
  // tMax = a quarter of the front root. Either way nothing refines it: tier 1 decides the ray.
  function nearSurface(n: number) {
    const rnd = prng(23);
    const out: { rs: ReturnType<typeof ray>; sp: ReturnType<typeof sphere> }[] = [];
    for (let k = 0; k < n; k++) {
      const c = v(rnd() * 8 - 4, rnd() * 8 - 4, rnd() * 8 - 4);
      const R = 0.5 + rnd();
      const z = 2 * rnd() - 1,
        phi = 2 * Math.PI * rnd();
      const nrm = v(Math.sqrt(1 - z * z) * Math.cos(phi), Math.sqrt(1 - z * z) * Math.sin(phi), z);
      const delta = 10 ** (-12 + 2 * rnd());
      const e = v(c.x + (R + delta) * nrm.x, c.y + (R + delta) * nrm.y, c.z + (R + delta) * nrm.z);
      // inward, tilted up to ~25° off the normal
      const d = v(-nrm.x + 0.4 * (rnd() - 0.5), -nrm.y + 0.4 * (rnd() - 0.5), -nrm.z + 0.4 * (rnd() - 0.5));
      out.push({ rs: ray(e, d), sp: sphere(c, R) });
    }
    return out;
  }
  const tr = createSphereTrace();
  const check = (t: SphereTrace, msg: string) => expect(t.decidedBy, msg).toBe('double');
  test('tMin between the roots: the front root is put before it, the back root is the hit (maxUlps 64)', () => {
    let n = 0;
    for (const [k, c] of nearSurface(200).entries()) {
      traceSphere(c.rs, c.sp, { method: 'robust', maxUlps: 64 }, tr);
      // (no window: the front root, which tier 1 cannot certify)
      expect([tr.hit, tr.root], `case ${k}`).toEqual([true, 0]);
      if (tr.decidedBy === 'double') continue;
      n++;
      traceSphere(c.rs, c.sp, { method: 'robust', maxUlps: 64, tMin: tr.t1 / 2 }, tr);
      expect([tr.hit, tr.root], `case ${k}`).toEqual([true, 1]);
      check(tr, `case ${k}`);
    }
    expect(n).toBeGreaterThan(150);
  });
  test('tMax before the front root: a miss tier 1 decides (maxUlps 64)', () => {
    let n = 0;
    for (const [k, c] of nearSurface(200).entries()) {
      traceSphere(c.rs, c.sp, { method: 'robust', maxUlps: 64 }, tr);
      if (tr.decidedBy === 'double') continue;
      n++;
      traceSphere(c.rs, c.sp, { method: 'robust', maxUlps: 64, tMax: tr.t / 4 }, tr);
      expect(tr.hit, `case ${k}`).toBe(false);
      check(tr, `case ${k}`);
    }
    expect(n).toBeGreaterThan(150);
  });
});

describe('the tame limits are strict: at each limit exactly, exact decides', () => {
  // x² + y² = 10¹⁰⁰ exactly as the kernel sums it (found by a search of y's neighbours; no single
  // double squares to 10¹⁰⁰, so R² = 10¹⁰⁰ cannot occur, while 10⁻⁵⁰ squares to 10⁻¹⁰⁰ exactly).
  const [x, y] = [3.620858985772e49, 9.321447323519785e49];
  test('the limits are reached exactly by these inputs', () => {
    expect(x * x + y * y).toBe(1e100);
    expect(1e-50 * 1e-50).toBe(1e-100);
  });
  test.each([
    // (each with a twin a thousandth inside the limit, where the tiers decide)
    [
      'A = 10⁻¹⁰⁰ (d = (10⁻⁵⁰, 0, 0))',
      v(-3, 0, 0),
      v(1e-50, 0, 0),
      1,
      (k: number) => [v(-3, 0, 0), v(k * 1e-50, 0, 0), 1],
    ],
    [
      'A = 10¹⁰⁰ (d = (x, y, 0))',
      v(-3e-50 * x, -3e-50 * y, 0),
      v(x, y, 0),
      1,
      (k: number) => [v(-3e-50 * x, -3e-50 * y, 0), v(x / k, y / k, 0), 1],
    ],
    [
      'R² = 10⁻¹⁰⁰ (R = 10⁻⁵⁰)',
      v(-3e-50, 0, 0),
      v(1, 0, 0),
      1e-50,
      (k: number) => [v(-3e-50, 0, 0), v(1, 0, 0), k * 1e-50],
    ],
    [
      '|f|² = 10¹⁰⁰ (f = (x, y, 0))',
      v(x, y, 0),
      v(-1e-50 * x, -1e-50 * y, 0),
      5e49,
      (k: number) => [v(x / k, y / k, 0), v(-1e-50 * x, -1e-50 * y, 0), 5e49],
    ],
  ] as const)('%s', (_, e, d, R, twin) => {
    const tr = createSphereTrace();
    const [e2, d2, R2] = twin(1.001) as [typeof e, typeof d, number];
    for (const maxUlps of [1, 4, 64]) {
      traceSphere(ray(e, d), sphere(v(0, 0, 0), R), { method: 'robust', maxUlps }, tr);
      expect([tr.hit, tr.decidedBy], `maxUlps ${maxUlps}`).toEqual([true, 'exact']);
      traceSphere(ray(e2, d2), sphere(v(0, 0, 0), R2), { method: 'robust', maxUlps }, tr);
      expect(tr.hit, `twin, maxUlps ${maxUlps}`).toBe(true);
      expect(tr.decidedBy, `twin, maxUlps ${maxUlps}`).not.toBe('exact');
    }
  });
});

describe('robust triangle: the window’s ends a few ulps from t*, the verdict is exact’s', () => {
  test.each([false, true])('shifted %s: tMin and tMax at t ± 0 to 16 ulps, maxUlps 1, 4 and 64', (shift) => {
    const sc = makeScene(400);
    const r = createTriangleTrace(),
      x = createTriangleTrace();
    const out = new Float64Array(1);
    let cases = 0,
      decided = 0,
      straddled = 0;
    for (let k = 0; k < sc.n && cases < 40; k++) {
      const rays = sc.triangleRays.slice(6 * k, 6 * k + 6),
        tris = sc.triangles.slice(9 * k, 9 * k + 9);
      if (shift)
        for (let c = 0; c < 3; c++) {
          rays[c] += SHIFT[c];
          for (let p = 0; p < 3; p++) tris[3 * p + c] += SHIFT[c];
        }
      const tr = tri(P(tris, 0), P(tris, 3), P(tris, 6)),
        rs = ray(P(rays, 0), P(rays, 3));
      traceTriangle(rs, tr, { method: 'exact', tMin: -1e300 }, x);
      if (!x.hit || !(x.t > 0)) continue;
      cases++;
      const t = x.t;
      for (const kk of [-16, -4, -2, -1, 0, 1, 2, 4, 16]) {
        const w = step(t, kk);
        for (const [tMin, tMax] of [
          [w, Infinity],
          [-1e300, w],
        ])
          for (const maxUlps of [1, 4, 64]) {
            const msg = `case ${k}, t ${t}, window [${tMin}, ${tMax}], maxUlps ${maxUlps}`;
            traceTriangle(rs, tr, { method: 'exact', tMin, tMax }, x);
            traceTriangle(rs, tr, { method: 'robust', maxUlps, tMin, tMax }, r);
            expect(r.hit, msg).toBe(x.hit);
            const hits = intersectTriangles(rays, tris, out, { method: 'robust', maxUlps, tMin, tMax });
            expect([hits, out[0]], msg).toEqual(r.hit ? [1, r.t] : [0, Infinity]);
            if (!r.hit) continue;
            expect(triangleTWithin(rays, 0, tris, 0, r.t, r.tBound), `t* within tBound, ${msg}`).toBe(true);
            if (r.decidedBy === 'exact') decided++;
            else if (r.t - r.tBound <= tMin || r.t + r.tBound >= tMax) straddled++;
          }
      }
    }
    expect(cases).toBe(40);
    expect(decided).toBeGreaterThan(50);
    expect(straddled).toBe(0);
  });
});
