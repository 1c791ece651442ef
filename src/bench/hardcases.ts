// Hard-case families, generated with seeded randomness and packed as the
// kernels read them, each case with the exact verdict and correctly rounded t
// from `exact`. Shared by the stability tests (tests/stability) and the
// benchmark's error report. Pure: imports only src/math.

import {
  intersectSpheres,
  intersectTriangles,
  sphereExact,
  triangleExact,
  ulpDistance,
  ulpDistance32,
  createTriangleTrace,
  traceTriangle,
  type Precision,
  type TriangleMethod,
} from '../math';
import { makeScene, prng } from './scene';
import { ORDINARY } from './summary';

export { ORDINARY };

export interface SphereFamily {
  kind: 'sphere';
  id: string;
  label: string;
  rays: Float64Array;
  spheres: Float64Array;
  tMin: number;
  /** exact t per case (+Infinity for a miss) */
  exact: Float64Array;
}

export interface TriangleFamily {
  kind: 'triangle';
  id: string;
  label: string;
  rays: Float64Array;
  triangles: Float64Array;
  exact: Float64Array;
  /** For closed meshes: cases come in groups of `group` triangles sharing one ray; a crack is a group that exact hits and the method misses entirely. */
  group?: number;
}

export type Family = SphereFamily | TriangleFamily;

/** A unit vector along (x, y, z). */
export const unit = (x: number, y: number, z: number): [number, number, number] => {
  // √ of the sum of squares, not Math.hypot: IEEE operations give every engine the same bits.
  const l = Math.sqrt(x * x + y * y + z * z);
  return [x / l, y / l, z / l];
};

/** A random unit vector (seeded). */
function randomDir(rnd: () => number): [number, number, number] {
  for (;;) {
    const x = 2 * rnd() - 1,
      y = 2 * rnd() - 1,
      z = 2 * rnd() - 1;
    const l = Math.sqrt(x * x + y * y + z * z);
    if (l > 0.1 && l <= 1) return [x / l, y / l, z / l];
  }
}

/** Unit vectors u ⟂ d and v ⟂ d, u. */
function basis(d: [number, number, number]): [[number, number, number], [number, number, number]] {
  const a: [number, number, number] = Math.abs(d[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const u = unit(d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]);
  const v: [number, number, number] = [d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]];
  return [u, v];
}

function sphereFamily(
  id: string,
  label: string,
  n: number,
  seed: number,
  make: (rnd: () => number, i: number) => { e: number[]; d: number[]; c: number[]; R: number },
  tMin = 0,
): SphereFamily {
  const rnd = prng(seed);
  const rays = new Float64Array(6 * n),
    spheres = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const k = make(rnd, i);
    rays.set([...k.e, ...k.d], 6 * i);
    spheres.set([...k.c, k.R], 4 * i);
  }
  const exact = new Float64Array(n);
  sphereExact(rays, spheres, exact, n, tMin, Number.MAX_VALUE);
  return { kind: 'sphere', id, label, rays, spheres, tMin, exact };
}

// The benchmark's ordinary scene (src/bench/scene.ts: the seeded cases `npm
// run bench` times, all 65,536 of them by default) as one family of each
// kind, against exact: the stated bounds (src/math/bounds.ts) cover it too.
const ORDINARY_LABEL = 'the ordinary scene (the benchmark’s rays)';

/** The first `n` sphere cases of the benchmark's scene, with exact's t. */
export function ordinarySphereFamily(n = ORDINARY_CASES): SphereFamily {
  const sc = makeScene(n);
  const exact = new Float64Array(n);
  sphereExact(sc.sphereRays, sc.spheres, exact, n, 0, Number.MAX_VALUE);
  return {
    kind: 'sphere',
    id: ORDINARY,
    label: ORDINARY_LABEL,
    rays: sc.sphereRays,
    spheres: sc.spheres,
    tMin: 0,
    exact,
  };
}

/** The first `n` triangle cases of the benchmark's scene, with exact's t. */
export function ordinaryTriangleFamily(n = ORDINARY_CASES): TriangleFamily {
  const sc = makeScene(n);
  const exact = new Float64Array(n);
  triangleExact(sc.triangleRays, sc.triangles, exact, n, 0, Number.MAX_VALUE, false);
  return {
    kind: 'triangle',
    id: ORDINARY,
    label: ORDINARY_LABEL,
    rays: sc.triangleRays,
    triangles: sc.triangles,
    exact,
  };
}

/** How many of the benchmark scene's cases the ordinary family holds: the bench's default size. */
export const ORDINARY_CASES = 65536;

/**
 * The sphere families: the ordinary scene (`ordinary` cases of it, by
 * default the bench's 65,536), then the precision issue's hard cases, `n` each.
 */
export function sphereFamilies(n = 400, ordinary = ORDINARY_CASES): SphereFamily[] {
  return [
    ordinarySphereFamily(ordinary),
    // distance/radius from 1e1 to 1e12, aimed inside the silhouette
    sphereFamily('tiny-far', 'tiny spheres far away (distance/R 1e1–1e12)', n, 101, (rnd) => {
      const dist = 10 ** (1 + 11 * rnd());
      const R = 10 ** (-3 + 3 * rnd());
      const d = randomDir(rnd);
      const [u, v] = basis(d);
      const off = 0.9 * R * Math.sqrt(rnd()),
        a = 2 * Math.PI * rnd();
      const c = [dist * R * d[0], dist * R * d[1], dist * R * d[2]].map(
        (x, i) => x + off * (Math.cos(a) * u[i] + Math.sin(a) * v[i]),
      );
      return { e: [0, 0, 0], d, c, R };
    }),
    // radius 1e2–1e10, origin just outside (1e-3 R to 1 R away), aimed at the sphere
    sphereFamily('huge-near', 'huge spheres, origin just outside (R 1e2–1e10)', n, 102, (rnd) => {
      const R = 10 ** (2 + 8 * rnd());
      const gap = R * 10 ** (-3 * rnd() - 1e-9);
      const dir = randomDir(rnd);
      const e = dir.map((x) => x * (R + gap));
      const target = randomDir(rnd).map((x) => x * R * 0.3);
      const d = unit(target[0] - e[0], target[1] - e[1], target[2] - e[2]);
      return { e, d, c: [0, 0, 0], R };
    }),
    // miss distance R(1 ± 10⁻ᵏ), k = 1..15
    sphereFamily('grazing', 'grazing rays (miss distance R(1 ± 10⁻ᵏ))', n, 103, (rnd, i) => {
      const R = 10 ** (-1 + 3 * rnd());
      const k = 1 + (i % 15);
      const b = R * (1 + (i % 2 ? 1 : -1) * 10 ** -k);
      const d = randomDir(rnd);
      const [u] = basis(d);
      const back = 5 * R;
      const e = [0, 1, 2].map((j) => b * u[j] - back * d[j]);
      return { e, d, c: [0, 0, 0], R };
    }),
    // e on the surface (as rounded), leaving it: with tMin the spawned ray must not hit its own point
    sphereFamily(
      'surface-spawn',
      'origin on the surface, tMin > 0 (a spawned ray)',
      n,
      104,
      (rnd) => {
        const R = 10 ** (-1 + 3 * rnd());
        const p = randomDir(rnd).map((x) => x * R);
        // half leave outward (should miss), half go back in (should hit the far side)
        const inward = rnd() < 0.5;
        const w = randomDir(rnd);
        const dot = w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
        const d = inward === dot < 0 ? w : w.map((x) => -x);
        return { e: p, d, c: [0, 0, 0], R };
      },
      1e-9,
    ),
    sphereFamily('inside', 'origin inside', n, 105, (rnd) => {
      const R = 10 ** (-2 + 4 * rnd());
      const e = randomDir(rnd).map((x) => x * R * rnd());
      return { e, d: randomDir(rnd), c: [0, 0, 0], R };
    }),
    sphereFamily('behind', 'sphere behind the origin', n, 106, (rnd) => {
      const R = 10 ** (-2 + 4 * rnd());
      const d = randomDir(rnd);
      const e = d.map((x) => x * R * (1.5 + 10 * rnd()));
      return { e, d, c: [0, 0, 0], R };
    }),
    // the scene translated by 1e3–1e12
    sphereFamily('offset', 'large coordinate offsets (1e3–1e12)', n, 107, (rnd) => {
      const T = randomDir(rnd).map((x) => x * 10 ** (3 + 9 * rnd()));
      const R = 0.5 + 2 * rnd();
      const d = randomDir(rnd);
      const [u] = basis(d);
      const off = R * 1.4 * (rnd() - 0.5);
      const e = [0, 1, 2].map((j) => T[j] - 10 * d[j] + off * u[j]);
      return { e, d, c: T, R };
    }),
    // |d| from 1e-150 to 1e150
    sphereFamily('scaled-d', '|d| from 1e-150 to 1e150', n, 108, (rnd) => {
      const s = 10 ** (-150 + 300 * rnd());
      const dir = randomDir(rnd);
      const R = 1;
      const target = randomDir(rnd).map((x) => x * 1.3 * rnd());
      const e = dir.map((x) => 8 * x);
      const d = unit(target[0] - e[0], target[1] - e[1], target[2] - e[2]).map((x) => x * s);
      return { e, d, c: [0, 0, 0], R };
    }),
  ];
}

function triangleFamily(
  id: string,
  label: string,
  n: number,
  seed: number,
  make: (rnd: () => number, i: number) => { e: number[]; d: number[]; a: number[]; b: number[]; c: number[] },
): TriangleFamily {
  const rnd = prng(seed);
  const rays = new Float64Array(6 * n),
    triangles = new Float64Array(9 * n);
  for (let i = 0; i < n; i++) {
    const k = make(rnd, i);
    rays.set([...k.e, ...k.d], 6 * i);
    triangles.set([...k.a, ...k.b, ...k.c], 9 * i);
  }
  const exact = new Float64Array(n);
  triangleExact(rays, triangles, exact, n, 0, Number.MAX_VALUE, false);
  return { kind: 'triangle', id, label, rays, triangles, exact };
}

const randPt = (rnd: () => number, s = 4) => [s * (2 * rnd() - 1), s * (2 * rnd() - 1), s * (2 * rnd() - 1)];

/**
 * A closed-mesh family: each ray aimed at a point of a shared edge (or at a
 * shared vertex) and tested against every triangle. Only edges and vertices
 * whose triangles all face the ray are used: at a silhouette the projected
 * triangles fold over each other, and a miss there is a graze, not a crack.
 */
function meshFamily(
  id: string,
  label: string,
  rays: number,
  seed: number,
  verts: number[][],
  faces: number[][],
  aim: 'edge' | 'vertex',
): TriangleFamily {
  const rnd = prng(seed);
  const g = faces.length;
  const R = new Float64Array(6 * rays * g),
    T = new Float64Array(9 * rays * g);
  const edgeFaces = new Map<string, number[]>();
  faces.forEach((f, fi) => {
    for (let k = 0; k < 3; k++) {
      const a = f[k],
        b = f[(k + 1) % 3];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      edgeFaces.set(key, [...(edgeFaces.get(key) ?? []), fi]);
    }
  });
  const shared = [...edgeFaces.entries()].filter(([, fs]) => fs.length === 2);
  const normal = (fi: number) => {
    const [a, b, c] = faces[fi].map((i) => verts[i]);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
      w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    return unit(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]);
  };
  const normals = faces.map((_, i) => normal(i));
  const facesAt = (v: number) => faces.map((f, i) => (f.includes(v) ? i : -1)).filter((i) => i >= 0);
  for (let i = 0; i < rays; i++) {
    let p: number[], e: number[], around: number[];
    for (;;) {
      if (aim === 'edge') {
        const [key, fs] = shared[Math.floor(rnd() * shared.length)];
        const [a, b] = key.split(',').map(Number);
        const s = 0.05 + 0.9 * rnd();
        p = [0, 1, 2].map((j) => verts[a][j] + s * (verts[b][j] - verts[a][j]));
        around = fs;
      } else {
        const v = Math.floor(rnd() * verts.length);
        p = verts[v];
        around = facesAt(v);
      }
      e = randomDir(rnd).map((x, j) => p[j] + 6 * x);
      const dir = unit(p[0] - e[0], p[1] - e[1], p[2] - e[2]);
      // every triangle at the aim point faces the ray, by a clear margin
      if (around.every((fi) => normals[fi][0] * dir[0] + normals[fi][1] * dir[1] + normals[fi][2] * dir[2] < -0.2))
        break;
    }
    const d = [p[0] - e[0], p[1] - e[1], p[2] - e[2]];
    for (let k = 0; k < g; k++) {
      R.set([...e, ...d], 6 * (i * g + k));
      const f = faces[k];
      T.set([...verts[f[0]], ...verts[f[1]], ...verts[f[2]]], 9 * (i * g + k));
    }
  }
  const exact = new Float64Array(rays * g);
  triangleExact(R, T, exact, rays * g, 0, Number.MAX_VALUE, false);
  return { kind: 'triangle', id, label, rays: R, triangles: T, exact, group: g };
}

/** An icosphere (icosahedron subdivided once), outward-facing. */
export function icosphere(): { verts: number[][]; faces: number[][] } {
  const t = (1 + Math.sqrt(5)) / 2;
  let verts = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ].map((v) => unit(v[0], v[1], v[2]) as number[]);
  let faces = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  const mid = new Map<string, number>();
  const next: number[][] = [];
  const m = (a: number, b: number) => {
    const key = a < b ? `${a},${b}` : `${b},${a}`;
    let i = mid.get(key);
    if (i === undefined) {
      const v = verts[a].map((x, j) => (x + verts[b][j]) / 2);
      i = verts.push(unit(v[0], v[1], v[2]) as number[]) - 1;
      mid.set(key, i);
    }
    return i;
  };
  for (const [a, b, c] of faces) {
    const ab = m(a, b),
      bc = m(b, c),
      ca = m(c, a);
    next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
  }
  faces = next;
  verts = verts.map((v) => v.map((x) => x * 2));
  return { verts, faces };
}

/**
 * A fan of 9 triangles around a raised vertex (vertex 0), counter-clockwise
 * seen from +z: rim vertex i at (cos 2πi/9, sin 2πi/9, 0.3 sin 3i), written out
 * as node 20 computes them, so that every engine builds the same mesh
 * (Chromium's Math.sin differs from node's in the last bit for some of these).
 */
export function fan(): { verts: number[][]; faces: number[][] } {
  const verts: number[][] = [
    [0.1, -0.05, 0.7],
    [1, 0, 0],
    [0.766044443118978, 0.6427876096865393, 0.042336002417960164],
    [0.17364817766693041, 0.984807753012208, -0.08382464945967776],
    [-0.4999999999999998, 0.8660254037844387, 0.12363554557252697],
    [-0.9396926207859083, 0.3420201433256689, -0.16097187540013047],
    [-0.9396926207859084, -0.34202014332566866, 0.19508635204713504],
    [-0.5000000000000004, -0.8660254037844385, -0.22529617403150284],
    [0.17364817766692997, -0.9848077530122081, 0.25099669156081683],
    [0.7660444431189778, -0.6427876096865396, -0.27167350860198713],
  ];
  const k = 9;
  const faces = Array.from({ length: k }, (_, i) => [0, 1 + i, 1 + ((i + 1) % k)]);
  return { verts, faces };
}

/** The triangle families: the ordinary scene (as for spheres), then the precision issue's hard cases. */
export function triangleFamilies(n = 400, ordinary = ORDINARY_CASES): TriangleFamily[] {
  const { verts: fanVerts, faces: fanFaces } = fan();
  const ico = icosphere();
  return [
    ordinaryTriangleFamily(ordinary),
    // within 1e-12 (relative) of an edge or a vertex, either side
    triangleFamily('near-edge', 'rays within 1e-12 of an edge or a vertex', n, 201, (rnd, i) => {
      const a = randPt(rnd),
        b = randPt(rnd),
        c = randPt(rnd);
      const side = i % 2 ? 1 : -1;
      const eps = 10 ** (-12 - 3 * rnd()) * side;
      const onVertex = i % 5 === 0;
      const s = onVertex ? 0 : rnd();
      // a point on edge a–b, pushed off it by eps towards (or away from) c
      const p = [0, 1, 2].map((j) => a[j] + s * (b[j] - a[j]) + eps * (c[j] - a[j]));
      const e = [0, 1, 2].map((j) => p[j] + 5 * (2 * rnd() - 1)).map((x, j) => x + (j === 2 ? 8 : 0));
      return { e, d: [p[0] - e[0], p[1] - e[1], p[2] - e[2]], a, b, c };
    }),
    // within 1e-9 rad of the plane
    triangleFamily('near-parallel', 'rays nearly parallel to the plane (1e-9 rad)', n, 202, (rnd) => {
      const a = [-2, -2, 0],
        b = [3, -1, 0],
        c = [-1, 3, 0];
      const ang = 10 ** (-9 - 3 * rnd()) * (rnd() < 0.5 ? 1 : -1);
      const az = 2 * Math.PI * rnd();
      const d = [Math.cos(az) * Math.cos(ang), Math.sin(az) * Math.cos(ang), Math.sin(ang)];
      const p = [2 * rnd() - 1, 2 * rnd() - 1, 0];
      const back = 3;
      const e = [0, 1, 2].map((j) => p[j] - back * d[j]);
      return { e, d, a, b, c };
    }),
    // slivers (one tiny height) and needles (two tiny sides)
    triangleFamily('sliver', 'slivers and needles', n, 203, (rnd, i) => {
      const a = randPt(rnd),
        b = randPt(rnd);
      const w = 10 ** (-6 - 8 * rnd());
      const s = rnd();
      const perp = randPt(rnd, 1);
      const c =
        i % 2
          ? [0, 1, 2].map((j) => a[j] + s * (b[j] - a[j]) + w * perp[j])
          : [0, 1, 2].map((j) => a[j] + w * perp[j] + w * 0.5 * (b[j] - a[j]));
      const bb = i % 2 ? b : [0, 1, 2].map((j) => a[j] + w * (b[j] - a[j]));
      const beta = rnd(),
        gamma = (1 - beta) * rnd();
      const p = [0, 1, 2].map((j) => a[j] + beta * (bb[j] - a[j]) + gamma * (c[j] - a[j]));
      const e = randomDir(rnd).map((x, j) => p[j] + 6 * x);
      return { e, d: [p[0] - e[0], p[1] - e[1], p[2] - e[2]], a, b: bb, c };
    }),
    // an ordinary triangle and ray moved 1e3–1e12 from the origin: the
    // coordinates keep fewer bits of the triangle's shape
    triangleFamily('tri-offset', 'large coordinate offsets (1e3–1e12)', n, 207, (rnd) => {
      const off = randomDir(rnd).map((x) => x * 10 ** (3 + 9 * rnd()));
      const a = randPt(rnd).map((x, j) => x + off[j]),
        b = randPt(rnd).map((x, j) => x + off[j]),
        c = randPt(rnd).map((x, j) => x + off[j]);
      const beta = 1.4 * rnd() - 0.2,
        gamma = (1.2 - beta) * rnd() - 0.1;
      const p = [0, 1, 2].map((j) => a[j] + beta * (b[j] - a[j]) + gamma * (c[j] - a[j]));
      const e = randomDir(rnd).map((x, j) => p[j] + 10 * x);
      return { e, d: [p[0] - e[0], p[1] - e[1], p[2] - e[2]], a, b, c };
    }),
    meshFamily(
      'fan-edges',
      'fan around a vertex: rays at shared edges',
      Math.max(50, n >> 2),
      204,
      fanVerts,
      fanFaces,
      'edge',
    ),
    meshFamily('ico-edges', 'icosphere: rays at shared edges', Math.max(50, n >> 3), 205, ico.verts, ico.faces, 'edge'),
    meshFamily(
      'ico-vertices',
      'icosphere: rays at shared vertices',
      Math.max(50, n >> 3),
      206,
      ico.verts,
      ico.faces,
      'vertex',
    ),
  ];
}

export interface FamilyStats {
  family: string;
  method: string;
  precision: Precision;
  cases: number;
  /** verdicts that differ from exact (for a closed mesh: rays that hit it falsely; cracks are counted apart) */
  misclassified: number;
  /** both hit: t error in ulps of the precision */
  ulpMedian: number;
  ulpP99: number;
  ulpMax: number;
  /** closed meshes: rays that exact says hit and the method misses on every triangle */
  cracks: number;
  /** triangles, both hit: the largest |β − β_exact| or |γ − γ_exact| in units of the precision's u (2⁻⁵³ or 2⁻²⁴); NaN when not measured */
  baryMax: number;
}

function quantile(xs: number[], q: number): number {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * (s.length - 1)))];
}

/** Runs one method × precision over a family with the batch kernels and compares with exact. */
export function measure(f: Family, method: string, precision: Precision, maxUlps?: number): FamilyStats {
  const out = new Float64Array(f.exact.length);
  if (f.kind === 'sphere')
    intersectSpheres(f.rays, f.spheres, out, { method: method as 'stable', precision, tMin: f.tMin, maxUlps });
  else intersectTriangles(f.rays, f.triangles, out, { method: method as 'watertight', precision, maxUlps });
  const stats = compare(f, out, method, precision);
  if (f.kind === 'triangle') stats.baryMax = baryError(f, out, method as TriangleMethod, precision);
  return stats;
}

const P = (a: Float64Array, j: number) => ({ x: a[j], y: a[j + 1], z: a[j + 2] });
const tr = createTriangleTrace(),
  tx = createTriangleTrace();

/** The largest β or γ error against exact over the cases both hit, in units of u (traces: the kernels return t only). */
function baryError(f: TriangleFamily, out: Float64Array, method: TriangleMethod, precision: Precision): number {
  const unit = precision === 'float32' ? 2 ** -24 : 2 ** -53;
  let worst = NaN;
  for (let i = 0; i < f.exact.length; i++) {
    if (out[i] === Infinity || f.exact[i] === Infinity) continue;
    const ray = { origin: P(f.rays, 6 * i), direction: P(f.rays, 6 * i + 3) };
    const t = { a: P(f.triangles, 9 * i), b: P(f.triangles, 9 * i + 3), c: P(f.triangles, 9 * i + 6) };
    traceTriangle(ray, t, { method, precision }, tr);
    traceTriangle(ray, t, { method: 'exact' }, tx);
    const e = Math.max(Math.abs(tr.beta - tx.beta), Math.abs(tr.gamma - tx.gamma)) / unit;
    if (!(e <= worst)) worst = e;
  }
  return worst;
}

/** Compares a method's t per case (+Infinity for a miss) with exact's. */
export function compare(f: Family, out: Float64Array, method: string, precision: Precision): FamilyStats {
  const n = f.exact.length;
  const ulp = precision === 'float32' ? ulpDistance32 : ulpDistance;
  let mis = 0;
  const errs: number[] = [];
  for (let i = 0; i < n; i++) {
    const a = out[i] !== Infinity,
      b = f.exact[i] !== Infinity;
    if (a !== b) mis++;
    else if (a) errs.push(ulp(out[i], f.exact[i]));
  }
  let cracks = 0;
  if (f.kind === 'triangle' && f.group !== undefined) {
    // A mesh's verdict is per ray (does it hit the mesh?): a crack is exact
    // hitting and the method missing every triangle; a false hit the reverse.
    // Which of two triangles at a shared edge reports the hit is not an error.
    mis = 0;
    for (let i = 0; i < n; i += f.group) {
      let ex = false,
        me = false;
      for (let k = 0; k < f.group; k++) {
        ex ||= f.exact[i + k] !== Infinity;
        me ||= out[i + k] !== Infinity;
      }
      if (ex && !me) cracks++;
      else if (me && !ex) mis++;
    }
  }
  return {
    family: f.id,
    method,
    precision,
    cases: f.kind === 'triangle' && f.group ? n / f.group : n,
    misclassified: mis,
    ulpMedian: quantile(errs, 0.5),
    ulpP99: quantile(errs, 0.99),
    ulpMax: quantile(errs, 1),
    cracks,
    baryMax: NaN,
  };
}
