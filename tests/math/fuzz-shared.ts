// Shared by fuzz-spheres and fuzz-triangles. Fuzzing the math (fast-check, seeded): 100,000 random inputs per method
// across the full double range — subnormals, values near overflow (1e±300),
// NaN and ±Infinity, zero and tiny directions, degenerate triangles. Nothing
// throws; every field is a number; t0 ≤ t1 when both exist; a hit has a
// finite t in [tMin, tMax]; bad input never hits; and the verdict agrees with
// `exact` wherever the method's stated bound says it must.
import fc from 'fast-check';
import { expect } from 'vitest';
import type { SphereMethod, SphereTrace, TriangleTrace } from '../../src/math';

export const RUNS = Number(process.env.FUZZ_RUNS ?? 100_000);
export const u = 2 ** -53;
const gamma = (n: number) => (n * u) / (1 - n * u);

const special = fc.constantFrom(
  0,
  -0,
  1,
  -1,
  0.5,
  2,
  NaN,
  Infinity,
  -Infinity,
  Number.MIN_VALUE,
  -Number.MIN_VALUE,
  2 ** -1022,
  Number.MAX_VALUE,
  -Number.MAX_VALUE,
  1e300,
  -1e300,
  1e-300,
  -1e-300,
  1e150,
  1e-150,
  1e-320,
);
export const anyDouble = fc.oneof(
  { weight: 4, arbitrary: fc.double() },
  { weight: 2, arbitrary: special },
  { weight: 3, arbitrary: fc.integer({ min: -20, max: 20 }) },
  { weight: 3, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
);
export const anyVec = fc.tuple(anyDouble, anyDouble, anyDouble);
export const range = fc.oneof(
  { weight: 6, arbitrary: fc.constant<[number | undefined, number | undefined]>([undefined, undefined]) },
  { weight: 2, arbitrary: fc.tuple(anyDouble, anyDouble) as fc.Arbitrary<[number | undefined, number | undefined]> },
  { weight: 2, arbitrary: fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.constant(undefined)) },
);

export function checkSphereShape(t: SphereTrace, tMin: number, tMax: number, msg: string) {
  for (const k of ['A', 'B', 'C', 'discriminant', 't0', 't1', 'perpDistance', 't'] as const)
    expect(typeof t[k], `${k} ${msg}`).toBe('number');
  for (const v of [t.point, t.normal]) for (const c of [v.x, v.y, v.z]) expect(typeof c).toBe('number');
  expect(typeof t.hit).toBe('boolean');
  if (!Number.isNaN(t.t0) && !Number.isNaN(t.t1)) expect(t.t0 <= t.t1, `t0 ≤ t1 ${msg}`).toBe(true);
  if (t.hit) {
    expect(Number.isFinite(t.t), `finite t ${msg}`).toBe(true);
    expect(t.t >= tMin && t.t <= tMax, `t in range ${msg}`).toBe(true);
    expect(t.invalid, msg).toBeUndefined();
  } else expect(t.t, msg).toBeNaN();
}

export function checkTriangleShape(t: TriangleTrace, tMin: number, tMax: number, msg: string) {
  for (const k of ['t', 'beta', 'gamma', 'alpha', 'tPlane', 'det', 'M', 'a', 'l'] as const)
    expect(typeof t[k], `${k} ${msg}`).toBe('number');
  for (const v of [t.point, t.normal]) for (const c of [v.x, v.y, v.z]) expect(typeof c).toBe('number');
  if (t.hit) {
    expect(Number.isFinite(t.t), `finite t ${msg}`).toBe(true);
    expect(t.t >= tMin && t.t <= tMax, `t in range ${msg}`).toBe(true);
    expect(t.invalid, msg).toBeUndefined();
    expect(t.beta >= 0 || t.method === 'watertight', msg).toBe(true);
  } else expect(t.t, msg).toBeNaN();
}

/** Magnitudes where the methods' relative error bounds hold (no under- or overflow). */
const tame = (...xs: number[]) => xs.every((x) => x === 0 || (Math.abs(x) > 1e-100 && Math.abs(x) < 1e100));

/**
 * Does the method's stated bound certify its verdict here? textbook: its
 * discriminant is within γ(16)·(B² + 4A(|f|² + R²)); stable: |l| within
 * γ(24)·(|f| + R) of the true distance. Either way the roots must also be
 * clear of tMin and tMax.
 */
export function sphereCertified(
  method: SphereMethod,
  t: SphereTrace,
  ex: SphereTrace,
  e: number[],
  c: number[],
  R: number,
  lo: number,
  hi: number,
) {
  if (t.invalid !== undefined || ex.invalid !== undefined) return false;
  const f = Math.hypot(e[0] - c[0], e[1] - c[1], e[2] - c[2]);
  if (!tame(t.A, t.B, t.C, f, R) || !Number.isFinite(f)) return false;
  const clear = (x: number) =>
    !Number.isFinite(x) ||
    (Math.abs(x - lo) > 1e-6 * (1 + Math.abs(x)) && (hi === Infinity || Math.abs(x - hi) > 1e-6 * (1 + Math.abs(x))));
  if (!(clear(ex.t0) && clear(ex.t1))) return false;
  if (method === 'textbook') return Math.abs(t.discriminant) > gamma(16) * (t.B * t.B + 4 * t.A * (f * f + R * R));
  return Math.abs(R - t.perpDistance) > gamma(24) * (f + R);
}
