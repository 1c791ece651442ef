// The speed-against-error report: for every method × precision, M tests/s on
// the ordinary scene and the error figures on each hard-case family, beside
// three.js's Ray measured on the same data. Renders the table (Markdown) and
// the scatter (SVG, log axes, Pareto front marked). Pure: no DOM, no node.

import { basisOf, boundOf, INF } from '../math/bounds';
import { BENCH_KINDS } from './entries';
import { errorRate, figure as fmt, ORDINARY, type Entry } from './summary';

export function markdown(entries: Entry[], header: string): string {
  const lines = [header, ''];
  for (const { kind, title, bary: tri } of BENCH_KINDS) {
    const es = entries.filter((e) => e.kind === kind);
    if (!es.length) continue;
    const fams = es[0].families.map((f) => f.family);
    lines.push(`### ${title}`, '');
    // A kind with barycentrics (triangles) adds the largest β/γ error (units of u) to each family's cell.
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
  for (const { kind, title, bary: tri } of BENCH_KINDS) {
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
      `#### ${title}`,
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

/** robust's error knob: "robust float64 ≤N ulps" → N (undefined for every other entry). */
export function knobOf(e: Entry): number | undefined {
  const m = /^robust \S+ ≤(\d+) ulps$/.exec(e.name);
  return m ? Number(m[1]) : undefined;
}

/** The worst t error in ulps over the hard-case families (the ordinary scene apart, as for the wrong verdicts). */
export function hardUlps(e: Entry): number {
  let w = 0;
  for (const f of e.families) if (f.family !== ORDINARY && Number.isFinite(f.ulpMax)) w = Math.max(w, f.ulpMax);
  return w;
}

type Box = [number, number, number, number];

/** One row of the figure: what is plotted against speed, its axis and its floor. */
interface Row {
  title: string;
  value: (e: Entry) => number;
  floor: number;
  top: number;
  tick: (v: number) => string;
  pareto: boolean;
}

const ROWS: Row[] = [
  {
    title: 'wrong verdicts on the hard cases (log)',
    value: errorRate,
    floor: 1e-4,
    top: 1,
    tick: (r) => (r === 1e-4 ? '≤10⁻⁴' : r === 1 ? '1' : `10${sup(Math.log10(r))}`),
    pareto: true,
  },
  {
    title: 'worst t error on the hard cases, ulps (log)',
    value: hardUlps,
    floor: 0.5,
    top: 1e20,
    tick: (u) => (u === 0.5 ? '≤½' : u < 1e3 ? String(u) : `10${sup(Math.log10(u))}`),
    pareto: false,
  },
];

const SUP = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** An exponent written as superscript digits (10⁶, not 1e6). */
const sup = (n: number) =>
  (n < 0 ? '⁻' : '') +
  String(Math.round(Math.abs(n)))
    .split('')
    .map((c) => SUP[Number(c)])
    .join('');

/**
 * Speed (x, log) against error (y, log), one column per primitive and two
 * rows: the wrong-verdict rate (Pareto front marked) and the worst t error in
 * ulps. robust's error knob (t certified within 1, 4, 16, 64 ulps) is drawn as
 * one curve in both: its verdicts stay exact while its t error and speed trade.
 */
export function svg(entries: Entry[], title: string): string {
  const W = 1000,
    pad = 72,
    gap = 84,
    rowH = 300,
    rowGap = 70,
    top = 44;
  const H = top + ROWS.length * rowH + (ROWS.length - 1) * rowGap + 64;
  const cols = BENCH_KINDS.length;
  const pw = (W - 2 * pad - (cols - 1) * gap) / cols,
    ph = rowH - 40;
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="system-ui, sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="#fff"/>`,
    `<text x="${W / 2}" y="22" text-anchor="middle" font-size="15" font-weight="600">${esc(title)}</text>`,
  ];
  ROWS.forEach((row, ri) => {
    BENCH_KINDS.forEach(({ kind, title }, k) => {
      const es = entries.filter((e) => e.kind === kind);
      if (!es.length) return;
      const x0 = pad + k * (pw + gap),
        y0 = top + ri * (rowH + rowGap) + 24;
      const speeds = es.map((e) => e.mTestsPerS).filter((v) => v > 0);
      const sMin = Math.min(...speeds) / 1.5,
        sMax = Math.max(...speeds) * 1.5;
      const lf = Math.log10(row.floor),
        lt = Math.log10(row.top);
      const X = (v: number) => x0 + ((Math.log10(v) - Math.log10(sMin)) / (Math.log10(sMax) - Math.log10(sMin))) * pw;
      const Y = (r: number) =>
        y0 + ph - ((Math.log10(Math.min(Math.max(r, row.floor), row.top)) - lf) / (lt - lf)) * ph;
      out.push(`<rect x="${x0}" y="${y0}" width="${pw}" height="${ph}" fill="none" stroke="#999"/>`);
      out.push(`<text x="${x0 + pw / 2}" y="${y0 - 8}" text-anchor="middle" font-weight="600">${title}</text>`);
      out.push(`<text x="${x0 + pw / 2}" y="${y0 + ph + 34}" text-anchor="middle">M tests/s (log)</text>`);
      out.push(
        `<text x="${x0 - 50}" y="${y0 + ph / 2}" text-anchor="middle" transform="rotate(-90 ${x0 - 50} ${y0 + ph / 2})">${esc(row.title)}</text>`,
      );
      // Horizontal grid: every power of ten (every fourth on the tall ulps axis).
      const stepP = lt - lf > 8 ? 4 : 1;
      const ticks = [row.floor];
      // (The first power a whole step above the floor, so no tick label sits on the floor's.)
      for (let p = Math.ceil(lf) + (stepP > 1 ? stepP : 0); p <= lt; p += stepP)
        if (10 ** p > row.floor) ticks.push(10 ** p);
      for (const r of ticks) {
        out.push(`<line x1="${x0}" x2="${x0 + pw}" y1="${Y(r)}" y2="${Y(r)}" stroke="#eee"/>`);
        out.push(`<text x="${x0 - 4}" y="${Y(r) + 4}" text-anchor="end">${row.tick(r)}</text>`);
      }
      // Vertical grid: 1, 2 and 5 times the powers of ten inside the range.
      for (let p = Math.floor(Math.log10(sMin)); p <= Math.ceil(Math.log10(sMax)); p++)
        for (const m of [1, 2, 5]) {
          const v = m * 10 ** p;
          if (v < sMin || v > sMax) continue;
          out.push(`<line x1="${X(v)}" x2="${X(v)}" y1="${y0}" y2="${y0 + ph}" stroke="#f3f3f3"/>`);
          out.push(`<text x="${X(v)}" y="${y0 + ph + 16}" text-anchor="middle">${Number(v.toPrecision(2))}</text>`);
        }
      const front = row.pareto ? [...pareto(es)].sort((a, b) => a.mTestsPerS - b.mTestsPerS) : [];
      if (front.length > 1)
        out.push(
          `<polyline fill="none" stroke="#d55e00" stroke-dasharray="4 3" points="${front.map((e) => `${X(e.mTestsPerS)},${Y(row.value(e))}`).join(' ')}"/>`,
        );
      // robust's knob as one curve, from the tightest bound to the loosest.
      const knob = es.filter((e) => knobOf(e) !== undefined).sort((a, b) => knobOf(a)! - knobOf(b)!);
      if (knob.length > 1)
        out.push(
          `<polyline fill="none" stroke="#009e73" stroke-width="2" points="${knob.map((e) => `${X(e.mTestsPerS)},${Y(row.value(e))}`).join(' ')}"/>`,
        );
      // Labels: the first of a few spots beside the point that overlaps no label
      // placed so far, no point and no axis text (widths estimated at 7.2 px a character).
      const boxes: Box[] = es.map((e) => {
        const x = X(e.mTestsPerS),
          y = Y(row.value(e));
        return [x - 6, y - 6, x + 6, y + 6];
      });
      const hit = (b: Box) => boxes.some((o) => b[0] < o[2] && b[2] > o[0] && b[1] < o[3] && b[3] > o[1]);
      for (const e of es) {
        const x = X(e.mTestsPerS),
          y = Y(row.value(e));
        const peer = e.name.startsWith('three.js');
        const onFront = front.includes(e);
        const n = knobOf(e);
        const fill = peer
          ? '#cc79a7'
          : n !== undefined
            ? '#009e73'
            : e.name.includes('float32')
              ? '#e69f00'
              : '#0072b2';
        out.push(
          `<circle cx="${x}" cy="${y}" r="5" fill="${fill}" stroke="${onFront ? '#d55e00' : 'none'}" stroke-width="2"/>`,
        );
        // The knob's points after the first are labelled by their bound alone.
        const label = n !== undefined && n !== knobOf(knob[0]) ? `≤${n}` : e.name;
        const w = 7.2 * label.length;
        const spots: [number, number, 'start' | 'end'][] = [
          [x + 8, y - 8, 'start'],
          [x + 8, y + 18, 'start'],
          [x - 8, y - 8, 'end'],
          [x - 8, y + 18, 'end'],
          [x + 8, y - 24, 'start'],
          [x + 8, y + 34, 'start'],
          [x - 8, y - 24, 'end'],
          [x - 8, y + 34, 'end'],
        ];
        const inside = (b: Box) => b[0] >= x0 + 2 && b[2] <= x0 + pw - 2 && b[1] >= y0 + 2 && b[3] <= y0 + ph - 2;
        const box = ([lx, ly, a]: [number, number, 'start' | 'end']): Box =>
          a === 'start' ? [lx, ly - 11, lx + w, ly + 2] : [lx - w, ly - 11, lx, ly + 2];
        const spot =
          spots.find((sp) => inside(box(sp)) && !hit(box(sp))) ?? spots.find((sp) => !hit(box(sp))) ?? spots[0];
        boxes.push(box(spot));
        out.push(`<text x="${spot[0]}" y="${spot[1]}" text-anchor="${spot[2]}">${esc(label)}</text>`);
      }
    });
  });
  out.push(
    `<text x="${pad}" y="${H - 12}" fill="#444">blue: float64 · orange: float32 · pink: three.js's Ray · green, joined: robust with t certified within 1, 4, 16, 64 ulps · ringed and dashed: the Pareto front</text>`,
  );
  out.push('</svg>');
  return out.join('\n');
}
