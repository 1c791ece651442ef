// Input checks shared by the trace functions and the batch kernels, so both
// reject exactly the same inputs. Each returns 0 for valid input, or a code
// whose reason is in REASONS. Bad input never throws and never hits.

export const REASONS = [
  '',
  'a coordinate is NaN or infinite',
  'the direction d is the zero vector',
  'the radius must be a positive number',
  'd·d is outside the double range (rescale d, or use method exact)',
  'degenerate triangle: (b − a) × (c − a) is the zero vector (collinear or repeated vertices)',
  'tMin and tMax must be numbers with tMin ≤ tMax',
  'a coordinate, or d·d, is beyond the float32 range (|x| ≤ 3.4e38; d·d > 0)',
] as const;

export const OK = 0;
export const NOT_FINITE = 1;
export const ZERO_DIRECTION = 2;
export const BAD_RADIUS = 3;
export const DD_RANGE = 4;
export const DEGENERATE = 5;
export const BAD_RANGE = 6;
export const F32_RANGE = 7;

/** x·0 is 0 for finite x and NaN for ±∞ or NaN, so one sum checks them all. */
function finite3(x: number, y: number, z: number): boolean {
  return x * 0 + y * 0 + z * 0 === 0;
}

/**
 * Validity of a ray and sphere. `scaleFree` is true for methods (exact) that
 * do not form d·d in doubles, where any finite nonzero d is fine.
 */
export function sphereInputCode(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  cx: number,
  cy: number,
  cz: number,
  r: number,
  scaleFree: boolean,
): number {
  if (!(finite3(ox, oy, oz) && finite3(dx, dy, dz) && finite3(cx, cy, cz) && r * 0 === 0)) return NOT_FINITE;
  if (dx === 0 && dy === 0 && dz === 0) return ZERO_DIRECTION;
  if (!(r > 0)) return BAD_RADIUS;
  if (!scaleFree) {
    // d·d underflows to 0 or overflows to ∞: A, and every t, would be garbage.
    const A = dx * dx + dy * dy + dz * dz;
    if (A === 0 || A === Infinity) return DD_RANGE;
  }
  return OK;
}

/**
 * Validity of a ray and triangle. With `checkDegenerate` (the double methods)
 * a triangle is degenerate when (b − a) × (c − a) evaluates to zero in doubles;
 * the exact method passes false and makes its own exact test instead.
 */
export function triangleInputCode(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  checkDegenerate: boolean,
): number {
  if (!(
    finite3(ox, oy, oz) &&
    finite3(dx, dy, dz) &&
    finite3(ax, ay, az) &&
    finite3(bx, by, bz) &&
    finite3(cx, cy, cz)
  ))
    return NOT_FINITE;
  if (dx === 0 && dy === 0 && dz === 0) return ZERO_DIRECTION;
  if (checkDegenerate) {
    const e1x = bx - ax,
      e1y = by - ay,
      e1z = bz - az;
    const e2x = cx - ax,
      e2y = cy - ay,
      e2z = cz - az;
    const nx = e1y * e2z - e1z * e2y;
    const ny = e1z * e2x - e1x * e2z;
    const nz = e1x * e2y - e1y * e2x;
    if (nx === 0 && ny === 0 && nz === 0) return DEGENERATE;
  }
  return OK;
}

/**
 * Writes [tMin, tMax] to out with ±∞ clamped to the largest double (so an
 * infinite root never counts as a hit); false when it is not an interval.
 */
export function resolveRange(tMin: number | undefined, tMax: number | undefined, out: number[]): boolean {
  const lo = tMin ?? 0;
  const hi = tMax ?? Infinity;
  if (typeof lo !== 'number' || typeof hi !== 'number' || !(lo <= hi) || lo === Infinity || hi === -Infinity)
    return false;
  out[0] = lo < -Number.MAX_VALUE ? -Number.MAX_VALUE : lo;
  out[1] = hi > Number.MAX_VALUE ? Number.MAX_VALUE : hi;
  return true;
}
