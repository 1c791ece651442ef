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
    const table = h('table', { class: 'speed-table' });
    table.append(
      h(
        'thead',
        {},
        h(
          'tr',
          {},
          h('th', {}, 'method'),
          h('th', {}, 'M tests/s'),
          h('th', {}, '× three.js'),
          h('th', {}, 'wrong / cases'),
          h('th', {}, 'worst t ulps'),
          h('th', {}, 'worst β, γ (u)'),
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
    this.result.replaceChildren(img, table);
  }
}
