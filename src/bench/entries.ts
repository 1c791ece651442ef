// What the CLI and the page's worker share: the contestants (every method ×
// precision with a kernel) and turning timings into report entries with the
// hard-case error figures, three.js included.
import {
  batchCombinations,
  intersectSpheres,
  intersectTriangles,
  type Precision,
  type SphereBatchOptions,
  type TriangleBatchOptions,
} from '../math';
import { peerSphereTs, peerTriangleTs } from '../scene/threePeer';
import { compare, measure, sphereFamilies, triangleFamilies } from './hardcases';
import { median, type Contestant, type PairTiming } from './harness';
import type { BenchScene } from './scene';
import type { Entry } from './summary';

/** A kernel to time: method and precision, and robust's certified bound on t (maxUlps, default 4). */
export type Contender = { method: string; precision: Precision; maxUlps?: number };

/** robust's error knob, drawn as one curve: t certified within 1, 4, 16 and 64 ulps. */
export const ROBUST_ULPS = [1, 4, 16, 64];

/**
 * Every sphere method × precision with a batch kernel (the registry's), float64
 * first, robust at each point of its error knob.
 */
const withKnob = (cs: Contender[]): Contender[] =>
  cs.flatMap((c) => (c.method === 'robust' ? ROBUST_ULPS.map((maxUlps) => ({ ...c, maxUlps })) : [c]));
export const SPHERE_CONTENDERS: Contender[] = withKnob(batchCombinations('sphere'));

/** Every triangle method × precision with a batch kernel, float64 first, robust at 1, 4, 16, 64 ulps. */
export const TRIANGLE_CONTENDERS: Contender[] = withKnob(batchCombinations('triangle'));

export const label = (m: Contender) =>
  m.maxUlps === undefined ? `${m.method} ${m.precision}` : `${m.method} ${m.precision} ≤${m.maxUlps} ulps`;

/** One batch kernel over the ordinary scene, as a contestant for the harness (out receives the t's). */
export function kernel(kind: 'sphere' | 'triangle', m: Contender, scene: BenchScene, out: Float64Array): Contestant {
  return kind === 'sphere'
    ? { name: label(m), run: () => intersectSpheres(scene.sphereRays, scene.spheres, out, m as SphereBatchOptions) }
    : {
        name: label(m),
        run: () => intersectTriangles(scene.triangleRays, scene.triangles, out, m as TriangleBatchOptions),
      };
}

/** robust and the method it refines, whose throughput the precision issue's target is a fraction of. */
export const ROBUST_BASE = {
  sphere: { method: 'stable', precision: 'float64' },
  triangle: { method: 'watertight', precision: 'float64' },
} as const satisfies Record<string, Contender>;
export const ROBUST: Contender = { method: 'robust', precision: 'float64' };

/** Report entries: three.js first, then each contender, timings in contender order. */
export function buildEntries(sphereTimes: PairTiming[], triangleTimes: PairTiming[], cases: number): Entry[] {
  const sf = sphereFamilies(cases);
  const tf = triangleFamilies(cases);
  const entries: Entry[] = [];
  entries.push({
    name: 'three.js Ray',
    kind: 'sphere',
    mTestsPerS: median(sphereTimes.map((t) => t.peerMTestsPerS)),
    ratio: 1,
    families: sf.map((f) => {
      const ts = new Float64Array(f.exact.length);
      peerSphereTs(f.rays, f.spheres, ts);
      return compare(f, ts, 'three.js', 'float64');
    }),
  });
  SPHERE_CONTENDERS.forEach((m, k) =>
    entries.push({
      name: label(m),
      kind: 'sphere',
      mTestsPerS: sphereTimes[k].mTestsPerS,
      ratio: sphereTimes[k].ratio,
      families: sf.map((f) => measure(f, m.method, m.precision, m.maxUlps)),
    }),
  );
  entries.push({
    name: 'three.js Ray',
    kind: 'triangle',
    mTestsPerS: median(triangleTimes.map((t) => t.peerMTestsPerS)),
    ratio: 1,
    families: tf.map((f) => {
      const ts = new Float64Array(f.exact.length);
      peerTriangleTs(f.rays, f.triangles, ts);
      return compare(f, ts, 'three.js', 'float64');
    }),
  });
  TRIANGLE_CONTENDERS.forEach((m, k) =>
    entries.push({
      name: label(m),
      kind: 'triangle',
      mTestsPerS: triangleTimes[k].mTestsPerS,
      ratio: triangleTimes[k].ratio,
      families: tf.map((f) => measure(f, m.method, m.precision, m.maxUlps)),
    }),
  );
  return entries;
}
