// The controls: settings declared as data and generated from it, the preset
// buttons, the editable values (e, d, c, R, a, b, c) and the keyboard handle
// buttons. Every control writes to the state through `onChange` and nothing
// else; text typed by the user is parsed as a number, never as HTML.

import { SPHERE_METHODS, TRIANGLE_METHODS } from '../math';
import { COORD_LIMIT, parseNumber } from '../state/hash';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../state/presets';
import type { AppState, PointKey } from '../state/state';
import { h, setText, toggleClass } from './dom';
import { formatNumber, fullValue } from './format';

type Setting =
  | {
      key: keyof AppState;
      label: string;
      kind: 'select' | 'segmented';
      options: { value: string; label: string; disabled?: string }[];
    }
  | { key: keyof AppState; label: string; kind: 'number'; min: number; max: number; step: number }
  | { key: keyof AppState; label: string; kind: 'checkbox' }
  | { key: keyof AppState; label: string; kind: 'real'; limit: number };

/** The settings, as data; the controls are generated from this list. */
export const SETTINGS: Setting[] = [
  {
    key: 'sphereMethod',
    label: 'Sphere method',
    kind: 'select',
    options: SPHERE_METHODS.map((m) => ({ value: m, label: m })),
  },
  {
    key: 'triangleMethod',
    label: 'Triangle method',
    kind: 'select',
    options: TRIANGLE_METHODS.map((m) => ({ value: m, label: m })),
  },
  {
    key: 'precision',
    label: 'Precision',
    kind: 'select',
    options: [
      { value: 'float64', label: 'float64' },
      { value: 'float32', label: 'float32 (GPU-like)' },
    ],
  },
  {
    key: 'view',
    label: 'Show',
    kind: 'select',
    options: [
      { value: 'both', label: 'sphere and triangle' },
      { value: 'sphere', label: 'sphere' },
      { value: 'triangle', label: 'triangle' },
    ],
  },
  { key: 'digits', label: 'Digits', kind: 'number', min: 3, max: 17, step: 1 },
  {
    key: 'snap',
    label: 'Snap to grid',
    kind: 'segmented',
    options: [
      { value: '0', label: 'off' },
      { value: '0.1', label: '0.1' },
      { value: '0.5', label: '0.5' },
    ],
  },
  { key: 'cullBackfaces', label: 'Cull back faces', kind: 'checkbox' },
  { key: 'tMin', label: 'tMin', kind: 'real', limit: COORD_LIMIT },
];

export interface ControlCallbacks {
  /** The state changed; `final` is true when an edit or click is complete. */
  onChange(final: boolean): void;
  /** A keyboard handle was focused or blurred (to highlight it in the scene). */
  onFocusHandle(key: string | null): void;
  /** A preset was applied (the view may reframe). */
  onPreset(): void;
}

type EditKey = PointKey | 'radius';
const EDITS: { key: EditKey; label: string }[] = [
  { key: 'e', label: 'e' },
  { key: 'd', label: 'd' },
  { key: 'center', label: 'c' },
  { key: 'radius', label: 'R' },
  { key: 'a', label: 'a' },
  { key: 'b', label: 'b' },
  { key: 'c', label: 'c' },
];

/** Keyboard handles: Tab to one, arrows nudge it (Shift for ×10), PageUp/PageDown for z. */
const NUDGE: { key: string; label: string; edits: EditKey }[] = [
  { key: 'e', label: 'e', edits: 'e' },
  { key: 'dTip', label: 'd tip', edits: 'd' },
  { key: 'center', label: 'c', edits: 'center' },
  { key: 'radius', label: 'R', edits: 'radius' },
  { key: 'a', label: 'a', edits: 'a' },
  { key: 'b', label: 'b', edits: 'b' },
  { key: 'c', label: 'c', edits: 'c' },
];

export class Controls {
  readonly toolbar: HTMLElement;
  readonly values: HTMLElement;
  readonly presets: HTMLElement;
  readonly hardCases: HTMLElement;
  private readonly inputs = new Map<keyof AppState, HTMLInputElement | HTMLSelectElement>();
  private readonly valueButtons = new Map<EditKey, HTMLButtonElement>();
  private readonly editor: HTMLFormElement;
  private readonly editorFields: HTMLInputElement[];
  private readonly editorMsg: HTMLElement;
  private readonly editorLabel: HTMLElement;
  private editing: EditKey | null = null;

  constructor(
    private readonly state: AppState,
    private readonly cb: ControlCallbacks,
  ) {
    this.toolbar = h('div', { class: 'toolbar', role: 'group', 'aria-label': 'Settings' });
    for (const s of SETTINGS) this.toolbar.append(this.setting(s));

    this.presets = h('div', { class: 'presets', role: 'group', 'aria-label': 'Presets' });
    for (const p of PRESETS) {
      const b = h('button', { type: 'button', 'data-preset': p.id, title: p.note }, p.label);
      b.addEventListener('click', () => {
        applyPreset(this.state, p);
        this.cb.onPreset();
        this.cb.onChange(true);
      });
      this.presets.append(b);
    }

    const caseNote = h('p', { class: 'hint hard-note', 'aria-live': 'polite' });
    const caseButtons = h('div', { class: 'presets hard', role: 'group', 'aria-label': 'Hard cases' });
    for (const c of HARD_CASES) {
      const b = h('button', { type: 'button', 'data-hard-case': c.id, title: c.note }, c.label);
      b.addEventListener('click', () => {
        applyHardCase(this.state, c);
        setText(caseNote, c.note);
        this.cb.onPreset();
        this.cb.onChange(true);
      });
      caseButtons.append(b);
    }
    this.hardCases = h(
      'section',
      { class: 'panel', 'data-panel': 'hard-cases', 'aria-labelledby': 'hard-title' },
      h('h2', { id: 'hard-title' }, 'Hard cases'),
      h(
        'p',
        { class: 'hint' },
        'One click loads a case where precision matters, with the method and precision that show it. Then switch methods and watch the verdict and the ulps.',
      ),
      caseButtons,
      caseNote,
    );

    // The value editor: one form reused for every value.
    this.editorFields = [0, 1, 2].map((i) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': ['x', 'y', 'z'][i],
      }),
    );
    this.editorMsg = h('p', { class: 'editor-msg', role: 'alert' });
    this.editorLabel = h('span', { class: 'editor-label' });
    this.editor = h(
      'form',
      { class: 'editor hidden', 'aria-label': 'Edit value' },
      this.editorLabel,
      ...this.editorFields,
      h('button', { type: 'submit' }, 'Set'),
      h('button', { type: 'button', class: 'cancel' }, 'Cancel'),
      this.editorMsg,
    );
    this.editor.addEventListener('submit', (ev) => {
      ev.preventDefault();
      this.commitEdit();
    });
    this.editor.querySelector('.cancel')?.addEventListener('click', () => this.closeEditor());
    this.editor.addEventListener('keydown', (ev) => {
      if (ev.key === 'Escape') this.closeEditor();
    });

    const list = h('div', { class: 'value-list' });
    for (const { key, label } of EDITS) {
      const b = h('button', { type: 'button', class: 'value', 'data-edit': key, title: `Type a new ${label}` });
      b.addEventListener('click', () => this.openEditor(key, label));
      this.valueButtons.set(key, b);
      list.append(b);
    }
    const nudge = h('div', { class: 'nudge', role: 'group', 'aria-label': 'Move a handle with the keyboard' });
    for (const n of NUDGE) {
      const b = h(
        'button',
        {
          type: 'button',
          class: 'handle-btn',
          'data-handle': n.key,
          'aria-label': `Handle ${n.label}: arrow keys move it, Shift for larger steps, Page Up and Page Down for z`,
        },
        n.label,
      );
      b.addEventListener('keydown', (ev) => this.nudge(ev, n.edits));
      b.addEventListener('focus', () => this.cb.onFocusHandle(n.key));
      b.addEventListener('blur', () => this.cb.onFocusHandle(null));
      nudge.append(b);
    }
    this.values = h(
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

  private readonly segments = new Map<keyof AppState, HTMLButtonElement[]>();

  private setting(s: Setting): HTMLElement {
    const id = `set-${String(s.key)}`;
    let input: HTMLInputElement | HTMLSelectElement;
    if (s.kind === 'segmented') {
      // One click per choice (snapping must be one click away for a lecturer).
      const buttons = s.options.map((o) => {
        const b = h(
          'button',
          { type: 'button', 'data-value': undefined, 'data-option': o.value, 'aria-pressed': 'false' },
          o.label,
        );
        b.addEventListener('click', () => {
          (this.state as unknown as Record<string, unknown>)[s.key] = s.key === 'snap' ? Number(o.value) : o.value;
          this.cb.onChange(true);
        });
        return b;
      });
      this.segments.set(s.key, buttons);
      return h(
        'div',
        { class: 'setting segmented', id, role: 'group', 'aria-label': s.label },
        h('span', {}, s.label),
        h('span', { class: 'seg' }, ...buttons),
      );
    }
    if (s.kind === 'select') {
      input = h('select', { id });
      for (const o of s.options)
        input.append(
          h(
            'option',
            { value: o.value, disabled: o.disabled !== undefined, title: o.disabled },
            o.disabled ? `${o.label} (${o.disabled})` : o.label,
          ),
        );
      input.addEventListener('change', () => {
        const v = input.value;
        (this.state as unknown as Record<string, unknown>)[s.key] = s.key === 'snap' ? Number(v) : v;
        this.cb.onChange(true);
      });
    } else if (s.kind === 'number') {
      input = h('input', { id, type: 'number', min: s.min, max: s.max, step: s.step });
      input.addEventListener('change', () => {
        const n = parseNumber(input.value);
        if (n !== undefined && Number.isInteger(n) && n >= s.min && n <= s.max) {
          (this.state as unknown as Record<string, unknown>)[s.key] = n;
          this.cb.onChange(true);
        } else this.sync();
      });
    } else if (s.kind === 'real') {
      // Any number, typed (1e-9 included): parsed as a number, never as markup.
      input = h('input', { id, type: 'text', inputmode: 'decimal', size: 8, spellcheck: 'false' });
      input.addEventListener('change', () => {
        const n = parseNumber(input.value);
        if (n !== undefined && Math.abs(n) <= s.limit) {
          (this.state as unknown as Record<string, unknown>)[s.key] = n;
          input.removeAttribute('aria-invalid');
          this.cb.onChange(true);
        } else {
          input.setAttribute('aria-invalid', 'true');
          this.sync();
        }
      });
    } else {
      input = h('input', { id, type: 'checkbox' });
      input.addEventListener('change', () => {
        (this.state as unknown as Record<string, unknown>)[s.key] = (input as HTMLInputElement).checked;
        this.cb.onChange(true);
      });
    }
    this.inputs.set(s.key, input);
    return h('label', { class: 'setting', for: id }, h('span', {}, s.label), input);
  }

  /** Shows the state in the controls (no events fired). */
  sync(): void {
    for (const [key, buttons] of this.segments) {
      const v = String(this.state[key]);
      for (const b of buttons) b.setAttribute('aria-pressed', String(b.getAttribute('data-option') === v));
    }
    for (const [key, input] of this.inputs) {
      const v = this.state[key];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = Boolean(v);
      else if (input.value !== String(v)) input.value = String(v);
    }
    const dg = this.state.digits;
    for (const { key, label } of EDITS) {
      const b = this.valueButtons.get(key)!;
      const text =
        key === 'radius'
          ? `${label} = ${formatNumber(this.state.radius, dg)}`
          : `${label} = (${formatNumber(this.state[key].x, dg)}, ${formatNumber(this.state[key].y, dg)}, ${formatNumber(this.state[key].z, dg)})`;
      setText(b, text);
    }
  }

  private openEditor(key: EditKey, label: string): void {
    this.editing = key;
    setText(this.editorLabel, `${label} =`);
    setText(this.editorMsg, '');
    const vals = key === 'radius' ? [this.state.radius] : [this.state[key].x, this.state[key].y, this.state[key].z];
    this.editorFields.forEach((f, i) => {
      f.hidden = i >= vals.length;
      f.value = i < vals.length ? fullValue(vals[i]) : '';
      f.removeAttribute('aria-invalid');
    });
    toggleClass(this.editor, 'hidden', false);
    this.editorFields[0].focus();
    this.editorFields[0].select();
  }

  private closeEditor(): void {
    const key = this.editing;
    this.editing = null;
    toggleClass(this.editor, 'hidden', true);
    if (key) this.valueButtons.get(key)?.focus();
  }

  /** Validates every field; on any error the state keeps its last good value. */
  private commitEdit(): void {
    const key = this.editing;
    if (!key) return;
    const count = key === 'radius' ? 1 : 3;
    const parsed: number[] = [];
    const problems: string[] = [];
    for (let i = 0; i < count; i++) {
      const f = this.editorFields[i];
      const raw = f.value;
      const n = parseNumber(raw);
      let why = '';
      if (raw.trim() === '') why = 'is empty';
      else if (n === undefined) why = 'is not a finite number';
      else if (Math.abs(n) > COORD_LIMIT) why = `is beyond ±${COORD_LIMIT}`;
      else if (key === 'radius' && !(n > 0)) why = 'must be positive';
      if (why) {
        f.setAttribute('aria-invalid', 'true');
        problems.push(`${count === 1 ? 'R' : ['x', 'y', 'z'][i]} ${why}`);
      } else {
        f.removeAttribute('aria-invalid');
        parsed.push(n!);
      }
    }
    if (!problems.length && key === 'd' && parsed.every((x) => x === 0)) problems.push('d must not be the zero vector');
    if (problems.length) {
      setText(this.editorMsg, `Not set: ${problems.join('; ')}. The last good value is kept.`);
      return;
    }
    if (key === 'radius') this.state.radius = parsed[0];
    else {
      const p = this.state[key];
      p.x = parsed[0];
      p.y = parsed[1];
      p.z = parsed[2];
    }
    this.closeEditor();
    this.cb.onChange(true);
  }

  private nudge(ev: KeyboardEvent, key: EditKey): void {
    const base = this.state.snap > 0 ? this.state.snap : 0.1;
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
      const next = r(this.state.radius + dx + dy + dz);
      if (next > 0) this.state.radius = next;
    } else {
      const p = this.state[key];
      p.x = r(p.x + dx);
      p.y = r(p.y + dy);
      p.z = r(p.z + dz);
      if (key === 'd' && p.x === 0 && p.y === 0 && p.z === 0) p.z = -step; // never the zero direction
    }
    this.cb.onChange(true);
  }
}
