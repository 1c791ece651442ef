// The scene as one plain, serialisable state object — the single source of
// truth — and its schema: one table of keys (SCHEMA below) that gives each
// key's type, default, limits, URL form and control. The defaults,
// assignState, the URL hash (hash.ts) and the controls' validation
// (panels/controls.ts) are all driven by it, so adding a key is one row here.
// Text is only ever parsed as numbers or matched against fixed lists — never
// as HTML.

import {
  DEFAULT_PRECISION,
  DEFAULT_SPHERE_METHOD,
  DEFAULT_TRIANGLE_METHOD,
  methodsOf,
  PRECISIONS,
  type Precision,
  type Vec3,
} from '../math';
import { SHADOW_MODES, type ShadowMode } from '../eye/spawn';
import { EYE_AIMS, EYE_SIZES, type EyeAim } from '../eye/view';
import { STEPS } from './steps';

/**
 * Coordinates and lengths beyond this are refused. The hard-case gallery goes
 * to 1.3·10⁸ (the far triangle in float32) and every case must load from its
 * own link (tests/state/schema.test.ts); a coordinate past 10⁹ is a typo more
 * often than a scene.
 */
export const COORD_LIMIT = 1e9;

// ---- the kinds of key -------------------------------------------------------

/** How a key is edited on the page; the controls are generated from these. */
export interface Control {
  /**
   * select: a drop-down; segmented: one button per choice (one click away);
   * stepper: a whole-number input; text: a typed number; checkbox; value: a
   * button in the Values list that opens the editor (vectors and R).
   */
  kind: 'select' | 'segmented' | 'stepper' | 'text' | 'checkbox' | 'value';
  /** The control's label (the key's name when absent). */
  label?: string;
  /** Labels of the choices that are not shown as their own value. */
  optionLabels?: Readonly<Record<string, string>>;
}

interface KeyBase<T> {
  /** The URL hash's name for the key, when it is not the state key. */
  url?: string;
  /** The key's short name in messages (e, d, c, R, tMin …). */
  name: string;
  default: T;
  /** Written to every link; otherwise only when it differs from the default. */
  always?: boolean;
  control?: Control;
}

/** Three coordinates, each within ±COORD_LIMIT. */
export interface VecKey extends KeyBase<Vec3> {
  kind: 'vec';
  /** The zero vector is refused (a direction). */
  nonZero?: boolean;
}

/** A number in [min, max] ((min, max] when `above`). */
export interface NumberKey extends KeyBase<number> {
  kind: 'number';
  min: number;
  max: number;
  /** min itself is refused. */
  above?: boolean;
  integer?: boolean;
  /** +∞ is accepted too (typed as ∞ or Infinity), as the default of an open bound. */
  infinite?: boolean;
  /** The name of a number key this one may not be below (checked against the state). */
  atLeast?: string;
  /** The name of a number key this one may not exceed. */
  atMost?: string;
}

/** One of a fixed list. */
export interface ChoiceKey<T extends string | number> extends KeyBase<T> {
  kind: 'choice';
  options: readonly T[];
}

/** On or off: 1 or 0 in the URL. */
export interface FlagKey extends KeyBase<boolean> {
  kind: 'flag';
}

export type AnyKey = VecKey | NumberKey | ChoiceKey<string> | ChoiceKey<number> | FlagKey;

const vec = (name: string, x: number, y: number, z: number, extra: Partial<VecKey> = {}): VecKey => ({
  kind: 'vec',
  name,
  default: { x, y, z },
  always: true,
  control: { kind: 'value' },
  ...extra,
});

const choice = <T extends string | number>(
  name: string,
  options: readonly T[],
  value: T,
  extra: Partial<ChoiceKey<T>> = {},
): ChoiceKey<T> => ({ kind: 'choice', name, options, default: value, ...extra });

const num = (name: string, value: number, limits: Omit<NumberKey, 'kind' | 'name' | 'default'>): NumberKey => ({
  kind: 'number',
  name,
  default: value,
  ...limits,
});

const flag = (name: string, extra: Partial<FlagKey> = {}): FlagKey => ({
  kind: 'flag',
  name,
  default: false,
  ...extra,
});

/** Each coordinate of a vector key. */
const COORDINATE = num('x', 0, { min: -COORD_LIMIT, max: COORD_LIMIT });

/** 'eye': both, and the eye's view (in embed mode it takes the canvas's place). */
export const VIEWS = ['both', 'sphere', 'triangle', 'eye'] as const;
/** Grid steps for drags and nudges (0: off). */
export const SNAPS = [0, 0.1, 0.5] as const;

// ---- the table --------------------------------------------------------------

/**
 * Every state key, in the order links and the settings list them. The
 * opening scene: the ray enters and leaves the sphere (A = 5.25, B = −23,
 * C = 23.75, B² − 4AC = 30.25 = 5.5², t = 5/3 and 19/7), then hits the
 * triangle inside: the triangle faces the ray (d·n = −22.5 < 0) and is hit at
 * t = 4.2 with β = 0.2, γ = 0.4, α = 0.4 (tests/state/model.test.ts).
 */
export const SCHEMA = {
  /** The ray's origin (the eye). */
  e: vec('e', -4, 1, 3),
  /** The ray's direction; t is in units of d, which need not be unit length. */
  d: vec('d', 2, -0.5, -1, { nonZero: true }),
  /** The sphere's centre. */
  center: vec('c', 0, 0, 0),
  /** The sphere's radius. */
  radius: num('R', 1.5, { min: 0, above: true, max: COORD_LIMIT, always: true, control: { kind: 'value' } }),
  /** The triangle's vertices, counter-clockwise seen from its front. */
  a: vec('a', 3.5, -2.5, -2),
  b: vec('b', 6, -2.5, 0),
  c: vec('c', 4.5, 1, -1),
  sphereMethod: choice('sphereMethod', methodsOf('sphere'), DEFAULT_SPHERE_METHOD, {
    always: true,
    control: { kind: 'select', label: 'Sphere method' },
  }),
  triangleMethod: choice('triangleMethod', methodsOf('triangle'), DEFAULT_TRIANGLE_METHOD, {
    always: true,
    control: { kind: 'select', label: 'Triangle method' },
  }),
  precision: choice<Precision>('precision', PRECISIONS, DEFAULT_PRECISION, {
    always: true,
    control: { kind: 'select', label: 'Precision', optionLabels: { float32: 'float32 (GPU-like)' } },
  }),
  /** Which primitives are shown. */
  view: choice<(typeof VIEWS)[number]>('view', VIEWS, 'both', {
    always: true,
    control: {
      kind: 'select',
      label: 'Show',
      optionLabels: { both: 'sphere and triangle', eye: 'both, and what the eye sees' },
    },
  }),
  /** Significant digits shown. */
  digits: num('digits', 6, {
    min: 3,
    max: 17,
    integer: true,
    always: true,
    control: { kind: 'stepper', label: 'Digits' },
  }),
  /** Grid snapping for drags and nudges (0: off). */
  snap: choice<number>('snap', SNAPS, 0, {
    control: { kind: 'segmented', label: 'Snap to grid', optionLabels: { 0: 'off' } },
  }),
  /** Reject a triangle whose back faces the ray. */
  cullBackfaces: flag('cull', { url: 'cull', control: { kind: 'checkbox', label: 'Cull back faces' } }),
  /** Hits count for t ≥ tMin (a spawned ray's ε). */
  tMin: num('tMin', 0, {
    min: -COORD_LIMIT,
    max: COORD_LIMIT,
    atMost: 'tMax',
    control: { kind: 'text', label: 'tMin' },
  }),
  /** Hits count for t ≤ tMax; +∞ by default (then left out of links). */
  tMax: num('tMax', Infinity, {
    min: -COORD_LIMIT,
    max: COORD_LIMIT,
    infinite: true,
    atLeast: 'tMin',
    control: { kind: 'text', label: 'tMax' },
  }),
  /** Step mode: the derivation one step at a time; 0 shows everything. */
  step: num('step', 0, { min: 0, max: STEPS.length, integer: true }),
  /** Embed mode: the canvas and its key strip only. */
  embed: flag('embed'),
  /** Projector mode (the URL's lecture=1): large type and high contrast. */
  lecture: flag('lecture'),
  // What the eye sees (src/panels/eyePanel.ts, src/eye/view.ts): the panel
  // edits these itself, so they have no row in the settings toolbar.
  /** The eye's image is rendered (view=eye renders it too). */
  eye: flag('eye'),
  /** The image's width in pixels: 256 × 144, or 512 × 288. */
  eyeSize: choice<number>('eyeSize', EYE_SIZES, 256),
  /** The eye's vertical field of view in degrees, when it looks at the middle (a zoom fits the primitive). */
  fov: num('fov', 50, { min: 5, max: 120 }),
  /** Where the eye looks: the middle of the shown scene, or zoomed onto the sphere or the triangle. */
  eyeAim: choice<EyeAim>('eyeAim', EYE_AIMS, 'middle'),
  /** Paint magenta the pixels whose verdict differs from robust's, and count them. */
  wrong: flag('wrong'),
  /** Shadow rays from each hit, and how they leave the surface. */
  shadows: choice<ShadowMode>('shadows', SHADOW_MODES, 'off'),
};

type ValueOf<K> = K extends { default: infer T } ? T : never;

/** The state: one field per row of SCHEMA, of that row's type. */
export type AppState = { [K in keyof typeof SCHEMA]: ValueOf<(typeof SCHEMA)[K]> };
export type StateKey = keyof AppState;

export const STATE_KEYS = Object.keys(SCHEMA) as StateKey[];

/** A key's row, widened to the union of kinds (switch on `kind`). */
export function keySpec(key: StateKey): AnyKey {
  return SCHEMA[key];
}

// ---- reading, checking and writing values -----------------------------------

/** A value read from text and checked, or why it was refused (and which of the parts were bad). */
export type Read<T> = { ok: true; value: T } | { ok: false; why: string; bad: readonly number[] };

/** Parses one decimal number strictly (no hex, no empty, finite). */
export function parseNumber(text: string): number | undefined {
  const s = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s)) return undefined;
  const x = Number(s);
  return Number.isFinite(x) ? x : undefined;
}

/** A number key's own limits (not its relations to other keys); '' when it passes. */
function numberLimit(k: NumberKey, x: number, name: string): string {
  if (x === Infinity && k.infinite) return '';
  if (k.integer && !Number.isInteger(x)) return `${name} must be a whole number`;
  const low = k.above ? !(x > k.min) : !(x >= k.min);
  if (!low && x <= k.max) return '';
  if (k.min === -k.max) return `${name} is beyond ±${k.max}`;
  if (k.min === 0 && k.above) return low ? `${name} must be positive` : `${name} must be at most ${k.max}`;
  return `${name} must be from ${k.min} to ${k.max}`;
}

/** One number typed or linked as `text`, checked against the key's own limits. */
function readNumber(k: NumberKey, text: string, name: string): Read<number> {
  const t = text.trim();
  if (t === '') return { ok: false, why: `${name} is empty`, bad: [0] };
  const x = k.infinite && (t === '∞' || t === 'Infinity' || t === '+Infinity') ? Infinity : parseNumber(t);
  if (x === undefined) return { ok: false, why: `${name} is not a finite number`, bad: [0] };
  const why = numberLimit(k, x, name);
  return why ? { ok: false, why, bad: [0] } : { ok: true, value: x };
}

/** The value of a number key named in a relation (NaN when it is not one: the schema test forbids that). */
function numberAt(s: AppState, key: string): number {
  const v = key in SCHEMA ? s[key as StateKey] : undefined;
  return typeof v === 'number' ? v : NaN;
}

/**
 * Why `value` may not be key's value in the state `s`: its limits and its
 * relations to the other keys ('' when it is fine). `name` is what the
 * message calls the key.
 */
export function refusal(key: StateKey, value: unknown, s: AppState, name = SCHEMA[key].name): string {
  const k = keySpec(key);
  switch (k.kind) {
    case 'vec': {
      if (typeof value !== 'object' || value === null) return `${name} must be a vector`;
      const v = value as Vec3;
      const why: string[] = [];
      for (const c of ['x', 'y', 'z'] as const)
        if (!(Math.abs(v[c]) <= COORD_LIMIT)) why.push(`${name}.${c} is beyond ±${COORD_LIMIT}`);
      if (!why.length && k.nonZero && v.x === 0 && v.y === 0 && v.z === 0)
        why.push(`${name} must not be the zero vector`);
      return why.join('; ');
    }
    case 'number': {
      if (typeof value !== 'number') return `${name} must be a number`;
      const x = value;
      const own = numberLimit(k, x, name);
      if (own) return own;
      if (k.atLeast !== undefined) {
        const lo = numberAt(s, k.atLeast);
        if (!(x >= lo)) return `${name} must be at least ${SCHEMA[k.atLeast as StateKey].name} (${lo})`;
      }
      if (k.atMost !== undefined) {
        const hi = numberAt(s, k.atMost);
        if (!(x <= hi)) return `${name} must be at most ${SCHEMA[k.atMost as StateKey].name} (${hi})`;
      }
      return '';
    }
    case 'choice':
      return (k.options as readonly unknown[]).includes(value) ? '' : `${name} must be one of ${k.options.join(', ')}`;
    case 'flag':
      return typeof value === 'boolean' ? '' : `${name} must be 0 or 1`;
  }
}

/**
 * Reads key's value from text — a vector as its three parts (x, y, z), any
 * other key as one part — and checks it against `s`. Never throws.
 */
export function readKey<K extends StateKey>(
  key: K,
  parts: readonly string[],
  s: AppState,
  name: string = SCHEMA[key].name,
): Read<AppState[K]> {
  const k = keySpec(key);
  const refuse = (why: string, bad: readonly number[] = []): Read<AppState[K]> => ({ ok: false, why, bad });
  let value: unknown;
  switch (k.kind) {
    case 'vec': {
      if (parts.length !== 3) return refuse(`${name} needs three comma-separated numbers`);
      const xyz: number[] = [];
      const why: string[] = [];
      const bad: number[] = [];
      (['x', 'y', 'z'] as const).forEach((c, i) => {
        const r = readNumber(COORDINATE, parts[i], `${name}.${c}`);
        if (r.ok) xyz.push(r.value);
        else {
          why.push(r.why);
          bad.push(i);
        }
      });
      if (why.length) return refuse(why.join('; '), bad);
      value = { x: xyz[0], y: xyz[1], z: xyz[2] };
      break;
    }
    case 'number': {
      if (parts.length !== 1) return refuse(`${name} is one number`);
      const r = readNumber(k, parts[0], name);
      if (!r.ok) return r;
      value = r.value;
      break;
    }
    case 'choice': {
      const text = parts.join(',');
      const found = (k.options as readonly (string | number)[]).find((o) => String(o) === text);
      if (found === undefined) return refuse(`${name} must be one of ${k.options.join(', ')}`, [0]);
      value = found;
      break;
    }
    case 'flag': {
      const text = parts.join(',');
      if (text !== '0' && text !== '1') return refuse(`${name} must be 0 or 1`, [0]);
      value = text === '1';
      break;
    }
  }
  const why = refusal(key, value, s, name);
  if (why) return refuse(why);
  // The row's kind decided the value's type above; TypeScript cannot follow a key to its row's kind.
  return { ok: true, value: value as AppState[K] };
}

/** Writes a value into the state, copying a vector into the state's own object (no allocation). */
export function putValue<K extends StateKey>(s: AppState, key: K, value: AppState[K]): void {
  const to: unknown = s[key];
  if (typeof to === 'object' && to !== null) {
    const [p, v] = [to as Vec3, value as Vec3];
    p.x = v.x;
    p.y = v.y;
    p.z = v.z;
  } else s[key] = value;
}

/**
 * Sets key from text (a control, the value editor, a link) when it passes its
 * checks; returns why not otherwise, leaving the state as it was.
 */
export function setFromText(s: AppState, key: StateKey, parts: readonly string[], name?: string): string {
  const r = readKey(key, parts, s, name);
  if (!r.ok) return r.why;
  putValue(s, key, r.value);
  return '';
}

/** A key's value as the URL writes it. */
export function formatValue(key: StateKey, value: AppState[StateKey]): string {
  const k = keySpec(key);
  if (k.kind === 'vec') {
    const v = value as Vec3;
    return `${v.x},${v.y},${v.z}`;
  }
  if (k.kind === 'flag') return value ? '1' : '0';
  return String(value);
}

/** Is the state's value of key its default (vectors compared by coordinates)? */
export function isDefault(s: AppState, key: StateKey): boolean {
  const v = s[key];
  const d = SCHEMA[key].default;
  if (typeof v === 'object') {
    const dv = d as Vec3;
    return v.x === dv.x && v.y === dv.y && v.z === dv.z;
  }
  return v === d;
}

/** The opening scene: every key at its default (fresh vector objects). */
export function defaultState(): AppState {
  const s: Partial<Record<StateKey, unknown>> = {};
  for (const key of STATE_KEYS) {
    const d = SCHEMA[key].default;
    s[key] = typeof d === 'object' ? { ...d } : d;
  }
  // Every key was filled from its row, with its row's type.
  return s as AppState;
}

/** Copies every field of `from` into `to`, keeping `to`'s vector objects (no allocation). */
export function assignState(to: AppState, from: AppState): void {
  for (const key of STATE_KEYS) putValue(to, key, from[key]);
}
