// The page's build for the browser tests and the page benchmark, made only
// when it is missing or older than its sources: CI's `npm run build` has just
// made it (.ci/run), so the browser tests do not build it three more times,
// while `npm run test:e2e` alone on a fresh clone still builds it first.
// RAYLAB_REBUILD=1 forces a build.
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { build } from 'vite';

/** What the build reads: a change to any of these makes the build stale. */
const SOURCES = [
  'src',
  'public',
  'build',
  'index.html',
  'deck.html',
  'vite.config.ts',
  'vite.single.config.ts',
  'package-lock.json',
];
/** What the build writes and the tests open. */
export const OUTPUTS = ['dist/index.html', 'dist/deck.html', 'dist-single/index.html', 'dist-single/deck.html'];

/** The newest modification time under `path` (a file or a folder), 0 when it does not exist. */
function newest(path: string): number {
  if (!existsSync(path)) return 0;
  const s = statSync(path);
  if (!s.isDirectory()) return s.mtimeMs;
  let t = 0;
  for (const name of readdirSync(path)) t = Math.max(t, newest(join(path, name)));
  return t;
}

/** Why the build must be made ('' when the one on disk is fresh). */
export function staleness(): string {
  if (process.env.RAYLAB_REBUILD === '1') return 'RAYLAB_REBUILD=1';
  const missing = OUTPUTS.filter((f) => !existsSync(f));
  if (missing.length) return `${missing.join(', ')} missing`;
  const built = Math.min(...OUTPUTS.map((f) => statSync(f).mtimeMs));
  const changed = SOURCES.filter((s) => newest(s) > built);
  return changed.length ? `${changed.join(', ')} changed since the last build` : '';
}

/** Builds the page, the deck and the offline single files unless the build on disk is fresh; says which. */
export async function buildOnce(): Promise<void> {
  const why = staleness();
  if (!why) {
    console.log('browser tests: reusing the build in dist/ and dist-single/ (newer than every source)');
    return;
  }
  console.log(`browser tests: building the page (${why})`);
  await build({ logLevel: 'warn' });
  // The offline single files: the page, then the deck (emptyOutDir false for the second).
  const entry = process.env.RAYLAB_ENTRY;
  delete process.env.RAYLAB_ENTRY;
  await build({ configFile: 'vite.single.config.ts', logLevel: 'warn' });
  process.env.RAYLAB_ENTRY = 'deck';
  await build({ configFile: 'vite.single.config.ts', logLevel: 'warn' });
  if (entry === undefined) delete process.env.RAYLAB_ENTRY;
  else process.env.RAYLAB_ENTRY = entry;
}
