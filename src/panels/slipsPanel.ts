// "Common slips": each classic mistake, what it computes for the current ray,
// and the right value beside it. The numbers come from math/slips.ts.

import type { Model } from '../state/model';
import { h, setAttr, setText } from './dom';
import { NumberSlot, VectorSlot } from './number';
import type { Panel } from './panel';
import { tex } from './tex';

export class SlipsPanel implements Panel {
  readonly el: HTMLElement;
  private readonly n: Record<string, NumberSlot> = {};
  private readonly v: Record<string, VectorSlot> = {};
  private readonly text: Record<string, HTMLElement> = {};
  private mzero: HTMLElement | null = null;

  constructor() {
    const n = (q: string) => (this.n[q] = new NumberSlot(q)).el;
    const v = (q: string) => (this.v[q] = new VectorSlot(q)).el;
    const t = (q: string) => (this.text[q] = h('span', { class: 'verdict', 'data-quantity': q }));
    const item = (title: string, wrong: Node, right: (Node | string)[], why: string, here?: HTMLElement) =>
      h(
        'li',
        { class: 'slip' },
        h('p', { class: 'slip-title' }, title),
        h('p', { class: 'slip-wrong' }, h('span', { class: 'tag bad' }, 'slip'), wrong),
        h('p', { class: 'slip-right' }, h('span', { class: 'tag good' }, 'right'), ...right),
        h('p', { class: 'slip-why' }, why, here ? ' ' : '', here),
      );
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'slips', 'aria-labelledby': 'slips-title' },
      h('h2', { id: 'slips-title' }, 'Common slips'),
      h(
        'ul',
        { class: 'slips' },
        item(
          'The normal’s sign',
          h('span', {}, tex('n = {(c - p)/R}'), ' = ', v('slipNormal')),
          [tex('n = {(p - c)/R}'), ' = ', v('rightNormal')],
          'The unit normal points outward, from the centre to the hit point.',
        ),
        item(
          '−R² outside the root',
          h(
            'span',
            {},
            tex(
              't = \\big(-d\\cdot f - (\\sqrt{(d\\cdot f)^2 - (d\\cdot d)(f\\cdot f)} - R^2)\\big)/(d\\cdot d)',
              true,
            ),
            'root’s argument = ',
            n('slipRootArg'),
            ', t = ',
            n('slipT'),
          ),
          [
            tex('t = \\big(-d\\cdot f - \\sqrt{(d\\cdot f)^2 - (d\\cdot d)(f\\cdot f - R^2)}\\big)/(d\\cdot d)', true),
            't = ',
            n('rightT'),
          ],
          'With f = e − c. By Cauchy–Schwarz the slipped root’s argument is never positive: the slip finds no hit.',
        ),
        item(
          'Cramer’s t without its minus sign',
          h(
            'span',
            {},
            tex('t = +[\\mathsf{f}(\\mathsf{a}\\mathsf{k} - \\mathsf{j}\\mathsf{b}) + \\dots]/M'),
            ' = ',
            n('slipTSign'),
          ),
          [tex('t = -[\\dots]/M'), ' = ', n('rightTSign')],
          'The slip puts a triangle that is in front of the ray behind it, and the other way round.',
        ),
        item(
          'The inside test with α for γ',
          h('span', {}, tex('\\beta \\ge 0,\\ \\alpha \\ge 0,\\ \\beta + \\alpha \\le 1'), ': ', t('slipInside')),
          [tex('\\beta \\ge 0,\\ \\gamma \\ge 0,\\ \\beta + \\gamma \\le 1'), ': ', t('rightInside')],
          'Harmless, as it happens: with α = 1 − β − γ, β + α ≤ 1 says γ ≥ 0, so the same three edges are tested (only the rounding at an edge differs). Swapping which vertex α belongs to is what breaks it.',
        ),
        item(
          'M = 0 without a guard',
          h('span', {}, 'unguarded transcription: ', t('slipUnguarded')),
          ['guarded: ', t('rightGuarded')],
          'Dividing by M = 0 gives ±∞ or NaN; every comparison with NaN is false, so a test written as “reject if β < 0 or …” lets it through as a hit.',
          (this.mzero = h('span', { class: 'slip-here', 'data-plane': '' })),
        ),
      ),
    );
  }

  update(model: Model): void {
    const { slips } = model;
    const sphere = model.sphere.trace,
      cramer = model.triangle.cramer;
    const dg = model.state.digits;
    this.v.slipNormal.set(slips.inwardNormal, dg);
    this.v.rightNormal.set(sphere.normal, dg);
    this.n.slipRootArg.set(slips.rootArgWithoutR2, dg);
    this.n.slipT.set(slips.tWithoutR2, dg);
    this.n.rightT.set(sphere.t, dg);
    this.n.slipTSign.set(slips.tWrongSign, dg);
    this.n.rightTSign.set(cramer.tPlane, dg);
    setText(this.text.slipInside, slips.insideWithAlpha ? 'inside' : 'outside');
    setText(this.text.rightInside, slips.insideRight ? 'inside' : 'outside');
    setText(this.text.slipUnguarded, slips.unguardedHit ? 'hit' : 'miss');
    setText(this.text.rightGuarded, cramer.hit ? 'hit' : 'miss');
    if (this.mzero) {
      setText(this.mzero, model.triangle.degenerate ? SLIP_DEGENERATE : SLIP_HERE[model.triangle.plane]);
      setAttr(this.mzero, 'data-plane', model.triangle.plane);
    }
  }
}

const SLIP_DEGENERATE = 'Here the triangle is degenerate: M = 0 for every ray, and every quotient is ±∞ or NaN.';

/** The M = 0 slip, for the ray on the page: which way M = 0 goes wrong here (src/state/model.ts, plane). */
const SLIP_HERE = {
  crosses: 'Here M ≠ 0: the guard changes nothing.',
  parallel: 'Here M = 0 with the ray beside the plane: t’s numerator is not 0, so t = ±∞ and β, γ are ±∞ or NaN.',
  'in-plane': 'Here M = 0 with the ray in the plane: every numerator is 0 too, and 0/0 = NaN for β, γ and t.',
} as const;
