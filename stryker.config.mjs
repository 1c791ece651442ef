// @ts-check
// Mutation testing of src/math (`npm run mutate`; docs/mutation.md says how to
// read and keep the report). Stryker 9.6, the last major that runs on Node 20
// (Stryker 10 requires Node 22, and this project stays on Node 20 for
// vitest 4). Not part of CI's default path: over every kernel file it takes
// hours on two cores.
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
const config = {
  testRunner: 'vitest',
  plugins: ['@stryker-mutator/vitest-runner'],
  // Only the tests that exercise src/math (stryker.vitest.config.ts), with the
  // fuzzing scaled down by the environment the `mutate` script sets.
  vitest: { configFile: 'stryker.vitest.config.ts', related: false },
  mutate: ['src/math/**/*.ts', '!src/math/index.ts', '!src/math/types.ts'],
  // Each mutant runs only the tests that reach it. Static mutants (module-level
  // code such as constant tables) reach every test: each would cost a whole
  // run of the suite, about half the total time; they are left out
  // (docs/mutation.md counts them and says how to include them).
  coverageAnalysis: 'perTest',
  ignoreStatic: true,
  // A re-run tests only mutants whose code or covering tests changed; the
  // file is committed so the next run starts from this one.
  incremental: true,
  incrementalFile: 'docs/mutation/stryker-incremental.json',
  // Two cores shared with others: one test process.
  concurrency: 1,
  // a mutant whose tests run past twice their normal time plus this is a timeout (counted as killed:
  // typically a loop mutant that never ends)
  timeoutMS: 5000,
  timeoutFactor: 2,
  reporters: ['clear-text', 'progress', 'json'],
  jsonReporter: { fileName: 'reports/mutation/mutation.json' },
  clearTextReporter: { allowColor: false, logTests: false, maxTestsToLog: 0 },
  thresholds: { high: 85, low: 75, break: null },
  tempDirName: '.stryker-tmp',
  cleanTempDir: true,
};
export default config;
