// ulpDistance and ulpDistance32 (src/math/ulp.ts), by hand: how every error
// in the tests and the report is measured.
import { describe, expect, test } from 'vitest';
import { ulpDistance, ulpDistance32 } from '../../src/math';

const MIN = Number.MIN_VALUE; // 2⁻¹⁰⁷⁴, the smallest subnormal double
const MIN32 = 2 ** -149; // the smallest subnormal float32

describe('ulpDistance (doubles)', () => {
  test.each([
    [1, 1, 0],
    [1, 1 + 2 ** -52, 1], // the ulp above 1 is 2⁻⁵²
    [1, 1 - 2 ** -53, 1], // below 1 it is 2⁻⁵³
    [1, 2, 2 ** 52], // a binade holds 2⁵² doubles
    [-1, -1 - 2 ** -52, 1],
    [-2, -1, 2 ** 52],
    [0, -0, 0], // ±0 are one point
    [-0, 0, 0],
    [0, MIN, 1],
    [-0, MIN, 1],
    [MIN, -MIN, 2], // across zero: −MIN, ±0, MIN
    [-1, 1, 2 * 0x3ff0000000000000],
    [Number.MAX_VALUE, Infinity, NaN],
    [Infinity, Infinity, 0],
    [-Infinity, -Infinity, 0],
    [Infinity, -Infinity, NaN],
    [Infinity, 1, NaN],
    [1, Infinity, NaN],
    [NaN, NaN, NaN],
    [NaN, 1, NaN],
    [1, NaN, NaN],
  ])('(%s, %s) = %s', (a, b, d) => {
    expect(ulpDistance(a, b)).toBe(d);
    expect(ulpDistance(b, a)).toBe(d);
  });
});

describe('ulpDistance32 (float32, after rounding both)', () => {
  test.each([
    [1, 1, 0],
    [1, 1 + 2 ** -23, 1],
    [1, 1 - 2 ** -24, 1],
    [1, 1 + 2 ** -30, 0], // rounds to 1 in float32
    [1, 2, 2 ** 23],
    [-1, -1 - 2 ** -23, 1],
    [-2, -1, 2 ** 23],
    [0, -0, 0],
    [MIN32, -MIN32, 2],
    [-0, MIN32, 1],
    [-1, 1, 2 * 0x3f800000],
    [3.5e38, 1, NaN], // beyond float32: rounds to ∞
    [3.5e38, 3.6e38, 0], // both round to +∞
    [Infinity, -Infinity, NaN],
    [NaN, NaN, NaN],
    [1, NaN, NaN],
  ])('(%s, %s) = %s', (a, b, d) => {
    expect(ulpDistance32(a, b)).toBe(d);
    expect(ulpDistance32(b, a)).toBe(d);
  });
});
