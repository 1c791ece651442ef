// The speed-against-error harness in a Web Worker, for the page's "Speed vs
// error" view: the same kernels, peer and hard cases as `npm run bench`, run in
// the reader's browser without blocking the page. Messages: { type: 'run' }
// in; { type: 'progress', done, total, label } and { type: 'done', entries,
// svg, header } out.
import { intersectSpheres, intersectTriangles, type Precision } from '../math';
import { makePeerData, peerSpheres, peerSphereTs, peerTriangles, peerTriangleTs } from '../scene/threePeer';
import { compare, measure, sphereFamilies, triangleFamilies } from './hardcases';
import { median, timePairs } from './harness';
import { svg, type Entry } from './report';
import { makeScene } from './scene';

type M = { method: string; precision: Precision };
const SPHERE: M[] = [
  { method: 'textbook', precision: 'float64' },
  { method: 'stable', precision: 'float64' },
  { method: 'robust', precision: 'float64' },
  { method: 'textbook', precision: 'float32' },
  { method: 'stable', precision: 'float32' },
];
const TRIANGLE: M[] = ['cramer', 'moller-trumbore', 'watertight'].flatMap((method) => [
  { method, precision: 'float64' as Precision },
  { method, precision: 'float32' as Precision },
]);
const label = (m: M) => `${m.method} ${m.precision}`;

const post = (m: unknown) => (self as unknown as { postMessage(m: unknown): void }).postMessage(m);

function run(n: number, rounds: number, cases: number): void {
  const total = 6;
  let done = 0;
  const step = (l: string) => post({ type: 'progress', done: done++, total, label: l });
  step('making the ordinary scene');
  const scene = makeScene(n);
  const out = new Float64Array(n);
  const peer = makePeerData(scene.sphereRays, scene.spheres, new Float64Array(0));
  const peerT = makePeerData(scene.triangleRays, new Float64Array(0), scene.triangles);
  step('timing the sphere kernels');
  const st = timePairs(
    { name: 'three.js Ray', run: () => peerSpheres(peer) },
    [
      ...SPHERE.map((m) => ({
        name: label(m),
        run: () =>
          intersectSpheres(scene.sphereRays, scene.spheres, out, m as { method: 'stable'; precision: Precision }),
      })),
    ],
    n,
    rounds,
    5,
  );
  step('timing the triangle kernels');
  const tt = timePairs(
    { name: 'three.js Ray', run: () => peerTriangles(peerT) },
    [
      ...TRIANGLE.map((m) => ({
        name: label(m),
        run: () =>
          intersectTriangles(
            scene.triangleRays,
            scene.triangles,
            out,
            m as { method: 'watertight'; precision: Precision },
          ),
      })),
    ],
    n,
    rounds,
    5,
  );
  step('the sphere hard cases against exact');
  const sf = sphereFamilies(cases);
  const entries: Entry[] = [];
  entries.push({
    name: 'three.js Ray',
    kind: 'sphere',
    mTestsPerS: median(st.map((t) => t.peerMTestsPerS)),
    ratio: 1,
    families: sf.map((f) => {
      const ts = new Float64Array(f.exact.length);
      peerSphereTs(f.rays, f.spheres, ts);
      return compare(f, ts, 'three.js', 'float64');
    }),
  });
  SPHERE.forEach((m, k) =>
    entries.push({
      name: label(m),
      kind: 'sphere',
      mTestsPerS: st[k].mTestsPerS,
      ratio: st[k].ratio,
      families: sf.map((f) => measure(f, m.method, m.precision)),
    }),
  );
  step('the triangle hard cases against exact');
  const tf = triangleFamilies(cases);
  entries.push({
    name: 'three.js Ray',
    kind: 'triangle',
    mTestsPerS: median(tt.map((t) => t.peerMTestsPerS)),
    ratio: 1,
    families: tf.map((f) => {
      const ts = new Float64Array(f.exact.length);
      peerTriangleTs(f.rays, f.triangles, ts);
      return compare(f, ts, 'three.js', 'float64');
    }),
  });
  TRIANGLE.forEach((m, k) =>
    entries.push({
      name: label(m),
      kind: 'triangle',
      mTestsPerS: tt[k].mTestsPerS,
      ratio: tt[k].ratio,
      families: tf.map((f) => measure(f, m.method, m.precision)),
    }),
  );
  step('drawing');
  const header = `${n} ray–primitive pairs, ${rounds} interleaved rounds, in this browser; hard cases: ${cases} per family.`;
  post({ type: 'done', entries, svg: svg(entries, 'speed against wrong verdicts, measured in this browser'), header });
}

self.onmessage = (ev: MessageEvent) => {
  const m = ev.data as { type: string; n?: number; rounds?: number; cases?: number };
  if (m?.type !== 'run') return;
  try {
    run(m.n ?? 16384, m.rounds ?? 7, m.cases ?? 200);
  } catch (err) {
    post({ type: 'error', message: String((err as Error)?.message ?? err) });
  }
};
