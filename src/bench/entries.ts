// What the CLI and the page's worker share: the contestants (every method ×
// precision with a batch kernel, from the registry), the two three.js peers,
// and turning timings into report entries with the hard-case error figures,
// three.js included.
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  type Kind,
  type Precision,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../math';
import {
  makePeerData,
  peer2Spheres,
  peer2Triangles,
  peerSpheres,
  peerSphereTs,
  peerTriangles,
  peerTriangleTs,
} from './peers/threePeer';
import { compare, measure, sphereFamilies, triangleFamilies, type Family } from './hardcases';
import { median, type Contestant, type PairTiming } from './harness';
import type { BenchScene } from './scene';
import type { Entry } from './summary';

/** A kernel to time: method and precision, and robust's certified bound on t (maxUlps, default 4). */
export type Contender = { method: string; precision: Precision; maxUlps?: number };

/** robust's error knob, drawn as one curve: t certified within 1, 4, 16 and 64 ulps. */
export const ROBUST_ULPS = [1, 4, 16, 64];

/** Every method × precision of a kind with a batch kernel (the registry's), float64 first, robust at each point of its error knob. */
const contendersOf = (kind: Kind): Contender[] =>
  batchCombinations(kind).flatMap((c) =>
    c.method === 'robust' ? ROBUST_ULPS.map((maxUlps) => ({ ...c, maxUlps })) : [c],
  );

/**
 * The primitives the bench times, in report order, and what it needs of each:
 * the one per-primitive table of the bench, which cli.ts, worker.ts and
 * report.ts iterate (a new primitive is a row here, its scene, peer and
 * families, not a branch in each of them).
 */
export interface BenchKind {
  kind: Kind;
  /** The report's heading and the figure's column title. */
  title: string;
  contenders: Contender[];
  /** The hard-case families (and the ordinary scene) with `cases` each. */
  families: (cases: number) => Family[];
  /** Each family case measures the β, γ error too. */
  bary: boolean;
  /** robust and the method it refines, timed as a pair (the speed issue's ratio), with the targets the report states. */
  robust?: { base: Contender; targets: string };
}

export const BENCH_KINDS: readonly BenchKind[] = [
  {
    kind: 'sphere',
    title: 'Spheres',
    contenders: contendersOf('sphere'),
    families: (cases) => sphereFamilies(cases),
    bary: false,
    robust: { base: { method: 'stable', precision: 'float64' }, targets: '≥ 0.6 at 64 and ≥ 0.4 at 4' },
  },
  {
    kind: 'triangle',
    title: 'Triangles',
    contenders: contendersOf('triangle'),
    families: (cases) => triangleFamilies(cases),
    bary: true,
    robust: { base: { method: 'watertight', precision: 'float64' }, targets: '≥ 0.75 at 64 and ≥ 0.6 at 4' },
  },
];

/** One value per kind the bench times. */
export const perKind = <T>(f: (b: BenchKind) => T): Record<Kind, T> =>
  Object.fromEntries(BENCH_KINDS.map((b) => [b.kind, f(b)])) as Record<Kind, T>;

/** The row of a kind the bench times (a RangeError for any other). */
export function benchKind(kind: string): BenchKind {
  const k = BENCH_KINDS.find((b) => b.kind === kind);
  if (!k)
    throw new RangeError(`no bench for kind ${JSON.stringify(kind)}: ${BENCH_KINDS.map((b) => b.kind).join(', ')}`);
  return k;
}

export const label = (m: Contender) =>
  m.maxUlps === undefined ? `${m.method} ${m.precision}` : `${m.method} ${m.precision} ≤${m.maxUlps} ulps`;

/** One batch kernel over the ordinary scene, as a contestant for the harness (out receives the t's). */
export function kernel(kind: Kind, m: Contender, scene: BenchScene, out: Float64Array): Contestant {
  return kind === 'sphere'
    ? { name: label(m), run: () => intersectSpheres(scene.sphereRays, scene.spheres, out, m as SphereBatchOptions) }
    : {
        name: label(m),
        run: () => intersectTriangles(scene.triangleRays, scene.triangles, out, m as TriangleBatchOptions),
      };
}

export const ROBUST: Contender = { method: 'robust', precision: 'float64' };

/** The peers: P1, three.js objects per test (as a scene graph holds them); P2, one reused Ray filled from the arrays. */
export const PEERS = ['P1', 'P2'] as const;
export type PeerId = (typeof PEERS)[number];
export const PEER_NAMES: Record<PeerId, string> = {
  P1: 'three.js Ray',
  P2: 'three.js Ray, reused (P2)',
};

/** A peer over the ordinary scene, as a contestant for the harness (P1 builds its objects here, once). */
export function peerContestant(peer: PeerId, kind: Kind, scene: BenchScene): Contestant {
  const name = PEER_NAMES[peer];
  const { n } = scene;
  if (peer === 'P2')
    return kind === 'sphere'
      ? { name, run: () => peer2Spheres(scene.sphereRays, scene.spheres, n) }
      : { name, run: () => peer2Triangles(scene.triangleRays, scene.triangles, n) };
  if (kind === 'sphere') {
    const data = makePeerData(scene.sphereRays, scene.spheres, new Float64Array(0));
    return { name, run: () => peerSpheres(data) };
  }
  const data = makePeerData(scene.triangleRays, new Float64Array(0), scene.triangles);
  return { name, run: () => peerTriangles(data) };
}

/** Timings per peer, one per contender in contender order. */
export type PeerTimings = Record<PeerId, PairTiming[]>;

/**
 * Report entries, per kind in BENCH_KINDS's order: the two peers first
 * (ratio: against P1, as the kernels'), then each contender (its ratio
 * against P1; the CLI lists P2's beside). `times[kind]`: one timing per
 * contender, in contender order.
 */
export function buildEntries(times: Readonly<Record<Kind, PeerTimings>>, cases: number): Entry[] {
  const entries: Entry[] = [];
  for (const { kind, contenders, families: familiesOf } of BENCH_KINDS) {
    const fams = familiesOf(cases);
    const { P1, P2 } = times[kind];
    // three.js's verdicts are the same for both peers: one set of error figures.
    const families = fams.map((f) => {
      const ts = new Float64Array(f.exact.length);
      if (f.kind === 'sphere') peerSphereTs(f.rays, f.spheres, ts);
      else peerTriangleTs(f.rays, f.triangles, ts);
      return compare(f, ts, 'three.js', 'float64');
    });
    const p1 = median(P1.map((t) => t.peerMTestsPerS)),
      p2 = median(P2.map((t) => t.peerMTestsPerS));
    entries.push({ name: PEER_NAMES.P1, kind, mTestsPerS: p1, ratio: 1, families });
    entries.push({ name: PEER_NAMES.P2, kind, mTestsPerS: p2, ratio: p2 / p1, families });
    contenders.forEach((m, k) =>
      entries.push({
        name: label(m),
        kind,
        mTestsPerS: P1[k].mTestsPerS,
        ratio: P1[k].ratio,
        families: fams.map((f) => measure(f, m.method, m.precision, m.maxUlps)),
      }),
    );
  }
  return entries;
}
