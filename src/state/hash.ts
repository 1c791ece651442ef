// The URL hash as state: `#e=0,0,5&d=0,0,-1&radius=1&sphereMethod=textbook`.
// Any subset of keys; the rest keep their defaults. Text from the URL is only
// ever parsed as numbers or matched against fixed lists — never as HTML.
// A bad value falls back to its default with a notice; an unknown key is
// ignored (and noted, so a typo in a link is visible).

import { SPHERE_METHODS, TRIANGLE_METHODS, type Precision, type SphereMethod, type TriangleMethod } from '../math';
import { defaultState, POINT_KEYS, type AppState, type View } from './state';
import { STEPS } from './steps';

/** Longest value read from the hash (longer ones are refused, not parsed). */
const MAX_VALUE_LENGTH = 200;
/** Coordinates beyond this are refused: the scene would be unviewable. */
export const COORD_LIMIT = 1e6;

const VIEWS: readonly View[] = ['both', 'sphere', 'triangle'];
const PRECISIONS: readonly Precision[] = ['float64', 'float32'];

/** Parses one decimal number strictly (no hex, no empty, finite). */
export function parseNumber(text: string): number | undefined {
  const s = text.trim();
  if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(s)) return undefined;
  const x = Number(s);
  return Number.isFinite(x) ? x : undefined;
}

function parseVec(text: string): { x: number; y: number; z: number } | undefined {
  const parts = text.split(',');
  if (parts.length !== 3) return undefined;
  const [x, y, z] = parts.map(parseNumber);
  if (x === undefined || y === undefined || z === undefined) return undefined;
  if (Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) > COORD_LIMIT) return undefined;
  return { x, y, z };
}

/** A short, printable rendering of untrusted text for a notice. */
function quote(text: string): string {
  const clean = text.replace(/[^\x20-\x7e]/g, '?');
  return JSON.stringify(clean.length > 40 ? clean.slice(0, 40) + '…' : clean);
}

export interface ParsedHash {
  state: AppState;
  notices: string[];
}

/** State from a location hash (with or without the leading #). Never throws. */
export function parseHash(hash: string, base: AppState = defaultState()): ParsedHash {
  const state = base;
  const notices: string[] = [];
  let params: URLSearchParams;
  try {
    params = new URLSearchParams(hash.startsWith('#') ? hash.slice(1) : hash);
  } catch {
    return { state, notices: ['The link could not be read; the default scene is shown.'] };
  }
  const seen = new Set<string>();
  for (const [key, raw] of params) {
    if (seen.has(key)) {
      notices.push(`“${key}” appears more than once in the link; the first value is used.`);
      continue;
    }
    seen.add(key);
    if (raw.length > MAX_VALUE_LENGTH) {
      notices.push(`The value of “${key}” is too long; its default is used.`);
      continue;
    }
    const bad = (what: string) => notices.push(`${key}=${quote(raw)} is not ${what}; the default is used.`);
    if ((POINT_KEYS as readonly string[]).includes(key)) {
      const v = parseVec(raw);
      if (!v) bad(`three comma-separated numbers within ±${COORD_LIMIT}`);
      else if (key === 'd' && v.x === 0 && v.y === 0 && v.z === 0) bad('a direction (it is zero)');
      else Object.assign(state[key as (typeof POINT_KEYS)[number]], v);
    } else if (key === 'radius') {
      const r = parseNumber(raw);
      if (r === undefined || !(r > 0) || r > COORD_LIMIT) bad('a positive radius');
      else state.radius = r;
    } else if (key === 'sphereMethod') {
      if ((SPHERE_METHODS as readonly string[]).includes(raw)) state.sphereMethod = raw as SphereMethod;
      else bad(`one of ${SPHERE_METHODS.join(', ')}`);
    } else if (key === 'triangleMethod') {
      if ((TRIANGLE_METHODS as readonly string[]).includes(raw)) state.triangleMethod = raw as TriangleMethod;
      else bad(`one of ${TRIANGLE_METHODS.join(', ')}`);
    } else if (key === 'precision') {
      if ((PRECISIONS as readonly string[]).includes(raw)) state.precision = raw as Precision;
      else bad('float64 or float32');
    } else if (key === 'view') {
      if ((VIEWS as readonly string[]).includes(raw)) state.view = raw as View;
      else bad(`one of ${VIEWS.join(', ')}`);
    } else if (key === 'digits') {
      const n = parseNumber(raw);
      if (n === undefined || !Number.isInteger(n) || n < 3 || n > 17) bad('a whole number from 3 to 17');
      else state.digits = n;
    } else if (key === 'snap') {
      const n = parseNumber(raw);
      if (n !== 0 && n !== 0.1 && n !== 0.5) bad('0, 0.1 or 0.5');
      else state.snap = n;
    } else if (key === 'tMin') {
      const n = parseNumber(raw);
      if (n === undefined || Math.abs(n) > COORD_LIMIT) bad(`a number within ±${COORD_LIMIT}`);
      else state.tMin = n;
    } else if (key === 'cull') {
      if (raw === '1' || raw === '0') state.cullBackfaces = raw === '1';
      else bad('0 or 1');
    } else if (key === 'step') {
      const n = parseNumber(raw);
      if (n === undefined || !Number.isInteger(n) || n < 0 || n > STEPS.length)
        bad(`a step number from 0 to ${STEPS.length}`);
      else state.step = n;
    } else if (key === 'embed') {
      if (raw === '1' || raw === '0') state.embed = raw === '1';
      else bad('0 or 1');
    } else if (key === 'lecture') {
      if (raw === '1' || raw === '0') state.lecture = raw === '1';
      else bad('0 or 1');
    } else {
      notices.push(`The link's key ${quote(key)} is not one raylab knows; it is ignored.`);
    }
  }
  return { state, notices };
}

/** The state as a hash (every key, shortest round-trip numbers). */
export function toHash(s: AppState): string {
  const v = (p: { x: number; y: number; z: number }) => `${p.x},${p.y},${p.z}`;
  const parts = [
    `e=${v(s.e)}`,
    `d=${v(s.d)}`,
    `center=${v(s.center)}`,
    `radius=${s.radius}`,
    `a=${v(s.a)}`,
    `b=${v(s.b)}`,
    `c=${v(s.c)}`,
    `sphereMethod=${s.sphereMethod}`,
    `triangleMethod=${s.triangleMethod}`,
    `precision=${s.precision}`,
    `view=${s.view}`,
    `digits=${s.digits}`,
  ];
  if (s.snap) parts.push(`snap=${s.snap}`);
  if (s.cullBackfaces) parts.push('cull=1');
  if (s.tMin) parts.push(`tMin=${s.tMin}`);
  if (s.step) parts.push(`step=${s.step}`);
  if (s.embed) parts.push('embed=1');
  if (s.lecture) parts.push('lecture=1');
  return '#' + parts.join('&');
}
