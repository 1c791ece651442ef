// Every stated accuracy bound of raylab's methods, as data: one place for each
// bound. Per method × precision × family of cases — the benchmark's ordinary
// scene (src/bench/scene.ts, family 'ordinary') and each hard-case family
// (src/bench/hardcases.ts) — the largest number of wrong verdicts, t error,
// β/γ error and cracks the method is stated to have there. The benchmark's
// report prints each beside its measured worst, and tests/stability fails when
// a measured figure exceeds its bound, on the same seeded cases.
//
// Units. Verdicts: cases whose hit/miss differs from exact's (closed meshes:
// rays that hit the mesh falsely); 0 or INF ("not bounded": the method is
// known to misclassify there). t: the largest distance, in ulps of the
// precision, from exact's correctly rounded t over the cases both hit. β/γ:
// the largest |β − β_exact| or |γ − γ_exact| in units of the precision's u
// (2⁻⁵³ for float64, 2⁻²⁴ for float32), over the same cases. Cracks (closed
// meshes only): rays that exact says hit the mesh and the method misses on
// every triangle; 0 or INF.
//
// Where a bound comes from. `derived`: proved for every input, not only
// these cases — robust's certificates (robust.ts, robustTriangle.ts: exact
// verdicts, t within 4 ulps of the correctly rounded t, β/γ correctly rounded)
// and watertight's consistency at shared edges (Woop, Benthin and Wald 2013:
// no cracks). The rest is `measured`: the worst seen on the family's seeded
// cases, with a margin — the smallest power of two at least twice the measured
// worst (so 2× to 4× it; the comment after each entry gives the measured
// figure) — and INF where that would be 2^52 ulps or more in float64 (2^23 in
// float32): a relative error of 1/2 or more, no digit right. A verdict bound
// of 0 is measured too: none wrong on these cases. The margin lets a kernel
// change its rounding a little (kernels are meant to stay bit-identical or
// move closer to exact) without restating the table; a change that loses
// digits fails the test.
//
// Pure data: no imports but the Precision type.

import type { Precision } from './types';

/** Not bounded. */
export const INF = Infinity;

export interface StatedBound {
  /** wrong verdicts allowed: 0 or INF */
  wrong: number;
  /** t error, ulps of the precision (max over cases both hit); absent when the family has no hit */
  t?: number;
  /** triangles: β/γ absolute error, units of the precision's u */
  bary?: number;
  /** closed meshes: cracks allowed, 0 or INF */
  cracks?: number;
}

export type Basis = 'derived' | 'measured';

/** The bounds of one method in one precision, per family id. */
export interface MethodBounds {
  kind: 'sphere' | 'triangle';
  method: string;
  precision: Precision;
  /** derived for every figure, or measured (with the exceptions in `derivedFigures`) */
  basis: Basis;
  /** measured methods' figures that are derived nonetheless (watertight's cracks) */
  derivedFigures?: (keyof StatedBound)[];
  families: Record<string, StatedBound>;
}

/** The family ids, in the report's order: the ordinary scene first. */
export const SPHERE_FAMILY_IDS = [
  'ordinary',
  'tiny-far',
  'huge-near',
  'grazing',
  'surface-spawn',
  'inside',
  'behind',
  'offset',
  'scaled-d',
] as const;
export const TRIANGLE_FAMILY_IDS = [
  'ordinary',
  'near-edge',
  'near-parallel',
  'sliver',
  'tri-offset',
  'fan-edges',
  'ico-edges',
  'ico-vertices',
] as const;

const everywhere = <T>(ids: readonly string[], b: T): Record<string, T> =>
  Object.fromEntries(ids.map((id) => [id, { ...b }]));

// robust: exact's verdict on every input, t within 4 ulps of the correctly
// rounded root (robust.ts: E ≤ 3u(|t| − E)). The 'behind' family has no hit.
const robustSphere = everywhere(SPHERE_FAMILY_IDS, { wrong: 0, t: 4 } as StatedBound);
delete robustSphere['behind'].t;

export const BOUNDS: MethodBounds[] = [
  {
    kind: 'sphere',
    method: 'textbook',
    precision: 'float64',
    basis: 'measured',
    families: {
      // near-grazing rays (targets within 1.5 R of the centre): −B + √disc cancels
      ordinary: { wrong: 0, t: 2 ** 16 }, // 24562
      'tiny-far': { wrong: INF, t: 2 ** 28 }, // 44 wrong, 134213872: the lesson
      'huge-near': { wrong: 0, t: 2 ** 11 }, // 779
      grazing: { wrong: INF, t: 2 ** 28 }, // 7 wrong, 92916235: the lesson
      'surface-spawn': { wrong: 0, t: 2 ** 15 }, // 15057
      inside: { wrong: 0, t: 32 }, // 16
      behind: { wrong: 0 },
      offset: { wrong: 0, t: 64 }, // 25
      'scaled-d': { wrong: 0, t: 256 }, // 107
    },
  },
  {
    kind: 'sphere',
    method: 'stable',
    precision: 'float64',
    basis: 'measured',
    families: {
      // near-grazing rays: t's condition number grows like 1/√(R − |l|)
      ordinary: { wrong: 0, t: 256 }, // 92
      'tiny-far': { wrong: 0, t: 8 }, // 3
      'huge-near': { wrong: 0, t: 2 ** 10 }, // 454: C = |f|² − R² cancels
      grazing: { wrong: 0, t: 2 ** 24 }, // 6229862: t's conditioning
      'surface-spawn': { wrong: 0, t: 2 ** 15 }, // 10891: C cancels
      inside: { wrong: 0, t: 64 }, // 28
      behind: { wrong: 0 },
      offset: { wrong: 0, t: 4 }, // 2
      'scaled-d': { wrong: 0, t: 4 }, // 2
    },
  },
  { kind: 'sphere', method: 'robust', precision: 'float64', basis: 'derived', families: robustSphere },
  {
    kind: 'sphere',
    method: 'textbook',
    precision: 'float32',
    basis: 'measured',
    families: {
      ordinary: { wrong: 0, t: 2 ** 14 }, // 5154
      'tiny-far': { wrong: INF, t: 2 ** 14 }, // 88 wrong, 7081
      'huge-near': { wrong: 0, t: 2 ** 12 }, // 1423
      grazing: { wrong: INF, t: 2 ** 14 }, // 119 wrong, 5791
      // the inputs rounded to float32 move the origin off the surface
      'surface-spawn': { wrong: INF, t: INF }, // 64 wrong, 209680574
      inside: { wrong: 0, t: 16 }, // 8
      behind: { wrong: 0 },
      // offsets of 1e3–1e12 leave float32 few or no bits of the sphere
      offset: { wrong: INF, t: INF }, // 260 wrong, 32916402
      // |d|² under- or overflows float32
      'scaled-d': { wrong: INF, t: 32 }, // 338 wrong, 15
    },
  },
  {
    kind: 'sphere',
    method: 'stable',
    precision: 'float32',
    basis: 'measured',
    families: {
      ordinary: { wrong: 0, t: 2 ** 10 }, // 265
      // the inputs rounded to float32 move a tiny far sphere
      'tiny-far': { wrong: INF, t: 8 }, // 136 wrong, 3
      'huge-near': { wrong: 0, t: 2 ** 11 }, // 761
      grazing: { wrong: INF, t: 2 ** 12 }, // 100 wrong, 1666
      'surface-spawn': { wrong: INF, t: INF }, // 71 wrong, 214684132
      inside: { wrong: 0, t: 32 }, // 11
      behind: { wrong: 0 },
      offset: { wrong: INF, t: INF }, // 260 wrong, 32916402
      'scaled-d': { wrong: INF, t: 2 ** 15 }, // 334 wrong, 9386
    },
  },
  {
    kind: 'triangle',
    method: 'cramer',
    precision: 'float64',
    basis: 'measured',
    families: {
      // the scene has rays nearly parallel to their triangle and thin triangles
      ordinary: { wrong: 0, t: 2 ** 16, bary: 2 ** 19 }, // 16784, 160000
      'near-edge': { wrong: INF, t: 256, bary: 512 }, // 14 wrong, 83, 251
      'near-parallel': { wrong: 0, t: 8, bary: 8 }, // 3, 3
      sliver: { wrong: INF, t: INF, bary: INF }, // 2 wrong, 2.3e15, 3.2e15
      'tri-offset': { wrong: 0, t: 2 ** 10, bary: 2 ** 12 }, // 285, 1120
      'fan-edges': { wrong: 0, t: 16, bary: 64, cracks: INF }, // 4 cracks, 8, 28
      'ico-edges': { wrong: 0, t: 8, bary: 128, cracks: 0 }, // 3, 35
      'ico-vertices': { wrong: 0, t: 8, bary: 32, cracks: 0 }, // 3, 13
    },
  },
  {
    kind: 'triangle',
    method: 'cramer',
    precision: 'float32',
    basis: 'measured',
    families: {
      ordinary: { wrong: 0, t: 2 ** 16, bary: 2 ** 18 }, // 21737, 81300
      'near-edge': { wrong: INF, t: 512, bary: 512 }, // 176 wrong, 219, 189
      'near-parallel': { wrong: 0, t: 8, bary: 8 }, // 3, 3.86
      sliver: { wrong: INF, t: INF, bary: INF }, // 357 wrong, 1.1e9, 1.6e7
      'tri-offset': { wrong: INF, t: INF, bary: INF }, // 147 wrong, 1.1e9, 1.6e7
      'fan-edges': { wrong: 0, t: 8, bary: 64, cracks: INF }, // 5 cracks, 3, 31.9
      'ico-edges': { wrong: 0, t: 8, bary: 64, cracks: 0 }, // 3, 29.9
      'ico-vertices': { wrong: 0, t: 8, bary: 64, cracks: 0 }, // 3, 18.7
    },
  },
  {
    kind: 'triangle',
    method: 'moller-trumbore',
    precision: 'float64',
    basis: 'measured',
    families: {
      ordinary: { wrong: 0, t: 2 ** 15, bary: 2 ** 19 }, // 14995, 189000
      'near-edge': { wrong: INF, t: 64, bary: 512 }, // 14 wrong, 27, 251
      'near-parallel': { wrong: 0, t: 8, bary: 8 }, // 3, 3
      sliver: { wrong: INF, t: 2 ** 50, bary: INF }, // 2 wrong, 3.6e14, 3.2e15
      'tri-offset': { wrong: 0, t: 2 ** 10, bary: 2 ** 11 }, // 367, 799
      'fan-edges': { wrong: 0, t: 16, bary: 128, cracks: INF }, // 4 cracks, 8, 39
      'ico-edges': { wrong: 0, t: 8, bary: 128, cracks: 0 }, // 3, 35
      'ico-vertices': { wrong: 0, t: 16, bary: 64, cracks: 0 }, // 5, 20
    },
  },
  {
    kind: 'triangle',
    method: 'moller-trumbore',
    precision: 'float32',
    basis: 'measured',
    families: {
      ordinary: { wrong: 0, t: 2 ** 16, bary: 2 ** 18 }, // 21737, 85000
      'near-edge': { wrong: INF, t: 512, bary: 2 ** 10 }, // 172 wrong, 195, 377
      'near-parallel': { wrong: 0, t: 8, bary: 8 }, // 3, 3.87
      sliver: { wrong: INF, t: INF, bary: INF }, // 355 wrong, 1.1e9, 1.6e7
      'tri-offset': { wrong: INF, t: INF, bary: INF }, // 147 wrong, 1.1e9, 1.6e7
      'fan-edges': { wrong: 0, t: 8, bary: 128, cracks: INF }, // 2 cracks, 3, 35.4
      'ico-edges': { wrong: 0, t: 8, bary: 64, cracks: 0 }, // 3, 19.1
      'ico-vertices': { wrong: 0, t: 8, bary: 64, cracks: 0 }, // 3, 18.7
    },
  },
  {
    kind: 'triangle',
    method: 'watertight',
    precision: 'float64',
    basis: 'measured',
    derivedFigures: ['cracks'],
    families: {
      ordinary: { wrong: 0, t: 2 ** 14, bary: 2 ** 17 }, // 4406, 34600
      'near-edge': { wrong: INF, t: 256, bary: 512 }, // 13 wrong, 78, 179
      'near-parallel': { wrong: 0, t: 8, bary: 4 }, // 4, 1.5
      sliver: { wrong: INF, t: 2 ** 46, bary: 2 ** 51 }, // 4 wrong, 1.9e13, 7.1e14
      'tri-offset': { wrong: 0, t: 512, bary: 512 }, // 163, 232
      'fan-edges': { wrong: 0, t: 8, bary: 32, cracks: 0 }, // 3, 13
      'ico-edges': { wrong: 0, t: 8, bary: 16, cracks: 0 }, // 3, 7
      'ico-vertices': { wrong: 0, t: 4, bary: 16, cracks: 0 }, // 2, 7
    },
  },
  {
    kind: 'triangle',
    method: 'watertight',
    precision: 'float32',
    basis: 'measured',
    derivedFigures: ['cracks'],
    families: {
      ordinary: { wrong: 0, t: 2 ** 15, bary: 2 ** 17 }, // 9693, 50900
      'near-edge': { wrong: INF, t: 256, bary: 512 }, // 192 wrong, 88, 196
      'near-parallel': { wrong: 0, t: 8, bary: 8 }, // 3, 2.28
      sliver: { wrong: INF, t: 4, bary: INF }, // 363 wrong, 2, 1.6e7
      'tri-offset': { wrong: INF, t: INF, bary: INF }, // 147 wrong, 1.1e9, 1.6e7
      'fan-edges': { wrong: 0, t: 8, bary: 32, cracks: 0 }, // 3, 15.1
      'ico-edges': { wrong: 0, t: 4, bary: 32, cracks: 0 }, // 2, 11
      'ico-vertices': { wrong: 0, t: 4, bary: 32, cracks: 0 }, // 2, 11.7
    },
  },
  // robust triangle: exact's verdicts (so no cracks), t within 4 ulps, β/γ
  // correctly rounded (within one u of exact's, which the reference also rounds).
  {
    kind: 'triangle',
    method: 'robust',
    precision: 'float64',
    basis: 'derived',
    families: Object.fromEntries(
      TRIANGLE_FAMILY_IDS.map((id) => [
        id,
        id.startsWith('fan') || id.startsWith('ico')
          ? { wrong: 0, t: 4, bary: 1, cracks: 0 }
          : { wrong: 0, t: 4, bary: 1 },
      ]),
    ),
  },
];

/** The bounds of `method` in `precision` on `family`, or undefined when none is stated. */
export function boundOf(
  kind: 'sphere' | 'triangle',
  method: string,
  precision: Precision,
  family: string,
): StatedBound | undefined {
  return BOUNDS.find((b) => b.kind === kind && b.method === method && b.precision === precision)?.families[family];
}

/** Whether a figure of a method's bound is derived (true for every input) or measured (on these cases, with margin). */
export function basisOf(
  kind: 'sphere' | 'triangle',
  method: string,
  precision: Precision,
  figure: keyof StatedBound,
): Basis | undefined {
  const b = BOUNDS.find((x) => x.kind === kind && x.method === method && x.precision === precision);
  if (!b) return undefined;
  return b.derivedFigures?.includes(figure) ? 'derived' : b.basis;
}

/**
 * Bounds on the property tests' well-conditioned cases (tests/math/generators.ts:
 * coordinates within ±20; spheres of radius 0.5–5 with |l| and |e − c| at
 * least 1% away from R; triangles with edges ≥ 0.1, angles ≥ 10°, rays
 * meeting the plane at 10° or more), float64, held by
 * tests/math/properties.test.ts. Measured over 20,000 generated cases
 * (seeded), with the margin above; the figure measured after each.
 */
export const CONDITIONED = {
  /** verdict exact's, t (both roots) within this many ulps */
  stableTUlps: 32, // 14
  /** t within this many ulps (the verdict: by the discriminant bound, properties.test.ts) */
  textbookTUlps: 2 ** 10, // 435
  /** β, γ within this many u of exact's; tPlane within tUlps; the verdict exact's wherever min(α, β, γ) exceeds bary·u */
  triangle: {
    cramer: { bary: 256, tUlps: 64 }, // 125, 19
    'moller-trumbore': { bary: 256, tUlps: 64 }, // 97, 18
    watertight: { bary: 128, tUlps: 32 }, // 58, 12
  },
} as const;
