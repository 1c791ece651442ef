// How the 3D view frames each scene (src/state/framing.ts): every preset in
// one view; the hard cases at extreme scale in an inset (far) or with the
// sphere as its tangent plane (huge); grid squares as powers of ten; d drawn
// longer only when it would be invisible.
import { describe, expect, test } from 'vitest';
import { computeFraming, createFraming, gridCell, SCALE_GAP } from '../../src/state/framing';
import { computeModel, createModel } from '../../src/state/model';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../../src/state/presets';
import { defaultState, type AppState } from '../../src/state/state';

const hard = (id: string): AppState => {
  const s = defaultState();
  applyHardCase(
    s,
    HARD_CASES.find((c) => c.id === id)!,
  );
  return s;
};
const framing = (s: AppState) => computeModel(s, createModel()).framing;

describe('regimes', () => {
  test.each(PRESETS.map((p) => p.id))('preset %s fits one view, d drawn at its length', (id) => {
    const s = defaultState();
    applyPreset(
      s,
      PRESETS.find((p) => p.id === id)!,
    );
    const f = framing(s);
    expect(f.regime).toBe('one');
    expect(f.dScale).toBe(1);
    expect(f.mainCell).toBe(1);
  });

  test('the opening scene: one view, grid squares of 1', () => {
    const f = framing(defaultState());
    expect([f.regime, f.mainCell, f.dScale]).toEqual(['one', 1, 1]);
  });

  test.each([
    ['hc-tiny-far-32', 'far'],
    ['hc-tiny-far-64', 'far'],
    ['hc-sliver', 'far'],
    ['hc-huge-near', 'huge'],
    ['hc-grazing', 'one'],
    ['hc-offset-32', 'one'],
    ['hc-surface-spawn', 'one'],
    ['hc-inside', 'one'],
    ['hc-behind', 'one'],
    ['hc-scaled-d', 'one'],
    ['hc-near-edge', 'one'],
    ['hc-parallel', 'one'],
    ['hc-tri-offset-32', 'one'],
  ])('%s: %s', (id, regime) => {
    expect(framing(hard(id)).regime).toBe(regime);
  });

  test('every hard case has a regime (none left out of the table above)', () => {
    expect(HARD_CASES.length).toBe(13);
  });
});

describe('the views', () => {
  test('tiny far sphere (float32): the main view is the sphere, 10⁻² squares; the inset is e, squares of 1; 10³ apart', () => {
    const f = framing(hard('hc-tiny-far-32'));
    // R = 0.01 at (0, 0, 1000), e at the origin, d = (0, 0, 1).
    expect(f.main).toEqual({ x: 0, y: 0, z: 1000 });
    expect(f.mainSize).toBeCloseTo(2.5 * 0.02, 12);
    expect(f.mainCell).toBe(0.01);
    expect(f.nearCell).toBe(1);
    expect(f.distance).toBe(1000);
    expect(f.closest).toEqual({ x: 0, y: 0, z: 1000 });
    // The inset shows e and e + d: its size is 2|d|.
    expect(f.nearSize).toBe(2);
    expect(f.dScale).toBe(1);
    expect(f.distance).toBeGreaterThan(SCALE_GAP * f.primSize);
  });

  test('huge sphere close by: e and the hit in view, 10⁻³ squares, the tangent plane at the view', () => {
    const f = framing(hard('hc-huge-near'));
    // e is 10⁻³ above a sphere of radius 10⁸; d = (0.6, 0, −0.8) meets it at t ≈ 1.25·10⁻³.
    expect(f.regime).toBe('huge');
    expect(f.mainSize).toBeCloseTo(4 * 1.25e-3, 6);
    expect(f.mainCell).toBe(1e-3);
    expect(f.patchNormal.z).toBeCloseTo(1, 12);
    expect(f.patch.z).toBeCloseTo(0, 6);
    // d (length 1) drawn at half the view: 10³× shorter, about.
    expect(f.dScale * 1).toBeCloseTo(f.mainSize / 2, 12);
  });

  test('|d| = 10⁻¹⁶⁰: one view, d drawn long enough to see (the tip handle sits there)', () => {
    const f = framing(hard('hc-scaled-d'));
    expect(f.regime).toBe('one');
    expect(f.dScale).toBeGreaterThan(1e159);
    expect(1e-160 * f.dScale).toBeGreaterThan(0.1);
  });
});

test('grid squares are powers of ten, a fifth of the view', () => {
  expect(gridCell(5)).toBe(1);
  expect(gridCell(12)).toBe(1);
  expect(gridCell(0.05)).toBe(0.01);
  expect(gridCell(5e8)).toBe(1e8);
  expect(gridCell(0)).toBe(1);
  expect(gridCell(NaN)).toBe(1);
});

test('the framing is refilled in place, not allocated', () => {
  const f = createFraming();
  const main = f.main;
  computeFraming(hard('hc-tiny-far-32'), NaN, f);
  computeFraming(defaultState(), NaN, f);
  expect(f.main).toBe(main);
  expect(f.regime).toBe('one');
});
