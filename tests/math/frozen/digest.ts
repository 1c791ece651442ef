// Digests of what the float64 and float32 kernels and traces compute, over
// the benchmark's scene, seeded random cases and the hard-case families: the
// frozen copy that tests/math/frozen.test.ts holds the rewritten kernels to,
// bit for bit. The family inputs are stored in the fixture (compressed), so a
// change to the families (src/bench/hardcases.ts) does not move the goalposts.
import { createHash } from 'node:crypto';
import { brotliCompressSync, brotliDecompressSync } from 'node:zlib';
import {
  createSphereTrace,
  createTriangleTrace,
  intersectSpheres,
  intersectTriangles,
  traceSphere,
  traceTriangle,
  type Precision,
  type SphereMethod,
  type TriangleMethod,
} from '../../../src/math';
import { makeScene, prng } from '../../../src/bench/scene';

export interface FrozenFamily {
  id: string;
  kind: 'sphere' | 'triangle';
  tMin: number;
  rays: Float64Array;
  prims: Float64Array;
}

/** The methods and precisions frozen: the kernels this track rewrites (robust and exact are not). */
export const FROZEN_SPHERE: [Exclude<SphereMethod, 'exact'>, Precision][] = [
  ['textbook', 'float64'],
  ['stable', 'float64'],
  ['textbook', 'float32'],
  ['stable', 'float32'],
];
export const FROZEN_TRIANGLE: [Exclude<TriangleMethod, 'exact'>, Precision][] = [
  ['cramer', 'float64'],
  ['moller-trumbore', 'float64'],
  ['watertight', 'float64'],
  ['cramer', 'float32'],
  ['moller-trumbore', 'float32'],
  ['watertight', 'float32'],
];

export const hash = (a: Float64Array): string =>
  createHash('sha256')
    .update(Buffer.from(a.buffer, a.byteOffset, a.byteLength))
    .digest('hex')
    .slice(0, 24);

export function pack(fams: FrozenFamily[]): string {
  const parts = fams.map((f) => ({
    id: f.id,
    kind: f.kind,
    tMin: f.tMin,
    rays: Buffer.from(f.rays.buffer, f.rays.byteOffset, f.rays.byteLength).toString('base64'),
    prims: Buffer.from(f.prims.buffer, f.prims.byteOffset, f.prims.byteLength).toString('base64'),
  }));
  return brotliCompressSync(Buffer.from(JSON.stringify(parts))).toString('base64');
}

export function unpack(s: string): FrozenFamily[] {
  const parts = JSON.parse(brotliDecompressSync(Buffer.from(s, 'base64')).toString()) as {
    id: string;
    kind: 'sphere' | 'triangle';
    tMin: number;
    rays: string;
    prims: string;
  }[];
  const f64 = (b64: string) => {
    const b = Buffer.from(b64, 'base64');
    return new Float64Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
  };
  return parts.map((p) => ({ id: p.id, kind: p.kind, tMin: p.tMin, rays: f64(p.rays), prims: f64(p.prims) }));
}

/** Seeded ordinary-ish cases: coordinates within ±8, rays aimed near the primitive, some far off. */
export function randomCases(
  n: number,
  seed: number,
): { sphereRays: Float64Array; spheres: Float64Array; triangleRays: Float64Array; triangles: Float64Array } {
  const rnd = prng(seed);
  const u = (a: number, b: number) => a + (b - a) * rnd();
  const sphereRays = new Float64Array(6 * n),
    spheres = new Float64Array(4 * n),
    triangleRays = new Float64Array(6 * n),
    triangles = new Float64Array(9 * n);
  for (let i = 0; i < n; i++) {
    const c = [u(-8, 8), u(-8, 8), u(-8, 8)];
    const R = u(0.1, 4);
    const e = [u(-8, 8), u(-8, 8), u(-8, 8)];
    const s = u(0.05, 3); // direction scale: d need not be unit
    const d = [0, 1, 2].map((k) => s * (c[k] + u(-1.5, 1.5) * R - e[k]));
    sphereRays.set([...e, ...d], 6 * i);
    spheres.set([...c, R], 4 * i);
    const a = [u(-8, 8), u(-8, 8), u(-8, 8)];
    const b = a.map((x) => x + u(-4, 4));
    const q = a.map((x) => x + u(-4, 4));
    const beta = u(-0.3, 1.1),
      gamma = u(-0.3, 1.1);
    const p = [0, 1, 2].map((k) => a[k] + beta * (b[k] - a[k]) + gamma * (q[k] - a[k]));
    const o = [u(-8, 8), u(-8, 8), u(-8, 8)];
    triangleRays.set([...o, ...[0, 1, 2].map((k) => s * (p[k] - o[k]))], 6 * i);
    triangles.set([...a, ...b, ...q], 9 * i);
  }
  return { sphereRays, spheres, triangleRays, triangles };
}

const SPHERE_FIELDS = ['A', 'B', 'C', 'discriminant', 't0', 't1', 'perpDistance', 't'] as const;
const TRIANGLE_FIELDS = [
  'beta',
  'gamma',
  'alpha',
  'tPlane',
  'det',
  't',
  'a',
  'b',
  'c',
  'd',
  'e',
  'f',
  'g',
  'h',
  'i',
  'j',
  'k',
  'l',
  'M',
] as const;

const V = (a: Float64Array, j: number) => ({ x: a[j], y: a[j + 1], z: a[j + 2] });

/** Every step value of traceSphere over the cases, in one array (flags as 0/1). */
export function sphereSteps(
  rays: Float64Array,
  spheres: Float64Array,
  method: SphereMethod,
  precision: Precision,
  tMin: number,
): Float64Array {
  const n = rays.length / 6;
  const w = SPHERE_FIELDS.length + 3;
  const out = new Float64Array(n * w);
  const tr = createSphereTrace();
  for (let i = 0; i < n; i++) {
    traceSphere(
      { origin: V(rays, 6 * i), direction: V(rays, 6 * i + 3) },
      { center: V(spheres, 4 * i), radius: spheres[4 * i + 3] },
      { method, precision, tMin },
      tr,
    );
    SPHERE_FIELDS.forEach((k, m) => (out[w * i + m] = tr[k]));
    out[w * i + SPHERE_FIELDS.length] = +tr.hit;
    out[w * i + SPHERE_FIELDS.length + 1] = tr.root;
    out[w * i + SPHERE_FIELDS.length + 2] = +tr.originInside;
  }
  return out;
}

/** Every step value of traceTriangle over the cases, in one array (flags as 0/1). */
export function triangleSteps(
  rays: Float64Array,
  tris: Float64Array,
  method: TriangleMethod,
  precision: Precision,
  cullBackfaces: boolean,
): Float64Array {
  const n = rays.length / 6;
  const w = TRIANGLE_FIELDS.length + 3;
  const out = new Float64Array(n * w);
  const tr = createTriangleTrace();
  for (let i = 0; i < n; i++) {
    traceTriangle(
      { origin: V(rays, 6 * i), direction: V(rays, 6 * i + 3) },
      { a: V(tris, 9 * i), b: V(tris, 9 * i + 3), c: V(tris, 9 * i + 6) },
      { method, precision, cullBackfaces },
      tr,
    );
    TRIANGLE_FIELDS.forEach((k, m) => (out[w * i + m] = tr[k]));
    out[w * i + TRIANGLE_FIELDS.length] = +tr.hit;
    out[w * i + TRIANGLE_FIELDS.length + 1] = +tr.frontFace;
    out[w * i + TRIANGLE_FIELDS.length + 2] = +tr.culled;
  }
  return out;
}

export type Digests = Record<string, string>;

/** All digests: kernel t arrays (bench scene, random cases, families) and trace steps (random cases, families). */
export function computeDigests(families: FrozenFamily[]): Digests {
  const d: Digests = {};
  const scene = makeScene(65536);
  d['input bench scene'] = hash(
    new Float64Array([...scene.sphereRays, ...scene.spheres, ...scene.triangleRays, ...scene.triangles]),
  );
  const rc = randomCases(4000, 7);
  const sets = [
    { id: 'bench', kind: 'sphere', tMin: 0, rays: scene.sphereRays, prims: scene.spheres },
    { id: 'bench', kind: 'triangle', tMin: 0, rays: scene.triangleRays, prims: scene.triangles },
    { id: 'random', kind: 'sphere', tMin: 0, rays: rc.sphereRays, prims: rc.spheres },
    { id: 'random tMin 1', kind: 'sphere', tMin: 1, rays: rc.sphereRays, prims: rc.spheres },
    { id: 'random', kind: 'triangle', tMin: 0, rays: rc.triangleRays, prims: rc.triangles },
    { id: 'random tMin 1', kind: 'triangle', tMin: 1, rays: rc.triangleRays, prims: rc.triangles },
    ...families,
  ] as FrozenFamily[];
  for (const s of sets) {
    const n = s.rays.length / 6;
    const out = new Float64Array(n);
    if (s.kind === 'sphere') {
      for (const [m, p] of FROZEN_SPHERE) {
        intersectSpheres(s.rays, s.prims, out, { method: m, precision: p, tMin: s.tMin });
        d[`t sphere ${s.id} ${m} ${p}`] = hash(out);
        if (s.id !== 'bench') d[`steps sphere ${s.id} ${m} ${p}`] = hash(sphereSteps(s.rays, s.prims, m, p, s.tMin));
      }
    } else {
      for (const [m, p] of FROZEN_TRIANGLE)
        for (const cull of [false, true]) {
          intersectTriangles(s.rays, s.prims, out, { method: m, precision: p, tMin: s.tMin, cullBackfaces: cull });
          const tag = `${s.id} ${m} ${p}${cull ? ' cull' : ''}`;
          d[`t triangle ${tag}`] = hash(out);
          if (s.id !== 'bench' && s.tMin === 0)
            d[`steps triangle ${tag}`] = hash(triangleSteps(s.rays, s.prims, m, p, cull));
        }
    }
  }
  return d;
}
