// validate.ts directly: the reason codes and the range, at their edges (each
// test guards a line a mutation run showed unheld: docs/mutation.md).
import { describe, expect, test } from 'vitest';
import { sphereInputCode32, triangleInputCode32 } from '../../src/math/float32';
import {
  DD_RANGE,
  F32_RANGE,
  NOT_FINITE,
  OK,
  resolveRange,
  sphereInputCode,
  ZERO_DIRECTION,
} from '../../src/math/validate';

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

describe('float32 input (float32.ts): the reason a rounded input is refused', () => {
  // ray (e, d) and sphere (c, R) packed as the kernels read them
  const sphere32 = (e: number[], d: number[], R = 1) =>
    sphereInputCode32(Float64Array.from([...e, ...d]), 0, Float64Array.from([0, 0, 5, R]), 0);
  const tri32 = (e: number[], d: number[]) =>
    triangleInputCode32(Float64Array.from([...e, ...d]), 0, Float64Array.from([0, 0, 5, 1, 0, 5, 0, 1, 5]), 0);
  test('NaN or ±∞ as given is not finite, in the ray or in the primitive', () => {
    expect(sphere32([NaN, 0, 0], [0, 0, 1])).toBe(NOT_FINITE);
    expect(sphere32([0, 0, 0], [0, 0, Infinity])).toBe(NOT_FINITE);
    expect(sphere32([0, 0, 0], [0, 0, 1], NaN)).toBe(NOT_FINITE);
    expect(tri32([0, 0, 0], [0, -Infinity, 1])).toBe(NOT_FINITE);
    expect(
      triangleInputCode32(
        Float64Array.from([0, 0, 0, 0, 0, 1]),
        0,
        Float64Array.from([0, 0, 5, 1, 0, 5, 0, NaN, 5]),
        0,
      ),
    ).toBe(NOT_FINITE);
  });
  test('a finite double beyond float32 (1e39 rounds to ∞) is out of float32 range, not "not finite"', () => {
    expect(sphere32([1e39, 0, 0], [0, 0, 1])).toBe(F32_RANGE);
    expect(sphere32([0, 0, 0], [0, 0, 1], 1e39)).toBe(F32_RANGE);
    expect(tri32([0, 0, 0], [0, 1e39, 1])).toBe(F32_RANGE);
  });
  test('d that rounds to 0 in float32 is a zero direction; d·d past float32 is out of range', () => {
    expect(sphere32([0, 0, 0], [1e-50, 0, 0])).toBe(ZERO_DIRECTION);
    expect(tri32([0, 0, 0], [0, 1e-50, 0])).toBe(ZERO_DIRECTION);
    expect(sphere32([0, 0, 0], [1e20, 0, 0])).toBe(F32_RANGE); // (1e20)² = 1e40 > 3.4e38
    expect(sphere32([0, 0, 0], [0, 0, 1])).toBe(OK);
    expect(tri32([0, 0, 0], [0, 0, 1])).toBe(OK);
  });
});
