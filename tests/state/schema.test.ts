// The state's schema (src/state/state.ts): one table drives the defaults,
// assignState, the URL and the controls' checks. Every key round-trips
// through a link; every limit is refused with its notice and leaves the
// state as it was; a control refuses exactly what a link refuses.
import { describe, expect, test } from 'vitest';
import { parseHash, toHash } from '../../src/state/hash';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../../src/state/presets';
import {
  assignState,
  COORD_LIMIT,
  defaultState,
  keySpec,
  readKey,
  SCHEMA,
  setFromText,
  STATE_KEYS,
  type AppState,
  type StateKey,
} from '../../src/state/state';
import { STEPS } from '../../src/state/steps';

/** A valid value of key that is not its default, read from its URL text. */
function sampleText(key: StateKey): string {
  const k = keySpec(key);
  switch (k.kind) {
    case 'vec':
      return '1.5,-2,1e-9';
    case 'number':
      return String(k.integer ? k.max : k.default === 0 ? 0.25 : 7.5);
    case 'choice':
      return String(k.options.find((o) => o !== k.default));
    case 'flag':
      return '1';
  }
}
const url = (key: StateKey) => keySpec(key).url ?? key;

describe('the table', () => {
  test('the defaults are the opening scene, and its link is the one links have always had', () => {
    expect(toHash(defaultState())).toBe(
      '#e=-4,1,3&d=2,-0.5,-1&center=0,0,0&radius=1.5&a=3.5,-2.5,-2&b=6,-2.5,0&c=4.5,1,-1' +
        '&sphereMethod=stable&triangleMethod=watertight&precision=float64&view=both&digits=6',
    );
    const s = defaultState();
    expect(s.tMin).toBe(0);
    expect(s.tMax).toBe(Infinity);
    expect([s.snap, s.step, s.cullBackfaces, s.embed, s.lecture]).toEqual([0, 0, false, false, false]);
  });

  test('defaultState gives fresh vectors each time; assignState copies into the existing ones', () => {
    const a = defaultState(),
      b = defaultState();
    expect(a.e).not.toBe(b.e);
    b.e.x = 9;
    b.tMax = 3;
    b.precision = 'float32';
    const e = a.e;
    assignState(a, b);
    expect(a.e).toBe(e);
    expect(a).toEqual(b);
    expect(SCHEMA.e.default.x).toBe(-4); // the table's default is not shared with a state
  });

  test('every relation names a number key', () => {
    for (const key of STATE_KEYS) {
      const k = keySpec(key);
      if (k.kind !== 'number') continue;
      for (const other of [k.atLeast, k.atMost])
        if (other !== undefined) expect(keySpec(other as StateKey)?.kind, `${key} → ${other}`).toBe('number');
    }
  });

  test('URL names are unique', () => {
    const names = STATE_KEYS.map(url);
    expect(new Set(names).size).toBe(names.length);
  });
});

describe('every key round-trips through a link', () => {
  test.each(STATE_KEYS)('%s', (key) => {
    const text = sampleText(key);
    const { state, notices } = parseHash(`#${url(key)}=${encodeURIComponent(text)}`);
    expect(notices).toEqual([]);
    const want = defaultState();
    expect(setFromText(want, key, keySpec(key).kind === 'vec' ? text.split(',') : [text])).toBe('');
    expect(state).toEqual(want);
    expect(state[key]).not.toEqual(defaultState()[key]);
    // written to the link (it differs from the default) and read back the same
    expect(toHash(state)).toContain(`${url(key)}=${text}`);
    const back = parseHash(toHash(state));
    expect(back.notices).toEqual([]);
    expect(back.state).toEqual(state);
  });

  test('tMax: left out while +∞, written when finite, never below tMin', () => {
    expect(toHash(defaultState())).not.toMatch(/tMax/);
    const { state, notices } = parseHash('#tMin=1e-9&tMax=2.5');
    expect(notices).toEqual([]);
    expect([state.tMin, state.tMax]).toEqual([1e-9, 2.5]);
    expect(toHash(state)).toMatch(/&tMin=1e-9&tMax=2.5$/);
    // the relation is checked against the link's own tMin, whatever the order of the keys
    expect(parseHash('#tMax=1&tMin=2').notices).toEqual([
      'tMax="1" is refused: tMax must be at least tMin (2); the default is used.',
    ]);
    expect(parseHash('#tMax=1&tMin=2').state.tMax).toBe(Infinity);
  });

  test('every preset and hard case loads from its own link', () => {
    const scenes = [
      ...PRESETS.map((p) => [p.id, (s: AppState) => applyPreset(s, p)] as const),
      ...HARD_CASES.map((c) => [c.id, (s: AppState) => applyHardCase(s, c)] as const),
    ];
    for (const [id, apply] of scenes) {
      const s = defaultState();
      apply(s);
      const back = parseHash(toHash(s));
      expect(back.notices, id).toEqual([]);
      expect(back.state, id).toEqual(s);
    }
  });
});

describe('each limit is refused with its notice, and the state is left as it was', () => {
  const over = String(2 * COORD_LIMIT);
  const REFUSED: [string, string][] = [
    ['e=1,2', 'e needs three comma-separated numbers'],
    ['e=1,2,3,4', 'e needs three comma-separated numbers'],
    ['e=1,,3', 'e.y is empty'],
    ['e=1,2,NaN', 'e.z is not a finite number'],
    ['e=0x10,0,0', 'e.x is not a finite number'],
    [`center=${over},0,-${over}`, `center.x is beyond ±${COORD_LIMIT}; center.z is beyond ±${COORD_LIMIT}`],
    ['d=0,0,0', 'd must not be the zero vector'],
    ['d=0,-0,0e5', 'd must not be the zero vector'],
    ['radius=0', 'radius must be positive'],
    ['radius=-1', 'radius must be positive'],
    ['radius=Infinity', 'radius is not a finite number'],
    [`radius=${over}`, `radius must be at most ${COORD_LIMIT}`],
    ['digits=2', 'digits must be from 3 to 17'],
    ['digits=18', 'digits must be from 3 to 17'],
    ['digits=6.5', 'digits must be a whole number'],
    [`step=${STEPS.length + 1}`, `step must be from 0 to ${STEPS.length}`],
    ['step=-1', `step must be from 0 to ${STEPS.length}`],
    [`tMin=${over}`, `tMin is beyond ±${COORD_LIMIT}`],
    ['tMin=abc', 'tMin is not a finite number'],
    ['tMin=', 'tMin is empty'],
    ['tMax=-1', 'tMax must be at least tMin (0)'],
    [`tMax=${over}`, `tMax is beyond ±${COORD_LIMIT}`],
    ['sphereMethod=magic', 'sphereMethod must be one of textbook, stable, robust, exact'],
    ['triangleMethod=Cramer', 'triangleMethod must be one of cramer, moller-trumbore, watertight, robust, exact'],
    ['precision=float16', 'precision must be one of float64, float32'],
    ['view=everything', 'view must be one of both, sphere, triangle, eye'],
    ['snap=0.2', 'snap must be one of 0, 0.1, 0.5'],
    ['cull=yes', 'cull must be 0 or 1'],
    ['embed=true', 'embed must be 0 or 1'],
    ['lecture=2', 'lecture must be 0 or 1'],
    ['a=1,2,3e999', 'a.z is not a finite number'],
    ['b=-1e10,0,0', `b.x is beyond ±${COORD_LIMIT}`],
    ['c=Infinity,0,0', 'c.x is not a finite number'],
    ['eye=on', 'eye must be 0 or 1'],
    ['eyeSize=300', 'eyeSize must be one of 256, 512'],
    ['fov=180', 'fov must be from 5 to 120'],
    ['fov=4', 'fov must be from 5 to 120'],
    ['eyeAim=centre', 'eyeAim must be one of middle, sphere, triangle'],
    ['wrong=2', 'wrong must be 0 or 1'],
    ['shadows=soft', 'shadows must be one of off, raw, epsilon, offset'],
  ];
  test.each(REFUSED)('%s', (hash, why) => {
    const { state, notices } = parseHash(hash);
    const [key, raw] = hash.split(/=(.*)/s);
    expect(notices).toEqual([`${key}=${JSON.stringify(raw)} is refused: ${why}; the default is used.`]);
    expect(state).toEqual(defaultState());
  });

  test('every key has a refused value above (a new key gets a row)', () => {
    const tried = new Set(REFUSED.map(([hash]) => hash.split('=')[0]));
    expect(STATE_KEYS.map(url).filter((k) => !tried.has(k))).toEqual([]);
  });
});

describe('a control refuses what a link refuses (one check)', () => {
  test.each([
    ['radius', ['-1'], 'R', 'R must be positive'],
    ['radius', ['abc'], 'R', 'R is not a finite number'],
    ['e', ['1', '', 'x'], 'e', 'e.y is empty; e.z is not a finite number'],
    ['d', ['0', '0', '0'], 'd', 'd must not be the zero vector'],
    ['digits', ['40'], undefined, 'digits must be from 3 to 17'],
    ['tMin', ['1e-4'], undefined, ''],
    ['tMax', ['12'], undefined, ''],
  ] as [StateKey, string[], string | undefined, string][])('%s %j', (key, parts, name, why) => {
    const s = defaultState();
    const before = structuredClone(s);
    expect(setFromText(s, key, parts, name)).toBe(why);
    if (why) expect(s).toEqual(before);
    else expect(s).not.toEqual(before);
  });

  test('a relation is checked against the state as it stands', () => {
    const s = defaultState();
    expect(setFromText(s, 'tMax', ['2'])).toBe('');
    expect(setFromText(s, 'tMin', ['3'])).toBe('tMin must be at most tMax (2)');
    expect(s.tMin).toBe(0);
    expect(setFromText(s, 'tMax', ['∞'])).toBe('');
    expect(setFromText(s, 'tMin', ['3'])).toBe('');
    expect(readKey('tMax', ['2'], s)).toEqual({ ok: false, why: 'tMax must be at least tMin (3)', bad: [] });
  });

  test('the bad parts of a vector are named', () => {
    const r = readKey('center', ['1', 'x', String(2 * COORD_LIMIT)], defaultState(), 'c');
    expect(r).toEqual({
      ok: false,
      why: `c.y is not a finite number; c.z is beyond ±${COORD_LIMIT}`,
      bad: [1, 2],
    });
  });
});

describe('hostile text is only ever a notice', () => {
  const same = (s: AppState) => expect(s).toEqual(defaultState());
  test('markup in a key and in a value', () => {
    const { state, notices } = parseHash('#e=<img src=x onerror=alert(1)>&<script>=1');
    same(state);
    expect(notices).toEqual([
      'The link\'s key "<script>" is not one raylab knows; it is ignored.',
      'e="<img src=x onerror=alert(1)>" is refused: e needs three comma-separated numbers; the default is used.',
    ]);
  });
  test('a script URL, control characters and right-to-left marks are quoted as ? and cut at 40', () => {
    const { state, notices } = parseHash(
      '#radius=javascript:alert(1)&c=%E2%80%AE1,2,3&sphereMethod=%00%1b[31m&' + 'x'.repeat(60) + '=1',
    );
    same(state);
    expect(notices).toEqual([
      `The link's key "${'x'.repeat(40)}…" is not one raylab knows; it is ignored.`,
      'radius="javascript:alert(1)" is refused: radius is not a finite number; the default is used.',
      'c="?1,2,3" is refused: c.x is not a finite number; the default is used.',
      'sphereMethod="??[31m" is refused: sphereMethod must be one of textbook, stable, robust, exact; the default is used.',
    ]);
  });
  test('a value longer than 200 characters is not parsed; a repeated key keeps its first value', () => {
    const { state, notices } = parseHash(`#d=${'1,'.repeat(150)}1&radius=2&radius=3`);
    expect(notices).toEqual([
      '"radius" appears more than once in the link; the first value is used.',
      'The value of “d” is too long; its default is used.',
    ]);
    expect(state).toEqual({ ...defaultState(), radius: 2 });
  });
  test('a malformed escape is read as text, not thrown', () => {
    const { state, notices } = parseHash('#e=%E0%A4%A&radius=%');
    same(state);
    // e's bytes are an incomplete UTF-8 sequence (decoded to U+FFFD, shown as ?) and a stray %A
    expect(notices).toEqual([
      'e="?%A" is refused: e needs three comma-separated numbers; the default is used.',
      'radius="%" is refused: radius is not a finite number; the default is used.',
    ]);
  });
});
