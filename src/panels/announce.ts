// The screen reader's live region: it announces a change of case (a miss
// becoming a hit), not every number of a drag.

import type { Model } from '../state/model';
import { h, setText } from './dom';
import type { Panel } from './panel';

export class Announcer implements Panel {
  readonly el = h('div', { class: 'sr-only', 'aria-live': 'polite' });
  private sphere = '';
  private triangle = '';

  update(model: Model): void {
    const sc = model.sphere.case,
      tc = model.triangle.case;
    if (sc.id === this.sphere && tc.id === this.triangle) return;
    this.sphere = sc.id;
    this.triangle = tc.id;
    setText(this.el, `Sphere: ${sc.text} Triangle: ${tc.text}`);
  }
}
