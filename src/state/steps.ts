// Step mode (step=N): the derivation revealed one step at a time, each step
// addressable by URL. Steps 1–7 derive the sphere, 8–11 the triangle; each
// names the panel rows (data-step) it reveals.

export interface Step {
  panel: 'sphere' | 'triangle';
  title: string;
  /** The data-step rows this step adds. */
  rows: string[];
}

export const STEPS: Step[] = [
  { panel: 'sphere', title: 'The ray: p(t) = e + t d', rows: ['ray'] },
  { panel: 'sphere', title: 'The sphere as an implicit surface', rows: ['implicit'] },
  { panel: 'sphere', title: 'Substitute the ray into the implicit equation', rows: ['subst'] },
  { panel: 'sphere', title: 'A quadratic in t: A, B, C', rows: ['A', 'B', 'C'] },
  { panel: 'sphere', title: 'The discriminant decides: miss, graze or two hits', rows: ['disc', 'stable'] },
  { panel: 'sphere', title: 'The roots t₀ ≤ t₁ and the nearest hit', rows: ['roots', 't', 'point'] },
  { panel: 'sphere', title: 'The unit normal at the hit', rows: ['normal', 'plot'] },
  { panel: 'triangle', title: 'Barycentric form of the triangle', rows: ['bary'] },
  { panel: 'triangle', title: 'A 3×3 linear system', rows: ['system', 'matrix'] },
  { panel: 'triangle', title: 'Cramer’s rule: M, β, γ, t', rows: ['M', 'beta', 'gamma', 'tplane', 'alpha'] },
  { panel: 'triangle', title: 'The inside test', rows: ['checks', 't'] },
];

/** The rows of `panel` visible at step n (0: all). */
export function visibleRows(panel: Step['panel'], n: number): Set<string> | null {
  if (n <= 0) return null;
  const rows = new Set<string>();
  for (let i = 0; i < Math.min(n, STEPS.length); i++)
    if (STEPS[i].panel === panel) for (const r of STEPS[i].rows) rows.add(r);
  return rows;
}
