// npm run bench: bundle the benchmark into one ES module (as the page's
// build does: one scope, imports resolved to direct bindings) and run it; then
// the eye's view (src/eye/bench.ts, also `npm run bench:eye`): rays per second
// for the image per method, appended to bench-results/report.md.
// Running the TypeScript through a loader instead turns every cross-module
// import into a getter call, which slowed the kernels up to 40× (measured).
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { appendFileSync } from 'node:fs';

const bundle = (entry, outfile) =>
  build({
    entryPoints: [entry],
    bundle: true,
    format: 'esm',
    platform: 'node',
    target: 'node20',
    outfile,
    logLevel: 'warning',
  });

await bundle('src/bench/cli.ts', 'bench-results/bench.mjs');
const r = spawnSync(process.execPath, ['bench-results/bench.mjs', ...process.argv.slice(2)], { stdio: 'inherit' });
if (r.status !== 0) process.exit(r.status ?? 1);
// A child run (--pair, --base) is the CLI's business; the eye's view follows only a full run.
if (process.argv.length > 2) process.exit(0);
await bundle('src/eye/bench.ts', 'bench-results/eye-bench.mjs');
const eye = spawnSync(process.execPath, ['bench-results/eye-bench.mjs'], { encoding: 'utf8' });
process.stdout.write(eye.stdout);
if (eye.status !== 0) {
  process.stderr.write(eye.stderr);
  process.exit(eye.status ?? 1);
}
appendFileSync('bench-results/report.md', `\n### The eye's view (npm run bench:eye)\n\n${eye.stdout}\n`);
console.log('appended the eye view to bench-results/report.md');
