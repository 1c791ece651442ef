// The ray–triangle derivation: the barycentric form, the 3×3 system with
// Shirley's entries a..l as a live matrix, Cramer's rule, and the inside test
// with each condition marked passed or failed. The matrix shows the cramer
// trace (Shirley's entries); β, γ, α, t come from the chosen method.

import type { TriangleTrace } from '../math';
import { ulpDistance, ulpDistance32 } from '../math';
import type { AppState } from '../state/state';
import { visibleRows } from '../state/steps';
import { h, setAttr, setText, toggleClass } from './dom';
import { triangleMethodNote, verdictNote } from './format';
import { NumberSlot } from './number';
import { tex } from './tex';

export type TriangleCase = 'invalid' | 'parallel' | 'inside' | 'outside' | 'culled' | 'behind';

/** The case in words, from the trace. */
// The case texts, made once (triangleCase runs several times a frame).
const TRIANGLE_CASES = {
  parallel: {
    id: 'parallel',
    text: 'Parallel: the determinant is 0 — the ray never crosses the plane (a miss, not a division by zero).',
  },
  front: { id: 'inside', text: 'Inside: β ≥ 0, γ ≥ 0, β + γ ≤ 1 — a hit on the front face.' },
  back: { id: 'inside', text: 'Inside: β ≥ 0, γ ≥ 0, β + γ ≤ 1 — a hit on the back face.' },
  culled: { id: 'culled', text: 'Back face culled: d·n > 0 and back faces are rejected.' },
  behind: { id: 'behind', text: 'The line crosses the triangle, but outside [tMin, tMax] (behind the origin).' },
  outside: { id: 'outside', text: 'Outside: the plane is hit, but a barycentric condition fails.' },
} as const satisfies Record<string, { id: TriangleCase; text: string }>;

export function triangleCase(t: TriangleTrace): { id: TriangleCase; text: string } {
  if (t.invalid !== undefined) return { id: 'invalid', text: `Invalid input: ${t.invalid}.` };
  if (!Number.isFinite(t.tPlane)) return TRIANGLE_CASES.parallel;
  if (t.hit) return t.frontFace ? TRIANGLE_CASES.front : TRIANGLE_CASES.back;
  if (t.culled) return TRIANGLE_CASES.culled;
  const inside = t.beta >= 0 && t.gamma >= 0 && t.beta + t.gamma <= 1;
  return inside ? TRIANGLE_CASES.behind : TRIANGLE_CASES.outside;
}

const ENTRIES = ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h', 'i', 'j', 'k', 'l', 'M'] as const;

interface Check {
  el: HTMLElement;
  mark: HTMLElement;
  status: HTMLElement;
}

export class TrianglePanel {
  readonly el: HTMLElement;
  private readonly caseEl: HTMLElement;
  private readonly s: Record<string, NumberSlot> = {};
  private readonly checks: Record<string, Check> = {};
  private readonly errNote: HTMLElement;
  private readonly methodNote: HTMLElement;

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    const eq = () => h('span', { class: 'eq' }, '=');
    const cell = (letter: string) => h('span', { class: 'cell' }, h('span', { class: 'letter' }, letter), n(letter));
    const check = (key: string, formula: HTMLElement) => {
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
  }

  /** Step mode: only the rows revealed by step n (0 shows all). */
  applyStep(n: number): void {
    const rows = visibleRows('triangle', n);
    for (const el of this.el.querySelectorAll('[data-step]'))
      toggleClass(el, 'step-hidden', rows !== null && !rows.has(el.getAttribute('data-step')!));
  }

  update(state: AppState, t: TriangleTrace, cramer: TriangleTrace, exact: TriangleTrace): void {
    const dg = state.digits;
    const s = this.s;
    for (const k of ENTRIES) s[k].set(cramer[k], dg);
    s.beta.set(t.beta, dg);
    s.gamma.set(t.gamma, dg);
    s.alpha.set(t.alpha, dg);
    s.tPlane.set(t.tPlane, dg);
    s.t.set(t.t, dg);
    s.tErrorUlps.set(
      t.hit && exact.hit ? (t.precision === 'float32' ? ulpDistance32 : ulpDistance)(t.t, exact.t) : NaN,
      3,
    );
    setText(this.errNote, verdictNote(t.hit, exact.hit));
    setText(this.methodNote, triangleMethodNote(t.method, t.decidedBy));
    setAttr(this.methodNote, 'data-decided-by', t.decidedBy ?? '');
    const c = triangleCase(t);
    setText(this.caseEl, c.text);
    this.caseEl.setAttribute('data-case', c.id);
    const planeOk = Number.isFinite(t.tPlane) && t.invalid === undefined;
    this.setCheck('beta', planeOk ? t.beta >= 0 : null);
    this.setCheck('gamma', planeOk ? t.gamma >= 0 : null);
    this.setCheck('sum', planeOk ? t.beta + t.gamma <= 1 : null);
    this.setCheck('range', planeOk ? t.tPlane >= 0 && t.tPlane <= Number.MAX_VALUE : null);
    this.setCheck('face', planeOk ? !t.culled : null);
  }

  private setCheck(key: string, pass: boolean | null): void {
    const c = this.checks[key];
    setText(c.mark, pass === null ? '·' : pass ? '✓' : '✗');
    toggleClass(c.el, 'pass', pass === true);
    toggleClass(c.el, 'fail', pass === false);
    setText(c.status, pass === null ? ' (not evaluated)' : pass ? ' (passed)' : ' (failed)');
  }
}
