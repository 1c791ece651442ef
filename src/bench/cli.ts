// npm run bench: the batch kernels against three.js's Ray on the same 64k
// rays and primitives, interleaved in one process (speed), and every method ×
// precision on the hard-case families against exact (error), three.js
// included. Prints the table; writes bench-results/report.json, report.md and
// report.svg (speed against error, log axes, Pareto front marked).
import { spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import type { Precision } from '../math';
import { makePeerData, peerSpheres, peerTriangles, THREE_REVISION } from '../scene/threePeer';
import {
  buildEntries,
  kernel,
  ROBUST,
  ROBUST_BASE,
  ROBUST_ULPS,
  SPHERE_CONTENDERS,
  TRIANGLE_CONTENDERS,
  type Contender,
} from './entries';
import { timePairs, type PairTiming } from './harness';
import { markdown, svg } from './report';
import { makeScene } from './scene';

const n = Number(process.env.BENCH_N ?? 65536);
const rounds = Number(process.env.BENCH_ROUNDS ?? 21);
const scene = makeScene(n);
const out = new Float64Array(n);
const peer = makePeerData(scene.sphereRays, scene.spheres, new Float64Array(0));
const peerT = makePeerData(scene.triangleRays, new Float64Array(0), scene.triangles);

type M = Contender;
const sphereMethods = SPHERE_CONTENDERS;
const triangleMethods = TRIANGLE_CONTENDERS;

// Each kernel is timed against three.js's Ray in a pair of its own, in a fresh
// node process: what ran before changes the JIT's choices and the peer's cache
// behaviour (measured: the same textbook kernel at 37 or 65 M tests/s, three.js's
// sphere test at 34 or 49, depending on the company), so no pair inherits
// another's state.
/** Runs this script again with `args` in a fresh node process and returns the pair timing it prints. */
function inChild(args: string[]): PairTiming {
  const r = spawnSync(process.execPath, [process.argv[1], ...args], { encoding: 'utf8', env: { ...process.env } });
  if (r.status !== 0) throw new Error(`${args.join(' ')} failed: ${r.stderr}`);
  return JSON.parse(r.stdout.trim().split('\n').pop()!) as PairTiming;
}

// In a child: one kernel against three.js's Ray (--pair kind method precision
// [maxUlps]), or robust against the method it refines (--base kind [maxUlps]);
// print the timing.
const three = (kind: string) =>
  kind === 'sphere'
    ? { name: 'three.js Ray', run: () => peerSpheres(peer) }
    : { name: 'three.js Ray', run: () => peerTriangles(peerT) };
const pairArg = process.argv.indexOf('--pair');
const baseArg = process.argv.indexOf('--base');
if (pairArg >= 0 || baseArg >= 0) {
  const kind = process.argv[Math.max(pairArg, baseArg) + 1] as 'sphere' | 'triangle';
  const [method, precision, ulps] = process.argv.slice(pairArg + 2);
  const [bUlps] = process.argv.slice(baseArg + 2);
  const maxUlps = (x: string | undefined) => (x ? Number(x) : undefined);
  const [t] =
    pairArg >= 0
      ? timePairs(
          three(kind),
          [kernel(kind, { method, precision: precision as Precision, maxUlps: maxUlps(ulps) }, scene, out)],
          n,
          rounds,
        )
      : timePairs(
          kernel(kind, ROBUST_BASE[kind], scene, out),
          [kernel(kind, { ...ROBUST, maxUlps: maxUlps(bUlps) }, scene, out)],
          n,
          rounds,
        );
  console.log(JSON.stringify(t));
  process.exit(0);
}

// Three fresh processes per pair; the one with the median ratio is reported.
const REPEATS = Number(process.env.BENCH_REPEATS ?? 3);
function pair(kind: 'sphere' | 'triangle', m: M): PairTiming {
  const args = ['--pair', kind, m.method, m.precision, ...(m.maxUlps === undefined ? [] : [String(m.maxUlps)])];
  const runs = Array.from({ length: REPEATS }, () => inChild(args)).sort((a, b) => a.ratio - b.ratio);
  return runs[runs.length >> 1];
}
const sphereTimes = sphereMethods.map((m) => pair('sphere', m));
const triangleTimes = triangleMethods.map((m) => pair('triangle', m));

function baseRatio(kind: 'sphere' | 'triangle', maxUlps: number): number {
  const runs = Array.from({ length: REPEATS }, () => inChild(['--base', kind, String(maxUlps)]).ratio).sort(
    (a, b) => a - b,
  );
  return runs[runs.length >> 1];
}
// robust at each maxUlps against its base, keyed by maxUlps.
const robustVsBase = {
  sphere: Object.fromEntries(ROBUST_ULPS.map((m) => [m, baseRatio('sphere', m)])),
  triangle: Object.fromEntries(ROBUST_ULPS.map((m) => [m, baseRatio('triangle', m)])),
};
const vsBase = (k: 'sphere' | 'triangle') =>
  ROBUST_ULPS.map((m) => `${robustVsBase[k][m].toFixed(2)} at ${m} ulps`).join(', ');

// Errors on the hard cases.
const entries = buildEntries(sphereTimes, triangleTimes, 400);

const cpu = cpus()[0]?.model ?? 'unknown CPU';
const ofRuns = REPEATS === 1 ? 'one run' : `the median of ${REPEATS}`;
const header = [
  `raylab bench: ${n} ray–primitive pairs (the ordinary scene: unit rays aimed near their primitive), ${rounds} interleaved rounds after 20 warm-up passes, medians; each kernel timed in an interleaved pair with three.js's Ray in fresh processes (${ofRuns}), the ratio from that pair;`,
  `errors on the hard-case families (400 cases each, src/bench/hardcases.ts) against exact. node ${process.version}, ${cpu} (${cpus().length} cores), three.js r${THREE_REVISION}.`,
  `three.js's Ray assumes a unit direction and has no tMin: its errors on "scaled-d" and "surface-spawn" are that semantics.`,
  `robust's throughput against the method it refines, timed as an interleaved pair (fresh processes, ${ofRuns}), at maxUlps 1, 4, 16, 64: sphere robust/stable ${vsBase('sphere')}; triangle robust/watertight ${vsBase('triangle')} (targets: sphere ≥ 0.6 at 64 and ≥ 0.4 at 4, triangle ≥ 0.75 at 64 and ≥ 0.6 at 4).`,
].join('\n');
const md = markdown(entries, header);
console.log(md);
mkdirSync('bench-results', { recursive: true });
writeFileSync(
  'bench-results/report.json',
  JSON.stringify({ node: process.version, cpu, three: THREE_REVISION, n, rounds, robustVsBase, entries }, null, 2),
);
writeFileSync('bench-results/report.md', md + '\n');
writeFileSync('bench-results/report.svg', svg(entries, 'raylab: speed against wrong verdicts on the hard cases'));
console.log('wrote bench-results/report.json, report.md, report.svg');
