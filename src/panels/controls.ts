// The controls, as panels: the settings (generated from the state's schema,
// src/state/state.ts), the editable values (e, d, c, R, a, b, c) with the
// keyboard handle buttons, the preset buttons and the hard-case gallery.
// Every control writes to the state and nothing else, through the schema's
// checks (setFromText), so a control refuses exactly what a link refuses;
// text typed by the user is parsed as a number, never as HTML.

import { precisionsOf, SPHERE_REGISTRY, TRIANGLE_REGISTRY, type Vec3 } from '../math';
import type { Model } from '../state/model';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../state/presets';
import {
  keySpec,
  putValue,
  readKey,
  setFromText,
  STATE_KEYS,
  type AnyKey,
  type AppState,
  type StateKey,
} from '../state/state';
import { h, setAttr, setText, toggleClass } from './dom';
import { fullValue } from './format';
import { NumberSlot, VectorSlot } from './number';
import type { PageContext, Panel } from './panel';

/** A value as a control shows it (+∞ as ∞, which the schema reads back). */
function shown(v: AppState[StateKey]): string {
  return v === Infinity ? '∞' : String(v);
}

/**
 * The settings toolbar: one control per schema row that asks for one, in
 * table order. A method that has no version in the chosen precision (robust
 * and exact exist in float64 only) says so in its option, and a notice under
 * the toolbar says what runs instead — never "Invalid input" (issue 10).
 */
export class Settings implements Panel {
  readonly el: HTMLElement;
  private readonly inputs = new Map<StateKey, HTMLInputElement | HTMLSelectElement>();
  private readonly segments = new Map<StateKey, HTMLButtonElement[]>();
  private readonly notice: HTMLElement;
  /** Per method select: each option with its plain label and its label when the precision lacks it. */
  private readonly methodOptions: {
    kind: 'sphere' | 'triangle';
    option: HTMLOptionElement;
    method: string;
    plain: string;
    only: string;
  }[] = [];

  constructor(private readonly page: PageContext) {
    this.el = h('div', { class: 'toolbar', role: 'group', 'aria-label': 'Settings', 'data-panel': 'settings' });
    for (const key of STATE_KEYS) {
      const k = keySpec(key);
      if (k.control && k.control.kind !== 'value') this.el.append(this.setting(key, k));
    }
    this.notice = h('p', { class: 'settings-notice hidden', role: 'status' });
    this.el.append(this.notice);
    for (const [key, kind] of [
      ['sphereMethod', 'sphere'],
      ['triangleMethod', 'triangle'],
    ] as const) {
      const select = this.inputs.get(key) as HTMLSelectElement;
      for (const option of select.options) {
        const method = option.value;
        const precisions = precisionsOf(kind, method);
        this.methodOptions.push({
          kind,
          option,
          method,
          plain: option.text,
          only: `${option.text} (${precisions.join(', ')} only)`,
        });
      }
    }
  }

  /** Sets key from a control's text; on refusal the control shows why and the state is kept. */
  private set(key: StateKey, text: string, input?: HTMLInputElement): void {
    const why = setFromText(this.page.state, key, [text]);
    if (input) {
      if (why) input.setAttribute('aria-invalid', 'true');
      else input.removeAttribute('aria-invalid');
      setAttr(input, 'title', why);
    }
    if (why) this.update();
    else this.page.changed(true);
  }

  private readonly notes = new Map<string, Map<string, string>>();
  /** "robust (spheres) has no float32 version: it runs in float64." — made once per pair of methods. */
  private fallbackNote(sphere: string, triangle: string): string {
    let bySphere = this.notes.get(sphere);
    if (bySphere === undefined) this.notes.set(sphere, (bySphere = new Map()));
    let note = bySphere.get(triangle);
    if (note === undefined) {
      const who = [sphere && `${sphere} (spheres)`, triangle && `${triangle} (triangles)`]
        .filter(Boolean)
        .join(' and ');
      note = `${who} ${sphere && triangle ? 'have' : 'has'} no ${this.page.state.precision} version: computed in float64 instead, and said so in the panel.`;
      bySphere.set(triangle, note);
    }
    return note;
  }

  private setting(key: StateKey, k: AnyKey): HTMLElement {
    const id = `set-${key}`;
    const control = k.control!;
    const label = control.label ?? k.name;
    const options = k.kind === 'choice' ? (k.options as readonly (string | number)[]) : [];
    const optionLabel = (o: string | number) => control.optionLabels?.[String(o)] ?? String(o);
    if (control.kind === 'segmented') {
      // One click per choice (snapping must be one click away for a lecturer).
      const buttons = options.map((o) => {
        const b = h('button', { type: 'button', 'data-option': String(o), 'aria-pressed': 'false' }, optionLabel(o));
        b.addEventListener('click', () => this.set(key, String(o)));
        return b;
      });
      this.segments.set(key, buttons);
      return h(
        'div',
        { class: 'setting segmented', id, role: 'group', 'aria-label': label },
        h('span', {}, label),
        h('span', { class: 'seg' }, ...buttons),
      );
    }
    let input: HTMLInputElement | HTMLSelectElement;
    if (control.kind === 'select') {
      const select = h('select', { id });
      for (const o of options) select.append(h('option', { value: String(o) }, optionLabel(o)));
      select.addEventListener('change', () => this.set(key, select.value));
      input = select;
    } else if (control.kind === 'checkbox') {
      const box = h('input', { id, type: 'checkbox' });
      box.addEventListener('change', () => this.set(key, box.checked ? '1' : '0'));
      input = box;
    } else {
      // stepper: a whole number between the row's limits; text: any number, typed (1e-9 included).
      const field =
        control.kind === 'stepper' && k.kind === 'number'
          ? h('input', { id, type: 'number', min: k.min, max: k.max, step: 1 })
          : h('input', { id, type: 'text', inputmode: 'decimal', size: 8, spellcheck: 'false' });
      field.addEventListener('change', () => this.set(key, field.value, field));
      input = field;
    }
    this.inputs.set(key, input);
    return h('label', { class: 'setting', for: id }, h('span', {}, label), input);
  }

  /** Shows the state in the controls (no events fired), and what runs where a precision is missing. */
  update(model?: Model): void {
    const s = this.page.state;
    for (const m of this.methodOptions) {
      const registry = m.kind === 'sphere' ? SPHERE_REGISTRY : TRIANGLE_REGISTRY;
      const has = (registry as Record<string, { kernels: Partial<Record<string, unknown>> }>)[m.method].kernels[
        s.precision
      ];
      const text = has ? m.plain : m.only;
      if (m.option.text !== text) m.option.text = text;
    }
    if (model) {
      const sp = model.sphere.precisionFallback,
        tp = model.triangle.precisionFallback;
      const note =
        sp || tp ? this.fallbackNote(sp ? model.sphere.trace.method : '', tp ? model.triangle.trace.method : '') : '';
      setText(this.notice, note);
      toggleClass(this.notice, 'hidden', note === '');
    }
    for (const [key, buttons] of this.segments) {
      const v = String(s[key]);
      for (const b of buttons) setAttr(b, 'aria-pressed', String(b.getAttribute('data-option') === v));
    }
    for (const [key, input] of this.inputs) {
      const v = s[key];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = Boolean(v);
      else if (input.value !== shown(v)) input.value = shown(v);
    }
  }
}

/**
 * Keyboard handles: Tab to one, arrows nudge it (Shift for ×10), PageUp/PageDown for z.
 * Every symbol named so it cannot be misread: the sphere's centre and the
 * triangle's vertex c are both "c" in the textbook, told apart here by name
 * (and by colour, src/style.css); the tip of d sits at e + d.
 */
const NUDGE: { handle: string; label: string; edits: ValueKey; kind: string }[] = [
  { handle: 'e', label: 'e', edits: 'e', kind: 'ray' },
  { handle: 'dTip', label: 'tip e + d', edits: 'd', kind: 'ray' },
  { handle: 'center', label: 'centre c', edits: 'center', kind: 'sphere' },
  { handle: 'radius', label: 'R', edits: 'radius', kind: 'sphere' },
  { handle: 'a', label: 'vertex a', edits: 'a', kind: 'triangle' },
  { handle: 'b', label: 'vertex b', edits: 'b', kind: 'triangle' },
  { handle: 'c', label: 'vertex c', edits: 'c', kind: 'triangle' },
];
/** What each value is called on its button and in the editor. */
const VALUE_LABEL: Record<string, { label: string; kind: string }> = {
  e: { label: 'e', kind: 'ray' },
  d: { label: 'd', kind: 'ray' },
  center: { label: 'centre c', kind: 'sphere' },
  radius: { label: 'R', kind: 'sphere' },
  a: { label: 'vertex a', kind: 'triangle' },
  b: { label: 'vertex b', kind: 'triangle' },
  c: { label: 'vertex c', kind: 'triangle' },
};
type ValueKey = 'e' | 'd' | 'center' | 'radius' | 'a' | 'b' | 'c';

/** The Values list (the schema's rows with a 'value' control), its editor, and the keyboard handles. */
export class Values implements Panel {
  readonly el: HTMLElement;
  private readonly edits: { key: StateKey; label: string; button: HTMLButtonElement; slot: NumberSlot | VectorSlot }[] =
    [];
  private readonly editor: HTMLFormElement;
  private readonly fields: HTMLInputElement[];
  private readonly msg: HTMLElement;
  private readonly editorLabel: HTMLElement;
  private editing: { key: StateKey; label: string; button: HTMLButtonElement } | null = null;

  constructor(
    private readonly page: PageContext,
    /** A keyboard handle was focused (its key) or blurred (null), to highlight it in the scene. */
    onFocusHandle: (handle: string | null) => void,
  ) {
    // The value editor: one form reused for every value.
    this.fields = [0, 1, 2].map((i) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': ['x', 'y', 'z'][i],
      }),
    );
    this.msg = h('p', { class: 'editor-msg', role: 'alert' });
    this.editorLabel = h('span', { class: 'editor-label' });
    this.editor = h(
      'form',
      { class: 'editor hidden', 'aria-label': 'Edit value' },
      this.editorLabel,
      ...this.fields,
      h('button', { type: 'submit' }, 'Set'),
      h('button', { type: 'button', class: 'cancel' }, 'Cancel'),
      this.msg,
    );
    this.editor.addEventListener('submit', (ev) => {
      ev.preventDefault();
      this.commit();
    });
    this.editor.querySelector('.cancel')?.addEventListener('click', () => this.close());
    this.editor.addEventListener('keydown', (ev) => {
      if (ev.key === 'Escape') this.close();
    });

    const list = h('div', { class: 'value-list' });
    for (const key of STATE_KEYS) {
      const k = keySpec(key);
      if (k.control?.kind !== 'value') continue;
      const named = VALUE_LABEL[key] ?? { label: k.control.label ?? k.name, kind: '' };
      const label = named.label;
      // Fixed-width slots, so a drag does not re-wrap the list.
      const slot = k.kind === 'vec' ? new VectorSlot(`value.${key}`) : new NumberSlot(`value.${key}`);
      const button = h(
        'button',
        { type: 'button', class: `value ${named.kind}`, 'data-edit': key, title: `Type a new ${label}` },
        `${label} = `,
        slot.el,
      );
      const edit = { key, label, button, slot };
      button.addEventListener('click', () => this.open(edit));
      this.edits.push(edit);
      list.append(button);
    }
    const nudge = h('div', { class: 'nudge', role: 'group', 'aria-label': 'Move a handle with the keyboard' });
    for (const n of NUDGE) {
      const b = h(
        'button',
        {
          type: 'button',
          class: `handle-btn ${n.kind}`,
          'data-handle': n.handle,
          'aria-label': `Handle ${n.label}: arrow keys move it, Shift for larger steps, Page Up and Page Down for z`,
        },
        n.label,
      );
      b.addEventListener('keydown', (ev) => this.nudge(ev, n.edits));
      b.addEventListener('focus', () => onFocusHandle(n.handle));
      b.addEventListener('blur', () => onFocusHandle(null));
      nudge.append(b);
    }
    this.el = h(
      'section',
      { class: 'panel values', 'data-panel': 'values', 'aria-labelledby': 'values-title' },
      h('h2', { id: 'values-title' }, 'Values'),
      h(
        'p',
        { class: 'hint' },
        'Click a value to type it; drag the handles in the view; or Tab to a handle below and use the arrow keys.',
      ),
      list,
      this.editor,
      h('p', { class: 'hint' }, 'Handles:'),
      nudge,
    );
  }

  update(model: Model): void {
    const s = model.state;
    const dg = s.digits;
    for (const { key, slot } of this.edits) {
      const v = s[key];
      if (slot instanceof VectorSlot) slot.set(v as Vec3, dg);
      else slot.set(Number(v), dg);
    }
  }

  private open(edit: { key: StateKey; label: string; button: HTMLButtonElement }): void {
    this.editing = edit;
    setText(this.editorLabel, `${edit.label} =`);
    setText(this.msg, '');
    const v = this.page.state[edit.key];
    const vals = typeof v === 'object' ? [v.x, v.y, v.z] : [Number(v)];
    this.fields.forEach((f, i) => {
      f.hidden = i >= vals.length;
      f.value = i < vals.length ? fullValue(vals[i]) : '';
      f.removeAttribute('aria-invalid');
    });
    toggleClass(this.editor, 'hidden', false);
    this.fields[0].focus();
    this.fields[0].select();
  }

  private close(): void {
    const edit = this.editing;
    this.editing = null;
    toggleClass(this.editor, 'hidden', true);
    edit?.button.focus();
  }

  /** Checks the typed value with the schema; on any refusal the state keeps its last good value. */
  private commit(): void {
    const edit = this.editing;
    if (!edit) return;
    const parts = this.fields.filter((f) => !f.hidden).map((f) => f.value);
    const r = readKey(edit.key, parts, this.page.state, edit.label);
    this.fields.forEach((f, i) => {
      if (!r.ok && r.bad.includes(i)) f.setAttribute('aria-invalid', 'true');
      else f.removeAttribute('aria-invalid');
    });
    if (!r.ok) {
      setText(this.msg, `Not set: ${r.why}. The last good value is kept.`);
      return;
    }
    putValue(this.page.state, edit.key, r.value);
    this.close();
    this.page.changed(true);
  }

  private nudge(ev: KeyboardEvent, key: ValueKey): void {
    const s = this.page.state;
    const base = s.snap > 0 ? s.snap : 0.1;
    const step = ev.shiftKey ? base * 10 : base;
    let dx = 0,
      dy = 0,
      dz = 0;
    switch (ev.key) {
      case 'ArrowLeft':
        dx = -step;
        break;
      case 'ArrowRight':
        dx = step;
        break;
      case 'ArrowDown':
        dy = -step;
        break;
      case 'ArrowUp':
        dy = step;
        break;
      case 'PageDown':
        dz = -step;
        break;
      case 'PageUp':
        dz = step;
        break;
      default:
        return;
    }
    ev.preventDefault();
    // Round to 10 decimals so repeated 0.1 steps land on the decimal values a class expects.
    const r = (x: number) => Number(x.toFixed(10));
    if (key === 'radius') {
      const next = r(s.radius + dx + dy + dz);
      if (next > 0) s.radius = next;
    } else {
      const p = s[key];
      p.x = r(p.x + dx);
      p.y = r(p.y + dy);
      p.z = r(p.z + dz);
      if (key === 'd' && p.x === 0 && p.y === 0 && p.z === 0) p.z = -step; // never the zero direction
    }
    this.page.changed(true);
  }
}

/** The preset buttons under the view: one click, one scene a student can check by hand. */
export class Presets implements Panel {
  readonly el: HTMLElement;

  constructor(page: PageContext, onPreset: () => void) {
    this.el = h('div', { class: 'presets', role: 'group', 'aria-label': 'Presets' });
    for (const p of PRESETS) {
      const b = h('button', { type: 'button', 'data-preset': p.id, title: p.note }, p.label);
      b.addEventListener('click', () => {
        applyPreset(page.state, p);
        onPreset();
        page.changed(true);
      });
      this.el.append(b);
    }
  }

  update(): void {}
}

/** The hard-case gallery: a case where precision matters, with the method and precision that show it. */
export class HardCases implements Panel {
  readonly el: HTMLElement;

  constructor(page: PageContext, onPreset: () => void) {
    const note = h('p', { class: 'hint hard-note', 'aria-live': 'polite' });
    const buttons = h('div', { class: 'presets hard', role: 'group', 'aria-label': 'Hard cases' });
    for (const c of HARD_CASES) {
      const b = h('button', { type: 'button', 'data-hard-case': c.id, title: c.note }, c.label);
      b.addEventListener('click', () => {
        applyHardCase(page.state, c);
        setText(note, c.note);
        onPreset();
        page.changed(true);
      });
      buttons.append(b);
    }
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'hard-cases', 'aria-labelledby': 'hard-title' },
      h('h2', { id: 'hard-title' }, 'Hard cases'),
      h(
        'p',
        { class: 'hint' },
        'One click loads a case where precision matters, with the method and precision that show it. Then switch methods and watch the verdict and the ulps.',
      ),
      buttons,
      note,
    );
  }

  update(): void {}
}
