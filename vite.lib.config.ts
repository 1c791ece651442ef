import { defineConfig } from 'vite';

// `npm run build:lib`: the math module alone as an ES module library
// (dist-lib/raylab-math.js), with its .d.ts from tsconfig.lib.json.
export default defineConfig({
  publicDir: false,
  build: {
    outDir: 'dist-lib',
    emptyOutDir: true,
    target: 'es2022',
    sourcemap: true,
    lib: { entry: 'src/math/index.ts', formats: ['es'], fileName: () => 'raylab-math.js' },
  },
});
