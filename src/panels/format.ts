// Numbers as the page shows them: `digits` significant digits, trailing
// zeros dropped, −0 as 0, NaN as an em dash; the full value (shortest
// round-trip form) goes to data-value and the hover title.

export function formatNumber(x: number, digits: number): string {
  if (Number.isNaN(x)) return '—';
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (x === 0) return '0';
  let s = x.toPrecision(digits);
  if (s.includes('e')) {
    const [m, ex] = s.split('e');
    const mm = m.includes('.') ? m.replace(/\.?0+$/, '') : m;
    s = `${mm}×10^${Number(ex)}`;
  } else if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s.replace('-', '−');
}

/** The exact value as text: String(x) round-trips every double. */
export function fullValue(x: number): string {
  return Number.isNaN(x) ? 'NaN' : String(x);
}

/** What robust's deciding tier did, in words (robust only). */
export const TIER_TEXT: Record<'double' | 'double-double' | 'exact', string> = {
  double: 'decided in double, with a certified error bound',
  'double-double': 'a certified Newton step in double-double',
  exact: 'exact arithmetic (the bounds could not decide)',
};
