import { defineConfig } from 'vitest/config';

// Browser tests: build the page, serve it with `vite preview` on a free port
// on 127.0.0.1 (tests/e2e/global-setup.ts), and drive Debian's Chromium.
export default defineConfig({
  test: {
    include: ['tests/e2e/**/*.test.ts'],
    globalSetup: ['tests/e2e/global-setup.ts'],
    environment: 'node',
    testTimeout: 60_000,
    hookTimeout: 180_000,
    fileParallelism: false,
  },
});
