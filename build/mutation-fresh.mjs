// node build/mutation-fresh.mjs [--write]
//
// Keeps docs/mutation.md honest about which code its scores are for. For each
// kernel file of src/math it compares the file as it is now with the source
// Stryker mutated in the last run on record (docs/mutation/stryker-incremental.json
// keeps each mutated file's full source beside its mutants):
//
//   current  the same text: the score shown is this code's;
//   stale    the file has changed since (a kernel change without a re-run):
//            the score shown is the old code's, and says so;
//   part run the file is current, but only some of its lines have been
//            mutated so far (docs/mutation/partial.json lists them): the
//            score shown is for those lines' mutants only.
//   not run  no run on record covers the file.
//
// A long kernel file can be run in parts, `npm run mutate -- --mutate
// src/math/robust.ts:1-400`: Stryker's incremental mode keeps the results of
// the mutants outside the range from earlier runs (its IncrementalDiffer
// re-adds every old mutant that is outside the mutated scope), so the parts
// add up across runs and sessions. docs/mutation/partial.json records which
// lines have been run; this script checks that every recorded mutant of the
// file lies in those lines, and the entry is removed once the file has been
// run whole.
//
// The table between the freshness markers in docs/mutation.md is written by
// `--write` from those facts. Without `--write` (CI, via .ci/mutation-fresh)
// the script fails when the committed table differs from what it would write:
// a kernel change that leaves a score looking current fails CI until the table
// says "stale" (or `npm run mutate` makes it current again). It compares text,
// not dates, so it needs no git history, and a comment-only change counts as a
// change (re-run: the incremental file makes that quick). Why not fail on every
// stale file: a full run takes hours on two cores (docs/mutation.md), so a gate
// on it would stop every kernel change from landing for hours.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { score } from './mutation-summary.mjs';

export const KERNELS = [
  'src/math/sphere.ts',
  'src/math/sphere32.ts',
  'src/math/triangle.ts',
  'src/math/triangle32.ts',
  'src/math/float32.ts',
  'src/math/robust.ts',
  'src/math/robustTriangle.ts',
  'src/math/exact.ts',
  'src/math/validate.ts',
];
const GOAL = 85;
const DOC = 'docs/mutation.md';
const INCREMENTAL = 'docs/mutation/stryker-incremental.json';
const PARTIAL = 'docs/mutation/partial.json';
const BEGIN = '<!-- freshness:begin (node build/mutation-fresh.mjs --write) -->';
const END = '<!-- freshness:end -->';

function table() {
  const files = JSON.parse(readFileSync(INCREMENTAL, 'utf8')).files;
  const rows = [
    '| kernel file | mutation result | score | killed / valid | goal (≥ 85%) |',
    '| --- | --- | ---: | ---: | --- |',
  ];
  const counts = { current: 0, stale: 0, 'part run': 0, 'not run': 0 };
  /** @type {Record<string, [number, number][]>} file → line ranges run (1-based, inclusive) */
  const parts = existsSync(PARTIAL) ? JSON.parse(readFileSync(PARTIAL, 'utf8')).files : {};
  for (const path of Object.keys(parts))
    if (!KERNELS.includes(path)) throw new Error(`${PARTIAL}: ${path} is not a kernel file`);
  for (const path of KERNELS) {
    const f = files[path];
    let src;
    try {
      src = readFileSync(path, 'utf8');
    } catch {
      continue; // a kernel file that no longer exists
    }
    if (!f) {
      counts['not run']++;
      rows.push(`| ${path} | not run | — | — | — |`);
      continue;
    }
    const ranges = parts[path];
    const state = f.source !== src ? 'stale' : ranges ? 'part run' : 'current';
    counts[state]++;
    const s = score(f.mutants);
    if (state === 'part run') {
      // The report's lines are 1-based, as the ranges are.
      const outside = f.mutants.filter(
        (m) => !ranges.some(([a, b]) => m.location.start.line >= a && m.location.start.line <= b),
      );
      if (outside.length > 0)
        throw new Error(`${PARTIAL}: ${path} has ${outside.length} recorded mutants outside the lines listed`);
      const lines = src.split('\n').length;
      const run = ranges.map(([a, b]) => `${a}–${b}`).join(', ');
      rows.push(
        `| ${path} | part run: lines ${run} of ${lines} | ${s.pct.toFixed(1)}% of those lines | ${s.killed} / ${s.valid} | unknown (part run) |`,
      );
      continue;
    }
    const goal = state === 'current' ? (s.pct >= GOAL ? 'met' : 'missed') : 'unknown (code changed)';
    const shown = state === 'current' ? `${s.pct.toFixed(1)}%` : `(${s.pct.toFixed(1)}% of an older version)`;
    rows.push(`| ${path} | ${state} | ${shown} | ${s.killed} / ${s.valid} | ${goal} |`);
  }
  rows.push('');
  rows.push(
    `${counts.current} of the kernel files' scores are for the code as it is, ${counts.stale} stale (the file changed after its run), ${counts['part run']} run in part, ${counts['not run']} not run.`,
  );
  return rows.join('\n');
}

const doc = readFileSync(DOC, 'utf8');
const a = doc.indexOf(BEGIN),
  b = doc.indexOf(END);
if (a < 0 || b < a) {
  console.error(`${DOC} has no freshness table (markers ${BEGIN} … ${END})`);
  process.exit(1);
}
// prettier would realign the table: the block is left as written.
const want = `${BEGIN}\n<!-- prettier-ignore-start -->\n\n${table()}\n\n<!-- prettier-ignore-end -->\n${END}`;
const have = doc.slice(a, b + END.length);
if (process.argv.includes('--write')) {
  writeFileSync(DOC, doc.slice(0, a) + want + doc.slice(b + END.length));
  console.log(want);
} else if (have !== want) {
  console.error(`${DOC}'s freshness table is not true of the code. It should read:\n\n${want}\n`);
  console.error('Run npm run mutate (the kernel files changed), or node build/mutation-fresh.mjs --write to mark');
  console.error('the changed files stale, and commit docs/mutation.md.');
  process.exit(1);
} else {
  console.log(want.split('\n').slice(3, -3).join('\n'));
}
