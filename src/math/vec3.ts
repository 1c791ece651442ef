// Vec3 and the few operations the intersectors and the page need.
// Free functions with the result first where one is written (gl-matrix style),
// so a caller can reuse its objects; a THREE.Vector3 fits the interface.

export interface Vec3 {
  x: number;
  y: number;
  z: number;
}

/** A new vector (for set-up code; hot paths write into a given `out`). */
export function vec3(x = 0, y = 0, z = 0): Vec3 {
  return { x, y, z };
}

/** out = v; returns out. */
export function copy(out: Vec3, v: Vec3): Vec3 {
  out.x = v.x;
  out.y = v.y;
  out.z = v.z;
  return out;
}

/** out = (x, y, z); returns out. */
export function set(out: Vec3, x: number, y: number, z: number): Vec3 {
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}

/** u · v, evaluated left to right: ux·vx + uy·vy + uz·vz. */
export function dot(u: Vec3, v: Vec3): number {
  return u.x * v.x + u.y * v.y + u.z * v.z;
}

/** out = u − v; returns out. */
export function sub(out: Vec3, u: Vec3, v: Vec3): Vec3 {
  out.x = u.x - v.x;
  out.y = u.y - v.y;
  out.z = u.z - v.z;
  return out;
}

/** out = u × v; returns out (out may alias neither input). */
export function cross(out: Vec3, u: Vec3, v: Vec3): Vec3 {
  const x = u.y * v.z - u.z * v.y;
  const y = u.z * v.x - u.x * v.z;
  const z = u.x * v.y - u.y * v.x;
  out.x = x;
  out.y = y;
  out.z = z;
  return out;
}

/** √(v · v). */
export function length(v: Vec3): number {
  return Math.hypot(v.x, v.y, v.z);
}

/** out = e + t·d, the ray's point at t; returns out. */
export function rayPoint(out: Vec3, e: Vec3, d: Vec3, t: number): Vec3 {
  out.x = e.x + t * d.x;
  out.y = e.y + t * d.y;
  out.z = e.z + t * d.z;
  return out;
}

/** out = (p − c)/R, the sphere's outward unit normal at a point p on it; returns out. */
export function sphereNormal(out: Vec3, c: Vec3, R: number, p: Vec3): Vec3 {
  out.x = (p.x - c.x) / R;
  out.y = (p.y - c.y) / R;
  out.z = (p.z - c.z) / R;
  return out;
}
