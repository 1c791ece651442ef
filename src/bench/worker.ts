// The speed-against-error harness in a Web Worker, for the page's "Speed vs
// error" view: the same kernels, peers and hard cases as `npm run bench`, run in
// the reader's browser without blocking the page. Messages: { type: 'run' }
// in; { type: 'progress', done, total, label } and { type: 'done', entries,
// svg, header } out; and { type: 'cracks', options } in, { type: 'cracks',
// image } out (the page's crack view, src/bench/cracks.ts).
import { DEFAULT_MAX_ULPS, type Kind } from '../math';
import { castCracks, type CrackOptions } from './cracks';
import {
  BENCH_KINDS,
  buildEntries,
  kernel,
  PEERS,
  peerContestant,
  ROBUST,
  type Contender,
  type PeerTimings,
} from './entries';
import { timePairs } from './harness';
import { svg } from './report';
import { makeScene } from './scene';

const post = (m: unknown) => (self as unknown as { postMessage(m: unknown): void }).postMessage(m);

function run(n: number, rounds: number, cases: number): void {
  const robustKinds = BENCH_KINDS.filter((b) => b.robust);
  const total = BENCH_KINDS.length + (robustKinds.length ? 1 : 0) + 3;
  let done = 0;
  const step = (l: string) => post({ type: 'progress', done: done++, total, label: l });
  step('making the ordinary scene');
  const scene = makeScene(n);
  const out = new Float64Array(n);
  /** Each kernel in a pair with each peer, interleaved. */
  const timed = (kind: Kind, ms: Contender[]): PeerTimings => {
    const [P1, P2] = PEERS.map((peer) =>
      timePairs(
        peerContestant(peer, kind, scene),
        ms.map((m) => kernel(kind, m, scene, out)),
        n,
        rounds,
        5,
      ),
    );
    return { P1, P2 };
  };
  const times = {} as Record<Kind, PeerTimings>;
  for (const { kind, contenders } of BENCH_KINDS) {
    step(`timing the ${kind} kernels against both three.js peers`);
    times[kind] = timed(kind, contenders);
  }
  const bases = robustKinds.map(({ robust }) => robust!.base.method);
  if (robustKinds.length) step(`robust against ${bases.join(' and ')}`);
  const vsBase = robustKinds.map(
    ({ kind, robust }) =>
      timePairs(kernel(kind, robust!.base, scene, out), [kernel(kind, ROBUST, scene, out)], n, rounds, 5)[0],
  );
  step('the hard cases against exact');
  const entries = buildEntries(times, cases);
  step('drawing');
  const knob = vsBase.length
    ? ` robust (t certified within ${DEFAULT_MAX_ULPS} ulps) runs at ${vsBase.map((t, k) => `${t.ratio.toFixed(2)}× ${bases[k]}’s${k ? '' : ' throughput'}`).join(' and ')}.`
    : '';
  const header = `${n} ray–primitive pairs, ${rounds} interleaved rounds, in this browser; hard cases: ${cases} per family.${knob}`;
  post({ type: 'done', entries, svg: svg(entries, 'speed against wrong verdicts, measured in this browser'), header });
}

self.onmessage = (ev: MessageEvent) => {
  const m = ev.data as { type: string; n?: number; rounds?: number; cases?: number; options?: CrackOptions };
  try {
    if (m?.type === 'cracks' && m.options) {
      const image = castCracks(m.options);
      (self as unknown as { postMessage(m: unknown, t: Transferable[]): void }).postMessage({ type: 'cracks', image }, [
        image.pixels.buffer,
      ]);
      return;
    }
    if (m?.type !== 'run') return;
    run(m.n ?? 16384, m.rounds ?? 7, m.cases ?? 200);
  } catch (err) {
    post({ type: 'error', message: String((err as Error)?.message ?? err) });
  }
};
// Alive and listening: the page's start watchdog waits for this (src/panels/workers.ts).
post({ type: 'ready' });
