// "Speed vs error": runs the benchmark's harness in a Web Worker in the
// reader's browser (loaded only when asked for), shows progress while the page
// stays responsive, then the scatter and the table. The SVG comes from
// src/bench/report.ts and is shown as an image (a data: URL), never as markup.

import { figure, worstBary, worstUlps, wrongOf, type Entry } from '../bench/summary';
import { h, setText } from './dom';
import type { Panel } from './panel';
import { loadBenchWorker, startWorker } from './workers';

export class SpeedPanel implements Panel {
  readonly el: HTMLElement;
  private readonly status: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private readonly result: HTMLElement;
  private readonly runBtn: HTMLButtonElement;
  private worker: Worker | null = null;

  constructor() {
    this.runBtn = h('button', { type: 'button', 'data-action': 'run-bench' }, 'Run in this browser');
    this.status = h('p', { class: 'hint', role: 'status' });
    this.bar = h('progress', { max: 6, value: 0, class: 'hidden', 'aria-label': 'Benchmark progress' });
    this.result = h('div', { class: 'speed-result' });
    this.runBtn.addEventListener('click', () => void this.run());
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'speed', 'aria-labelledby': 'speed-title' },
      h('h2', { id: 'speed-title' }, 'Speed vs error'),
      h(
        'p',
        { class: 'hint' },
        'Every method × precision: tests per second on ordinary rays, and wrong verdicts on the hard cases, beside three.js’s Ray — measured here, in a worker.',
      ),
      this.runBtn,
      this.bar,
      this.status,
      this.result,
    );
  }

  /** Runs on demand (its button), not from the model. */
  update(): void {}

  private async run(): Promise<void> {
    this.runBtn.disabled = true;
    this.bar.classList.remove('hidden');
    this.bar.value = 0;
    setText(this.status, 'Loading the benchmark…');
    this.result.replaceChildren();
    this.worker?.terminate();
    const w = (this.worker = await startWorker(loadBenchWorker, {
      message: (data) => {
        const m = data as
          | { type: 'progress'; done: number; total: number; label: string }
          | { type: 'done'; entries: Entry[]; svg: string; header: string }
          | { type: 'error'; message: string };
        if (m.type === 'progress') {
          this.bar.max = m.total;
          this.bar.value = m.done;
          setText(this.status, `${m.label}…`);
        } else if (m.type === 'done') {
          this.show(m.entries, m.svg, m.header);
          w?.terminate();
          this.worker = null;
        } else {
          setText(this.status, `The benchmark failed: ${m.message}`);
          this.runBtn.disabled = false;
        }
      },
      fail: (why) => {
        // Whatever the cause (issue 10: never a silent hang), the panel says so and can be run again.
        setText(this.status, `The benchmark could not run: ${why}.`);
        this.bar.classList.add('hidden');
        this.runBtn.disabled = false;
        this.worker = null;
      },
    }));
    w?.postMessage({ type: 'run' });
  }

  private show(entries: Entry[], svg: string, header: string): void {
    this.bar.classList.add('hidden');
    this.runBtn.disabled = false;
    setText(this.status, header);
    const img = h('img', {
      class: 'speed-plot',
      alt: 'Scatter plot: speed (M tests/s, log) against the rate of wrong verdicts on the hard cases (log), one point per method and precision, the Pareto front joined',
      src: 'data:image/svg+xml;charset=utf-8,' + encodeURIComponent(svg),
    });
    // The chart's smallest text at 12 CSS px or more: the image is drawn wide enough, and scrolls sideways in the panel.
    const { width, minFont } = svgMetrics(svg);
    if (width > 0 && minFont > 0) img.style.width = `${Math.ceil((width * MIN_CHART_PX) / minFont)}px`;
    const plot = h(
      'div',
      {
        class: 'speed-plot-scroll',
        role: 'region',
        tabindex: 0,
        'aria-label': 'Speed against error chart (scrolls sideways)',
      },
      img,
    );
    const table = h('table', { class: 'speed-table' });
    table.append(
      h(
        'caption',
        {},
        'M tests/s: each kernel timed on its own, the median over the rounds. × three.js: three.js’s time over the kernel’s in that kernel’s own interleaved pair with three.js’s Ray — so two rows with equal M tests/s can show different ratios (three.js ran at its own speed in each pair; its row shows the median of its pairs). Worst β, γ error in u, the unit roundoff of the row’s precision: u = 2⁻⁵³ for float64, 2⁻²⁴ for float32.',
      ),
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          h('th', {}, 'method'),
          h('th', {}, 'M tests/s'),
          h('th', { title: 'From this kernel’s own interleaved pair with three.js’s Ray' }, '× three.js (paired)'),
          h('th', {}, 'wrong / cases'),
          h('th', {}, 'worst t ulps'),
          h('th', { title: 'u: the unit roundoff, 2⁻⁵³ (float64) or 2⁻²⁴ (float32)' }, 'worst β, γ (in u)'),
        ),
      ),
    );
    const body = h('tbody');
    for (const e of entries) {
      const { wrong, cases } = wrongOf(e);
      body.append(
        h(
          'tr',
          { 'data-entry': `${e.kind} ${e.name}` },
          h('td', {}, `${e.kind === 'sphere' ? '○' : '△'} ${e.name}`),
          h('td', {}, e.mTestsPerS.toFixed(1)),
          h('td', {}, e.ratio.toFixed(2)),
          h('td', {}, `${wrong} / ${cases}`),
          h('td', {}, figure(worstUlps(e))),
          h('td', {}, figure(worstBary(e))),
        ),
      );
    }
    table.append(body);
    this.result.replaceChildren(plot, table);
  }
}

/** The smallest chart text, in CSS px (issue 10: the chart's labels were under 12 px in the side column). */
const MIN_CHART_PX = 12;

/** The SVG's viewBox width and its smallest font-size (user units), read from the report's markup. */
export function svgMetrics(svg: string): { width: number; minFont: number } {
  const box = /viewBox="\s*[-\d.]+\s+[-\d.]+\s+([\d.]+)\s+[\d.]+\s*"/.exec(svg);
  let minFont = Infinity;
  for (const m of svg.matchAll(/font-size="([\d.]+)"/g)) minFont = Math.min(minFont, Number(m[1]));
  return { width: box ? Number(box[1]) : 0, minFont: Number.isFinite(minFont) ? minFont : 0 };
}
