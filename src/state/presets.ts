// One-click scenes, each set so a student can check the numbers by hand.
// A preset changes the ray and the primitives only (methods and view stay).

import type { AppState } from './state';

type V = [number, number, number];
export interface Preset {
  id: string;
  label: string;
  /** What the class should see, in one sentence. */
  note: string;
  e: V;
  d: V;
  center?: V;
  radius?: number;
  a?: V;
  b?: V;
  c?: V;
  /** Hits count for t ≥ tMin (0 unless given). */
  tMin?: number;
}

// The triangle of the triangle presets: in the plane z = −3, front face towards +z,
// b − a = (3, 0, 0) and c − a = (0, 3, 0), so β = (x + 1)/3 and γ = (y + 1)/3.
const TA: V = [-1, -1, -3];
const TB: V = [2, -1, -3];
const TC: V = [-1, 2, -3];
// Where each family puts the other primitive: in view, out of the ray's way.
const SPHERE_ASIDE: V = [4, 2.5, -1];
const TRI_ASIDE = { a: [2.5, -2.5, -2] as V, b: [4.5, -2.5, -2] as V, c: [2.5, -0.5, -2] as V };

export const PRESETS: Preset[] = [
  {
    id: 'two-hits',
    label: 'Two hits',
    note: 'B² − 4AC > 0: the ray enters at t0 and leaves at t1.',
    e: [0, 0, 5],
    d: [0, 0, -1],
    center: [0, 0, 0],
    radius: 1,
    ...TRI_ASIDE,
  },
  {
    id: 'tangent',
    label: 'Tangent',
    note: 'B² − 4AC = 0: one double root, the ray grazes the sphere.',
    e: [0, 1, 5],
    d: [0, 0, -1],
    center: [0, 0, 0],
    radius: 1,
    ...TRI_ASIDE,
  },
  {
    id: 'miss',
    label: 'Miss',
    note: 'B² − 4AC < 0: no real root.',
    e: [0, 2, 5],
    d: [0, 0, -1],
    center: [0, 0, 0],
    radius: 1,
    ...TRI_ASIDE,
  },
  {
    id: 'inside',
    label: 'Origin inside',
    note: 'C < 0: e is inside, t0 < 0 < t1, the hit is the exit t1.',
    e: [0, 0, 0],
    d: [1, 0, 0],
    center: [0, 0, 0],
    radius: 2,
    ...TRI_ASIDE,
  },
  {
    id: 'behind',
    label: 'Sphere behind',
    note: 'Both roots negative: the sphere is behind e.',
    e: [0, 0, 5],
    d: [0, 0, 1],
    center: [0, 0, 0],
    radius: 1,
    ...TRI_ASIDE,
  },
  {
    id: 'non-unit',
    label: 'Non-unit d',
    note: '|d| = 2: t is measured in units of d, so the roots halve.',
    e: [0, 0, 5],
    d: [0, 0, -2],
    center: [0, 0, 0],
    radius: 1,
    ...TRI_ASIDE,
  },
  {
    id: 'tri-inside',
    label: 'Triangle interior',
    note: 'β = γ = 1/3: the inside test β ≥ 0, γ ≥ 0, β + γ ≤ 1 holds with room to spare.',
    e: [0, 0, 1],
    d: [0, 0, -1],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
  {
    id: 'edge',
    label: 'Edge hit',
    note: 'β + γ = 1 exactly: on the edge b–c, a hit (the triangle is closed: β ≥ 0, γ ≥ 0, β + γ ≤ 1).',
    e: [0.5, 0.5, 1],
    d: [0, 0, -1],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
  {
    id: 'vertex',
    label: 'Vertex hit',
    note: 'β = 1, γ = 0: through the vertex b.',
    e: [2, -1, 1],
    d: [0, 0, -1],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
  {
    id: 'in-plane',
    label: 'Ray in the plane',
    note: 'd lies in the plane: M = 0, a miss (no division by zero).',
    e: [-3, 0, -3],
    d: [1, 0, 0],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
  {
    id: 'parallel',
    label: 'Parallel ray',
    note: 'd ∥ plane above it: M = 0, a miss.',
    e: [-3, 0, -1],
    d: [1, 0, 0],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
  {
    id: 'back-face',
    label: 'Back face',
    note: 'd·n > 0: seen from behind; a hit unless back faces are culled.',
    e: [0, 0, -6],
    d: [0, 0, 1],
    center: SPHERE_ASIDE,
    radius: 1,
    a: TA,
    b: TB,
    c: TC,
  },
];

/** A hard case: a preset that also picks the method, precision and view that show the failure. */
export interface HardCase extends Preset {
  sphereMethod?: AppState['sphereMethod'];
  triangleMethod?: AppState['triangleMethod'];
  precision: AppState['precision'];
  view: AppState['view'];
}

const FAR_TRI = { a: [40, 40, 40] as V, b: [41, 40, 40] as V, c: [40, 41, 40] as V };
const FAR_SPHERE: V = [40, 40, 40];

/**
 * The hard-case gallery: one click loads a representative of each family
 * (src/bench/hardcases.ts), so the class sees the textbook formula fail and
 * the stable one hold; the live ulps readout shows by how much.
 */
export const HARD_CASES: HardCase[] = [
  {
    id: 'hc-tiny-far-32',
    label: 'Tiny far sphere, float32',
    note: 'In float32, C = |f|² − R² rounds to |f|²: the textbook discriminant is 0, a graze through the middle. Switch to stable.',
    e: [0, 0, 0],
    d: [0, 0, 1],
    center: [0, 0, 1000],
    radius: 0.01,
    ...FAR_TRI,
    sphereMethod: 'textbook',
    precision: 'float32',
    view: 'sphere',
  },
  {
    id: 'hc-tiny-far-64',
    label: 'Tiny far sphere, float64',
    note: 'Distance/R = 1e8: B² and 4AC agree in all 53 bits; textbook finds B² − 4AC = 0.',
    e: [0, 0, 0],
    d: [0, 0, 1],
    center: [0, 0, 1e8],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'textbook',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-grazing',
    label: 'Grazing ray (1 − 10⁻¹²)',
    note: 'The ray passes 10⁻¹² inside the silhouette: t is ill-conditioned; compare stable’s and robust’s ulps.',
    e: [-5, 0.999999999999, 0],
    d: [1, 0, 0],
    center: [0, 0, 0],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-huge-near',
    label: 'Huge sphere close by',
    note: 'R = 1e8 and e 10⁻³ above it: C = |f|² − R² cancels; stable is off by hundreds of ulps, robust by none.',
    e: [0, 0, 0.001],
    d: [0.6, 0, -0.8],
    center: [0, 0, -1e8],
    radius: 1e8,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-offset-32',
    label: 'Far from the origin, float32',
    note: 'At x ≈ 1.2·10⁸ float32’s spacing is 8: e and c snap to it, and t is off by ~10⁵ float32 ulps in every method.',
    e: [123456789.3, 0.4, 5],
    d: [0, 0, -1],
    center: [123456789, 0, 0],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float32',
    view: 'sphere',
  },
  {
    id: 'hc-surface-spawn',
    label: 'Spawned on the surface, float32',
    note: 'e is on the sphere (to rounding) and d points out: stable in float32 finds t = 3·10⁻⁸ and hits its own starting point; exact says e is just outside and misses. Set tMin to 1e-4 and the self-hit is gone.',
    e: [0.352, 0.936, 0],
    d: [0.352, 0.936, 0],
    center: [0, 0, 0],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float32',
    view: 'sphere',
  },
  {
    id: 'hc-inside',
    label: 'Origin inside',
    note: 'C < 0: one root behind e, one ahead; the hit is the exit, t = t₁. Every method keeps the verdict.',
    e: [0.3, -0.2, 0.1],
    d: [1, 0.5, -0.25],
    center: [0, 0, 0],
    radius: 2,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-behind',
    label: 'Sphere behind the ray',
    note: 'Both roots are negative: the line meets the sphere behind e, so the ray misses.',
    e: [0, 0, 5],
    d: [0, 0, 1],
    center: [0, 0, 0],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-scaled-d',
    label: '|d| = 10⁻¹⁶⁰',
    note: 'd·d = 10⁻³²⁰ is subnormal, with 20 bits left: textbook misses, stable is off by 4 parts in 10⁶; robust and exact hit at t = 4·10¹⁶⁰ (t is in units of d).',
    e: [0, 0, 5],
    d: [0, 0, -1e-160],
    center: [0, 0, 0],
    radius: 1,
    ...FAR_TRI,
    sphereMethod: 'stable',
    precision: 'float64',
    view: 'sphere',
  },
  {
    id: 'hc-near-edge',
    label: 'Triangle: two ulps outside an edge',
    note: 'e.x is 2 ulps past 0.5: exactly, β + γ = 1 + 7·10⁻¹⁷, a miss; cramer and Möller–Trumbore round it to 1 and hit; watertight misses; robust’s bound cannot decide, so exact does.',
    e: [0.5000000000000002, 0.5, 1],
    d: [0, 0, -1],
    center: FAR_SPHERE,
    radius: 1,
    a: [-1, -1, -3],
    b: [2, -1, -3],
    c: [-1, 2, -3],
    triangleMethod: 'cramer',
    precision: 'float64',
    view: 'triangle',
  },
  {
    id: 'hc-parallel',
    label: 'Triangle: nearly parallel ray',
    note: 'The ray meets the plane at 10⁻⁹ rad: tPlane is huge and still right.',
    e: [-3, 0, -2.999999997],
    d: [1, 0, -1e-9],
    center: FAR_SPHERE,
    radius: 1,
    a: [-1, -1, -3],
    b: [2, -1, -3],
    c: [-1, 2, -3],
    triangleMethod: 'watertight',
    precision: 'float64',
    view: 'triangle',
  },
  {
    id: 'hc-sliver',
    label: 'Triangle: a sliver 10⁻¹³ wide',
    note: 'The ray hits inside a needle-thin triangle (exact: t = 1): watertight and cramer both miss it; robust hits.',
    e: [-6.583109361722927, 1.7093649895103291, 3.787389579499702],
    d: [2.7484218921958776, -4.1594467085958975, -3.338439782420701],
    center: FAR_SPHERE,
    radius: 1,
    a: [-3.8346874695271254, -2.450081719085574, 0.4489497970789671],
    b: [-3.834687469527013, -2.450081719085567, 0.44894979707901655],
    c: [-3.834687469527057, -2.4500817190855635, 0.4489497970790016],
    triangleMethod: 'watertight',
    precision: 'float64',
    view: 'triangle',
  },
  {
    id: 'hc-tri-offset-32',
    label: 'Triangle far from the origin, float32',
    note: 'At z ≈ 1.3·10⁸ float32’s spacing is 8, larger than the triangle: every float32 method misses a ray exact hits.',
    e: [-101697.3781455078, -3686.462466506763, -125935969.17236207],
    d: [-0.6305574654543307, -2.6770731181395604, -9.614347442984581],
    center: FAR_SPHERE,
    radius: 1,
    a: [-101699.26324466878, -3691.400569527671, -125935977.60968232],
    b: [-101696.73109300138, -3693.659742734656, -125935978.71492043],
    c: [-101697.94369614572, -3688.9264033411446, -125935978.86557125],
    triangleMethod: 'watertight',
    precision: 'float32',
    view: 'triangle',
  },
];

export function applyHardCase(state: AppState, h: HardCase): void {
  applyPreset(state, h);
  if (h.sphereMethod) state.sphereMethod = h.sphereMethod;
  if (h.triangleMethod) state.triangleMethod = h.triangleMethod;
  state.precision = h.precision;
  state.view = h.view;
}

export function applyPreset(state: AppState, p: Preset): void {
  const put = (k: 'e' | 'd' | 'center' | 'a' | 'b' | 'c', v: [number, number, number] | undefined) => {
    if (!v) return;
    state[k].x = v[0];
    state[k].y = v[1];
    state[k].z = v[2];
  };
  put('e', p.e);
  put('d', p.d);
  put('center', p.center);
  put('a', p.a);
  put('b', p.b);
  put('c', p.c);
  if (p.radius !== undefined) state.radius = p.radius;
  state.tMin = p.tMin ?? 0;
}
