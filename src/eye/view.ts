// The eye's view as the page sets it: from the page's settings (the methods,
// precision and range of the explained ray, which primitives are shown, and
// the eye's own keys — image size, field of view, aim, wrong pixels, shadows)
// to renderEye's options, and the camera those options give. The worker's
// image, the crosshair and a click on a pixel all go through eyeOptions and
// eyeCamera, so they agree on one camera; the panel computes no geometry.

import { SPHERE_REGISTRY, TRIANGLE_REGISTRY, type Precision, type SphereMethod, type TriangleMethod } from '../math';
import type { Vec3 } from '../math';
import {
  cameraBasis,
  fovToFit,
  pixelDirection,
  pixelOf,
  shownMiddle,
  triangleCentroid,
  type Camera,
  type EyeShow,
} from './camera';
import type { EyeOptions, EyeScene, ShadowMode } from './render';

/** Where the camera looks: the middle of the shown scene, or zoomed onto the sphere or the triangle. */
export type EyeAim = 'middle' | 'sphere' | 'triangle';
export const EYE_AIMS: readonly EyeAim[] = ['middle', 'sphere', 'triangle'];
/** Image widths; the height is 9/16 of the width (256 × 144, 512 × 288). */
export const EYE_SIZES: readonly number[] = [256, 512];

/** What eyeOptions reads: the page's state has these fields (src/state/state.ts). */
export interface EyeSettings {
  sphereMethod: SphereMethod;
  triangleMethod: TriangleMethod;
  precision: Precision;
  tMin: number;
  tMax: number;
  cullBackfaces: boolean;
  /** Which primitives are shown ('eye': both, with the eye's view). */
  view: string;
  /** Image width (256 or 512). */
  eyeSize: number;
  /** Vertical field of view in degrees, used when the aim is the middle (or a zoom is impossible). */
  fov: number;
  eyeAim: EyeAim;
  wrong: boolean;
  shadows: ShadowMode;
}

/** What eyeOptions had to change, as bits (the panel words them). */
export const EYE_NOTE = {
  /** exact has no batch kernel: the sphere is cast with robust (exact's verdicts). */
  sphereExact: 1,
  triangleExact: 2,
  /** The chosen methods have no common float32 kernel (robust): the image is cast in float64. */
  float64: 4,
  /** The eye is inside the primitive zoomed onto (or it is degenerate): no zoom, the field of view is the setting's. */
  noZoom: 8,
} as const;

const castable = (sm: SphereMethod, tm: TriangleMethod, p: Precision) =>
  SPHERE_REGISTRY[sm].kernels[p] !== undefined && TRIANGLE_REGISTRY[tm].kernels[p] !== undefined;

/**
 * Fills `out` (renderEye's options, reused) from the settings; `target` is
 * the options' own target vector. Returns the EYE_NOTE bits of what it changed:
 * - exact has no batch kernel: robust casts instead (its verdicts are exact's,
 *   its t within its certified ulps);
 * - a method with no kernel in the chosen precision (robust in float32): the
 *   image is cast in float64 (castRays casts both primitives in one precision);
 *   a hidden primitive is not cast, so its method is the default, which has both;
 * - a zoom onto a primitive the eye is inside: the setting's field of view.
 * Allocates nothing.
 */
export function eyeOptions(scene: EyeScene, s: EyeSettings, out: EyeOptions, target: Vec3): number {
  let notes = 0;
  const show: EyeShow = s.view === 'sphere' || s.view === 'triangle' ? s.view : 'both';
  let sm: SphereMethod = show === 'triangle' ? 'stable' : s.sphereMethod;
  let tm: TriangleMethod = show === 'sphere' ? 'watertight' : s.triangleMethod;
  if (sm === 'exact') {
    sm = 'robust';
    notes |= EYE_NOTE.sphereExact;
  }
  if (tm === 'exact') {
    tm = 'robust';
    notes |= EYE_NOTE.triangleExact;
  }
  let precision = s.precision;
  if (!castable(sm, tm, precision)) {
    precision = 'float64';
    notes |= EYE_NOTE.float64;
  }
  // (sm and tm are batch methods here: exact was replaced above.)
  out.sphereMethod = sm as Exclude<SphereMethod, 'exact'>;
  out.triangleMethod = tm as Exclude<TriangleMethod, 'exact'>;
  out.precision = precision;
  out.tMin = s.tMin;
  out.tMax = s.tMax;
  out.cullBackfaces = s.cullBackfaces;
  out.show = show;
  out.width = s.eyeSize;
  out.height = (s.eyeSize * 9) / 16;
  out.wrongPixels = s.wrong;
  out.shadows = s.shadows;
  out.light = undefined;
  // Where the camera looks, and how wide.
  let fov = NaN;
  if (s.eyeAim === 'sphere') {
    target.x = scene.center.x;
    target.y = scene.center.y;
    target.z = scene.center.z;
    fov = fovToFit(scene.e, scene.center, scene.radius);
  } else if (s.eyeAim === 'triangle') {
    const radius = triangleCentroid(scene.a, scene.b, scene.c, target);
    fov = fovToFit(scene.e, target, radius);
  } else shownMiddle(scene, show, target);
  if (s.eyeAim !== 'middle' && !(fov > 0)) {
    notes |= EYE_NOTE.noZoom;
    fov = NaN;
  }
  out.fovDeg = fov > 0 ? fov : s.fov;
  out.target = target;
  return notes;
}

/** The camera of an image rendered with `options` (as renderEye sets it up). */
export function eyeCamera(scene: EyeScene, options: EyeOptions, cam: Camera, middle: Vec3): Camera {
  const target = options.target ?? shownMiddle(scene, options.show ?? 'both', middle);
  return cameraBasis(cam, scene.e, target, options);
}

/**
 * The pixel under a point of the displayed image, given as fractions of its
 * width and height from the top left; clamped to the image (a drag that
 * leaves it keeps to the edge). −1 when a fraction is not a number.
 */
export function pixelAt(cam: Camera, fx: number, fy: number): number {
  if (!(fx === fx && fy === fy)) return -1;
  const col = Math.min(cam.width - 1, Math.max(0, Math.floor(fx * cam.width)));
  const row = Math.min(cam.height - 1, Math.max(0, Math.floor(fy * cam.height)));
  return row * cam.width + col;
}

/**
 * The pixel `cols` columns right and `rows` rows down of the one d passes
 * through (the image's centre pixel when d is out of view), clamped to the
 * image: the arrow keys on the image.
 */
export function pixelStep(cam: Camera, d: Vec3, cols: number, rows: number): number {
  const p = pixelOf(cam, d);
  const W = cam.width,
    H = cam.height;
  const col0 = p < 0 ? W >> 1 : p % W,
    row0 = p < 0 ? H >> 1 : (p - (p % W)) / W;
  const col = Math.min(W - 1, Math.max(0, col0 + cols)),
    row = Math.min(H - 1, Math.max(0, row0 + rows));
  return row * W + col;
}

/**
 * Points d through pixel p of the camera, keeping |d| (click-to-set-d).
 * Returns false and leaves d alone when p is not a pixel or |d| is not a
 * usable length.
 */
export function aimAtPixel(cam: Camera, p: number, d: Vec3): boolean {
  return pixelDirection(cam, p, Math.hypot(d.x, d.y, d.z), d);
}
