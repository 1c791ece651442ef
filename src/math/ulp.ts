// Distance between doubles in units in the last place: how the page and the
// tests measure a method's t against the correctly rounded `exact` t.

const F = new Float64Array(1);
const I = new BigInt64Array(F.buffer);

/** Position of x on the ordered line of doubles (±0 both 0). */
function ordinal(x: number): bigint {
  F[0] = x;
  const i = I[0];
  return i < 0n ? -(i & 0x7fffffffffffffffn) : i;
}

/**
 * How many doubles lie between a and b, plus one (0 when equal): the error of
 * a against the reference b in ulps. NaN when either is not finite (unless
 * both are the same infinity).
 */
export function ulpDistance(a: number, b: number): number {
  if (!Number.isFinite(a) || !Number.isFinite(b)) return a === b ? 0 : NaN;
  const d = ordinal(a) - ordinal(b);
  return Number(d < 0n ? -d : d);
}

const F32 = new Float32Array(1);
const I32 = new Int32Array(F32.buffer);

/** As ulpDistance, in float32 ulps, after rounding both to float32. */
export function ulpDistance32(a: number, b: number): number {
  const fa = Math.fround(a),
    fb = Math.fround(b);
  if (!Number.isFinite(fa) || !Number.isFinite(fb)) return fa === fb ? 0 : NaN;
  const ord = (x: number) => {
    F32[0] = x;
    const i = I32[0];
    return i < 0 ? -(i & 0x7fffffff) : i;
  };
  return Math.abs(ord(fa) - ord(fb));
}
