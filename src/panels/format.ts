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
  `Method: robust — watertight’s edge signs certified in double, t by a certified compensated step, else exact; here: ${here}. The matrix shows Shirley’s entries; β, γ, α are exact’s, correctly rounded.`;
const ROBUST_TRIANGLE_NOTE: Record<RobustTier | 'none', string> = {
  none: ROBUST_TRIANGLE('—'),
  double: ROBUST_TRIANGLE(TIER_TEXT.double),
  'double-double': ROBUST_TRIANGLE(TIER_TEXT['double-double']),
  exact: ROBUST_TRIANGLE(TIER_TEXT.exact),
};
const METHOD_NOTE = new Map<string, string>();

/** The triangle panel's method line. */
export function triangleMethodNote(method: string, tier: RobustTier | undefined): string {
  if (method === 'robust') return ROBUST_TRIANGLE_NOTE[tier ?? 'none'];
  let note = METHOD_NOTE.get(method);
  if (note === undefined) {
    note =
      method === 'cramer'
        ? 'Method: Cramer’s rule, as above.'
        : `Method: ${method}. The matrix shows Shirley’s entries; β, γ, α and t are the ${method} method’s.`;
    METHOD_NOTE.set(method, note);
  }
  return note;
}
