import { defineConfig } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { contentSecurityPolicy, katexAtBuildTime, katexWoff2Only } from './build/plugins.ts';

// Offline single files: `vite build --config vite.single.config.ts` writes
// dist-single/index.html (the page) and, with RAYLAB_ENTRY=deck, deck.html —
// scripts, styles and fonts inlined, so each opens from file:// with no network.
const entry = process.env.RAYLAB_ENTRY === 'deck' ? 'deck.html' : 'index.html';

export default defineConfig({
  base: './',
  plugins: [
    katexAtBuildTime(),
    katexWoff2Only(),
    viteSingleFile({ removeViteModuleLoader: true }),
    contentSecurityPolicy({ hashes: true }),
  ],
  // Classic (IIFE) workers: a module worker does not start from a blob URL under file:// (the
  // single file's inline workers), a classic one does; the served page builds them the same way.
  worker: { format: 'iife' },
  build: {
    target: 'es2022',
    outDir: 'dist-single',
    emptyOutDir: entry === 'index.html',
    assetsInlineLimit: 100_000_000,
    chunkSizeWarningLimit: 2000,
    rolldownOptions: { input: entry },
  },
});
