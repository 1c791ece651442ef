// The scene as one plain, serialisable state object: the single source of
// truth. Handles, inputs and presets write to it; scene and panels are
// functions of it (and of the traces computed from it).

import type { Precision, SphereMethod, TriangleMethod, Vec3 } from '../math';

export type View = 'both' | 'sphere' | 'triangle';

export interface AppState {
  e: Vec3;
  d: Vec3;
  center: Vec3;
  radius: number;
  a: Vec3;
  b: Vec3;
  c: Vec3;
  sphereMethod: SphereMethod;
  triangleMethod: TriangleMethod;
  precision: Precision;
  view: View;
  /** Significant digits shown (3 to 17). */
  digits: number;
  /** Grid snapping for drags and nudges: 0 (off), 0.1 or 0.5. */
  snap: number;
  cullBackfaces: boolean;
  /** Hits count for t ≥ tMin (a spawned ray's ε); 0 by default. */
  tMin: number;
  /** Step mode (the slides issue); 0 shows everything. */
  step: number;
  embed: boolean;
  /** Lecture theme: large type and high contrast. */
  lecture: boolean;
}

/**
 * The opening scene: the ray enters and leaves the sphere (A = 5.25, B = −23,
 * C = 23.75, B² − 4AC = 30.25 = 5.5², t = 5/3 and 19/7), then hits the
 * triangle inside.
 */
export function defaultState(): AppState {
  return {
    e: { x: -4, y: 1, z: 3 },
    d: { x: 2, y: -0.5, z: -1 },
    center: { x: 0, y: 0, z: 0 },
    radius: 1.5,
    // Facing the ray (d·n = −22.5 < 0); it is hit at t = 4.2 with β = 0.2, γ = 0.4, α = 0.4.
    a: { x: 3.5, y: -2.5, z: -2 },
    b: { x: 6, y: -2.5, z: 0 },
    c: { x: 4.5, y: 1, z: -1 },
    sphereMethod: 'stable',
    triangleMethod: 'watertight',
    precision: 'float64',
    view: 'both',
    digits: 6,
    snap: 0,
    cullBackfaces: false,
    tMin: 0,
    step: 0,
    embed: false,
    lecture: false,
  };
}

/** The point handles, by state key, with their labels. */
export const POINT_KEYS = ['e', 'd', 'center', 'a', 'b', 'c'] as const;
export type PointKey = (typeof POINT_KEYS)[number];

/** Copies every field of `from` into `to`, keeping `to`'s vector objects (no allocation). */
export function assignState(to: AppState, from: AppState): void {
  for (const k of POINT_KEYS) {
    to[k].x = from[k].x;
    to[k].y = from[k].y;
    to[k].z = from[k].z;
  }
  to.radius = from.radius;
  to.sphereMethod = from.sphereMethod;
  to.triangleMethod = from.triangleMethod;
  to.precision = from.precision;
  to.view = from.view;
  to.digits = from.digits;
  to.snap = from.snap;
  to.cullBackfaces = from.cullBackfaces;
  to.tMin = from.tMin;
  to.step = from.step;
  to.embed = from.embed;
  to.lecture = from.lecture;
}
