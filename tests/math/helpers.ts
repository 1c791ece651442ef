// Shared test helpers: vector builders and ulp distances.
import type { Ray, Sphere, Triangle, Vec3 } from '../../src/math';

export const v = (x: number, y: number, z: number): Vec3 => ({ x, y, z });
export const ray = (e: Vec3, d: Vec3): Ray => ({ origin: e, direction: d });
export const sphere = (center: Vec3, radius: number): Sphere => ({ center, radius });
export const tri = (a: Vec3, b: Vec3, c: Vec3): Triangle => ({ a, b, c });

const F = new Float64Array(1);
const I = new BigInt64Array(F.buffer);

/** Position of a double on the line of doubles (monotonic, ±0 both 0). */
function ordinal(x: number): bigint {
  F[0] = x;
  const i = I[0];
  return i < 0n ? -(i & 0x7fffffffffffffffn) : i;
}

/** Distance in units in the last place between two finite doubles (NaN if either is not). */
export function ulps(a: number, b: number): number {
  if (!Number.isFinite(a) || !Number.isFinite(b)) return a === b ? 0 : NaN;
  const d = ordinal(a) - ordinal(b);
  return Number(d < 0n ? -d : d);
}

/** Inputs as a string for failure messages. */
export const show = (x: unknown): string => JSON.stringify(x);

// Error-free transformations for the tests that restate robust's bounds
// (written as the kernels' comments state them: Knuth's TwoSum, Veltkamp's
// split, Dekker's TwoProduct).
/** a + b = s + e exactly (TwoSum). */
export const twoSum = (a: number, b: number): [number, number] => {
  const s = a + b,
    w = s - a;
  return [s, a - (s - w) + (b - w)];
};
/** a = hi + lo with 26-bit halves (Veltkamp's split, 2²⁷ + 1). */
export const split = (a: number): [number, number] => {
  const z = 134217729 * a,
    h = z - (z - a);
  return [h, a - h];
};
/** a·b = p + e exactly (Dekker's TwoProduct). */
export const twoProd = (a: number, b: number): [number, number] => {
  const p = a * b;
  const [ah, al] = split(a),
    [bh, bl] = split(b);
  return [p, al * bl - (p - ah * bh - al * bh - ah * bl)];
};
/**
 * The shift that makes the benchmark scene's fixed-point coordinates full
 * doubles: added to origins and vertices, differences such as e − c round.
 */
export const SHIFT = [1 / 3, -1 / 7, 1 / 11];
