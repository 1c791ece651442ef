// three.js's Ray as the benchmark's peer, two ways, both with three.js's own
// verdicts (Ray.intersectSphere / Ray.intersectTriangle, no culling):
// - P1, as a scene graph holds them: the packed data turned into three.js
//   objects once (a Ray, Sphere or three Vector3s per test), then the tests
//   run over them. node stores their coordinates boxed, so each test follows
//   pointers.
// - P2, three.js used well: one Ray, one Sphere and three Vector3s, created
//   once and filled from the packed arrays per test (the fair peer: the same
//   data layout the kernels read).
// The bench's peers are the one place outside src/scene that imports three.js.
// three.js assumes a unit direction for spheres, so the benchmark's rays are
// unit length.
import { Ray, REVISION, Sphere, Vector3 } from 'three';

export interface PeerData {
  rays: Ray[];
  spheres: Sphere[];
  tris: Vector3[];
  target: Vector3;
}

export const THREE_REVISION = REVISION;

/** three.js objects for packed rays (6 per ray), spheres (4) and triangles (9). */
export function makePeerData(rays: Float64Array, spheres: Float64Array, tris: Float64Array): PeerData {
  const n = rays.length / 6;
  const r: Ray[] = [];
  const s: Sphere[] = [];
  const t: Vector3[] = [];
  for (let i = 0; i < n; i++) {
    r.push(
      new Ray(
        new Vector3(rays[6 * i], rays[6 * i + 1], rays[6 * i + 2]),
        new Vector3(rays[6 * i + 3], rays[6 * i + 4], rays[6 * i + 5]),
      ),
    );
  }
  for (let i = 0; i < spheres.length / 4; i++)
    s.push(new Sphere(new Vector3(spheres[4 * i], spheres[4 * i + 1], spheres[4 * i + 2]), spheres[4 * i + 3]));
  for (let i = 0; i < tris.length / 3; i++) t.push(new Vector3(tris[3 * i], tris[3 * i + 1], tris[3 * i + 2]));
  return { rays: r, spheres: s, tris: t, target: new Vector3() };
}

/** P1: ray i against sphere i with three.js's objects per test; returns the hit count. */
export function peerSpheres(p: PeerData): number {
  let hits = 0;
  const { rays, spheres, target } = p;
  for (let i = 0; i < rays.length; i++) if (rays[i].intersectSphere(spheres[i], target) !== null) hits++;
  return hits;
}

/** P1: ray i against triangle i (no culling) with three.js's objects per test; returns the hit count. */
export function peerTriangles(p: PeerData): number {
  let hits = 0;
  const { rays, tris, target } = p;
  for (let i = 0; i < rays.length; i++)
    if (rays[i].intersectTriangle(tris[3 * i], tris[3 * i + 1], tris[3 * i + 2], false, target) !== null) hits++;
  return hits;
}

// P2's objects: created once, refilled per test.
const ray2 = new Ray(),
  sphere2 = new Sphere(),
  a2 = new Vector3(),
  b2 = new Vector3(),
  c2 = new Vector3(),
  target2 = new Vector3();

/** P2: ray i against sphere i with one reused Ray and Sphere filled from the packed arrays; returns the hit count. */
export function peer2Spheres(rays: Float64Array, spheres: Float64Array, n: number): number {
  const ray = ray2,
    sph = sphere2,
    target = target2;
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 4) {
    ray.origin.set(rays[i], rays[i + 1], rays[i + 2]);
    ray.direction.set(rays[i + 3], rays[i + 4], rays[i + 5]);
    sph.center.set(spheres[j], spheres[j + 1], spheres[j + 2]);
    sph.radius = spheres[j + 3];
    if (ray.intersectSphere(sph, target) !== null) hits++;
  }
  return hits;
}

/** P2: ray i against triangle i (no culling) with one reused Ray and three Vector3s; returns the hit count. */
export function peer2Triangles(rays: Float64Array, tris: Float64Array, n: number): number {
  const ray = ray2,
    a = a2,
    b = b2,
    c = c2,
    target = target2;
  let hits = 0;
  for (let k = 0, i = 0, j = 0; k < n; k++, i += 6, j += 9) {
    ray.origin.set(rays[i], rays[i + 1], rays[i + 2]);
    ray.direction.set(rays[i + 3], rays[i + 4], rays[i + 5]);
    a.set(tris[j], tris[j + 1], tris[j + 2]);
    b.set(tris[j + 3], tris[j + 4], tris[j + 5]);
    c.set(tris[j + 6], tris[j + 7], tris[j + 8]);
    if (ray.intersectTriangle(a, b, c, false, target) !== null) hits++;
  }
  return hits;
}

const _p = new Vector3();

/**
 * three.js's answers as t per case, for the error report: t = (p − e)·d/(d·d)
 * from the point it returns (+Infinity for null). three.js assumes a unit d
 * and has no tMin; that is its semantics, and the report says so.
 */
export function peerSphereTs(rays: Float64Array, spheres: Float64Array, out: Float64Array): void {
  const ray = new Ray(),
    sph = new Sphere();
  for (let i = 0; i < out.length; i++) {
    ray.origin.set(rays[6 * i], rays[6 * i + 1], rays[6 * i + 2]);
    ray.direction.set(rays[6 * i + 3], rays[6 * i + 4], rays[6 * i + 5]);
    sph.center.set(spheres[4 * i], spheres[4 * i + 1], spheres[4 * i + 2]);
    sph.radius = spheres[4 * i + 3];
    const p = ray.intersectSphere(sph, _p);
    out[i] = p ? _p.sub(ray.origin).dot(ray.direction) / ray.direction.lengthSq() : Infinity;
  }
}

export function peerTriangleTs(rays: Float64Array, tris: Float64Array, out: Float64Array): void {
  const ray = new Ray(),
    a = new Vector3(),
    b = new Vector3(),
    c = new Vector3();
  for (let i = 0; i < out.length; i++) {
    ray.origin.set(rays[6 * i], rays[6 * i + 1], rays[6 * i + 2]);
    ray.direction.set(rays[6 * i + 3], rays[6 * i + 4], rays[6 * i + 5]);
    a.set(tris[9 * i], tris[9 * i + 1], tris[9 * i + 2]);
    b.set(tris[9 * i + 3], tris[9 * i + 4], tris[9 * i + 5]);
    c.set(tris[9 * i + 6], tris[9 * i + 7], tris[9 * i + 8]);
    const p = ray.intersectTriangle(a, b, c, false, _p);
    out[i] = p ? _p.sub(ray.origin).dot(ray.direction) / ray.direction.lengthSq() : Infinity;
  }
}
