// Which case a trace is in (miss, tangent, two hits …), named in words for
// the banners, the key strip and the screen-reader announcement. Read from
// the trace's fields only: no geometry is computed here. Each case's text is
// made once (the model names the cases on every frame).

import type { SphereTrace, TriangleTrace } from '../math';

export type SphereCaseId = 'invalid' | 'miss' | 'tangent' | 'two-hits' | 'inside' | 'behind' | 'out-of-range';
export type TriangleCaseId = 'invalid' | 'parallel' | 'inside' | 'outside' | 'culled' | 'behind';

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

const TRIANGLE_CASES = {
  parallel: {
    id: 'parallel',
    text: 'Parallel: the determinant is 0 — the ray never crosses the plane (a miss, not a division by zero).',
  },
  front: { id: 'inside', text: 'Inside: β ≥ 0, γ ≥ 0, β + γ ≤ 1 — a hit on the front face.' },
  back: { id: 'inside', text: 'Inside: β ≥ 0, γ ≥ 0, β + γ ≤ 1 — a hit on the back face.' },
  culled: { id: 'culled', text: 'Back face culled: d·n > 0 and back faces are rejected.' },
  behind: { id: 'behind', text: 'The line crosses the triangle, but outside [tMin, tMax] (behind the origin).' },
  outside: { id: 'outside', text: 'Outside: the plane is hit, but a barycentric condition fails.' },
} as const satisfies Record<string, Case<TriangleCaseId>>;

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

/** The triangle trace's case. */
export function triangleCase(t: TriangleTrace): Case<TriangleCaseId> {
  if (t.invalid !== undefined) return invalidCase(t.invalid);
  if (!Number.isFinite(t.tPlane)) return TRIANGLE_CASES.parallel;
  if (t.hit) return t.frontFace ? TRIANGLE_CASES.front : TRIANGLE_CASES.back;
  if (t.culled) return TRIANGLE_CASES.culled;
  const inside = t.beta >= 0 && t.gamma >= 0 && t.beta + t.gamma <= 1;
  return inside ? TRIANGLE_CASES.behind : TRIANGLE_CASES.outside;
}
