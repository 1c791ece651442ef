// The speed-against-error harness in a Web Worker, for the page's "Speed vs
// error" view: the same kernels, peers and hard cases as `npm run bench`, run in
// the reader's browser without blocking the page. Messages: { type: 'run' }
// in; { type: 'progress', done, total, label } and { type: 'done', entries,
// svg, header } out; and { type: 'cracks', options } in, { type: 'cracks',
// image } out (the page's crack view, src/bench/cracks.ts).
import { DEFAULT_MAX_ULPS } from '../math';
import { castCracks, type CrackOptions } from './cracks';
import {
  buildEntries,
  kernel,
  PEERS,
  peerContestant,
  ROBUST,
  ROBUST_BASE,
  SPHERE_CONTENDERS,
  TRIANGLE_CONTENDERS,
  type PeerTimings,
} from './entries';
import { timePairs } from './harness';
import { svg } from './report';
import { makeScene } from './scene';

const post = (m: unknown) => (self as unknown as { postMessage(m: unknown): void }).postMessage(m);

function run(n: number, rounds: number, cases: number): void {
  const total = 6;
  let done = 0;
  const step = (l: string) => post({ type: 'progress', done: done++, total, label: l });
  step('making the ordinary scene');
  const scene = makeScene(n);
  const out = new Float64Array(n);
  /** Each kernel in a pair with each peer, interleaved. */
  const timed = (kind: 'sphere' | 'triangle', ms: typeof SPHERE_CONTENDERS): PeerTimings => {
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
  step('timing the sphere kernels against both three.js peers');
  const st = timed('sphere', SPHERE_CONTENDERS);
  step('timing the triangle kernels against both three.js peers');
  const tt = timed('triangle', TRIANGLE_CONTENDERS);
  step('robust against stable and watertight');
  const [rs, rt] = (['sphere', 'triangle'] as const).map(
    (k) => timePairs(kernel(k, ROBUST_BASE[k], scene, out), [kernel(k, ROBUST, scene, out)], n, rounds, 5)[0],
  );
  step('the hard cases against exact');
  const entries = buildEntries(st, tt, cases);
  step('drawing');
  const header = `${n} ray–primitive pairs, ${rounds} interleaved rounds, in this browser; hard cases: ${cases} per family. robust (t certified within ${DEFAULT_MAX_ULPS} ulps) runs at ${rs.ratio.toFixed(2)}× stable’s throughput and ${rt.ratio.toFixed(2)}× watertight’s.`;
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
