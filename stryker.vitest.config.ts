import { defineConfig } from 'vitest/config';

// The tests Stryker runs against each mutant of src/math (stryker.config.mjs):
// the node tests that reach the math. Browser, build, library and state
// tests do not exercise src/math directly and would only slow every run.
export default defineConfig({
  test: {
    include: ['tests/math/**/*.test.ts', 'tests/stability/**/*.test.ts'],
    // purity and generated read the sources as text, which Stryker has
    // instrumented (globalThis, // @ts-nocheck): they check files, not behaviour
    exclude: ['tests/math/purity.test.ts', 'tests/math/generated.test.ts'],
    environment: 'node',
    // fast-check stops at the first failing input, without shrinking it.
    setupFiles: ['tests/stryker-setup.ts'],
    // Instrumented code runs several times slower than plain.
    testTimeout: 120_000,
    hookTimeout: 120_000,
  },
});
