// URL hash state: defaults for what is missing, exact round trips, and any
// text at all giving only notices of the known forms, with nothing set that
// the link did not name. (Each key's limits: schema.test.ts.)
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { parseHash, toHash } from '../../src/state/hash';
import { defaultState, keySpec, parseNumber, STATE_KEYS } from '../../src/state/state';

describe('parseHash', () => {
  test('an empty hash is the default state, with no notices', () => {
    expect(parseHash('')).toEqual({ state: defaultState(), notices: [] });
    expect(parseHash('#')).toEqual({ state: defaultState(), notices: [] });
  });

  test('a subset of keys sets those and keeps the rest', () => {
    const { state, notices } = parseHash('#e=0,0,5&d=0,0,-1&radius=2.5&sphereMethod=textbook&cull=1');
    expect(notices).toEqual([]);
    expect(state).toEqual({
      ...defaultState(),
      e: { x: 0, y: 0, z: 5 },
      d: { x: 0, y: 0, z: -1 },
      radius: 2.5,
      sphereMethod: 'textbook',
      cullBackfaces: true,
    });
  });

  test('an unknown key is ignored with a notice; a repeated key keeps the first', () => {
    const { state, notices } = parseHash('zoom=3&radius=2&radius=3');
    expect(state).toEqual({ ...defaultState(), radius: 2 });
    expect(notices).toEqual([
      'The link\'s key "zoom" is not one raylab knows; it is ignored.',
      '"radius" appears more than once in the link; the first value is used.',
    ]);
  });

  test('toHash → parseHash round-trips every number exactly', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -1e9, max: 1e9, noNaN: true }), { minLength: 21, maxLength: 21 }), (xs) => {
        const s = defaultState();
        const pts = [s.e, s.d, s.center, s.a, s.b, s.c];
        pts.forEach((p, i) => Object.assign(p, { x: xs[3 * i] + 0, y: xs[3 * i + 1] + 0, z: xs[3 * i + 2] + 0 }));
        if (s.d.x === 0 && s.d.y === 0 && s.d.z === 0) return;
        s.radius = Math.abs(xs[18]) / 2 + 1e-3;
        s.tMin = Math.min(xs[19], xs[20]) + 0;
        s.tMax = Math.max(xs[19], xs[20]) + 0;
        const back = parseHash(toHash(s));
        expect(back.notices).toEqual([]);
        expect(back.state).toEqual(s);
      }),
      { seed: 41, numRuns: 300 },
    );
  });

  test('any text gives only notices of the known forms, and sets nothing the link did not name', () => {
    const forms = [
      /^The link's key ".*" is not one raylab knows; it is ignored\.$/s,
      /^".*" appears more than once in the link; the first value is used\.$/s,
      /^The value of “.*” is too long; its default is used\.$/s,
      /^[a-zA-Z]+=".*" is refused: .+; the default is used\.$/s,
    ];
    const junk = fc.oneof(
      fc.string({ maxLength: 300 }),
      // key=value pairs with real keys and hostile values
      fc
        .array(fc.tuple(fc.constantFrom(...STATE_KEYS.map((k) => keySpec(k).url ?? k), 'x'), fc.string()), {
          maxLength: 6,
        })
        .map((kv) => '#' + kv.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&')),
    );
    fc.assert(
      fc.property(junk, (text) => {
        const { state, notices } = parseHash(text);
        for (const n of notices)
          expect(
            forms.some((f) => f.test(n)),
            n,
          ).toBe(true);
        // quoted text is printable ASCII: no control characters, no bidirectional overrides
        for (const n of notices)
          expect([...n].every((ch) => ch >= ' ' && ch !== '\u007f' && !/[\u0080-\u009f\u202a-\u202e]/.test(ch))).toBe(
            true,
          );
        const named = new URLSearchParams(text.startsWith('#') ? text.slice(1) : text);
        const def = defaultState();
        for (const k of STATE_KEYS)
          if (!named.has(keySpec(k).url ?? k)) expect(state[k], `${k} from ${JSON.stringify(text)}`).toEqual(def[k]);
      }),
      { seed: 42, numRuns: 2000 },
    );
  });
});

test('parseNumber is strict', () => {
  expect(['1', '-2.5', '.5', '1e3', ' 7 '].map(parseNumber)).toEqual([1, -2.5, 0.5, 1000, 7]);
  expect(['', 'abc', '1,5', 'Infinity', '1e999', '0x1f', '--1'].map(parseNumber)).toEqual(Array(7).fill(undefined));
});
