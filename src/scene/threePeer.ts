// three.js's Ray as the benchmark's peer: the same packed data turned into
// three.js objects once, then Ray.intersectSphere / Ray.intersectTriangle run
// over them. Lives in src/scene because scene/ is the one folder that imports
// three.js. three.js assumes a unit direction for spheres, so the benchmark's
// rays are unit length.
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

/** Ray i against sphere i with three.js; returns the hit count. */
export function peerSpheres(p: PeerData): number {
  let hits = 0;
  const { rays, spheres, target } = p;
  for (let i = 0; i < rays.length; i++) if (rays[i].intersectSphere(spheres[i], target) !== null) hits++;
  return hits;
}

/** Ray i against triangle i (no culling) with three.js; returns the hit count. */
export function peerTriangles(p: PeerData): number {
  let hits = 0;
  const { rays, tris, target } = p;
  for (let i = 0; i < rays.length; i++)
    if (rays[i].intersectTriangle(tris[3 * i], tris[3 * i + 1], tris[3 * i + 2], false, target) !== null) hits++;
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
