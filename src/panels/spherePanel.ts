// The ray–sphere derivation: each step typeset once, with its live numbers.
// The case (miss / tangent / two hits / origin inside / sphere behind, named
// by the model) is shown in words and the active step highlighted. Shows what
// the model holds; computes no geometry.

import type { Model } from '../state/model';
import { h, setAttr, setText, toggleClass } from './dom';
import { SPHERE_TIER_NOTE, verdictNote } from './format';
import { NumberSlot, VectorSlot } from './number';
import { StepRows, type Panel } from './panel';
import { QuadraticPlot } from './plot';
import { tex } from './tex';

function row(step: string, ...children: (Node | string)[]): HTMLElement {
  return h('div', { class: 'row', 'data-step': step }, ...children);
}

export class SpherePanel implements Panel {
  readonly el: HTMLElement;
  private readonly steps: StepRows;
  private readonly caseEl: HTMLElement;
  private readonly s: Record<string, NumberSlot> = {};
  private readonly v: Record<string, VectorSlot> = {};
  private readonly rows: Record<string, HTMLElement> = {};
  private readonly stableRow: HTMLElement;
  private readonly errNote: HTMLElement;
  private readonly tierNote: HTMLElement;
  private readonly plot: QuadraticPlot;

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    const vec = (q: string) => (this.v[q] = new VectorSlot(q)).el;
    const eq = () => h('span', { class: 'eq' }, '=');
    this.caseEl = h('p', { class: 'case', 'data-case': '', 'data-step': 'disc' });
    this.errNote = h('span', { class: 'err-note' });
    this.tierNote = h('span', { class: 'tier-note', 'data-decided-by': '' });
    this.plot = new QuadraticPlot();
    const rows: [string, HTMLElement][] = [
      ['ray', row('ray', tex('p(t) = e + t\\,d'), h('span', { class: 'vals' }, 'e = ', vec('e'), ', d = ', vec('d')))],
      [
        'implicit',
        row(
          'implicit',
          tex('(p - c)\\cdot(p - c) - R^2 = 0'),
          h('span', { class: 'vals' }, 'c = ', vec('center'), ', R = ', n('R')),
        ),
      ],
      ['subst', row('subst', tex('(d\\cdot d)\\,t^2 + 2\\,d\\cdot(e - c)\\,t + (e - c)\\cdot(e - c) - R^2 = 0'))],
      ['A', row('A', tex('A = d\\cdot d'), eq(), n('A'))],
      ['B', row('B', tex('B = 2\\,d\\cdot(e - c)'), eq(), n('B'))],
      ['C', row('C', tex('C = (e - c)\\cdot(e - c) - R^2'), eq(), n('C'))],
      ['disc', row('disc', tex('\\Delta = B^2 - 4AC'), eq(), n('discriminant'))],
    ];
    this.stableRow = row(
      'stable',
      tex('\\Delta = 4A\\,(R - |l|)(R + |l|),\\ l = f - \\tfrac{d\\cdot f}{A}\\,d'),
      h('span', { class: 'vals' }, tex('|l|'), ' = ', n('perpDistance')),
    );
    rows.push(
      ['stable', this.stableRow],
      [
        'roots',
        row(
          'roots',
          tex('t_{0,1} = \\dfrac{-B \\mp \\sqrt{\\Delta}}{2A}'),
          h('span', { class: 'vals' }, 't₀ = ', n('t0'), ', t₁ = ', n('t1')),
        ),
      ],
      [
        't',
        row(
          't',
          tex('t = \\min\\{t_i \\ge t_{\\min}\\}'),
          eq(),
          n('t'),
          h('span', { class: 'err' }, ' error vs exact: ', n('tErrorUlps'), ' ulp', this.errNote),
          this.tierNote,
        ),
      ],
      ['point', row('point', tex('p = e + t\\,d'), eq(), vec('point'))],
      ['normal', row('normal', tex('n = \\dfrac{p - c}{R}'), eq(), vec('normal'))],
    );
    for (const [k, el] of rows) this.rows[k] = el;
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'sphere', 'aria-labelledby': 'sphere-title' },
      h('h2', { id: 'sphere-title' }, 'Ray meets sphere'),
      this.caseEl,
      ...rows.map(([, el]) => el),
      h(
        'figure',
        { class: 'plot', 'data-step': 'plot' },
        this.plot.canvas,
        h('figcaption', {}, 'f(t) = At² + Bt + C; the roots are where it crosses 0; t ≥ 0 shaded.'),
      ),
    );
    this.steps = new StepRows(this.el, 'sphere');
  }

  /** Step mode: only the rows revealed by step n (0 shows all). */
  applyStep(n: number): void {
    this.steps.apply(n);
  }

  update(model: Model): void {
    const state = model.state;
    const { trace: t, exact } = model.sphere;
    const dg = state.digits;
    const s = this.s;
    this.v.e.set(state.e, dg);
    this.v.d.set(state.d, dg);
    this.v.center.set(state.center, dg);
    s.R.set(state.radius, dg);
    s.A.set(t.A, dg);
    s.B.set(t.B, dg);
    s.C.set(t.C, dg);
    s.discriminant.set(t.discriminant, dg);
    s.perpDistance.set(t.perpDistance, dg);
    s.t0.set(t.t0, dg);
    s.t1.set(t.t1, dg);
    s.t.set(t.t, dg);
    s.tErrorUlps.set(model.sphere.errorUlps, 3);
    setText(this.errNote, verdictNote(t.hit, exact.hit));
    setText(this.tierNote, t.decidedBy ? SPHERE_TIER_NOTE[t.decidedBy] : '');
    setAttr(this.tierNote, 'data-decided-by', t.decidedBy ?? '');
    this.v.point.set(t.point, dg);
    this.v.normal.set(t.normal, dg);
    toggleClass(this.stableRow, 'hidden', t.method === 'textbook');

    const c = model.sphere.case;
    setText(this.caseEl, c.text);
    setAttr(this.caseEl, 'data-case', c.id);
    const r = this.rows;
    const miss = c.id === 'miss' || c.id === 'invalid';
    toggleClass(r.disc, 'active', true);
    toggleClass(r.disc, 'fail', miss);
    toggleClass(r.roots, 'dim', miss);
    toggleClass(r.t, 'active', t.hit);
    toggleClass(r.t, 'dim', !t.hit);
    toggleClass(r.point, 'dim', !t.hit);
    toggleClass(r.normal, 'dim', !t.hit);
    toggleClass(r.C, 'active', t.originInside);
    this.plot.draw(t.A, t.B, t.C, t.t0, t.t1);
  }
}
