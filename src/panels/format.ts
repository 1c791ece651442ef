// The panels' fixed texts (made once, not per frame); numbers are written by
// src/state/numbers.ts, re-exported here for the panels.

import type { RobustTier } from '../math';

export { formatNumber, formatTex, fullValue } from '../state/numbers';

/** What robust's deciding tier did, in words (robust only). */
const TIER_TEXT: Record<RobustTier, string> = {
  double: 'decided in double, with a certified error bound',
  'double-double': 'a certified Newton step in double-double',
  exact: 'exact arithmetic (the bounds could not decide)',
};

// The panels' notes are made here once, not per frame: a panel update (every
// pointer move during a drag) only picks one.

/** After the error readout: where the method's verdict and exact's differ. */
export function verdictNote(hit: boolean, exactHit: boolean): string {
  return hit === exactHit ? '' : exactHit ? VERDICT_EXACT_HITS : VERDICT_EXACT_MISSES;
}
const VERDICT_EXACT_HITS = ' — the verdict differs from exact (exact hits)';
const VERDICT_EXACT_MISSES = ' — the verdict differs from exact (exact misses)';

/** The sphere panel's note after t, for robust: which tier decided. */
export const SPHERE_TIER_NOTE: Record<RobustTier, string> = {
  double: ` · robust: ${TIER_TEXT.double}`,
  'double-double': ` · robust: ${TIER_TEXT['double-double']}`,
  exact: ` · robust: ${TIER_TEXT.exact}`,
};

const ROBUST_TRIANGLE = (here: string) =>
  `robust: watertight’s edge signs certified in double, t by a certified compensated step, else exact; here: ${here}. Its β, γ, α are exact’s, correctly rounded.`;
const ROBUST_TRIANGLE_NOTE: Record<RobustTier | 'none', string> = {
  none: ROBUST_TRIANGLE('—'),
  double: ROBUST_TRIANGLE(TIER_TEXT.double),
  'double-double': ROBUST_TRIANGLE(TIER_TEXT['double-double']),
  exact: ROBUST_TRIANGLE(TIER_TEXT.exact),
};
const METHOD_NOTE = new Map<string, string>();

/** The line under the chosen method's verdict: how it computes β, γ, t beside Cramer's rule above. */
export function triangleMethodNote(method: string, tier: RobustTier | undefined): string {
  if (method === 'robust') return ROBUST_TRIANGLE_NOTE[tier ?? 'none'];
  let note = METHOD_NOTE.get(method);
  if (note === undefined) {
    note =
      method === 'cramer'
        ? 'cramer: Cramer’s rule as above, in the chosen precision.'
        : method === 'exact'
          ? 'exact: BigInt rationals — the exact verdict, β, γ and t correctly rounded.'
          : `${method}: the same β, γ, t as Cramer’s rule, computed another way — so the last digits can differ from the rows above, and so can a verdict at an edge.`;
    METHOD_NOTE.set(method, note);
  }
  return note;
}

/** Under the inside test when M = 0: the ray beside the plane or in it. */
export const M_ZERO_NOTE: Record<'parallel' | 'in-plane', string> = {
  parallel: 'M = 0 and the ray runs beside the plane: it never meets it, so β, γ and t do not exist (not evaluated).',
  'in-plane':
    'M = 0 and the ray lies in the plane: every point of its line solves the plane’s equation, so β, γ and t are not unique (not evaluated).',
};

/** After Δ, what its sign says (before the roots are found). */
export const ROOTS_SAY: Record<'none' | 'double' | 'two', string> = {
  none: ' < 0: no real root',
  double: ' = 0: one double root',
  two: ' > 0: two real roots',
};

/** Under the roots, for the methods that do not use the textbook formula for them. */
export const STABLE_ROOTS =
  'stable and robust find the same two roots as q/A and C/q with q = −(B + sgn(B)·√Δ)/2: one root from each, so neither subtracts nearly equal numbers (Ray Tracing Gems, ch. 7).';

/** Under the normal when it came out (0, 0, 0). */
export const ZERO_NORMAL =
  'n = (0, 0, 0): p = e + t d rounded onto the centre c, so p − c = 0 — and no point of the sphere is its centre. The t that gave this p is wrong in this precision (compare exact’s t above); a normal of length 0 is the sign.';

const PRECISION_NOTES = new Map<string, string>();
/** Above a panel when the chosen precision does not exist for its method: what ran instead (made once per method). */
export function precisionNote(method: string, ran: string, chosen: string): string {
  let note = PRECISION_NOTES.get(method);
  if (note === undefined) {
    note = `${method} has no ${chosen} version: it runs in ${ran} here (the precision setting applies to the methods that have it).`;
    PRECISION_NOTES.set(method, note);
  }
  return note;
}
