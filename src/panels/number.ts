// A live number on the page: <span data-quantity="NAME" data-value="…">.
// Created once; set() touches the DOM only when the value or digits change.

import { h, setAttr, setText } from './dom';
import { formatNumber, fullValue } from './format';

export class NumberSlot {
  readonly el: HTMLSpanElement;
  private value = NaN;
  private digits = -1;
  private first = true;

  constructor(
    readonly quantity: string,
    cls = '',
  ) {
    this.el = h('span', { class: `num ${cls}`.trim(), 'data-quantity': quantity, 'data-value': 'NaN' }, '—');
  }

  set(x: number, digits: number): void {
    if (!this.first && Object.is(x, this.value) && digits === this.digits) return;
    this.first = false;
    this.value = x;
    this.digits = digits;
    setText(this.el, formatNumber(x, digits));
    const full = fullValue(x);
    setAttr(this.el, 'data-value', full);
    // The hover title is filled in from data-value when the pointer arrives (showFullValues).
  }
}

/** Three slots shown as (x, y, z), with data-value "x,y,z" on the wrapper. */
export class VectorSlot {
  readonly el: HTMLSpanElement;
  private readonly parts: [NumberSlot, NumberSlot, NumberSlot];

  constructor(readonly quantity: string) {
    this.parts = [new NumberSlot(`${quantity}.x`), new NumberSlot(`${quantity}.y`), new NumberSlot(`${quantity}.z`)];
    this.el = h(
      'span',
      { class: 'vec', 'data-vector': quantity },
      '(',
      this.parts[0].el,
      ', ',
      this.parts[1].el,
      ', ',
      this.parts[2].el,
      ')',
    );
  }

  set(v: { x: number; y: number; z: number }, digits: number): void {
    this.parts[0].set(v.x, digits);
    this.parts[1].set(v.y, digits);
    this.parts[2].set(v.z, digits);
  }
}

/**
 * Every number's full value on hover or focus: the title is set when the
 * pointer arrives, so a drag does not rewrite dozens of attributes per frame.
 */
export function showFullValues(root: Document): void {
  const fill = (ev: Event) => {
    const el = (ev.target as Element | null)?.closest?.('[data-value]');
    if (el) el.setAttribute('title', el.getAttribute('data-value') ?? '');
  };
  root.addEventListener('pointerover', fill);
  root.addEventListener('focusin', fill);
}
