// three.js's Ray as the benchmark's peer: the same packed data turned into
// three.js objects once, then Ray.intersectSphere / Ray.intersectTriangle run
// over them. Lives in src/scene because scene/ is the one folder that imports
// three.js. three.js assumes a unit direction for spheres, so the benchmark's
// rays are unit length.
import { Ray, Sphere, Vector3 } from 'three';

export interface PeerData {
  rays: Ray[];
  spheres: Sphere[];
  tris: Vector3[];
  target: Vector3;
}

export const THREE_REVISION = (await import('three')).REVISION;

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
