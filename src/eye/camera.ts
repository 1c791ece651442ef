// The eye's camera: at e, looking at a target (by default the middle of the
// scene, halfway between the sphere's centre and the triangle's centroid), up
// +y, a vertical field of view (50° by default), one ray per pixel through the
// pixel's centre. Pixels are numbered row by row from the top left, as in an
// ImageData: pixel = row·width + column.
//
// The basis (f forward, r right, v up, all unit):
//   f = (target − e)/|target − e|,
//   r = f × ŷ normalised = (−f_z, 0, f_x)/√(f_x² + f_z²)   (exact component moves),
//   v = r × f.
// f × ŷ is formed without rounding, so r is defined whenever f_x or f_z is
// nonzero, however small; only a view exactly along ±y needs a fallback (see
// cameraBasis). Pixel (i, j) looks along
//   dir = f + s_x·r + s_y·v,  s_x = (2(i + ½)/W − 1)·tan(fov/2)·W/H,  s_y = (1 − 2(j + ½)/H)·tan(fov/2),
// a direction whose component along f is 1 (so it need not be unit length).

import type { Vec3 } from '../math';

export const DEFAULT_WIDTH = 256;
export const DEFAULT_HEIGHT = 144;
/** The large image: twice the default in each direction. */
export const LARGE_WIDTH = 512;
export const LARGE_HEIGHT = 288;
export const DEFAULT_FOV_DEG = 50;

export interface CameraOptions {
  /** Image size in pixels (default 256 × 144). */
  width?: number;
  height?: number;
  /** Vertical field of view in degrees, in (0, 180) (default 50). */
  fovDeg?: number;
  /** Where the camera looks; default the middle of the scene. */
  target?: Vec3;
}

/** A camera as numbers: position, unit basis, and the half extents of the image plane at distance 1. */
export interface Camera {
  width: number;
  height: number;
  fovDeg: number;
  /** The eye, e. */
  ex: number;
  ey: number;
  ez: number;
  /** Forward f, right r, up v: an orthonormal basis. */
  fx: number;
  fy: number;
  fz: number;
  rx: number;
  ry: number;
  rz: number;
  vx: number;
  vy: number;
  vz: number;
  /** tan(fov/2)·W/H and tan(fov/2): the image plane's half width and half height at distance 1 along f. */
  halfW: number;
  halfH: number;
}

export function createCamera(): Camera {
  return {
    width: DEFAULT_WIDTH,
    height: DEFAULT_HEIGHT,
    fovDeg: DEFAULT_FOV_DEG,
    ex: 0,
    ey: 0,
    ez: 0,
    fx: 0,
    fy: 0,
    fz: -1,
    rx: 1,
    ry: 0,
    rz: 0,
    vx: 0,
    vy: 1,
    vz: 0,
    halfW: 0,
    halfH: 0,
  };
}

/** The middle of the scene: halfway between the sphere's centre and the triangle's centroid. */
export function sceneMiddle(center: Vec3, a: Vec3, b: Vec3, c: Vec3, out: Vec3): Vec3 {
  out.x = 0.5 * center.x + (a.x + b.x + c.x) / 6;
  out.y = 0.5 * center.y + (a.y + b.y + c.y) / 6;
  out.z = 0.5 * center.z + (a.z + b.z + c.z) / 6;
  return out;
}

/** Which primitives an image shows (the page's `view`). */
export type EyeShow = 'both' | 'sphere' | 'triangle';

/** The triangle's centroid (to out) and its bounding radius about it: the largest distance to a vertex. */
export function triangleCentroid(a: Vec3, b: Vec3, c: Vec3, out: Vec3): number {
  out.x = (a.x + b.x + c.x) / 3;
  out.y = (a.y + b.y + c.y) / 3;
  out.z = (a.z + b.z + c.z) / 3;
  return Math.max(
    Math.hypot(a.x - out.x, a.y - out.y, a.z - out.z),
    Math.hypot(b.x - out.x, b.y - out.y, b.z - out.z),
    Math.hypot(c.x - out.x, c.y - out.y, c.z - out.z),
  );
}

/** The middle of the shown primitives: the sphere's centre, the triangle's centroid, or sceneMiddle for both. */
export function shownMiddle(scene: { center: Vec3; a: Vec3; b: Vec3; c: Vec3 }, show: EyeShow, out: Vec3): Vec3 {
  if (show === 'sphere') {
    out.x = scene.center.x;
    out.y = scene.center.y;
    out.z = scene.center.z;
  } else if (show === 'triangle') triangleCentroid(scene.a, scene.b, scene.c, out);
  else sceneMiddle(scene.center, scene.a, scene.b, scene.c, out);
  return out;
}

function checkSize(name: string, v: number): number {
  if (!Number.isInteger(v) || v < 1 || v > 4096)
    throw new RangeError(`camera ${name} must be an integer in 1…4096 (got ${v})`);
  return v;
}

/**
 * Sets `cam` to look from e at target. Fallbacks, each a defined choice:
 * - e = target (no direction to look along): look along −z, three.js's default camera.
 * - looking exactly along ±y (f_x = f_z = 0, so f × ŷ = 0): right is +x and up is
 *   −z looking down, +z looking up — the limit of a camera tilted down (or up)
 *   from looking along −z, so the image does not flip as the view passes the pole.
 * Non-finite e or target give a camera whose rays are NaN: every pixel misses.
 * A size or field of view out of range is a programming error (RangeError).
 */
export function cameraBasis(cam: Camera, e: Vec3, target: Vec3, options: CameraOptions = {}): Camera {
  const W = checkSize('width', options.width ?? DEFAULT_WIDTH);
  const H = checkSize('height', options.height ?? DEFAULT_HEIGHT);
  const fov = options.fovDeg ?? DEFAULT_FOV_DEG;
  if (!(fov > 0 && fov < 180)) throw new RangeError(`camera fovDeg must be in (0, 180) degrees (got ${fov})`);
  cam.width = W;
  cam.height = H;
  cam.fovDeg = fov;
  cam.ex = e.x;
  cam.ey = e.y;
  cam.ez = e.z;
  let fx = target.x - e.x,
    fy = target.y - e.y,
    fz = target.z - e.z;
  // Math.hypot: no overflow or underflow for a target 1e200 away or 1e-200 close.
  const fl = Math.hypot(fx, fy, fz);
  if (fl === 0) {
    fx = 0;
    fy = 0;
    fz = -1;
  } else {
    fx /= fl;
    fy /= fl;
    fz /= fl;
  }
  cam.fx = fx;
  cam.fy = fy;
  cam.fz = fz;
  const rl = Math.hypot(fx, fz);
  if (rl === 0) {
    cam.rx = 1;
    cam.ry = 0;
    cam.rz = 0;
  } else {
    cam.rx = -fz / rl;
    cam.ry = 0;
    cam.rz = fx / rl;
  }
  // v = r × f
  cam.vx = cam.ry * fz - cam.rz * fy;
  cam.vy = cam.rz * fx - cam.rx * fz;
  cam.vz = cam.rx * fy - cam.ry * fx;
  const tanHalf = Math.tan((fov * Math.PI) / 360);
  cam.halfH = tanHalf;
  cam.halfW = (tanHalf * W) / H;
  return cam;
}

/**
 * Fills rays (6 numbers per pixel, at least width·height·6 of them) with one
 * ray per pixel from e through the pixel's centre; returns the pixel count.
 */
export function fillPixelRays(cam: Camera, rays: Float64Array): number {
  const W = cam.width,
    H = cam.height;
  const n = W * H;
  if (rays.length < 6 * n)
    throw new RangeError(`fillPixelRays: rays holds ${rays.length / 6} rays, the image has ${n}`);
  const sxScale = (2 * cam.halfW) / W,
    syScale = (2 * cam.halfH) / H;
  let i = 0;
  for (let j = 0; j < H; j++) {
    const sy = cam.halfH - (j + 0.5) * syScale;
    const bx = cam.fx + sy * cam.vx,
      by = cam.fy + sy * cam.vy,
      bz = cam.fz + sy * cam.vz;
    for (let c = 0; c < W; c++, i += 6) {
      const sx = (c + 0.5) * sxScale - cam.halfW;
      rays[i] = cam.ex;
      rays[i + 1] = cam.ey;
      rays[i + 2] = cam.ez;
      rays[i + 3] = bx + sx * cam.rx;
      rays[i + 4] = by + sx * cam.ry;
      rays[i + 5] = bz + sx * cam.rz;
    }
  }
  return n;
}

/**
 * The pixel the ray from e along d passes through, or −1 when it is out of
 * view (behind the camera, outside the image, or d not a usable direction).
 * Inverse of pixelDirection: pixelOf(cam, pixelDirection(cam, p, L)) === p.
 */
export function pixelOf(cam: Camera, d: Vec3): number {
  const z = d.x * cam.fx + d.y * cam.fy + d.z * cam.fz;
  // z ≤ 0: d points sideways or behind the eye; NaN fails the test as well.
  if (!(z > 0)) return -1;
  const sx = (d.x * cam.rx + d.y * cam.ry + d.z * cam.rz) / z;
  const sy = (d.x * cam.vx + d.y * cam.vy + d.z * cam.vz) / z;
  const col = Math.floor(((sx + cam.halfW) / (2 * cam.halfW)) * cam.width);
  const row = Math.floor(((cam.halfH - sy) / (2 * cam.halfH)) * cam.height);
  if (!(col >= 0 && col < cam.width && row >= 0 && row < cam.height)) return -1;
  return row * cam.width + col;
}

/**
 * The direction through the centre of pixel p (row·width + column), scaled to
 * length `length` (click-to-set-d keeps |d|), written to out. Returns false
 * and leaves out alone when p is not a pixel or length is not positive and finite.
 */
export function pixelDirection(cam: Camera, p: number, length: number, out: Vec3): boolean {
  if (!(Number.isInteger(p) && p >= 0 && p < cam.width * cam.height && length > 0 && length < Infinity)) return false;
  const col = p % cam.width,
    row = (p - col) / cam.width;
  // The same expressions, in the same order, as fillPixelRays: the same bits before scaling.
  const sy = cam.halfH - (row + 0.5) * ((2 * cam.halfH) / cam.height);
  const sx = (col + 0.5) * ((2 * cam.halfW) / cam.width) - cam.halfW;
  const x = cam.fx + sy * cam.vx + sx * cam.rx;
  const y = cam.fy + sy * cam.vy + sx * cam.ry;
  const z = cam.fz + sy * cam.vz + sx * cam.rz;
  const k = length / Math.hypot(x, y, z);
  out.x = x * k;
  out.y = y * k;
  out.z = z * k;
  return true;
}

/**
 * The vertical field of view (degrees) at which a sphere of radius R at
 * `center`, seen from e and looked at, spans `fraction` of the image height:
 * 2·atan(R/(fraction·|center − e|)). For the hard cases: a sphere of radius
 * 0.01 at distance 1000 subtends 10⁻⁵ rad, a 600th of a pixel at 50°, so no
 * pixel ray comes near it until the view is zoomed. NaN when e is inside or on the sphere.
 */
export function fovToFit(e: Vec3, center: Vec3, R: number, fraction = 0.6): number {
  const dist = Math.hypot(center.x - e.x, center.y - e.y, center.z - e.z);
  if (!(dist > R && fraction > 0)) return NaN;
  return (2 * Math.atan(R / (fraction * dist)) * 180) / Math.PI;
}
