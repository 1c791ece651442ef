// Branch-free helpers for the kernels. On the benchmark's scene a hit or miss
// is a coin toss, and a mispredicted branch costs more than the arithmetic of
// a whole test (measured: the sphere loop ran 2× faster on the same data
// sorted so that hits came first), so the kernels decide with comparisons
// turned into 0/1 and pick their output from two slots ([+Infinity, t]
// indexed by the hit bit: build/kernels/sphere.ts, PICK).

/** A comparison as 0 or 1: `| 0` converts the boolean without a jump in V8. */
export const bit = (b: boolean): number => (b as unknown as number) | 0;
