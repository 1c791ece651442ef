// The hand-worked cases, shared by the hand tests (sphere.hand.test.ts,
// triangle.hand.test.ts: every method must give these numbers) and the
// reference tests (reference.test.ts: every step of every variant equals the
// reference evaluator's on them too). Inputs exact in binary, the arithmetic
// in the comments.

// ---- spheres ----------------------------------------------------------------

export interface SphereCase {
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

export const SPHERE_CASES: SphereCase[] = [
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

// ---- triangles --------------------------------------------------------------
// Hand-worked ray–triangle cases. The triangle a = (0,0,0), b = (1,0,0),
// c = (0,1,0) lies in z = 0 with n = (b − a) × (c − a) = (0,0,1); a ray from
// e = (x, y, 2) along d = (0,0,−1) sees its front face. Shirley's entries:
//   a = xa − xb = −1, b = ya − yb = 0, c = za − zb = 0,
//   d = xa − xc = 0,  e = ya − yc = −1, f = za − zc = 0,
//   g, h, i = d = 0, 0, −1;  j, k, l = a − e = −x, −y, −2.
//   ei − hf = 1, gf − di = 0, dh − eg = 0  ⇒  M = a·1 = −1 (= d·n: front face)
//   β = (j·1)/M = x;  ak − jb = y, jc − al = −2, bl − kc = 0
//   γ = (i·y)/M = y;  t = −(e·(−2))/M = −2/(−1) = 2.

export type V = [number, number, number];
export interface TriangleCase {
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

export const base: [V, V, V] = [
  [0, 0, 0],
  [1, 0, 0],
  [0, 1, 0],
];
const down: V = [0, 0, -1];

export const TRIANGLE_CASES: TriangleCase[] = [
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
