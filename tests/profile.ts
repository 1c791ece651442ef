// The test profile. `npm run mutate` sets RAYLAB_PROFILE=mutate: Stryker runs
// the covering tests once per mutant, so the slow tests take fewer cases
// (docs/mutation.md). Every seeded family and generator produces its cases in
// sequence, so fewer cases are the first of the same cases, and a bound that
// holds on all of them holds on these. Unset (CI, npm test): the full counts.
export const MUTATE = process.env.RAYLAB_PROFILE === 'mutate';

/** `full` normally; `fast` in the mutation profile. */
export const scaled = (full: number, fast: number): number => (MUTATE ? fast : full);
