// The ray–triangle derivation: the barycentric form, the 3×3 system with
// Shirley's entries a..l as a live matrix, Cramer's rule, and the inside test
// with each condition marked passed or failed (the model evaluates them). The
// matrix shows the cramer trace (Shirley's entries); β, γ, α, t come from the
// chosen method.

import type { Check, Model } from '../state/model';
import { h, setAttr, setText, toggleClass } from './dom';
import { triangleMethodNote, verdictNote } from './format';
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
  private readonly s: Record<string, NumberSlot> = {};
  private readonly checks: Record<CheckKey, CheckRow> = {} as Record<CheckKey, CheckRow>;
  private readonly errNote: HTMLElement;
  private readonly methodNote: HTMLElement;

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    const eq = () => h('span', { class: 'eq' }, '=');
    const cell = (letter: string) => h('span', { class: 'cell' }, h('span', { class: 'letter' }, letter), n(letter));
    const check = (key: CheckKey, formula: HTMLElement) => {
      const mark = h('span', { class: 'mark', 'aria-hidden': 'true' }, '');
      const status = h('span', { class: 'sr-only' });
      const el = h('li', { class: 'check', 'data-check': key }, mark, formula, status);
      this.checks[key] = { el, mark, status };
      return el;
    };
    this.caseEl = h('p', { class: 'case', 'data-case': '', 'data-step': 'checks' });
    this.errNote = h('span', { class: 'err-note' });
    this.methodNote = h('span', { class: 'method-note' });
    const matrix = h(
      'div',
      {
        class: 'matrix',
        'data-step': 'matrix',
        role: 'group',
        'aria-label': "The linear system with Shirley's entries",
      },
      h(
        'div',
        { class: 'm3' },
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
      h('div', { class: 'mvec' }, tex('\\beta'), tex('\\gamma'), tex('t')),
      h('span', { class: 'eq big' }, '='),
      h('div', { class: 'mvec' }, cell('j'), cell('k'), cell('l')),
    );
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'triangle', 'aria-labelledby': 'triangle-title' },
      h('h2', { id: 'triangle-title' }, 'Ray meets triangle'),
      this.caseEl,
      h('div', { class: 'row', 'data-step': 'bary' }, tex('e + t\\,d = a + \\beta\\,(b - a) + \\gamma\\,(c - a)')),
      h(
        'div',
        { class: 'row', 'data-step': 'system' },
        tex('a = x_a - x_b,\\ \\dots,\\ g, h, i = d,\\ j, k, l = a - e'),
      ),
      matrix,
      h('div', { class: 'row', 'data-step': 'M' }, tex('M = a(ei - hf) + b(gf - di) + c(dh - eg)'), eq(), n('M')),
      h(
        'div',
        { class: 'row', 'data-step': 'beta' },
        tex('\\beta = \\tfrac{j(ei - hf) + k(gf - di) + l(dh - eg)}{M}'),
        eq(),
        n('beta'),
      ),
      h(
        'div',
        { class: 'row', 'data-step': 'gamma' },
        tex('\\gamma = \\tfrac{i(ak - jb) + h(jc - al) + g(bl - kc)}{M}'),
        eq(),
        n('gamma'),
      ),
      h(
        'div',
        { class: 'row', 'data-step': 'tplane' },
        tex('t = -\\tfrac{f(ak - jb) + e(jc - al) + d(bl - kc)}{M}'),
        eq(),
        n('tPlane'),
      ),
      h('div', { class: 'row', 'data-step': 'alpha' }, tex('\\alpha = 1 - \\beta - \\gamma'), eq(), n('alpha')),
      h('p', { class: 'method-line', 'data-step': 'alpha' }, this.methodNote),
      h(
        'ul',
        { class: 'checks', 'data-step': 'checks', 'aria-label': 'Inside test' },
        check('beta', tex('\\beta \\ge 0')),
        check('gamma', tex('\\gamma \\ge 0')),
        check('sum', tex('\\beta + \\gamma \\le 1')),
        check('range', tex('t \\in [t_{\\min}, t_{\\max}]')),
        check('face', tex('\\text{face kept (culling)}')),
      ),
      h(
        'div',
        { class: 'row', 'data-step': 't' },
        tex('t_{\\text{hit}}'),
        eq(),
        n('t'),
        h('span', { class: 'err' }, ' error vs exact: ', n('tErrorUlps'), ' ulp', this.errNote),
      ),
    );
    this.steps = new StepRows(this.el, 'triangle');
  }

  /** Step mode: only the rows revealed by step n (0 shows all). */
  applyStep(n: number): void {
    this.steps.apply(n);
  }

  update(model: Model): void {
    const { trace: t, cramer, exact, checks } = model.triangle;
    const dg = model.state.digits;
    const s = this.s;
    for (const k of ENTRIES) s[k].set(cramer[k], dg);
    s.beta.set(t.beta, dg);
    s.gamma.set(t.gamma, dg);
    s.alpha.set(t.alpha, dg);
    s.tPlane.set(t.tPlane, dg);
    s.t.set(t.t, dg);
    s.tErrorUlps.set(model.triangle.errorUlps, 3);
    setText(this.errNote, verdictNote(t.hit, exact.hit));
    setText(this.methodNote, triangleMethodNote(t.method, t.decidedBy));
    setAttr(this.methodNote, 'data-decided-by', t.decidedBy ?? '');
    const c = model.triangle.case;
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
