// The one interface every piece of the page shares: an element, built once,
// and update(model), called on every frame in which the state changed. main.ts
// holds the panels in a list and calls each in turn; a panel never calls
// another. Panels show what the model holds and compute no geometry; those that
// edit the state are given a PageContext and write to the state only.

import type { Model } from '../state/model';
import type { AppState } from '../state/state';
import { STEPS, visibleRows, type Step } from '../state/steps';
import { toggleClass } from './dom';

export interface Panel {
  readonly el: HTMLElement;
  /** Shows the model (the state, its traces and derived values). Allocates nothing per call. */
  update(model: Model): void;
  /** Step mode: only what steps 1..n have introduced is shown (0 shows everything). */
  applyStep?(step: number): void;
}

/** What a panel that edits the state is given. */
export interface PageContext {
  readonly state: AppState;
  /**
   * The state changed: schedule a frame. `final` when an edit is complete
   * (a click, a committed value, the end of a drag), which writes the URL.
   */
  changed(final: boolean): void;
}

/**
 * Step mode for a derivation panel: hides its [data-step] rows that step n
 * has not reached yet, and scrolls the rows step n adds into view in the
 * column that scrolls (issue 10: at 960×540 step 5 cut Δ off and a deck
 * figure had its roots below the frame). The scroll is the column's own — set
 * on it, not by scrollIntoView, which would scroll a slide deck around its
 * iframe too — and is done again when the panel's size changes (type
 * loading, a resize).
 */
export class StepRows {
  private shown = -1;
  private scroller: HTMLElement | null | undefined;

  constructor(
    private readonly el: HTMLElement,
    private readonly panel: Step['panel'],
  ) {
    if (typeof ResizeObserver !== 'undefined') new ResizeObserver(() => this.reveal()).observe(el);
  }

  /** Runs only when the step changed (it queries the rows). */
  apply(n: number): void {
    if (n === this.shown) return;
    this.shown = n;
    const rows = visibleRows(this.panel, n);
    for (const row of this.el.querySelectorAll('[data-step]'))
      toggleClass(row, 'step-hidden', rows !== null && !rows.has(row.getAttribute('data-step')!));
    this.reveal();
  }

  /** Scrolls the current step's new rows into the scrolling column's view: their bottom, and their top when they fit. */
  private reveal(): void {
    const n = this.shown;
    if (n <= 0 || STEPS[n - 1].panel !== this.panel) return;
    const box = (this.scroller ??= scrollerOf(this.el));
    if (!box) return;
    let top = Infinity,
      bottom = -Infinity;
    for (const name of STEPS[n - 1].rows)
      for (const row of this.el.querySelectorAll<HTMLElement>(`[data-step="${name}"]`)) {
        // The case banner heads the panel; the formula rows are what must be in view.
        if (row.classList.contains('case') || row.offsetParent === null) continue;
        const r = row.getBoundingClientRect();
        top = Math.min(top, r.top);
        bottom = Math.max(bottom, r.bottom);
      }
    if (top === Infinity) return;
    const view = box.getBoundingClientRect();
    const pad = 6;
    let scroll = box.scrollTop;
    if (bottom > view.bottom - pad) scroll += bottom - (view.bottom - pad);
    // The rows' top wins when they do not all fit (newTop: where their top is after the scroll).
    const newTop = top - (scroll - box.scrollTop);
    if (newTop < view.top + pad) scroll -= view.top + pad - newTop;
    box.scrollTop = Math.max(0, scroll);
  }
}

/** The nearest ancestor that scrolls vertically (the side column), or null. */
function scrollerOf(el: HTMLElement): HTMLElement | null {
  for (let p = el.parentElement; p; p = p.parentElement) {
    const o = getComputedStyle(p).overflowY;
    if (o === 'auto' || o === 'scroll') return p;
  }
  return null;
}
