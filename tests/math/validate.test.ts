// validate.ts directly: the reason codes and the range, at their edges (each
// test guards a line a mutation run showed unheld: docs/mutation.md).
import { describe, expect, test } from 'vitest';
import { DD_RANGE, OK, resolveRange, sphereInputCode } from '../../src/math/validate';

describe('resolveRange', () => {
  const out = [NaN, NaN];
  test('defaults: [0, +∞) with +∞ written as the largest double (an infinite root never hits)', () => {
    expect(resolveRange(undefined, undefined, out)).toBe(true);
    expect(out).toEqual([0, Number.MAX_VALUE]);
  });
  test('−∞ written as −(largest double); a range of one point is a range', () => {
    expect(resolveRange(-Infinity, 2, out)).toBe(true);
    expect(out).toEqual([-Number.MAX_VALUE, 2]);
    expect(resolveRange(2, 2, out)).toBe(true);
    expect(out).toEqual([2, 2]);
  });
  test('not an interval: tMin > tMax, NaN, both −∞, both +∞', () => {
    for (const [lo, hi] of [
      [3, 2],
      [NaN, 1],
      [0, NaN],
      [-Infinity, -Infinity],
      [Infinity, Infinity],
    ])
      expect(resolveRange(lo, hi, out), `${lo}, ${hi}`).toBe(false);
  });
  test('a string is not a number, even one that compares like one ("1" <= 5 in JavaScript)', () => {
    expect(resolveRange('1' as unknown as number, 5, out)).toBe(false);
    expect(resolveRange(0, '5' as unknown as number, out)).toBe(false);
  });
});

describe('sphereInputCode', () => {
  const code = (dx: number, scaleFree: boolean) => sphereInputCode(0, 0, 0, dx, 0, 0, 0, 0, 5, 1, scaleFree);
  test("d·d overflowing to ∞ is refused for the methods that form it, accepted by exact's (scale-free)", () => {
    expect(code(1e200, false)).toBe(DD_RANGE); // (1e200)² = ∞
    expect(code(1e-200, false)).toBe(DD_RANGE); // (1e-200)² underflows to 0
    expect(code(1e200, true)).toBe(OK);
    expect(code(1, false)).toBe(OK);
  });
});
