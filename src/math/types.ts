// The shapes of the math API's contract (docs/architecture.md). Tests, the
// benchmark and the page depend on these names; add fields, never rename.

import type { Vec3 } from './vec3';

/** p(t) = e + t·d; d need not be unit length and t is measured in units of d. */
export interface Ray {
  origin: Vec3;
  direction: Vec3;
}

export interface Sphere {
  center: Vec3;
  radius: number;
}

/** Front faces wind counter-clockwise seen from the ray's origin, as in three.js. */
export interface Triangle {
  a: Vec3;
  b: Vec3;
  c: Vec3;
}

/** float32: inputs and every operation rounded by Math.fround (float32.ts). */
export type Precision = 'float64' | 'float32';
export type SphereMethod = 'textbook' | 'stable' | 'robust' | 'exact';
export type TriangleMethod = 'cramer' | 'moller-trumbore' | 'watertight' | 'robust' | 'exact';

export interface TraceOptions {
  precision?: Precision;
  /** Hits count for t in [tMin, tMax]; defaults 0 and +∞. */
  tMin?: number;
  tMax?: number;
  /**
   * robust only: t is certified within maxUlps ulps of the correctly rounded
   * exact t (default 4; any number ≥ 1, ∞ included; else a RangeError). Other
   * methods ignore it.
   */
  maxUlps?: number;
}

export interface SphereOptions extends TraceOptions {
  method?: SphereMethod;
}

export interface TriangleOptions extends TraceOptions {
  method?: TriangleMethod;
  /** Reject a triangle when d·((b − a) × (c − a)) > 0 (its back faces the ray). */
  cullBackfaces?: boolean;
}

/** Which of robust's tiers decided (robust only; undefined for the other methods). */
export type RobustTier = 'double' | 'double-double' | 'exact';

/** What every trace reports beside its method's own numbers. */
export interface TraceResult {
  /** True iff the ray hits in [tMin, tMax]. */
  hit: boolean;
  /** The hit's t (the nearest root in [tMin, tMax] for a sphere), else NaN. */
  t: number;
  /** e + t·d (NaN coordinates on a miss). */
  point: Vec3;
  /**
   * The unit normal. Sphere: (p − c)/R, outward (NaN coordinates on a miss).
   * Triangle: (b − a) × (c − a)/|…|, towards the viewer of the front face.
   */
  normal: Vec3;
  /** Why the input could not be traced; undefined for valid input. */
  invalid: string | undefined;
  /** robust: tBound in ulps of t (E divided by the spacing of the doubles above |t|); NaN for other methods and misses. */
  tBoundUlps: number;
}

/** Everything one ray–sphere test computed, as the method evaluated it. */
export interface SphereTrace extends SphereSteps, TraceResult {
  method: SphereMethod;
  precision: Precision;
  /** Which root is t: 0 for t0, 1 for t1, -1 for none. */
  root: -1 | 0 | 1;
  /** C < 0 as evaluated: the origin is inside the sphere. */
  originInside: boolean;
  /** robust: the tier that decided (double: stable's certified verdict and t; double-double: a certified Newton step; exact). */
  decidedBy: RobustTier | undefined;
  /** robust: the certified bound E of the hit, |t − t_exact| ≤ E (t_exact the exact root); NaN for other methods and misses. */
  tBound: number;
}

/**
 * Shirley's Cramer entries (Shirley & Marschner, Fundamentals of Computer Graphics): a … l
 * of the 3 × 3 system and its determinant M; NaN for the methods that do not
 * form them.
 */
export interface ShirleyEntries {
  a: number;
  b: number;
  c: number;
  d: number;
  e: number;
  f: number;
  g: number;
  h: number;
  i: number;
  j: number;
  k: number;
  l: number;
  M: number;
}

/** Everything one ray–triangle test computed, as the method evaluated it (Shirley's entries for cramer). */
export interface TriangleTrace extends TriangleSteps, TraceResult {
  method: TriangleMethod;
  precision: Precision;
  /** robust: the tier that decided (double: certified edge signs and t; double-double: a certified compensated t; exact). */
  decidedBy: RobustTier | undefined;
  /** robust: the certified bound E of the hit, |t − t_exact| ≤ E; NaN for other methods and misses. */
  tBound: number;
}

/** Intermediates a sphere method writes when given them (the page's numbers). */
export interface SphereSteps {
  /** A = d·d. */
  A: number;
  /** B = 2 d·(e − c). */
  B: number;
  /** C = (e − c)·(e − c) − R². */
  C: number;
  /** B² − 4AC, in the form the method evaluated it. */
  discriminant: number;
  /** The smaller root; NaN when there is no real root. */
  t0: number;
  /** The larger root (t0 ≤ t1); NaN when there is no real root. */
  t1: number;
  /** The perpendicular distance |l| from the centre to the ray's line (stable and exact); NaN otherwise. */
  perpDistance: number;
  decidedBy?: RobustTier;
  /** robust: the certified bound of the hit's t (NaN on a miss). */
  tBound?: number;
}

/** Intermediates a triangle method writes when given them. */
export interface TriangleSteps extends ShirleyEntries {
  /** Barycentric weight of b (kept on a miss). */
  beta: number;
  /** Barycentric weight of c (kept on a miss). */
  gamma: number;
  /** 1 − β − γ, the weight of a (kept on a miss). */
  alpha: number;
  /** Where the ray meets the triangle's plane; NaN when parallel. */
  tPlane: number;
  /**
   * The method's determinant: Shirley's M = d·n for cramer, e1·(d × e2) = −d·n
   * for Möller–Trumbore and exact, U + V + W for watertight. Zero means parallel
   * or degenerate.
   */
  det: number;
  /** The ray sees the front face (d·n < 0, by the sign of det as the method evaluated it). */
  frontFace: boolean;
  /** The hit was rejected only because cullBackfaces rejected the back face. */
  culled: boolean;
  decidedBy?: RobustTier;
  /** robust: the certified bound of the hit's t (NaN on a miss). */
  tBound?: number;
}
