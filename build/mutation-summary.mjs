// node build/mutation-summary.mjs [reports/mutation/mutation.json ...]
// Prints, from Stryker's JSON report(s), the Markdown docs/mutation.md is
// written from: the score per file (killed + timeout over all but ignored and
// compile errors, Stryker's "total" score) and each surviving or uncovered
// mutant with its line and replacement, for the notes beside it.
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

export const count = (ms, s) => ms.filter((m) => m.status === s).length;

/** Stryker's score: killed and timed-out over every mutant but ignored and compile/runtime errors. */
export function score(mutants) {
  const killed = count(mutants, 'Killed') + count(mutants, 'Timeout');
  const valid = mutants.filter((m) => !['Ignored', 'CompileError', 'RuntimeError'].includes(m.status)).length;
  return { killed, valid, pct: valid ? (100 * killed) / valid : NaN };
}

// Run as a script (not imported by build/mutation-fresh.mjs for score): print the summary.
if (import.meta.url === pathToFileURL(process.argv[1]).href) summary();

function summary() {
  const paths = process.argv.length > 2 ? process.argv.slice(2) : ['reports/mutation/mutation.json'];
  const files = {};
  for (const p of paths) Object.assign(files, JSON.parse(readFileSync(p, 'utf8')).files);

  const rows = [];
  let K = 0,
    V = 0;
  for (const [name, f] of Object.entries(files).sort()) {
    const ms = f.mutants;
    const { killed, valid } = score(ms);
    K += killed;
    V += valid;
    rows.push(
      `| ${name} | ${valid ? ((100 * killed) / valid).toFixed(1) : '—'}% | ${count(ms, 'Killed')} | ${count(ms, 'Timeout')} | ${count(ms, 'Survived')} | ${count(ms, 'NoCoverage')} | ${count(ms, 'Ignored')} |`,
    );
  }
  console.log('| file | score | killed | timeout | survived | no coverage | ignored (static) |');
  console.log('|---|---:|---:|---:|---:|---:|---:|');
  console.log(rows.join('\n'));
  console.log(`| all | ${V ? ((100 * K) / V).toFixed(1) : '—'}% | | | | | |\n`);
  for (const [name, f] of Object.entries(files).sort()) {
    const lines = f.source.split('\n');
    const open = f.mutants.filter((m) => m.status === 'Survived' || m.status === 'NoCoverage');
    if (!open.length) continue;
    console.log(`#### ${name}\n`);
    for (const m of open.sort((a, b) => a.location.start.line - b.location.start.line)) {
      const { start, end } = m.location;
      const orig =
        start.line === end.line
          ? lines[start.line - 1].slice(start.column - 1, end.column - 1)
          : lines[start.line - 1].slice(start.column - 1) + ' …';
      const clip = (s) => (s.length > 70 ? s.slice(0, 67) + '…' : s).replace(/\|/g, '\\|').replace(/\n\s*/g, ' ');
      console.log(
        `- ${name.split('/').pop()}:${start.line} ${m.mutatorName}${m.status === 'NoCoverage' ? ' (no coverage)' : ''}: \`${clip(orig)}\` → \`${clip(m.replacement ?? '')}\``,
      );
    }
    console.log('');
  }
}
