import { defineConfig } from 'vitest/config';
import { contentSecurityPolicy, katexAtBuildTime, katexWoff2Only } from './build/plugins.ts';

// The page (index.html) and the example deck (deck.html) for `vite build`;
// the single-file offline versions come from vite.single.config.ts.
export default defineConfig({
  base: './',
  plugins: [katexAtBuildTime(), katexWoff2Only(), contentSecurityPolicy()],
  // Classic (IIFE) workers: a module worker does not start from a blob URL under file:// (the
  // single file's inline workers), a classic one does; the served page builds them the same way.
  worker: { format: 'iife' },
  build: {
    target: 'es2022',
    sourcemap: true,
    chunkSizeWarningLimit: 700,
    rolldownOptions: { input: { main: 'index.html', deck: 'deck.html' } },
  },
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**'],
    environment: 'node',
  },
});
