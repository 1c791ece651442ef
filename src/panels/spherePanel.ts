// The ray–sphere derivation: each step typeset once, with its live numbers.
// The case (miss / tangent / two hits / origin inside / sphere behind, named
// by the model) is shown in words and the active step highlighted. Shows what
// the model holds; computes no geometry.
//
// Every formula's terms are TeX groups ({…}), so a narrow column breaks a
// formula only between terms, never inside one ("(e −" / "c)").

import type { Model } from '../state/model';
import { h, setAttr, setText, toggleClass } from './dom';
import { precisionNote, ROOTS_SAY, SPHERE_TIER_NOTE, STABLE_ROOTS, verdictNote, ZERO_NORMAL } from './format';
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
  private readonly precisionEl: HTMLElement;
  private readonly s: Record<string, NumberSlot> = {};
  private readonly v: Record<string, VectorSlot> = {};
  private readonly rows: Record<string, HTMLElement> = {};
  private readonly stableRow: HTMLElement;
  private readonly stableRoots: HTMLElement;
  private readonly rootsSay: HTMLElement;
  private readonly errNote: HTMLElement;
  private readonly tierNote: HTMLElement;
  private readonly bound: HTMLElement;
  private readonly zeroNote: HTMLElement;
  private readonly plot: QuadraticPlot;

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    // A number in running text: no fixed-width slot.
    const free = (q: string) => (this.s[q] = new NumberSlot(q, 'free')).el;
    const vec = (q: string) => (this.v[q] = new VectorSlot(q)).el;
    const eq = () => h('span', { class: 'eq' }, '=');
    // "= number" as one unit: a narrow column wraps before the "=", never between it and its number.
    const val = (q: string) => h('span', { class: 'val' }, eq(), n(q));
    const vval = (q: string) => h('span', { class: 'val' }, eq(), vec(q));
    // The case names the roots: it appears with them (step 6), not before.
    this.caseEl = h('p', { class: 'case', 'data-case': '', 'data-step': 'roots' });
    this.precisionEl = h('p', { class: 'precision-note hidden', role: 'note' });
    this.errNote = h('span', { class: 'err-note' });
    this.tierNote = h('span', { class: 'tier-note', 'data-decided-by': '' });
    this.bound = h('span', { class: 'bound hidden' }, ' ± ', free('tBoundUlps'), ' ulps, certified');
    this.rootsSay = h('span', { class: 'roots-say' });
    this.stableRoots = h('p', { class: 'method-line hidden', 'data-step': 'roots' }, STABLE_ROOTS);
    this.zeroNote = h('p', { class: 'zero-note hidden', 'data-step': 'normal', role: 'note' }, ZERO_NORMAL);
    this.plot = new QuadraticPlot();
    const rows: [string, HTMLElement][] = [
      ['ray', row('ray', tex('p(t) = e + t\\,d'), h('span', { class: 'vals' }, 'e = ', vec('e'), ', d = ', vec('d')))],
      [
        'implicit',
        row(
          'implicit',
          tex('{(p - c)\\cdot(p - c)} - R^2 = 0'),
          h('span', { class: 'vals' }, 'centre c = ', vec('center'), ', R = ', n('R')),
        ),
      ],
      ['subst', row('subst', tex('{(d\\cdot d)\\,t^2} + {2\\,d\\cdot(e - c)\\,t} + {(e - c)\\cdot(e - c)} - R^2 = 0'))],
      // f = e − c is named where it first appears (the stable form and the slips use it).
      ['f', row('subst', tex('\\text{write } f = e - c'), vval('f'))],
      ['A', row('A', tex('A = d\\cdot d'), val('A'))],
      ['B', row('B', tex('B = {2\\,d\\cdot(e - c)} = 2\\,d\\cdot f'), val('B'))],
      ['C', row('C', tex('C = {(e - c)\\cdot(e - c)} - R^2'), val('C'))],
      ['disc', row('disc', tex('\\Delta = B^2 - 4AC'), val('discriminant'), this.rootsSay)],
    ];
    this.stableRow = row(
      'stable',
      tex('\\Delta = {4A\\,(R - |l|)(R + |l|)}'),
      h(
        'span',
        { class: 'vals' },
        tex('l = f - \\tfrac{d\\cdot f}{A}\\,d'),
        ', ',
        tex('|l|'),
        ' = ',
        n('perpDistance'),
      ),
    );
    rows.push(
      ['stable', this.stableRow],
      [
        'roots',
        row(
          'roots',
          tex('t = \\dfrac{-B \\pm \\sqrt{\\Delta}}{2A}'),
          // t₀ takes the minus (A > 0, so t₀ ≤ t₁).
          h('span', { class: 'vals' }, tex('t_0'), ' (−) = ', n('t0'), ', ', tex('t_1'), ' (+) = ', n('t1')),
        ),
      ],
      [
        't',
        row(
          't',
          tex('t = \\min\\{t_i \\ge t_{\\min}\\}'),
          val('t'),
          this.bound,
          h('span', { class: 'err' }, ' error vs exact: ', free('tErrorUlps'), ' ulp', this.errNote),
          this.tierNote,
        ),
      ],
      ['point', row('point', tex('p = e + t\\,d'), vval('point'))],
      ['normal', row('normal', tex('n = \\dfrac{p - c}{R}'), vval('normal'))],
    );
    for (const [k, el] of rows) this.rows[k] = el;
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'sphere', 'aria-labelledby': 'sphere-title' },
      h('h2', { id: 'sphere-title' }, 'Ray meets sphere'),
      this.caseEl,
      this.precisionEl,
      ...rows.map(([, el]) => el),
      this.stableRoots,
      this.zeroNote,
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
    const sm = model.sphere;
    const { trace: t, exact } = sm;
    const dg = state.digits;
    const s = this.s;
    this.v.e.set(state.e, dg);
    this.v.d.set(state.d, dg);
    this.v.center.set(state.center, dg);
    this.v.f.set(sm.f, dg);
    s.R.set(state.radius, dg);
    s.A.set(t.A, dg);
    s.B.set(t.B, dg);
    s.C.set(t.C, dg);
    s.discriminant.set(t.discriminant, dg);
    s.perpDistance.set(t.perpDistance, dg);
    s.t0.set(t.t0, dg);
    s.t1.set(t.t1, dg);
    s.t.set(t.t, dg);
    s.tErrorUlps.set(sm.errorUlps, 3);
    // robust certifies its t: |t − exact t| ≤ tBound, here in ulps of t.
    s.tBoundUlps.set(t.tBoundUlps, 2);
    toggleClass(this.bound, 'hidden', !Number.isFinite(t.tBoundUlps));
    setText(this.errNote, verdictNote(t.hit, exact.hit));
    setText(this.tierNote, t.decidedBy ? SPHERE_TIER_NOTE[t.decidedBy] : '');
    setAttr(this.tierNote, 'data-decided-by', t.decidedBy ?? '');
    setText(this.rootsSay, t.invalid === undefined ? ROOTS_SAY[sm.roots] : '');
    setText(this.precisionEl, sm.precisionFallback ? precisionNote(t.method, t.precision, state.precision) : '');
    toggleClass(this.precisionEl, 'hidden', !sm.precisionFallback);
    toggleClass(this.zeroNote, 'hidden', !sm.zeroNormal);
    this.v.point.set(t.point, dg);
    this.v.normal.set(t.normal, dg);
    toggleClass(this.stableRow, 'hidden', t.method === 'textbook');
    toggleClass(this.stableRoots, 'hidden', t.method === 'textbook');

    const c = sm.case;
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
