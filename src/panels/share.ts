// Sharing and slides: the step bar (step mode, with its keys), the compact
// strip of key numbers for embed mode, and the header with the share bar (step
// mode, lecture type, copy link, copy the values as LaTeX, save as PNG). The
// LaTeX is written from the model the page already shows; nothing here
// computes geometry.

import type { Model } from '../state/model';
import { STEPS } from '../state/steps';
import { h, setAttr, setText, toggleClass } from './dom';
import { formatTex } from './format';
import { NumberSlot } from './number';
import type { PageContext, Panel } from './panel';

/** Step mode's bar: ◀ step n of N ▶, and → / PageDown / Space forward, ← / PageUp back (clickers send these). */
export class StepBar implements Panel {
  readonly el: HTMLElement;
  private readonly label: HTMLElement;
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;

  constructor(private readonly page: PageContext) {
    this.prev = h('button', { type: 'button', 'aria-label': 'Previous step' }, '◀');
    this.next = h('button', { type: 'button', 'aria-label': 'Next step' }, '▶');
    this.label = h('span', { class: 'step-label', 'aria-live': 'polite' });
    const exit = h('button', { type: 'button', class: 'step-exit' }, 'Show all');
    this.prev.addEventListener('click', () => this.go(-1));
    this.next.addEventListener('click', () => this.go(1));
    exit.addEventListener('click', () => {
      this.page.state.step = 0;
      this.page.changed(true);
    });
    this.el = h('nav', { class: 'stepbar', 'aria-label': 'Derivation steps' }, this.prev, this.label, this.next, exit);
    window.addEventListener('keydown', (ev) => {
      if (this.page.state.step <= 0 || ev.defaultPrevented || ev.altKey || ev.ctrlKey || ev.metaKey) return;
      const t = ev.target as HTMLElement | null;
      if (t && (t.closest('input, select, textarea, [data-handle]') || t.isContentEditable)) return;
      const forward = ev.key === 'ArrowRight' || ev.key === 'PageDown' || ev.key === ' ';
      const back = ev.key === 'ArrowLeft' || ev.key === 'PageUp';
      if (!forward && !back) return;
      ev.preventDefault();
      this.go(forward ? 1 : -1);
    });
  }

  /** Moves by `delta` steps within 1..STEPS.length (a change when it moved). */
  private go(delta: number): void {
    const s = this.page.state;
    const n = Math.min(STEPS.length, Math.max(1, (s.step || 0) + delta));
    if (n === s.step) return;
    s.step = n;
    this.page.changed(true);
  }

  update(model: Model): void {
    const n = model.state.step;
    toggleClass(this.el, 'hidden', n <= 0);
    if (n <= 0) return;
    setText(this.label, `Step ${n} of ${STEPS.length}: ${STEPS[n - 1].title}`);
    this.prev.disabled = n <= 1;
    this.next.disabled = n >= STEPS.length;
  }
}

const STRIP_SPHERE = ['A', 'B', 'C', 'discriminant', 't0', 't1', 't'] as const;

/** Embed mode's compact strip: the case and the key numbers of each primitive. */
export class KeyStrip implements Panel {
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

  update(model: Model): void {
    const st = model.sphere.trace,
      tt = model.triangle.trace;
    const dg = Math.min(model.state.digits, 6);
    for (const k of STRIP_SPHERE) this.s[k].set(st[k], dg);
    this.s.beta.set(tt.beta, dg);
    this.s.gamma.set(tt.gamma, dg);
    this.s.alpha.set(tt.alpha, dg);
    this.s.triT.set(tt.t, dg);
    setText(this.sphereCaseEl, model.sphere.case.text);
    setText(this.triCaseEl, model.triangle.case.text);
  }
}

const tx = formatTex;

/** The current values as a LaTeX aligned block, ready to paste into a slide. */
export function valuesAsLatex(model: Model): string {
  const state = model.state;
  const st = model.sphere.trace,
    tt = model.triangle.trace;
  const d = state.digits;
  const v = (p: { x: number; y: number; z: number }) => `(${tx(p.x, d)},\\ ${tx(p.y, d)},\\ ${tx(p.z, d)})`;
  // The sphere's centre and the triangle's third vertex are both c in the
  // textbook: the block names them apart.
  return [
    '\\begin{aligned}',
    `e &= ${v(state.e)}, & d &= ${v(state.d)}\\\\`,
    `c_{\\text{centre}} &= ${v(state.center)}, & R &= ${tx(state.radius, d)}\\\\`,
    `A &= ${tx(st.A, d)}, & B &= ${tx(st.B, d)}\\\\`,
    `C &= ${tx(st.C, d)}, & B^2 - 4AC &= ${tx(st.discriminant, d)}\\\\`,
    `t_0 &= ${tx(st.t0, d)}, & t_1 &= ${tx(st.t1, d)}\\\\`,
    `a &= ${v(state.a)}, & b &= ${v(state.b)}\\\\`,
    `c_{\\text{vertex}} &= ${v(state.c)}\\\\`,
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

export interface ShareHooks {
  /** Writes the URL and returns the link to exactly this scene. */
  link(): string;
  /** The figure as a PNG at twice its size, or null when there is no 3D view. */
  snapshot(): Promise<Blob | null> | null;
}

/** The page's header: its title, the share bar (step mode, lecture type, the exports) and `extra` (the theme button). */
export class Header implements Panel {
  readonly el: HTMLElement;
  private readonly lectureBtn: HTMLButtonElement;
  private model: Model | null = null;

  constructor(page: PageContext, hooks: ShareHooks, extra: HTMLElement) {
    const status = h('span', { class: 'share-status', role: 'status' });
    const flash = (text: string) => {
      setText(status, text);
      setTimeout(() => setText(status, ''), 2500);
    };
    const button = (label: string, title: string, onClick: () => void) => {
      const b = h('button', { type: 'button', title }, label);
      b.addEventListener('click', onClick);
      return b;
    };
    this.lectureBtn = button(
      'Projector mode',
      'Large type and high contrast, for a projector in a lecture hall',
      () => {
        page.state.lecture = !page.state.lecture;
        page.changed(true);
      },
    );
    const bar = h(
      'div',
      { class: 'share', role: 'group', 'aria-label': 'Share and export' },
      button('Step mode', 'Reveal the derivation one step at a time (→ and ←)', () => {
        page.state.step = page.state.step > 0 ? 0 : 1;
        page.changed(true);
      }),
      this.lectureBtn,
      button('Copy link', 'Copy a link to exactly this scene', async () => {
        const link = hooks.link();
        flash((await copyText(link)) ? 'Link copied.' : 'Copy failed: the link is in the address bar.');
      }),
      button('Copy LaTeX', 'Copy the current values as a LaTeX aligned block', async () => {
        if (!this.model) return;
        flash((await copyText(valuesAsLatex(this.model))) ? 'LaTeX copied.' : 'Copy failed.');
      }),
      button('Save PNG', 'The figure at twice its size, for slides', async () => {
        const shot = hooks.snapshot();
        if (!shot) return flash('No 3D view to save.');
        const blob = await shot;
        if (!blob) return flash('Saving the PNG failed.');
        const a = h('a', { href: URL.createObjectURL(blob), download: 'raylab.png' });
        a.click();
        setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
        flash('PNG saved.');
      }),
      status,
    );
    this.el = h(
      'header',
      { class: 'top' },
      h('h1', {}, 'raylab'),
      h(
        'p',
        { class: 'tagline' },
        'A ray p(t) = e + t d meets a sphere and a triangle — drag e, d and the shapes; every number is live.',
      ),
      bar,
      extra,
    );
  }

  update(model: Model): void {
    this.model = model;
    setAttr(this.lectureBtn, 'aria-pressed', String(model.state.lecture));
  }
}
