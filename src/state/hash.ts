// The URL hash as state: `#e=0,0,5&d=0,0,-1&radius=1&sphereMethod=textbook`.
// Any subset of keys; the rest keep their defaults. Which keys exist, their
// URL names, limits and forms all come from the schema (state.ts). A bad value
// falls back to its default with a notice; an unknown key is ignored (and
// noted, so a typo in a link is visible). Nothing from the URL becomes HTML.

import {
  defaultState,
  formatValue,
  isDefault,
  keySpec,
  putValue,
  readKey,
  SCHEMA,
  STATE_KEYS,
  type AppState,
  type StateKey,
} from './state';

/** Longest value read from the hash (longer ones are refused, not parsed). */
const MAX_VALUE_LENGTH = 200;

/** A key's name in the URL. */
const urlName = (key: StateKey): string => keySpec(key).url ?? key;
const BY_URL = new Map<string, StateKey>(STATE_KEYS.map((k) => [urlName(k), k]));

/** A short, printable rendering of untrusted text for a notice. */
export function quote(text: string): string {
  const clean = text.replace(/[^\x20-\x7e]/g, '?');
  return JSON.stringify(clean.length > 40 ? clean.slice(0, 40) + '…' : clean);
}

export interface ParsedHash {
  state: AppState;
  notices: string[];
}

/**
 * State from a location hash (with or without the leading #), on top of
 * `base` (the defaults unless given). Keys are read in the schema's order, so
 * a relation (tMax ≥ tMin) is checked against the link's own values. Never throws.
 */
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
  for (const key of params.keys()) {
    if (seen.has(key)) {
      notices.push(`${quote(key)} appears more than once in the link; the first value is used.`);
      continue;
    }
    seen.add(key);
    if (!BY_URL.has(key)) notices.push(`The link's key ${quote(key)} is not one raylab knows; it is ignored.`);
  }
  for (const key of STATE_KEYS) {
    const url = urlName(key);
    const raw = params.get(url);
    if (raw === null) continue;
    if (raw.length > MAX_VALUE_LENGTH) {
      notices.push(`The value of “${url}” is too long; its default is used.`);
      continue;
    }
    const r = readKey(key, keySpec(key).kind === 'vec' ? raw.split(',') : [raw], state, url);
    if (r.ok) putValue(state, key, r.value);
    else notices.push(`${url}=${quote(raw)} is refused: ${r.why}; the default is used.`);
  }
  return { state, notices };
}

/** The state as a hash: the keys marked `always`, then every other key that differs from its default. */
export function toHash(s: AppState): string {
  const parts: string[] = [];
  for (const key of STATE_KEYS)
    if (SCHEMA[key].always || !isDefault(s, key)) parts.push(`${urlName(key)}=${formatValue(key, s[key])}`);
  return '#' + parts.join('&');
}
