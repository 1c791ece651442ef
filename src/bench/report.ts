// The speed-against-error report: for every method × precision, M tests/s on
// the ordinary scene and the error figures on each hard-case family, beside
// three.js's Ray measured on the same data. Renders the table (Markdown) and
// the scatter (SVG, log axes, Pareto front marked). Pure: no DOM, no node.

import { basisOf, boundOf, INF } from '../math/bounds';
import { errorRate, figure as fmt, type Entry } from './summary';

export function markdown(entries: Entry[], header: string): string {
  const lines = [header, ''];
  for (const kind of ['sphere', 'triangle'] as const) {
    const es = entries.filter((e) => e.kind === kind);
    if (!es.length) continue;
    const fams = es[0].families.map((f) => f.family);
    lines.push(`### ${kind === 'sphere' ? 'Spheres' : 'Triangles'}`, '');
    // Triangles add the largest β/γ error (units of u) to each family's cell.
    const tri = kind === 'triangle';
    lines.push(
      `| method | M tests/s | × three.js | wrong verdicts (hard cases) | ${fams.map((f) => `${f}: wrong / t ulps median, p99, max${tri ? ' / β,γ max (u)' : ''}`).join(' | ')} |`,
      `|---|---:|---:|---:|${fams.map(() => '---:').join('|')}|`,
    );
    for (const e of es) {
      const cells = e.families.map(
        (f) =>
          `${f.misclassified}${f.cracks ? ` (${f.cracks} cracks)` : ''} / ${fmt(f.ulpMedian)}, ${fmt(f.ulpP99)}, ${fmt(f.ulpMax)}${tri ? ` / ${fmt(f.baryMax)}` : ''}`,
      );
      lines.push(
        `| ${e.name} | ${fmt(e.mTestsPerS)} | ${e.ratio.toFixed(2)} | ${(100 * errorRate(e)).toFixed(2)}% | ${cells.join(' | ')} |`,
      );
    }
    lines.push('');
  }
  lines.push(...boundsTable(entries));
  return lines.join('\n');
}

const bnd = (x: number | undefined) => (x === undefined ? 'n/a' : x === INF ? '∞' : fmt(x));

/** "measured / stated", flagged when the measured figure exceeds the stated bound (NaN: nothing to measure). */
function side(measured: number, stated: number | undefined): string {
  const over = stated !== undefined && measured > stated;
  return `${fmt(measured)} / ${bnd(stated)}${over ? ' **exceeds**' : ''}`;
}

/**
 * The stated bounds (src/math/bounds.ts) beside the measured worst, per
 * method and family: one row each, for every entry that has bounds (three.js
 * states none).
 */
export function boundsTable(entries: Entry[]): string[] {
  const lines = [
    '### Stated bounds against the measured worst',
    '',
    'Each figure as measured / stated (src/math/bounds.ts; tests/stability/bounds.test.ts fails when one exceeds the other). ' +
      '`derived`: proved for every input; `measured`: the worst on these seeded cases with a 2–4× margin. ' +
      'Wrong verdicts and cracks are counts (stated 0 or ∞, not bounded); t in ulps of the precision; β, γ in units of its u (2⁻⁵³ or 2⁻²⁴).',
    '',
  ];
  for (const kind of ['sphere', 'triangle'] as const) {
    const tri = kind === 'triangle';
    const rows: string[] = [];
    for (const e of entries.filter((x) => x.kind === kind))
      for (const f of e.families) {
        const b = boundOf(kind, f.method, f.precision, f.family);
        if (b === undefined) continue;
        const basis = basisOf(kind, f.method, f.precision, 'wrong');
        const crackBasis = basisOf(kind, f.method, f.precision, 'cracks');
        const cells = [
          f.family,
          e.name,
          crackBasis !== basis && b.cracks !== undefined ? `${basis} (cracks ${crackBasis})` : `${basis}`,
          side(f.misclassified, b.wrong),
          side(f.ulpMax, b.t),
        ];
        if (tri) cells.push(side(f.baryMax, b.bary), b.cracks === undefined ? '' : side(f.cracks, b.cracks));
        rows.push(`| ${cells.join(' | ')} |`);
      }
    if (!rows.length) continue;
    lines.push(
      `#### ${tri ? 'Triangles' : 'Spheres'}`,
      '',
      `| family | method | basis | wrong verdicts | t ulps max |${tri ? ' β,γ max (u) | cracks |' : ''}`,
      `|---|---|---|---:|---:|${tri ? '---:|---:|' : ''}`,
      ...rows,
      '',
    );
  }
  return lines;
}

/** Entries on the Pareto front: no other entry is both at least as fast and at most as wrong, and better in one. */
export function pareto(es: Entry[]): Set<Entry> {
  const front = new Set<Entry>();
  for (const a of es) {
    const ea = errorRate(a);
    const dominated = es.some((b) => {
      const eb = errorRate(b);
      return b !== a && b.mTestsPerS >= a.mTestsPerS && eb <= ea && (b.mTestsPerS > a.mTestsPerS || eb < ea);
    });
    if (!dominated) front.add(a);
  }
  return front;
}

const esc = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** Speed (x, log) against the wrong-verdict rate (y, log, floored at 1e-4), one panel per primitive. */
export function svg(entries: Entry[], title: string): string {
  const W = 980,
    H = 420,
    pad = 64,
    gap = 80;
  const pw = (W - 2 * pad - gap) / 2,
    ph = H - 2 * pad;
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="system-ui, sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="#fff"/>`,
    `<text x="${W / 2}" y="20" text-anchor="middle" font-size="14" font-weight="600">${esc(title)}</text>`,
  ];
  (['sphere', 'triangle'] as const).forEach((kind, k) => {
    const es = entries.filter((e) => e.kind === kind);
    const x0 = pad + k * (pw + gap),
      y0 = pad;
    const speeds = es.map((e) => e.mTestsPerS).filter((v) => v > 0);
    const sMin = Math.min(...speeds) / 1.5,
      sMax = Math.max(...speeds) * 1.5;
    const floor = 1e-4;
    const X = (v: number) => x0 + ((Math.log10(v) - Math.log10(sMin)) / (Math.log10(sMax) - Math.log10(sMin))) * pw;
    const Y = (r: number) =>
      y0 + ph - ((Math.log10(Math.max(r, floor)) - Math.log10(floor)) / (0 - Math.log10(floor))) * ph;
    out.push(`<rect x="${x0}" y="${y0}" width="${pw}" height="${ph}" fill="none" stroke="#999"/>`);
    out.push(
      `<text x="${x0 + pw / 2}" y="${y0 - 8}" text-anchor="middle" font-weight="600">${kind === 'sphere' ? 'Spheres' : 'Triangles'}</text>`,
    );
    out.push(`<text x="${x0 + pw / 2}" y="${y0 + ph + 32}" text-anchor="middle">M tests/s (log)</text>`);
    out.push(
      `<text x="${x0 - 44}" y="${y0 + ph / 2}" text-anchor="middle" transform="rotate(-90 ${x0 - 44} ${y0 + ph / 2})">wrong verdicts (log)</text>`,
    );
    for (const r of [1e-4, 1e-3, 1e-2, 1e-1, 1]) {
      out.push(`<line x1="${x0}" x2="${x0 + pw}" y1="${Y(r)}" y2="${Y(r)}" stroke="#eee"/>`);
      out.push(`<text x="${x0 - 4}" y="${Y(r) + 3}" text-anchor="end">${r === 1e-4 ? '≤1e-4' : r}</text>`);
    }
    // ticks at 1, 2 and 5 times the powers of ten inside the range
    for (let p = Math.floor(Math.log10(sMin)); p <= Math.ceil(Math.log10(sMax)); p++)
      for (const m of [1, 2, 5]) {
        const v = m * 10 ** p;
        if (v < sMin || v > sMax) continue;
        out.push(`<line x1="${X(v)}" x2="${X(v)}" y1="${y0}" y2="${y0 + ph}" stroke="#f3f3f3"/>`);
        out.push(`<text x="${X(v)}" y="${y0 + ph + 14}" text-anchor="middle">${Number(v.toPrecision(2))}</text>`);
      }
    const front = [...pareto(es)].sort((a, b) => a.mTestsPerS - b.mTestsPerS);
    if (front.length > 1)
      out.push(
        `<polyline fill="none" stroke="#d55e00" stroke-dasharray="4 3" points="${front.map((e) => `${X(e.mTestsPerS)},${Y(errorRate(e))}`).join(' ')}"/>`,
      );
    // Labels: the first of a few spots beside the point that overlaps no label
    // placed so far, no point and no axis text (widths estimated at 6 px a character).
    type Box = [number, number, number, number];
    const boxes: Box[] = es.map((e) => {
      const x = X(e.mTestsPerS),
        y = Y(errorRate(e));
      return [x - 6, y - 6, x + 6, y + 6];
    });
    const hit = (b: Box) => boxes.some((o) => b[0] < o[2] && b[2] > o[0] && b[1] < o[3] && b[3] > o[1]);
    for (const e of es) {
      const x = X(e.mTestsPerS),
        y = Y(errorRate(e));
      const peer = e.name.startsWith('three.js');
      const onFront = front.includes(e);
      out.push(
        `<circle cx="${x}" cy="${y}" r="5" fill="${peer ? '#cc79a7' : e.name.includes('float32') ? '#e69f00' : '#0072b2'}" stroke="${onFront ? '#d55e00' : 'none'}" stroke-width="2"/>`,
      );
      const w = 6 * e.name.length;
      const spots: [number, number, 'start' | 'end'][] = [
        [x + 8, y - 8, 'start'],
        [x + 8, y + 16, 'start'],
        [x - 8, y - 8, 'end'],
        [x - 8, y + 16, 'end'],
        [x + 8, y - 22, 'start'],
        [x + 8, y + 30, 'start'],
        [x - 8, y - 22, 'end'],
        [x - 8, y + 30, 'end'],
      ];
      const inside = (b: Box) => b[0] >= x0 + 2 && b[2] <= x0 + pw - 2 && b[1] >= y0 + 2 && b[3] <= y0 + ph - 2;
      const box = ([lx, ly, a]: [number, number, 'start' | 'end']): Box =>
        a === 'start' ? [lx, ly - 10, lx + w, ly + 2] : [lx - w, ly - 10, lx, ly + 2];
      const spot =
        spots.find((sp) => inside(box(sp)) && !hit(box(sp))) ?? spots.find((sp) => !hit(box(sp))) ?? spots[0];
      boxes.push(box(spot));
      out.push(`<text x="${spot[0]}" y="${spot[1]}" text-anchor="${spot[2]}">${esc(e.name)}</text>`);
    }
  });
  out.push(
    `<text x="${pad}" y="${H - 8}" fill="#555">blue: float64 · orange: float32 · pink: three.js's Ray · ringed and joined: the Pareto front</text>`,
  );
  out.push('</svg>');
  return out.join('\n');
}
