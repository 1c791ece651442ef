// Sharing and slides: the step bar (step mode), the compact strip of key
// numbers for embed mode, and the export buttons (copy link, copy the values
// as LaTeX, save the figure as PNG). The LaTeX is written from the traces the
// page already shows; nothing here computes geometry.

import type { SphereTrace, TriangleTrace } from '../math';
import type { AppState } from '../state/state';
import { STEPS } from '../state/steps';
import { h, setText, toggleClass } from './dom';
import { formatNumber } from './format';
import { NumberSlot } from './number';
import { sphereCase } from './spherePanel';
import { triangleCase } from './trianglePanel';

export class StepBar {
  readonly el: HTMLElement;
  private readonly label: HTMLElement;
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;

  constructor(
    private readonly state: AppState,
    onStep: () => void,
  ) {
    this.prev = h('button', { type: 'button', 'aria-label': 'Previous step' }, '◀');
    this.next = h('button', { type: 'button', 'aria-label': 'Next step' }, '▶');
    this.label = h('span', { class: 'step-label', 'aria-live': 'polite' });
    const exit = h('button', { type: 'button', class: 'step-exit' }, 'Show all');
    this.prev.addEventListener('click', () => {
      if (this.go(-1)) onStep();
    });
    this.next.addEventListener('click', () => {
      if (this.go(1)) onStep();
    });
    exit.addEventListener('click', () => {
      this.state.step = 0;
      onStep();
    });
    this.el = h('nav', { class: 'stepbar', 'aria-label': 'Derivation steps' }, this.prev, this.label, this.next, exit);
  }

  /** Moves by `delta` steps within 1..STEPS.length; returns whether it moved. */
  go(delta: number): boolean {
    const n = Math.min(STEPS.length, Math.max(1, (this.state.step || 0) + delta));
    if (n === this.state.step) return false;
    this.state.step = n;
    return true;
  }

  sync(): void {
    const n = this.state.step;
    toggleClass(this.el, 'hidden', n <= 0);
    if (n <= 0) return;
    setText(this.label, `Step ${n} of ${STEPS.length}: ${STEPS[n - 1].title}`);
    this.prev.disabled = n <= 1;
    this.next.disabled = n >= STEPS.length;
  }
}

const STRIP_SPHERE = ['A', 'B', 'C', 'discriminant', 't0', 't1', 't'] as const;

/** Embed mode's compact strip: the case and the key numbers of each primitive. */
export class KeyStrip {
  readonly el: HTMLElement;
  private readonly s: Record<string, NumberSlot> = {};
  private readonly sphereCaseEl = h('p', { class: 'strip-case' });
  private readonly triCaseEl = h('p', { class: 'strip-case' });

  constructor() {
    const n = (q: string) => (this.s[q] = new NumberSlot(q)).el;
    const item = (label: string, q: string) => h('span', { class: 'strip-item' }, `${label} = `, n(q));
    this.el = h(
      'div',
      { class: 'strip', 'data-panel': 'strip' },
      h(
        'div',
        { class: 'strip-sphere' },
        this.sphereCaseEl,
        item('A', 'A'),
        item('B', 'B'),
        item('C', 'C'),
        item('Δ', 'discriminant'),
        item('t₀', 't0'),
        item('t₁', 't1'),
        item('t', 't'),
      ),
      h(
        'div',
        { class: 'strip-triangle' },
        this.triCaseEl,
        item('β', 'beta'),
        item('γ', 'gamma'),
        item('α', 'alpha'),
        item('t', 'triT'),
      ),
    );
  }

  update(state: AppState, st: SphereTrace, tt: TriangleTrace): void {
    const dg = Math.min(state.digits, 6);
    for (const k of STRIP_SPHERE) this.s[k].set(st[k], dg);
    this.s.beta.set(tt.beta, dg);
    this.s.gamma.set(tt.gamma, dg);
    this.s.alpha.set(tt.alpha, dg);
    this.s.triT.set(tt.t, dg);
    setText(this.sphereCaseEl, sphereCase(st).text);
    setText(this.triCaseEl, triangleCase(tt).text);
  }
}

const tx = (x: number, digits: number) =>
  formatNumber(x, digits)
    .replace('−', '-')
    .replace(/×10\^(-?\d+)/, '\\times 10^{$1}')
    .replace('—', '\\text{---}');

/** The current values as a LaTeX aligned block, ready to paste into a slide. */
export function valuesAsLatex(state: AppState, st: SphereTrace, tt: TriangleTrace): string {
  const d = state.digits;
  const v = (p: { x: number; y: number; z: number }) => `(${tx(p.x, d)},\\ ${tx(p.y, d)},\\ ${tx(p.z, d)})`;
  return [
    '\\begin{aligned}',
    `e &= ${v(state.e)}, & d &= ${v(state.d)}\\\\`,
    `c &= ${v(state.center)}, & R &= ${tx(state.radius, d)}\\\\`,
    `A &= ${tx(st.A, d)}, & B &= ${tx(st.B, d)}\\\\`,
    `C &= ${tx(st.C, d)}, & B^2 - 4AC &= ${tx(st.discriminant, d)}\\\\`,
    `t_0 &= ${tx(st.t0, d)}, & t_1 &= ${tx(st.t1, d)}\\\\`,
    `\\beta &= ${tx(tt.beta, d)}, & \\gamma &= ${tx(tt.gamma, d)}\\\\`,
    `\\alpha &= ${tx(tt.alpha, d)}, & t_{\\triangle} &= ${tx(tt.t, d)}`,
    '\\end{aligned}',
  ].join('\n');
}

/** Copies text to the clipboard, with a fallback for pages without the async API. */
export async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    const area = h('textarea', { class: 'sr-only', 'aria-hidden': 'true' });
    area.value = text;
    document.body.append(area);
    area.select();
    const ok = document.execCommand?.('copy') ?? false;
    area.remove();
    return ok;
  }
}
