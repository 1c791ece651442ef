// npm run bench: bundle the benchmark into one ES module (as the page's
// build does: one scope, imports resolved to direct bindings) and run it.
// Running the TypeScript through a loader instead turns every cross-module
// import into a getter call, which slowed the kernels up to 40× (measured).
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';

await build({
  entryPoints: ['src/bench/cli.ts'],
  bundle: true,
  format: 'esm',
  platform: 'node',
  target: 'node20',
  outfile: 'bench-results/bench.mjs',
  logLevel: 'warning',
});
const r = spawnSync(process.execPath, ['bench-results/bench.mjs', ...process.argv.slice(2)], { stdio: 'inherit' });
process.exit(r.status ?? 1);
