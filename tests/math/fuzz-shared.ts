// Shared by fuzz-spheres and fuzz-triangles: fuzzing the math (fast-check,
// seeded) across the full double range — subnormals, values near overflow
// (1e±300), NaN and ±Infinity, zero and tiny directions, degenerate
// triangles, tMin/tMax, culling, robust's maxUlps. What each input is held to
// (the contract of types.ts):
// - `invalid` is exactly the validation predicate's reason (validate.ts, as
//   the trace applies it for the method), and invalid input never hits and
//   leaves every number NaN;
// - a hit has a finite t in [tMin, tMax] that is one of the method's roots
//   (or its tPlane), the point is e + t·d and the normal (p − c)/R as the
//   contract defines them; a miss has t, point and normal NaN;
// - t0 ≤ t1 whenever both are numbers; A ≥ 0, and on inputs whose
//   magnitudes keep every product finite (|x| ≤ 1e60) each of A, B, C, the
//   discriminant and the distance is a real number, not NaN (cramer's M with
//   |x| ≤ 1e100);
// - robust: decidedBy names a tier on valid input; a hit's tBound ≥ 0 with
//   tBoundUlps ≤ maxUlps, NaN otherwise and for every other method;
// - the verdict agrees with `exact` wherever the method's stated bound
//   certifies it (robust: everywhere, with the exact root within tBound).
//
// RAYLAB_FUZZ sets the number of inputs per method (default 100,000; e.g.
// RAYLAB_FUZZ=1000 for a mutation-testing run's fast profile).
import fc from 'fast-check';
import { expect } from 'vitest';
import { REASONS, type SphereMethod, type SphereTrace, type TriangleMethod, type TriangleTrace } from '../../src/math';
import { triangleDegenerateExact } from '../../src/math/exact';
import { BAD_RANGE, DEGENERATE, OK, resolveRange, sphereInputCode, triangleInputCode } from '../../src/math/validate';

export const RUNS = Number(process.env.RAYLAB_FUZZ ?? 100_000);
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
/** robust's maxUlps: the curve's points, and any number ≥ 1. */
export const anyMaxUlps = fc.oneof(
  fc.constantFrom(1, 4, 16, 64, Infinity),
  fc.double({ min: 1, max: 1000, noNaN: true }),
);

/** Every coordinate within ±1e100 (or 0 beyond ±1e-100): products of a few stay finite and normal. */
export const tame = (xs: number[]) => xs.every((x) => x === 0 || (Math.abs(x) > 1e-100 && Math.abs(x) < 1e100));

/** Every input within ±1e60 (or 0 beyond ±1e-60): polynomials of degree 4 in them stay finite. */
const moderate = (xs: number[]) => xs.every((x) => x === 0 || (Math.abs(x) > 1e-60 && Math.abs(x) < 1e60));

const RANGE_REASON = REASONS[BAD_RANGE];
const reason = (code: number) => (code === OK ? undefined : REASONS[code]);

/** The reason the trace must give (validate.ts, as traceSphere applies it), or undefined. */
export function sphereInvalid(
  method: SphereMethod,
  e: number[],
  d: number[],
  c: number[],
  R: number,
  lo?: number,
  hi?: number,
) {
  if (!resolveRange(lo, hi, [0, 0])) return RANGE_REASON;
  const scaleFree = method === 'exact' || method === 'robust';
  return reason(sphereInputCode(e[0], e[1], e[2], d[0], d[1], d[2], c[0], c[1], c[2], R, scaleFree));
}

export function triangleInvalid(
  method: TriangleMethod,
  e: number[],
  d: number[],
  a: number[],
  b: number[],
  c: number[],
  lo?: number,
  hi?: number,
) {
  if (!resolveRange(lo, hi, [0, 0])) return RANGE_REASON;
  const exactly = method === 'exact' || method === 'robust';
  const xs = [...e, ...d, ...a, ...b, ...c] as [
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
  ];
  let code = triangleInputCode(...xs, !exactly);
  if (
    code === OK &&
    exactly &&
    triangleDegenerateExact(
      ...(xs.slice(6) as [number, number, number, number, number, number, number, number, number]),
    )
  )
    code = DEGENERATE;
  return reason(code);
}

const isNum = (x: number) => !Number.isNaN(x);

/** The sphere trace's contract (see the top of this file). */
export function checkSphere(
  t: SphereTrace,
  method: SphereMethod,
  e: number[],
  d: number[],
  c: number[],
  R: number,
  lo: number | undefined,
  hi: number | undefined,
  maxUlps: number,
  msg: string,
) {
  const tMin = lo ?? 0,
    tMax = hi ?? Infinity;
  const why = sphereInvalid(method, e, d, c, R, lo, hi);
  expect(t.invalid, `invalid ${msg}`).toBe(why);
  expect(t.method, msg).toBe(method);
  const nums = [t.A, t.B, t.C, t.discriminant, t.t0, t.t1, t.perpDistance];
  if (why !== undefined) {
    expect(t.hit, msg).toBe(false);
    for (const x of [...nums, t.t, t.tBound, t.tBoundUlps, t.point.x, t.normal.z]) expect(x, msg).toBeNaN();
    expect(t.root, msg).toBe(-1);
    expect(t.decidedBy, msg).toBeUndefined();
    return;
  }
  expect(t.A >= 0, `A ≥ 0 ${msg}`).toBe(true);
  // Δ is of degree 4: with every input within ±1e60 no product overflows.
  if (moderate([...e, ...d, ...c, R])) {
    for (const x of [t.A, t.B, t.C, t.discriminant]) expect(Number.isFinite(x), `A, B, C, Δ real ${msg}`).toBe(true);
    if (method !== 'textbook') expect(t.perpDistance >= 0, `|l| ≥ 0 ${msg}`).toBe(true);
  }
  if (method === 'textbook') expect(t.perpDistance, msg).toBeNaN();
  if (isNum(t.t0) && isNum(t.t1)) expect(t.t0 <= t.t1, `t0 ≤ t1 ${msg}`).toBe(true);
  expect(t.originInside, msg).toBe(t.C < 0);
  if (method === 'robust') expect(['double', 'double-double', 'exact'], msg).toContain(t.decidedBy);
  else expect(t.decidedBy, msg).toBeUndefined();
  if (t.hit) {
    expect(Number.isFinite(t.t) && t.t >= tMin && t.t <= tMax, `finite t in range ${msg}`).toBe(true);
    expect(t.t === t.t0 || t.t === t.t1, `t is a root ${msg}`).toBe(true);
    expect(t.root, msg).toBe(t.t === t.t0 ? 0 : 1);
    const px = e[0] + t.t * d[0],
      py = e[1] + t.t * d[1],
      pz = e[2] + t.t * d[2];
    expect([t.point.x, t.point.y, t.point.z], `p = e + t d ${msg}`).toEqual([px, py, pz]);
    expect([t.normal.x, t.normal.y, t.normal.z], `n = (p − c)/R ${msg}`).toEqual([
      (px - c[0]) / R,
      (py - c[1]) / R,
      (pz - c[2]) / R,
    ]);
    if (method === 'robust') {
      expect(t.tBound >= 0 && Number.isFinite(t.tBound), `tBound ${msg}`).toBe(true);
      expect(t.tBoundUlps, `tBoundUlps ≤ maxUlps ${msg}`).toBeLessThanOrEqual(maxUlps);
    } else expect([t.tBound, t.tBoundUlps], msg).toEqual([NaN, NaN]);
  } else {
    for (const x of [t.t, t.point.x, t.point.y, t.point.z, t.normal.x, t.tBound, t.tBoundUlps])
      expect(x, msg).toBeNaN();
    expect(t.root, msg).toBe(-1);
  }
}

/** The triangle trace's contract (see the top of this file). */
export function checkTriangle(
  t: TriangleTrace,
  method: TriangleMethod,
  e: number[],
  d: number[],
  a: number[],
  b: number[],
  c: number[],
  lo: number | undefined,
  hi: number | undefined,
  cull: boolean,
  maxUlps: number,
  msg: string,
) {
  const tMin = lo ?? 0,
    tMax = hi ?? Infinity;
  const why = triangleInvalid(method, e, d, a, b, c, lo, hi);
  expect(t.invalid, `invalid ${msg}`).toBe(why);
  expect(t.method, msg).toBe(method);
  const shirley = [t.a, t.b, t.c, t.d, t.e, t.f, t.g, t.h, t.i, t.j, t.k, t.l, t.M];
  if (why !== undefined) {
    expect(t.hit || t.culled || t.frontFace, msg).toBe(false);
    for (const x of [t.t, t.beta, t.gamma, t.alpha, t.tPlane, t.det, ...shirley, t.point.x, t.tBound])
      expect(x, msg).toBeNaN();
    expect(t.decidedBy, msg).toBeUndefined();
    return;
  }
  if (method === 'cramer') {
    // Shirley's entries: a = xa − xb … l = za − ze, and M as evaluated (a number unless inputs overflow).
    expect(shirley.slice(0, 12), `Shirley's a..l ${msg}`).toEqual([
      a[0] - b[0],
      a[1] - b[1],
      a[2] - b[2],
      a[0] - c[0],
      a[1] - c[1],
      a[2] - c[2],
      d[0],
      d[1],
      d[2],
      a[0] - e[0],
      a[1] - e[1],
      a[2] - e[2],
    ]);
    if (tame([...e, ...d, ...a, ...b, ...c])) expect(Number.isFinite(t.M), `M real ${msg}`).toBe(true);
  } else for (const x of shirley) expect(x, msg).toBeNaN();
  if (method === 'robust') expect(['double', 'double-double', 'exact'], msg).toContain(t.decidedBy);
  else expect(t.decidedBy, msg).toBeUndefined();
  if (t.culled) expect(cull && !t.hit, `culled only when culling, and then no hit ${msg}`).toBe(true);
  if (t.hit) {
    expect(Number.isFinite(t.t) && t.t >= tMin && t.t <= tMax, `finite t in range ${msg}`).toBe(true);
    expect(t.t, `t is tPlane ${msg}`).toBe(t.tPlane);
    expect([t.point.x, t.point.y, t.point.z], `p = e + t d ${msg}`).toEqual([
      e[0] + t.t * d[0],
      e[1] + t.t * d[1],
      e[2] + t.t * d[2],
    ]);
    if (method === 'cramer' || method === 'moller-trumbore')
      expect(t.beta >= 0 && t.gamma >= 0 && t.beta + t.gamma <= 1, `inside as tested ${msg}`).toBe(true);
    if (method === 'exact' || method === 'robust')
      expect(t.beta >= 0 && t.gamma >= 0 && t.alpha >= 0, `exact's β, γ, α ≥ 0 ${msg}`).toBe(true);
    if (method === 'robust') {
      expect(t.tBound >= 0 && Number.isFinite(t.tBound), `tBound ${msg}`).toBe(true);
      expect(t.tBoundUlps, `tBoundUlps ≤ maxUlps ${msg}`).toBeLessThanOrEqual(maxUlps);
    } else expect([t.tBound, t.tBoundUlps], msg).toEqual([NaN, NaN]);
  } else {
    for (const x of [t.t, t.point.x, t.point.y, t.point.z, t.tBound, t.tBoundUlps]) expect(x, msg).toBeNaN();
  }
}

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
  if (!tame([t.A, t.B, t.C, f, R]) || !Number.isFinite(f)) return false;
  const clear = (x: number) =>
    !Number.isFinite(x) ||
    (Math.abs(x - lo) > 1e-6 * (1 + Math.abs(x)) && (hi === Infinity || Math.abs(x - hi) > 1e-6 * (1 + Math.abs(x))));
  if (!(clear(ex.t0) && clear(ex.t1))) return false;
  if (method === 'textbook') return Math.abs(t.discriminant) > gamma(16) * (t.B * t.B + 4 * t.A * (f * f + R * R));
  return Math.abs(R - t.perpDistance) > gamma(24) * (f + R);
}
