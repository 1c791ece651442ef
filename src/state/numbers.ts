// Numbers as the page and the 3D view write them: `digits` significant
// digits, trailing zeros dropped, −0 as 0, NaN as an em dash, and powers of
// ten as a lecturer writes them on the board — 1.5×10⁻⁷, and 10⁶ rather than
// 1×10⁶ — never 1×10^6 or 1e6. Shared by src/panels (the live numbers) and
// src/scene (the labels and the scale captions), so both read the same.

const SUPERSCRIPT: Record<string, string> = {
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
  '-': '⁻',
};

/** 10 to the integer power k, with a superscript exponent: 10⁶, 10⁻³ (1 for k = 0). */
export function powerOfTen(k: number): string {
  if (k === 0) return '1';
  return '10' + String(k).replace(/[-0-9]/g, (ch) => SUPERSCRIPT[ch]);
}

/** A mantissa and an exponent as m×10ᵏ, or 10ᵏ when the mantissa is 1 (−10ᵏ for −1). */
function withPower(mantissa: string, k: number): string {
  if (mantissa === '1') return powerOfTen(k);
  if (mantissa === '-1') return '-' + powerOfTen(k);
  return `${mantissa}×${powerOfTen(k)}`;
}

export function formatNumber(x: number, digits: number): string {
  if (Number.isNaN(x)) return '—';
  if (x === Infinity) return '∞';
  if (x === -Infinity) return '−∞';
  if (x === 0) return '0';
  let s = x.toPrecision(digits);
  if (s.includes('e')) {
    const [m, ex] = s.split('e');
    const mm = m.includes('.') ? m.replace(/\.?0+$/, '') : m;
    s = withPower(mm, Number(ex));
  } else if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s.replace('-', '−');
}

/** The exact value as text: String(x) round-trips every double. */
export function fullValue(x: number): string {
  return Number.isNaN(x) ? 'NaN' : String(x);
}

/** A number as LaTeX: the same digits, the power as \times 10^{k} (10^{k} alone for a mantissa of 1). */
export function formatTex(x: number, digits: number): string {
  if (Number.isNaN(x)) return '\\text{---}';
  if (x === Infinity) return '\\infty';
  if (x === -Infinity) return '-\\infty';
  if (x === 0) return '0';
  let s = x.toPrecision(digits);
  if (s.includes('e')) {
    const [m, ex] = s.split('e');
    const mm = m.includes('.') ? m.replace(/\.?0+$/, '') : m;
    const k = Number(ex);
    s = mm === '1' ? `10^{${k}}` : mm === '-1' ? `-10^{${k}}` : `${mm}\\times 10^{${k}}`;
  } else if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  return s;
}
