// npm run bench: the batch kernels against three.js's Ray on the same 64k
// rays and primitives — two peers, P1 (three.js objects per test) and P2
// (three.js used well: one reused Ray), each timed interleaved with each
// kernel in a fresh process (speed) — and every method × precision on the
// hard-case families against exact (error), three.js included. Prints the
// table; writes bench-results/report.json, report.md and report.svg (speed
// against error, log axes, Pareto front marked).
import { spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import type { Kind, Precision } from '../math';
import {
  BENCH_KINDS,
  benchKind,
  buildEntries,
  kernel,
  label,
  PEERS,
  peerContestant,
  perKind,
  ROBUST,
  ROBUST_ULPS,
  type Contender,
  type PeerId,
} from './entries';
import { median, timePairs, type PairTiming } from './harness';
import { THREE_REVISION } from './peers/threePeer';
import { markdown, svg } from './report';
import { makeScene } from './scene';

const n = Number(process.env.BENCH_N ?? 65536);
const rounds = Number(process.env.BENCH_ROUNDS ?? 21);

// Each kernel is timed against a peer in a pair of its own, in a fresh node
// process: what ran before changes the JIT's choices and the peer's cache
// behaviour (measured: the same textbook kernel at 37 or 65 M tests/s, three.js's
// sphere test at 34 or 49, depending on the company), so no pair inherits
// another's state.
//
// Each child is pinned to one CPU (taskset), and every pair runs on every CPU
// of a machine with up to 4: on this project's 2-vCPU machines the two are not
// alike — measured, cramer float64 at 0.90 ms a pass on one and 1.63 ms on the
// other in the same minute while three.js's P2 changed only 3.7 → 4.4 ms (the
// cause is outside the VM — likely a host core shared with other work, which
// slows the kernels' floating-point throughput more than the peer's pointer
// chasing), so
// an unpinned child's ratio depended on where the scheduler put it: 4.3× or
// 2.7×. The report gives each pair's figure on the CPU where its kernel ran
// fastest (the uncontended one) and, beside it, on the slowest.
const PIN = cpus().length > 1 && cpus().length <= 4 && spawnSync('taskset', ['-c', '0', 'true']).status === 0;
const CPUS = PIN ? cpus().map((_, k) => k) : [-1];
type Run = PairTiming & { cpu: number };
/** Runs this script again with `args` in a fresh node process (on `cpu`, or anywhere for −1) and returns the pair timing it prints. */
function inChild(args: string[], cpu: number): Run {
  const argv = [process.argv[1], ...args];
  const r =
    cpu >= 0
      ? spawnSync('taskset', ['-c', String(cpu), process.execPath, ...argv], {
          encoding: 'utf8',
          env: { ...process.env },
        })
      : spawnSync(process.execPath, argv, { encoding: 'utf8', env: { ...process.env } });
  if (r.status !== 0) throw new Error(`${args.join(' ')} failed: ${r.stderr}`);
  return { ...(JSON.parse(r.stdout.trim().split('\n').pop()!) as PairTiming), cpu };
}

// In a child: one kernel against a peer (--pair kind method precision
// [--peer P1|P2] [--ulps N]), or robust against the method it refines
// (--base kind [--ulps N]); print the timing.
const pairArg = process.argv.indexOf('--pair');
const baseArg = process.argv.indexOf('--base');
if (pairArg >= 0 || baseArg >= 0) {
  const { kind, robust } = benchKind(process.argv[Math.max(pairArg, baseArg) + 1]);
  const [method, precision] = process.argv.slice(pairArg + 2);
  const peerArg = process.argv.indexOf('--peer');
  const peer = (peerArg >= 0 ? process.argv[peerArg + 1] : 'P1') as PeerId;
  const ulpsArg = process.argv.indexOf('--ulps');
  const maxUlps = ulpsArg >= 0 ? Number(process.argv[ulpsArg + 1]) : undefined;
  const scene = makeScene(n);
  const out = new Float64Array(n);
  const [t] =
    pairArg >= 0
      ? timePairs(
          peerContestant(peer, kind, scene),
          [kernel(kind, { method, precision: precision as Precision, maxUlps }, scene, out)],
          n,
          rounds,
        )
      : timePairs(
          kernel(kind, robust!.base, scene, out),
          [kernel(kind, { ...ROBUST, maxUlps }, scene, out)],
          n,
          rounds,
        );
  console.log(JSON.stringify(t));
  process.exit(0);
}

// REPEATS fresh processes per pair, the repeats interleaved (every pair once,
// then every pair again), so drift in the machine's load falls on all pairs
// alike; on each CPU the run with the median ratio is kept (perCpu).
const REPEATS = Number(process.env.BENCH_REPEATS ?? 3);
const pairs: { kind: Kind; m: Contender; peer: PeerId }[] = [];
for (const { kind, contenders } of BENCH_KINDS)
  for (const m of contenders) for (const peer of PEERS) pairs.push({ kind, m, peer });
const runs = pairs.map(() => [] as Run[]);
const ulpsArgs = (m?: number) => (m === undefined ? [] : ['--ulps', String(m)]);
// robust at each point of its knob against its base, per kind that has one, keyed by maxUlps.
const ROBUST_KINDS = BENCH_KINDS.filter((b) => b.robust);
const baseRuns = Object.fromEntries(ROBUST_KINDS.map((b) => [b.kind, ROBUST_ULPS.map(() => [] as Run[])])) as Record<
  Kind,
  Run[][]
>;
for (let r = 0; r < REPEATS; r++)
  for (const cpu of CPUS) {
    pairs.forEach((p, i) =>
      runs[i].push(
        inChild(['--pair', p.kind, p.m.method, p.m.precision, '--peer', p.peer, ...ulpsArgs(p.m.maxUlps)], cpu),
      ),
    );
    for (const { kind } of ROBUST_KINDS)
      ROBUST_ULPS.forEach((u, k) => baseRuns[kind][k].push(inChild(['--base', kind, ...ulpsArgs(u)], cpu)));
  }
const medianRun = (ts: Run[]) => [...ts].sort((a, b) => a.ratio - b.ratio)[ts.length >> 1];
/** The median run on each CPU, fastest first by `ms` (the kernel's time; the base's for robust against its base). */
function perCpu(ts: Run[], ms: (t: Run) => number): Run[] {
  return CPUS.map((c) => medianRun(ts.filter((t) => t.cpu === c))).sort((a, b) => ms(a) - ms(b));
}
const pairRuns = (kind: Kind, m: Contender, peer: PeerId) =>
  perCpu(runs[pairs.findIndex((p) => p.kind === kind && p.m === m && p.peer === peer)], (t) => t.medianMs);
/** The pair on the CPU where its kernel ran fastest; `slowest`: where it ran slowest. */
const timing = (kind: Kind, m: Contender, peer: PeerId) => pairRuns(kind, m, peer)[0];
const slowest = (kind: Kind, m: Contender, peer: PeerId) => pairRuns(kind, m, peer).at(-1)!;
const times = (kind: Kind, ms: Contender[], peer: PeerId) => ms.map((m) => timing(kind, m, peer));
// The base's time per pass is the "peer" of a --base pair.
const baseOn = (ts: Run[]) => perCpu(ts, (t) => 1 / t.peerMTestsPerS);
/** robust against its base, keyed by maxUlps, on the CPU where the base ran fastest (`end` 0) or slowest (−1). */
const vsBaseOn = (k: Kind, end: 0 | -1) =>
  Object.fromEntries(ROBUST_ULPS.map((u, i) => [u, baseOn(baseRuns[k][i]).at(end)!.ratio]));
const robustVsBase = Object.fromEntries(ROBUST_KINDS.map((b) => [b.kind, vsBaseOn(b.kind, 0)]));
const robustVsBaseSlow = Object.fromEntries(ROBUST_KINDS.map((b) => [b.kind, vsBaseOn(b.kind, -1)]));
const vsBase = (k: Kind) =>
  ROBUST_ULPS.map(
    (u) =>
      `${robustVsBase[k][u].toFixed(2)}${CPUS.length > 1 ? ` (${robustVsBaseSlow[k][u].toFixed(2)})` : ''} at ${u} ulps`,
  ).join(', ');

// Errors on the hard cases.
const entries = buildEntries(
  perKind(({ kind, contenders }) => ({ P1: times(kind, contenders, 'P1'), P2: times(kind, contenders, 'P2') })),
  400,
);

/** Every kernel's ratio against each peer, from its own interleaved pairs. */
function speedTable(): string {
  const two = CPUS.length > 1;
  const rows = [
    `| kernel | M tests/s (pair with P1) | × P1 | × P2 |${two ? ' × P2, slowest CPU |' : ''}`,
    `|---|---:|---:|---:|${two ? '---:|' : ''}`,
  ];
  for (const { kind, contenders: ms } of BENCH_KINDS) {
    const p1 = median(ms.map((m) => timing(kind, m, 'P1').peerMTestsPerS));
    const p2 = median(ms.map((m) => timing(kind, m, 'P2').peerMTestsPerS));
    rows.push(`| ${kind}: three.js P1 | ${p1.toFixed(1)} | 1.00 | ${(p1 / p2).toFixed(2)} |${two ? ' |' : ''}`);
    rows.push(`| ${kind}: three.js P2 | ${p2.toFixed(1)} | ${(p2 / p1).toFixed(2)} | 1.00 |${two ? ' |' : ''}`);
    for (const m of ms) {
      const a = timing(kind, m, 'P1'),
        b = timing(kind, m, 'P2'),
        c = slowest(kind, m, 'P2');
      rows.push(
        `| ${kind} ${label(m)} | ${a.mTestsPerS.toFixed(1)} | ${a.ratio.toFixed(2)} | ${b.ratio.toFixed(2)} |${two ? ` ${c.ratio.toFixed(2)} (CPU ${c.cpu}) |` : ''}`,
      );
    }
  }
  return rows.join('\n');
}

const cpu = cpus()[0]?.model ?? 'unknown CPU';
const ofRuns = REPEATS === 1 ? 'one run' : `the median of ${REPEATS}`;
const header = [
  `raylab bench: ${n} ray–primitive pairs (the ordinary scene: unit rays aimed near their primitive), ${rounds} interleaved rounds after 20 warm-up passes, medians; each kernel timed in an interleaved pair with each three.js peer in fresh processes (${ofRuns}, the repeats interleaved), the ratio from that pair.`,
  CPUS.length > 1
    ? `Each child ran pinned to one CPU, every pair on each of the ${CPUS.length}: the ratios are from the CPU where the pair's kernel ran fastest, and "slowest CPU" gives the other end (on a VM whose vCPUs share host cores unevenly they differ: src/bench/cli.ts). robust against its base: the CPU where the base ran fastest, the slowest in brackets.`
    : 'Children not pinned to a CPU (taskset missing, one CPU, or more than 4).',
  `Peers: P1 is three.js's Ray over three.js objects made once per test (a Ray and a Sphere or three Vector3s each); P2 is three.js used well, one Ray, Sphere and three Vector3s reused and filled from the packed arrays per test. Both give three.js's verdicts.`,
  `Errors on the hard-case families (400 cases each, src/bench/hardcases.ts) against exact. node ${process.version}, ${cpu} (${cpus().length} cores), three.js r${THREE_REVISION}.`,
  `three.js's Ray assumes a unit direction and has no tMin: its errors on "scaled-d" and "surface-spawn" are that semantics.`,
  `robust's throughput against the method it refines, timed as an interleaved pair (fresh processes, ${ofRuns}), at maxUlps ${ROBUST_ULPS.join(', ')}: ${ROBUST_KINDS.map(({ kind, robust }) => `${kind} robust/${robust!.base.method} ${vsBase(kind)}`).join('; ')} (targets: ${ROBUST_KINDS.map(({ kind, robust }) => `${kind} ${robust!.targets}`).join(', ')}).`,
  '',
  '### Speed against both peers',
  '',
  speedTable(),
].join('\n');
const md = markdown(entries, header);
console.log(md);
mkdirSync('bench-results', { recursive: true });
const speed = pairs.map((p) => ({
  kind: p.kind,
  method: p.m.method,
  precision: p.m.precision,
  maxUlps: p.m.maxUlps,
  peer: p.peer,
  ...timing(p.kind, p.m, p.peer),
}));
writeFileSync(
  'bench-results/report.json',
  JSON.stringify(
    {
      node: process.version,
      cpu,
      three: THREE_REVISION,
      n,
      rounds,
      repeats: REPEATS,
      cpus: CPUS,
      robustVsBase,
      robustVsBaseSlowestCpu: robustVsBaseSlow,
      speed,
      slowestCpu: pairs.map((p) => ({ kind: p.kind, peer: p.peer, ...slowest(p.kind, p.m, p.peer) })),
      entries,
    },
    null,
    2,
  ),
);
writeFileSync('bench-results/report.md', md + '\n');
writeFileSync('bench-results/report.svg', svg(entries, 'raylab: speed against wrong verdicts on the hard cases'));
console.log('wrote bench-results/report.json, report.md, report.svg');
