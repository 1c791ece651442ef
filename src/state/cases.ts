// Which case a trace is in (miss, tangent, two hits …), named in words for
// the banners, the key strip and the screen-reader announcement. Read from
// the trace's fields only: no geometry is computed here. Each case's text is
// made once (the model names the cases on every frame).

import { REASONS, type SphereTrace, type TriangleTrace } from '../math';
import { DEGENERATE } from '../math/validate';
import type { HitPlace, PlaneCase } from './model';

const DEGENERATE_REASON = REASONS[DEGENERATE];

export type SphereCaseId = 'invalid' | 'miss' | 'tangent' | 'two-hits' | 'inside' | 'behind' | 'out-of-range';
export type TriangleCaseId =
  'invalid' | 'degenerate' | 'parallel' | 'in-plane' | 'inside' | 'edge' | 'vertex' | 'outside' | 'culled' | 'behind';

export interface Case<Id extends string> {
  id: Id;
  text: string;
}

const SPHERE_CASES = {
  miss: { id: 'miss', text: 'Miss: B² − 4AC < 0, so there is no real root.' },
  tangent: { id: 'tangent', text: 'Tangent: B² − 4AC = 0, one double root — the ray grazes the sphere.' },
  tangentBehind: { id: 'behind', text: 'Tangent, but behind the origin (t < 0).' },
  inside: { id: 'inside', text: 'Origin inside (C < 0): t₀ < 0 < t₁, so the hit is the exit point t₁.' },
  twoHits: { id: 'two-hits', text: 'Two hits: the ray enters at t₀ and leaves at t₁.' },
  behind: { id: 'behind', text: 'Sphere behind: both roots are negative.' },
  outOfRange: { id: 'out-of-range', text: 'Both roots lie outside [tMin, tMax].' },
} as const satisfies Record<string, Case<SphereCaseId>>;

// One inside test, written the same way everywhere: the closed triangle,
// β ≥ 0, γ ≥ 0, β + γ ≤ 1 (an edge or vertex hit counts).
const INSIDE = 'β ≥ 0, γ ≥ 0, β + γ ≤ 1';
const face = (front: boolean) => (front ? 'front' : 'back');
const hitOn = (id: 'inside' | 'edge' | 'vertex', where: string) => ({
  front: { id, text: `${where} — a hit on the front face.` },
  back: { id, text: `${where} — a hit on the back face.` },
});

const TRIANGLE_CASES = {
  parallel: {
    id: 'parallel',
    text: 'Parallel: M = 0 — d runs parallel to the plane, off it: the ray never meets the plane (a miss, not a division by zero).',
  },
  inPlane: {
    id: 'in-plane',
    text: 'In the plane: M = 0 — the ray lies in the triangle’s plane, so every point of the line solves the plane equation and the 3×3 system has no unique β, γ, t. Counted as a miss: seen edge-on, the triangle has no area.',
  },
  degenerate: {
    id: 'degenerate',
    text: 'Degenerate triangle: the vertices are collinear, (b − a) × (c − a) = 0, so M = 0 for every ray and the 3×3 system has no unique solution — no β, γ or t. Shirley’s entries are shown; the ray is marked invalid.',
  },
  culled: { id: 'culled', text: 'Back face culled: d·n > 0 and back faces are rejected.' },
  behind: { id: 'behind', text: 'The line crosses the triangle, but outside [tMin, tMax] (behind the origin).' },
  outside: { id: 'outside', text: `Outside: the plane is hit, but the inside test ${INSIDE} fails.` },
} as const satisfies Record<string, Case<TriangleCaseId>>;

/** A hit's banner by where it lies (src/state/model.ts, hitPlace) and the face. */
const HIT_CASES: Record<HitPlace, Record<'front' | 'back', Case<TriangleCaseId>>> = {
  interior: hitOn('inside', `Inside: ${INSIDE}`),
  'edge-bc': hitOn('edge', 'On edge b–c: β + γ = 1'),
  'edge-ca': hitOn('edge', 'On edge c–a: β = 0'),
  'edge-ab': hitOn('edge', 'On edge a–b: γ = 0'),
  'vertex-a': hitOn('vertex', 'At vertex a: β = γ = 0'),
  'vertex-b': hitOn('vertex', 'At vertex b: β = 1, γ = 0'),
  'vertex-c': hitOn('vertex', 'At vertex c: β = 0, γ = 1'),
};

/**
 * The text of an invalid case names the reason; the reasons are a fixed list
 * (src/math/validate.ts), so each text is made once and kept.
 */
const invalidTexts = new Map<string, Case<'invalid'>>();
function invalidCase(reason: string): Case<'invalid'> {
  let c = invalidTexts.get(reason);
  if (c === undefined) {
    c = { id: 'invalid', text: `Invalid input: ${reason}.` };
    invalidTexts.set(reason, c);
  }
  return c;
}

/** The sphere trace's case. */
export function sphereCase(t: SphereTrace): Case<SphereCaseId> {
  if (t.invalid !== undefined) return invalidCase(t.invalid);
  if (!(t.discriminant >= 0)) return SPHERE_CASES.miss;
  if (t.discriminant === 0) return t.hit ? SPHERE_CASES.tangent : SPHERE_CASES.tangentBehind;
  if (t.hit && t.originInside) return SPHERE_CASES.inside;
  if (t.hit) return SPHERE_CASES.twoHits;
  if (t.t1 < 0) return SPHERE_CASES.behind;
  return SPHERE_CASES.outOfRange;
}

/** The triangle trace's case: `plane` says where a ray with M = 0 runs, `place` where a hit lies. */
export function triangleCase(t: TriangleTrace, plane: PlaneCase, place: HitPlace): Case<TriangleCaseId> {
  if (t.invalid === DEGENERATE_REASON) return TRIANGLE_CASES.degenerate;
  if (t.invalid !== undefined) return invalidCase(t.invalid);
  if (!Number.isFinite(t.tPlane)) return plane === 'in-plane' ? TRIANGLE_CASES.inPlane : TRIANGLE_CASES.parallel;
  if (t.hit) return HIT_CASES[place][face(t.frontFace)];
  if (t.culled) return TRIANGLE_CASES.culled;
  const inside = t.beta >= 0 && t.gamma >= 0 && t.beta + t.gamma <= 1;
  return inside ? TRIANGLE_CASES.behind : TRIANGLE_CASES.outside;
}
