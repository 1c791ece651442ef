// Markers for the kernel templates (build/kernels/*.ts). The generator
// (build/gen-kernels.ts) folds them away: no generated kernel calls them.

/** True in the float32 kernels, false in the float64 ones: `F32 ? a : b` and `if (F32) { … } else { … }`. */
export const F32: boolean = false;

/**
 * `f64(x)`: x evaluated in double with no rounding inside, in the float32
 * kernels too, and there rounded once to float32 at the end (a shader's
 * fallback to double). In the float64 kernels, x.
 */
export const f64 = (x: number): number => x;
