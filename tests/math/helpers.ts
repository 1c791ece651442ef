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
