// Error-free transformations and a little double-double arithmetic (Dekker
// 1971; Knuth's TwoSum; Shewchuk 1997, "Adaptive precision floating-point
// arithmetic"). JavaScript has no fused multiply-add, so TwoProduct uses
// Veltkamp's split: each factor into two 26-bit halves whose products are
// exact. A double-double x = hi + lo with |lo| ≤ ulp(hi)/2 carries about 106
// bits. Results go to the two slots of DD (no allocation): read DD[0] (hi)
// and DD[1] (lo) right after each call. (A typed array, not exported `let`
// bindings: V8 reads and writes module bindings through a cell on every
// access, and that was 40× slower in the robust kernel, measured.)

/** Veltkamp's splitting constant 2^27 + 1. */
const SPLIT = 134217729;

export const DD = new Float64Array(2);

/** a + b = DD[0] + DD[1] exactly (Knuth's TwoSum, no branch). */
export function twoSum(a: number, b: number): void {
  const s = a + b;
  const bb = s - a;
  DD[0] = s;
  DD[1] = a - (s - bb) + (b - bb);
}

/** a·b = DD[0] + DD[1] exactly, barring overflow (Dekker's TwoProduct with Veltkamp's split). */
export function twoProd(a: number, b: number): void {
  const p = a * b;
  let t = SPLIT * a;
  const ah = t - (t - a),
    al = a - ah;
  t = SPLIT * b;
  const bh = t - (t - b),
    bl = b - bh;
  DD[0] = p;
  DD[1] = al * bl - (p - ah * bh - al * bh - ah * bl);
}

/** (ah + al) + (bh + bl) as a double-double, relative error ≤ 4u² (Shewchuk's accurate sum). */
export function ddAdd(ah: number, al: number, bh: number, bl: number): void {
  twoSum(ah, bh);
  const sh = DD[0],
    sl = DD[1];
  twoSum(al, bl);
  const th = DD[0],
    tl = DD[1];
  let c = sl + th;
  twoSum(sh, c);
  const vh = DD[0];
  c = DD[1] + tl;
  twoSum(vh, c);
}

/** (ah + al)·(bh + bl) as a double-double, relative error ≤ 8u² or so. */
export function ddMul(ah: number, al: number, bh: number, bl: number): void {
  twoProd(ah, bh);
  const ph = DD[0];
  const pl = DD[1] + (ah * bl + al * bh);
  twoSum(ph, pl);
}
