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
    note: 'β, γ > 0 and β + γ < 1: inside.',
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
    note: 'β + γ = 1 exactly: on the edge b–c, a hit (closed triangle).',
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
}
