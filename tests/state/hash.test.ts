// URL hash state: round trips, defaults for what is missing, notices for what
// is bad, and hostile text that never becomes anything but a notice.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { parseHash, parseNumber, toHash } from '../../src/state/hash';
import { defaultState } from '../../src/state/state';

describe('parseHash', () => {
  test('an empty hash is the default state, with no notices', () => {
    expect(parseHash('')).toEqual({ state: defaultState(), notices: [] });
  });
  test('a subset of keys sets those and keeps the rest', () => {
    const { state, notices } = parseHash('#e=0,0,5&d=0,0,-1&radius=2.5&sphereMethod=textbook');
    expect(notices).toEqual([]);
    expect(state.e).toEqual({ x: 0, y: 0, z: 5 });
    expect(state.d).toEqual({ x: 0, y: 0, z: -1 });
    expect(state.radius).toBe(2.5);
    expect(state.sphereMethod).toBe('textbook');
    expect(state.a).toEqual(defaultState().a);
  });
  test.each([
    ['e=1,2', /e=/],
    ['d=0,0,0', /direction/],
    ['radius=-1', /positive radius/],
    ['radius=Infinity', /positive radius/],
    ['e=1,2,NaN', /three comma-separated/],
    ['e=0x10,0,0', /three comma-separated/],
    ['sphereMethod=magic', /one of textbook/],
    ['digits=40', /3 to 17/],
    ['view=everything', /one of both/],
    ['tMin=1e9', /within ±/],
    ['tMin=abc', /within ±/],
  ])('bad value %s falls back to the default with a notice', (hash, why) => {
    const { state, notices } = parseHash(hash);
    expect(notices).toHaveLength(1);
    expect(notices[0]).toMatch(why);
    const def = defaultState();
    expect(state.e).toEqual(def.e);
    expect(state.radius).toBe(def.radius);
    expect(state.sphereMethod).toBe(def.sphereMethod);
  });
  test('tMin: read, written only when set, and round-trips exactly', () => {
    const { state, notices } = parseHash('#tMin=1e-9');
    expect(notices).toEqual([]);
    expect(state.tMin).toBe(1e-9);
    expect(toHash(state)).toMatch(/&tMin=1e-9(&|$)/);
    expect(parseHash(toHash(state)).state.tMin).toBe(1e-9);
    expect(toHash(defaultState())).not.toMatch(/tMin/);
  });
  test('an unknown key is ignored with a notice; a repeated key keeps the first', () => {
    const { state, notices } = parseHash('zoom=3&radius=2&radius=3');
    expect(state.radius).toBe(2);
    expect(notices.join(' ')).toMatch(/not one raylab knows/);
    expect(notices.join(' ')).toMatch(/more than once/);
  });
  test('toHash → parseHash round-trips every number exactly', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 19, maxLength: 19 }), (xs) => {
        const s = defaultState();
        const pts = [s.e, s.d, s.center, s.a, s.b, s.c];
        pts.forEach((p, i) => Object.assign(p, { x: xs[3 * i] + 0, y: xs[3 * i + 1] + 0, z: xs[3 * i + 2] + 0 }));
        if (s.d.x === 0 && s.d.y === 0 && s.d.z === 0) return;
        s.radius = Math.abs(xs[18]) / 2 + 1e-3;
        const back = parseHash(toHash(s));
        expect(back.notices).toEqual([]);
        expect(back.state).toEqual(s);
      }),
      { seed: 41, numRuns: 300 },
    );
  });
  test('hostile strings never throw and only ever produce notices', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 300 }), (junk) => {
        const r = parseHash(junk);
        expect(Number.isFinite(r.state.radius)).toBe(true);
        for (const n of r.notices) expect(typeof n).toBe('string');
      }),
      { seed: 42, numRuns: 2000 },
    );
    const r = parseHash('#e=<img src=x onerror=alert(1)>&<script>=1');
    expect(r.state.e).toEqual(defaultState().e);
    expect(r.notices).toHaveLength(2);
  });
});

test('parseNumber is strict', () => {
  expect(['1', '-2.5', '.5', '1e3', ' 7 '].map(parseNumber)).toEqual([1, -2.5, 0.5, 1000, 7]);
  expect(['', 'abc', '1,5', 'Infinity', '1e999', '0x1f', '--1'].map(parseNumber)).toEqual(Array(7).fill(undefined));
});
