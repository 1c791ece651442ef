// The ray–triangle derivation: the barycentric form, the 3×3 system with
// Shirley's entries as a live matrix (in brackets), Cramer's rule with
// Cramer's own numbers, and then — apart, labelled — the chosen method's β,
// γ, t with the inside test it decides by (the model evaluates each
// condition). Shirley's entries are set in sans-serif (𝖺 … 𝗅) with a legend,
// so they cannot be read as the points a, b, c or the eye e.

import type { Check, Model } from '../state/model';
import { h, setAttr, setText, toggleClass } from './dom';
import { M_ZERO_NOTE, precisionNote, triangleMethodNote, verdictNote } from './format';
import { NumberSlot } from './number';
import { StepRows, type Panel } from './panel';
import { tex } from './tex';

const ENTRIES = ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j', 'k', 'l', 'M'] as const;
/** The inside test's conditions, in the order they are listed. */
const CHECKS = [
  'beta',
  'gamma',
  'sum',
  'range',
  'face',
] as const satisfies readonly (keyof Model['triangle']['checks'])[];
type CheckKey = (typeof CHECKS)[number];

interface CheckRow {
  el: HTMLElement;
  mark: HTMLElement;
  status: HTMLElement;
}

export class TrianglePanel implements Panel {
  readonly el: HTMLElement;
  private readonly steps: StepRows;
  private readonly caseEl: HTMLElement;
  private readonly precisionEl: HTMLElement;
  private readonly s: Record<string, NumberSlot> = {};
  private readonly checks: Record<CheckKey, CheckRow> = {} as Record<CheckKey, CheckRow>;
  private readonly errNote: HTMLElement;
  private readonly methodNote: HTMLElement;
  private readonly methodName: HTMLElement;
  private readonly planeNote: HTMLElement;
  private readonly bound: HTMLElement;

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    // A number in running text: no fixed-width slot.
    const free = (q: string) => (this.s[q] = new NumberSlot(q, 'free')).el;
    const eq = () => h('span', { class: 'eq' }, '=');
    // "= number" as one unit: a narrow column wraps before the "=", never between it and its number.
    const val = (q: string) => h('span', { class: 'val' }, eq(), n(q));
    // A matrix entry: its sans-serif letter (aria-hidden: the slot's data-quantity names it) and its number.
    const cell = (letter: string) =>
      h('span', { class: 'cell' }, h('span', { class: 'entry', 'aria-hidden': 'true' }, letter), n(letter));
    const check = (key: CheckKey, formula: HTMLElement) => {
      const mark = h('span', { class: 'mark', 'aria-hidden': 'true' }, '');
      const status = h('span', { class: 'sr-only' });
      const el = h('li', { class: 'check', 'data-check': key }, mark, formula, status);
      this.checks[key] = { el, mark, status };
      return el;
    };
    this.caseEl = h('p', { class: 'case', 'data-case': '', 'data-step': 'checks' });
    this.precisionEl = h('p', { class: 'precision-note hidden', role: 'note' });
    this.errNote = h('span', { class: 'err-note' });
    this.methodNote = h('p', { class: 'method-line method-note' });
    this.methodName = h('span', { class: 'method-name' });
    this.planeNote = h('p', { class: 'plane-note hidden', 'data-plane': '' });
    this.bound = h('span', { class: 'bound hidden' }, ' ± ', free('tBoundUlps'), ' ulps, certified');
    const matrix = h(
      'div',
      {
        class: 'matrix',
        'data-step': 'matrix',
        role: 'group',
        'aria-label': "The linear system in β, γ, t with Shirley's entries",
      },
      h(
        'div',
        { class: 'm3 bmat' },
        cell('a'),
        cell('d'),
        cell('g'),
        cell('b'),
        cell('e'),
        cell('h'),
        cell('c'),
        cell('f'),
        cell('i'),
      ),
      h('div', { class: 'mvec bmat' }, tex('\\beta'), tex('\\gamma'), tex('t')),
      h('span', { class: 'eq big' }, '='),
      h('div', { class: 'mvec bmat' }, cell('j'), cell('k'), cell('l')),
    );
    const methodBox = h(
      'div',
      { class: 'method-box', 'data-step': 'checks', role: 'group', 'aria-label': 'The chosen method’s verdict' },
      h('p', { class: 'method-title' }, 'The verdict: ', this.methodName),
      h(
        'div',
        { class: 'row' },
        tex('\\beta'),
        val('beta'),
        tex('\\gamma'),
        val('gamma'),
        tex('\\alpha'),
        val('alpha'),
        tex('t_{\\text{plane}}'),
        val('tPlane'),
      ),
      h(
        'ul',
        { class: 'checks', 'aria-label': 'Inside test' },
        check('beta', tex('\\beta \\ge 0')),
        check('gamma', tex('\\gamma \\ge 0')),
        check('sum', tex('\\beta + \\gamma \\le 1')),
        check('range', tex('t \\in [t_{\\min}, t_{\\max}]')),
        check('face', tex('\\text{face kept (culling)}')),
      ),
      this.planeNote,
      h(
        'div',
        { class: 'row', 'data-step': 't' },
        tex('t_{\\text{hit}}'),
        val('t'),
        this.bound,
        h('span', { class: 'err' }, ' error vs exact: ', free('tErrorUlps'), ' ulp', this.errNote),
      ),
      this.methodNote,
    );
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'triangle', 'aria-labelledby': 'triangle-title' },
      h('h2', { id: 'triangle-title' }, 'Ray meets triangle'),
      this.caseEl,
      this.precisionEl,
      h('div', { class: 'row', 'data-step': 'bary' }, tex('e + t\\,d = {a + \\beta\\,(b - a)} + {\\gamma\\,(c - a)}')),
      h(
        'div',
        { class: 'row', 'data-step': 'system' },
        tex('{\\beta\\,(a - b)} + {\\gamma\\,(a - c)} + {t\\,d} = a - e'),
        h(
          'p',
          { class: 'legend-entries' },
          'Shirley’s entries, set in sans-serif — numbers, not the points a, b, c or the eye e: ',
          tex('\\mathsf{a}, \\mathsf{b}, \\mathsf{c} = a - b;'),
          ' ',
          tex('\\mathsf{d}, \\mathsf{e}, \\mathsf{f} = a - c;'),
          ' ',
          tex('\\mathsf{g}, \\mathsf{h}, \\mathsf{i} = d;'),
          ' ',
          tex('\\mathsf{j}, \\mathsf{k}, \\mathsf{l} = a - e'),
          ' (x, y, z of each).',
        ),
      ),
      matrix,
      h(
        'div',
        { class: 'row', 'data-step': 'M' },
        tex(
          'M = {\\mathsf{a}(\\mathsf{e}\\mathsf{i} - \\mathsf{h}\\mathsf{f})} + {\\mathsf{b}(\\mathsf{g}\\mathsf{f} - \\mathsf{d}\\mathsf{i})} + {\\mathsf{c}(\\mathsf{d}\\mathsf{h} - \\mathsf{e}\\mathsf{g})}',
        ),
        val('M'),
      ),
      h('p', { class: 'cramer-title', 'data-step': 'beta' }, 'Cramer’s rule, with its own numbers:'),
      h(
        'div',
        { class: 'row', 'data-step': 'beta' },
        tex(
          '\\beta = [{\\mathsf{j}(\\mathsf{e}\\mathsf{i} - \\mathsf{h}\\mathsf{f})} + {\\mathsf{k}(\\mathsf{g}\\mathsf{f} - \\mathsf{d}\\mathsf{i})} + {\\mathsf{l}(\\mathsf{d}\\mathsf{h} - \\mathsf{e}\\mathsf{g})}]/M',
        ),
        val('cramer.beta'),
      ),
      h(
        'div',
        { class: 'row', 'data-step': 'gamma' },
        tex(
          '\\gamma = [{\\mathsf{i}(\\mathsf{a}\\mathsf{k} - \\mathsf{j}\\mathsf{b})} + {\\mathsf{h}(\\mathsf{j}\\mathsf{c} - \\mathsf{a}\\mathsf{l})} + {\\mathsf{g}(\\mathsf{b}\\mathsf{l} - \\mathsf{k}\\mathsf{c})}]/M',
        ),
        val('cramer.gamma'),
      ),
      h(
        'div',
        { class: 'row', 'data-step': 'tplane' },
        tex(
          't = -[{\\mathsf{f}(\\mathsf{a}\\mathsf{k} - \\mathsf{j}\\mathsf{b})} + {\\mathsf{e}(\\mathsf{j}\\mathsf{c} - \\mathsf{a}\\mathsf{l})} + {\\mathsf{d}(\\mathsf{b}\\mathsf{l} - \\mathsf{k}\\mathsf{c})}]/M',
        ),
        val('cramer.tPlane'),
      ),
      h('div', { class: 'row', 'data-step': 'alpha' }, tex('\\alpha = 1 - \\beta - \\gamma'), val('cramer.alpha')),
      methodBox,
    );
    this.steps = new StepRows(this.el, 'triangle');
  }

  /** Step mode: only the rows revealed by step n (0 shows all). */
  applyStep(n: number): void {
    this.steps.apply(n);
  }

  update(model: Model): void {
    const tm = model.triangle;
    const { trace: t, cramer, exact, checks } = tm;
    const dg = model.state.digits;
    const s = this.s;
    for (const k of ENTRIES) s[k].set(cramer[k], dg);
    s['cramer.beta'].set(cramer.beta, dg);
    s['cramer.gamma'].set(cramer.gamma, dg);
    s['cramer.alpha'].set(cramer.alpha, dg);
    s['cramer.tPlane'].set(cramer.tPlane, dg);
    s.beta.set(t.beta, dg);
    s.gamma.set(t.gamma, dg);
    s.alpha.set(t.alpha, dg);
    s.tPlane.set(t.tPlane, dg);
    s.t.set(t.t, dg);
    s.tErrorUlps.set(tm.errorUlps, 3);
    s.tBoundUlps.set(t.tBoundUlps, 2);
    toggleClass(this.bound, 'hidden', !Number.isFinite(t.tBoundUlps));
    setText(this.errNote, verdictNote(t.hit, exact.hit));
    setText(this.methodName, triangleMethodName(t.method, t.precision));
    setText(this.methodNote, triangleMethodNote(t.method, t.decidedBy));
    setAttr(this.methodNote, 'data-decided-by', t.decidedBy ?? '');
    setText(this.precisionEl, tm.precisionFallback ? precisionNote(t.method, t.precision, model.state.precision) : '');
    toggleClass(this.precisionEl, 'hidden', !tm.precisionFallback);
    setText(this.planeNote, tm.plane === 'crosses' ? '' : M_ZERO_NOTE[tm.plane]);
    setAttr(this.planeNote, 'data-plane', tm.plane);
    toggleClass(this.planeNote, 'hidden', tm.plane === 'crosses');
    const c = tm.case;
    setText(this.caseEl, c.text);
    setAttr(this.caseEl, 'data-case', c.id);
    for (const k of CHECKS) this.setCheck(k, checks[k]);
  }

  private setCheck(key: CheckKey, pass: Check): void {
    const c = this.checks[key];
    setText(c.mark, pass === null ? '·' : pass ? '✓' : '✗');
    toggleClass(c.el, 'pass', pass === true);
    toggleClass(c.el, 'fail', pass === false);
    setText(c.status, pass === null ? ' (not evaluated)' : pass ? ' (passed)' : ' (failed)');
  }
}

const METHOD_NAMES = new Map<string, Map<string, string>>();
/** "watertight, float64 — the method chosen in the settings" (made once per method and precision). */
function triangleMethodName(method: string, precision: string): string {
  let byPrecision = METHOD_NAMES.get(method);
  if (byPrecision === undefined) METHOD_NAMES.set(method, (byPrecision = new Map()));
  let name = byPrecision.get(precision);
  if (name === undefined) {
    name = `${method}, ${precision} — the method chosen in the settings`;
    byPrecision.set(precision, name);
  }
  return name;
}
