// Hand-worked ray–triangle cases. The triangle a = (0,0,0), b = (1,0,0),
// c = (0,1,0) lies in z = 0 with n = (b − a) × (c − a) = (0,0,1); a ray from
// e = (x, y, 2) along d = (0,0,−1) sees its front face. Shirley's entries:
//   a = xa − xb = −1, b = ya − yb = 0, c = za − zb = 0,
//   d = xa − xc = 0,  e = ya − yc = −1, f = za − zc = 0,
//   g, h, i = d = 0, 0, −1;  j, k, l = a − e = −x, −y, −2.
//   ei − hf = 1, gf − di = 0, dh − eg = 0  ⇒  M = a·1 = −1 (= d·n: front face)
//   β = (j·1)/M = x;  ak − jb = y, jc − al = −2, bl − kc = 0
//   γ = (i·y)/M = y;  t = −(e·(−2))/M = −2/(−1) = 2.
import { describe, expect, test } from 'vitest';
import { methodsOf, precisionsOf, traceTriangle, type Precision, type TriangleMethod } from '../../src/math';
import { ray, show, tri, v } from './helpers';

type V = [number, number, number];
interface Case {
  name: string;
  e: V;
  d: V;
  tri?: [V, V, V];
  tMin?: number;
  cull?: boolean;
  hit: boolean;
  beta: number;
  gamma: number;
  tPlane: number;
  front: boolean;
  culled?: boolean;
}

const base: [V, V, V] = [
  [0, 0, 0],
  [1, 0, 0],
  [0, 1, 0],
];
const down: V = [0, 0, -1];

const cases: Case[] = [
  // β = 0.25, γ = 0.25, α = 0.5, t = 2, p = (0.25, 0.25, 0)
  { name: 'inside', e: [0.25, 0.25, 2], d: down, hit: true, beta: 0.25, gamma: 0.25, tPlane: 2, front: true },
  // β = x = −0.25 < 0: outside the edge c–a (opposite b)
  {
    name: 'outside edge ca (β < 0)',
    e: [-0.25, 0.25, 2],
    d: down,
    hit: false,
    beta: -0.25,
    gamma: 0.25,
    tPlane: 2,
    front: true,
  },
  // γ = y = −0.25 < 0: outside the edge a–b (opposite c)
  {
    name: 'outside edge ab (γ < 0)',
    e: [0.25, -0.25, 2],
    d: down,
    hit: false,
    beta: 0.25,
    gamma: -0.25,
    tPlane: 2,
    front: true,
  },
  // β + γ = 1.5 > 1 (α = −0.5): outside the edge b–c
  {
    name: 'outside edge bc (β + γ > 1)',
    e: [0.75, 0.75, 2],
    d: down,
    hit: false,
    beta: 0.75,
    gamma: 0.75,
    tPlane: 2,
    front: true,
  },
  // β + γ = 1 exactly: on the edge b–c, a hit (closed triangle)
  { name: 'on edge bc', e: [0.5, 0.5, 2], d: down, hit: true, beta: 0.5, gamma: 0.5, tPlane: 2, front: true },
  // β = 0: on the edge c–a
  { name: 'on edge ca', e: [0, 0.5, 2], d: down, hit: true, beta: 0, gamma: 0.5, tPlane: 2, front: true },
  // β = 1, γ = 0: the vertex b
  { name: 'on vertex b', e: [1, 0, 2], d: down, hit: true, beta: 1, gamma: 0, tPlane: 2, front: true },
  // β = γ = 0: the vertex a
  { name: 'on vertex a', e: [0, 0, 2], d: down, hit: true, beta: 0, gamma: 0, tPlane: 2, front: true },
  // from below, d = (0,0,1): M = d·n = +1 > 0, the back face; t = 2 and a hit without culling
  {
    name: 'back face, no culling',
    e: [0.25, 0.25, -2],
    d: [0, 0, 1],
    hit: true,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 2,
    front: false,
  },
  {
    name: 'back face, culled',
    e: [0.25, 0.25, -2],
    d: [0, 0, 1],
    cull: true,
    hit: false,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 2,
    front: false,
    culled: true,
  },
  // front face with culling on: still a hit
  {
    name: 'front face, culling on',
    e: [0.25, 0.25, 2],
    d: down,
    cull: true,
    hit: true,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 2,
    front: true,
  },
  // d = (1,0,0) in the plane z = 0: M = d·n = 0, parallel: a miss, tPlane NaN
  {
    name: 'ray in the plane',
    e: [-1, 0.25, 0],
    d: [1, 0, 0],
    hit: false,
    beta: NaN,
    gamma: NaN,
    tPlane: NaN,
    front: false,
  },
  // parallel above the plane: M = 0, a miss
  {
    name: 'parallel above',
    e: [0.25, 0.25, 1],
    d: [1, 0, 0],
    hit: false,
    beta: NaN,
    gamma: NaN,
    tPlane: NaN,
    front: false,
  },
  // e on the triangle: t = 0, a hit since tMin = 0 is closed
  {
    name: 'origin on the triangle',
    e: [0.25, 0.25, 0],
    d: down,
    hit: true,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 0,
    front: true,
  },
  // the same with tMin = 2⁻²⁰ (a spawned ray): a miss
  {
    name: 'origin on the triangle, tMin > 0',
    e: [0.25, 0.25, 0],
    d: down,
    tMin: 2 ** -20,
    hit: false,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 0,
    front: true,
  },
  // d = (0,0,1) pointing away: t = −2 < 0, behind the origin
  {
    name: 'behind the origin',
    e: [0.25, 0.25, 2],
    d: [0, 0, 1],
    hit: false,
    beta: 0.25,
    gamma: 0.25,
    tPlane: -2,
    front: false,
  },
  // non-unit d = (0,0,−4): t = 2/4 = 0.5 in units of d
  {
    name: 'non-unit d',
    e: [0.25, 0.25, 2],
    d: [0, 0, -4],
    hit: true,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 0.5,
    front: true,
  },
  // oblique: e = (0,0,1), d = (0.25, 0.25, −1) reaches (0.25, 0.25, 0) at t = 1
  {
    name: 'oblique ray',
    e: [0, 0, 1],
    d: [0.25, 0.25, -1],
    hit: true,
    beta: 0.25,
    gamma: 0.25,
    tPlane: 1,
    front: true,
  },
  // another plane: a = (0,0,−4), b = (2,0,−4), c = (0,4,−4) seen from the origin along −z:
  // p = (1, 1, −4) ⇒ β = 1/2, γ = 1/4, α = 1/4, t = 4
  {
    name: 'scaled triangle at z = −4',
    e: [1, 1, 0],
    d: down,
    tri: [
      [0, 0, -4],
      [2, 0, -4],
      [0, 4, -4],
    ],
    hit: true,
    beta: 0.5,
    gamma: 0.25,
    tPlane: 4,
    front: true,
  },
];

const methods = methodsOf('triangle');
// Every input and intermediate here is exact in float32 too, so float32 must
// agree: every method in every precision it exists in (the registry's).
const runs: [TriangleMethod, Precision][] = methods.flatMap((m) =>
  precisionsOf('triangle', m).map((p): [TriangleMethod, Precision] => [m, p]),
);
test('every triangle method and precision is worked', () => expect(runs).toHaveLength(8));

describe.each(runs)('triangle, hand-worked, method %s, %s', (method, precision) => {
  test.each(cases)('$name', (k) => {
    const [a, b, c] = k.tri ?? base;
    const T = tri(v(...a), v(...b), v(...c));
    const tr = traceTriangle(ray(v(...k.e), v(...k.d)), T, { method, precision, tMin: k.tMin, cullBackfaces: k.cull });
    const msg = show({ method, precision, ...k });
    expect(tr.invalid, msg).toBeUndefined();
    expect(tr.hit, msg).toBe(k.hit);
    expect(tr.beta, msg).toBe(k.beta);
    expect(tr.gamma, msg).toBe(k.gamma);
    expect(tr.alpha, msg).toBe(1 - k.beta - k.gamma);
    expect(tr.tPlane, msg).toBe(k.tPlane);
    expect(tr.t, msg).toBe(k.hit ? k.tPlane : NaN);
    expect(tr.culled, msg).toBe(k.culled ?? false);
    if (!Number.isNaN(k.tPlane)) expect(tr.frontFace, msg).toBe(k.front);
    // zero determinant exactly when the ray is parallel to the plane
    expect(tr.det === 0, msg).toBe(Number.isNaN(k.tPlane));
    if (k.hit)
      expect(tr.point, msg).toEqual(
        v(k.e[0] + k.tPlane * k.d[0], k.e[1] + k.tPlane * k.d[1], k.e[2] + k.tPlane * k.d[2]),
      );
    else expect(tr.point, msg).toEqual(v(NaN, NaN, NaN));
    expect(tr.normal, msg).toEqual(v(0, 0, 1));
  });
});

describe("Shirley's entries (cramer)", () => {
  test('a..l and M for the inside case, as worked above', () => {
    const tr = traceTriangle(ray(v(0.25, 0.25, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0)), {
      method: 'cramer',
    });
    expect([tr.a, tr.b, tr.c, tr.d, tr.e, tr.f]).toEqual([-1, 0, 0, 0, -1, 0]);
    expect([tr.g, tr.h, tr.i, tr.j, tr.k, tr.l]).toEqual([0, 0, -1, -0.25, -0.25, -2]);
    expect(tr.M).toBe(-1);
    expect(tr.det).toBe(-1);
  });

  test('a..l are NaN for the other methods', () => {
    const tr = traceTriangle(ray(v(0.25, 0.25, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0)), {
      method: 'watertight',
    });
    expect(tr.M).toBeNaN();
    expect(tr.a).toBeNaN();
    expect(tr.l).toBeNaN();
  });

  test('degenerate triangle: collinear vertices are invalid for every method', () => {
    for (const method of methods) {
      const tr = traceTriangle(ray(v(0.5, 0.5, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 1, 1), v(2, 2, 2)), { method });
      expect(tr.hit).toBe(false);
      expect(tr.invalid).toMatch(/degenerate/);
    }
  });
});
