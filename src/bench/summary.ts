// The figures a report entry is summed up by, shared by the bench report and
// the page's Speed vs error table (small and dependency-free, so the page's
// main bundle can use it without the report's renderers).

import type { Kind } from '../math';
import type { FamilyStats } from './hardcases';

export interface Entry {
  /** e.g. "stable float64", "three.js Ray" */
  name: string;
  kind: Kind;
  mTestsPerS: number;
  /** ratio to three.js's test in the same run */
  ratio: number;
  families: FamilyStats[];
}

/** The id of the family that is the benchmark's ordinary scene (src/bench/hardcases.ts), not a hard case. */
export const ORDINARY = 'ordinary';

/** The error summary a point is plotted with: misclassifications (and cracks) over the hard-case families, per case. */
export function errorRate(e: Entry): number {
  const { wrong, cases } = wrongOf(e);
  return cases ? wrong / cases : NaN;
}

/**
 * Wrong verdicts plus cracks, and cases, over the hard-case families (the
 * ordinary scene's 65,536 cases would drown the hard cases' rate; the report
 * lists its figures apart).
 */
export function wrongOf(e: Entry): { wrong: number; cases: number } {
  let wrong = 0,
    cases = 0;
  for (const f of e.families) {
    if (f.family === ORDINARY) continue;
    wrong += f.misclassified + f.cracks;
    cases += f.cases;
  }
  return { wrong, cases };
}

/** The worst t error in ulps over all families (0 when no family has a hit both sides agree on). */
export function worstUlps(e: Entry): number {
  let w = 0;
  for (const f of e.families) if (Number.isFinite(f.ulpMax)) w = Math.max(w, f.ulpMax);
  return w;
}

/** The worst β or γ error over all triangle families, in units of the precision's u (NaN: not measured). */
export function worstBary(e: Entry): number {
  let w = NaN;
  for (const f of e.families) if (Number.isFinite(f.baryMax) && !(f.baryMax <= w)) w = f.baryMax;
  return w;
}

/** A figure for a table: — when there is none, 3 significant digits, exponent from 10⁶. */
export const figure = (x: number) =>
  !Number.isFinite(x)
    ? '—'
    : x >= 1e6
      ? x.toExponential(1)
      : x >= 100
        ? x.toFixed(0)
        : String(Number(x.toPrecision(3)));
