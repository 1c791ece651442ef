// Hand-worked ray–sphere cases: every intermediate asserted, inputs exact in
// binary, the arithmetic in the comment. Every method must give these numbers.
import { describe, expect, test } from 'vitest';
import { methodsOf, precisionsOf, traceSphere, type Precision, type SphereMethod } from '../../src/math';
import { ray, show, sphere, v } from './helpers';

interface Case {
  name: string;
  e: [number, number, number];
  d: [number, number, number];
  c: [number, number, number];
  R: number;
  tMin?: number;
  tMax?: number;
  A: number;
  B: number;
  C: number;
  disc: number;
  /** perpendicular distance |l| from the centre to the line */
  l: number;
  t0: number;
  t1: number;
  t: number; // NaN for a miss
  root: -1 | 0 | 1;
  inside: boolean;
  n?: [number, number, number];
}

const cases: Case[] = [
  // e = (0,0,5), d = (0,0,−1), unit sphere at the origin:
  // A = 1, B = 2·(−5) = −10, C = 25 − 1 = 24, B² − 4AC = 100 − 96 = 4,
  // t = (10 ∓ 2)/2 = 4 and 6; p = (0,0,1), n = (0,0,1)
  {
    name: 'two roots',
    e: [0, 0, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: -10,
    C: 24,
    disc: 4,
    l: 0,
    t0: 4,
    t1: 6,
    t: 4,
    root: 0,
    inside: false,
    n: [0, 0, 1],
  },
  // e = (0,2,5): C = 4 + 25 − 1 = 28, disc = 100 − 112 = −12; |l| = |(0,2,0)| = 2 > R: miss
  {
    name: 'miss',
    e: [0, 2, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: -10,
    C: 28,
    disc: -12,
    l: 2,
    t0: NaN,
    t1: NaN,
    t: NaN,
    root: -1,
    inside: false,
  },
  // e = (0,1,5): C = 1 + 25 − 1 = 25, disc = 100 − 100 = 0, t0 = t1 = 10/2 = 5, p = (0,1,0)
  {
    name: 'tangent',
    e: [0, 1, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: -10,
    C: 25,
    disc: 0,
    l: 1,
    t0: 5,
    t1: 5,
    t: 5,
    root: 0,
    inside: false,
    n: [0, 1, 0],
  },
  // e = 0 inside R = 2, d = (1,0,0): A = 1, B = 0, C = −4, disc = 16, t = ∓4/2 = −2, 2 → t = 2
  {
    name: 'origin inside',
    e: [0, 0, 0],
    d: [1, 0, 0],
    c: [0, 0, 0],
    R: 2,
    A: 1,
    B: 0,
    C: -4,
    disc: 16,
    l: 0,
    t0: -2,
    t1: 2,
    t: 2,
    root: 1,
    inside: true,
    n: [1, 0, 0],
  },
  // d = (0,0,1) away from the sphere: B = 10, C = 24, disc = 4, t = (−10 ∓ 2)/2 = −6, −4: both behind
  {
    name: 'sphere behind',
    e: [0, 0, 5],
    d: [0, 0, 1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: 10,
    C: 24,
    disc: 4,
    l: 0,
    t0: -6,
    t1: -4,
    t: NaN,
    root: -1,
    inside: false,
  },
  // e on the surface going in: f = (0,0,1), B = −2, C = 0, disc = 4, t = (2 ∓ 2)/2 = 0, 2;
  // tMin = 0 is closed, so t = 0 (the point the ray starts on)
  {
    name: 'origin on the surface, inward',
    e: [0, 0, 1],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: -2,
    C: 0,
    disc: 4,
    l: 0,
    t0: 0,
    t1: 2,
    t: 0,
    root: 0,
    inside: false,
    n: [0, 0, 1],
  },
  // the same with tMin = 2⁻²⁰ (a spawned ray): t = 2, the far side, n = (0,0,−1)
  {
    name: 'origin on the surface, tMin > 0',
    e: [0, 0, 1],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    tMin: 2 ** -20,
    A: 1,
    B: -2,
    C: 0,
    disc: 4,
    l: 0,
    t0: 0,
    t1: 2,
    t: 2,
    root: 1,
    inside: false,
    n: [0, 0, -1],
  },
  // e on the surface going out: B = 2, C = 0, disc = 4, t = (−2 ∓ 2)/2 = −2, 0 → t = 0
  {
    name: 'origin on the surface, outward',
    e: [0, 0, 1],
    d: [0, 0, 1],
    c: [0, 0, 0],
    R: 1,
    A: 1,
    B: 2,
    C: 0,
    disc: 4,
    l: 0,
    t0: -2,
    t1: 0,
    t: 0,
    root: 1,
    inside: false,
    n: [0, 0, 1],
  },
  // the same with tMin = 2⁻²⁰: the only forward root is 0 < tMin, a miss
  {
    name: 'origin on the surface, outward, tMin > 0',
    e: [0, 0, 1],
    d: [0, 0, 1],
    c: [0, 0, 0],
    R: 1,
    tMin: 2 ** -20,
    A: 1,
    B: 2,
    C: 0,
    disc: 4,
    l: 0,
    t0: -2,
    t1: 0,
    t: NaN,
    root: -1,
    inside: false,
  },
  // non-unit d = (0,0,−2): A = 4, B = 2·(−10) = −20, C = 24, disc = 400 − 384 = 16,
  // t = (20 ∓ 4)/8 = 2, 3: t is in units of d, p = (0,0,5) + 2·(0,0,−2) = (0,0,1)
  {
    name: 'non-unit d',
    e: [0, 0, 5],
    d: [0, 0, -2],
    c: [0, 0, 0],
    R: 1,
    A: 4,
    B: -20,
    C: 24,
    disc: 16,
    l: 0,
    t0: 2,
    t1: 3,
    t: 2,
    root: 0,
    inside: false,
    n: [0, 0, 1],
  },
  // tMin = 5 cuts t0 = 4: t = 6, p = (0,0,−1), n = (0,0,−1)
  {
    name: 'tMin cuts the near root',
    e: [0, 0, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    tMin: 5,
    A: 1,
    B: -10,
    C: 24,
    disc: 4,
    l: 0,
    t0: 4,
    t1: 6,
    t: 6,
    root: 1,
    inside: false,
    n: [0, 0, -1],
  },
  // tMax = 3 < t0 = 4: a miss
  {
    name: 'tMax cuts both roots',
    e: [0, 0, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    tMax: 3,
    A: 1,
    B: -10,
    C: 24,
    disc: 4,
    l: 0,
    t0: 4,
    t1: 6,
    t: NaN,
    root: -1,
    inside: false,
  },
  // tMax = 5 equals the tangent root: [tMin, tMax] is closed, a hit
  {
    name: 'tangent root at tMax',
    e: [0, 1, 5],
    d: [0, 0, -1],
    c: [0, 0, 0],
    R: 1,
    tMax: 5,
    A: 1,
    B: -10,
    C: 25,
    disc: 0,
    l: 1,
    t0: 5,
    t1: 5,
    t: 5,
    root: 0,
    inside: false,
    n: [0, 1, 0],
  },
  // off-centre, non-unit: e = (−5,3,0), d = (2,0,0), R = 5: f = (−5,3,0), A = 4,
  // B = 2·(−10) = −20, C = 25 + 9 − 25 = 9, disc = 400 − 144 = 256, t = (20 ∓ 16)/8 = 0.5, 4.5;
  // l = f − (h/A)d = (−5,3,0) + 2.5·(2,0,0) = (0,3,0); p = (−4,3,0), n = (−4/5, 3/5, 0)
  {
    name: 'off-centre, non-unit d',
    e: [-5, 3, 0],
    d: [2, 0, 0],
    c: [0, 0, 0],
    R: 5,
    A: 4,
    B: -20,
    C: 9,
    disc: 256,
    l: 3,
    t0: 0.5,
    t1: 4.5,
    t: 0.5,
    root: 0,
    inside: false,
    n: [-4 / 5, 3 / 5, 0],
  },
  // a large sphere ahead: f = (0,0,−100), A = 1, B = −200, C = 10000 − 2500 = 7500,
  // disc = 40000 − 30000 = 10000, t = (200 ∓ 100)/2 = 50, 150
  {
    name: 'large sphere ahead',
    e: [0, 0, 0],
    d: [0, 0, 1],
    c: [0, 0, 100],
    R: 50,
    A: 1,
    B: -200,
    C: 7500,
    disc: 10000,
    l: 0,
    t0: 50,
    t1: 150,
    t: 50,
    root: 0,
    inside: false,
    n: [0, 0, -1],
  },
];

// Every input and intermediate here is exact in float32 too, so float32 must agree.
// Every method in every precision it exists in (the registry's).
const methods: [SphereMethod, Precision][] = methodsOf('sphere').flatMap((m) =>
  precisionsOf('sphere', m).map((p): [SphereMethod, Precision] => [m, p]),
);
test('every sphere method and precision is worked', () => expect(methods).toHaveLength(6));

describe.each(methods)('sphere, hand-worked, method %s, %s', (method, precision) => {
  test.each(cases)('$name', (k) => {
    const r = ray(v(...k.e), v(...k.d));
    const s = sphere(v(...k.c), k.R);
    const tr = traceSphere(r, s, { method, precision, tMin: k.tMin, tMax: k.tMax });
    const msg = show({ method, precision, ...k });
    expect(tr.invalid, msg).toBeUndefined();
    expect(tr.A, msg).toBe(k.A);
    expect(tr.B, msg).toBe(k.B);
    expect(tr.C, msg).toBe(k.C);
    expect(tr.discriminant, msg).toBe(k.disc);
    expect(tr.t0, msg).toBe(k.t0);
    expect(tr.t1, msg).toBe(k.t1);
    expect(tr.perpDistance, msg).toBe(method === 'textbook' ? NaN : k.l);
    expect(tr.hit, msg).toBe(!Number.isNaN(k.t));
    expect(tr.t, msg).toBe(k.t);
    expect(tr.root, msg).toBe(k.root);
    expect(tr.originInside, msg).toBe(k.inside);
    if (k.n) {
      const [nx, ny, nz] = k.n;
      // p = e + t d, exact here; n = (p − c)/R
      expect(tr.point, msg).toEqual(v(k.e[0] + k.t * k.d[0], k.e[1] + k.t * k.d[1], k.e[2] + k.t * k.d[2]));
      expect(tr.normal, msg).toEqual(v(nx, ny, nz));
    } else {
      expect(tr.point, msg).toEqual(v(NaN, NaN, NaN));
      expect(tr.normal, msg).toEqual(v(NaN, NaN, NaN));
    }
  });
});
