// The one interface every piece of the page shares: an element, built once,
// and update(model), called on every frame in which the state changed. main.ts
// holds the panels in a list and calls each in turn; a panel never calls
// another. Panels show what the model holds and compute no geometry; those that
// edit the state are given a PageContext and write to the state only.

import type { Model } from '../state/model';
import type { AppState } from '../state/state';
import { visibleRows } from '../state/steps';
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

/** Step mode for a derivation panel: hides its [data-step] rows that step n has not reached yet. */
export class StepRows {
  private shown = -1;

  constructor(
    private readonly el: HTMLElement,
    private readonly panel: 'sphere' | 'triangle',
  ) {}

  /** Runs only when the step changed (it queries the rows). */
  apply(n: number): void {
    if (n === this.shown) return;
    this.shown = n;
    const rows = visibleRows(this.panel, n);
    for (const row of this.el.querySelectorAll('[data-step]'))
      toggleClass(row, 'step-hidden', rows !== null && !rows.has(row.getAttribute('data-step')!));
  }
}
