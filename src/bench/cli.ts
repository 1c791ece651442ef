// npm run bench: the batch kernels against three.js's Ray on the same 64k
// rays and primitives, interleaved in one process. Prints M tests/s and the
// ratio to the peer, and writes bench-results/report.json.
import { mkdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { intersectSpheres, intersectTriangles } from '../math';
import { makePeerData, peerSpheres, peerTriangles, THREE_REVISION } from '../scene/threePeer';
import { timeInterleaved, type Timing } from './harness';
import { makeScene } from './scene';

const n = Number(process.env.BENCH_N ?? 65536);
const rounds = Number(process.env.BENCH_ROUNDS ?? 21);
const scene = makeScene(n);
const out = new Float64Array(n);
const peer = makePeerData(scene.sphereRays, scene.spheres, new Float64Array(0));
const peerT = makePeerData(scene.triangleRays, new Float64Array(0), scene.triangles);

const sphere = timeInterleaved(
  [
    { name: 'three.js Ray.intersectSphere', run: () => peerSpheres(peer) },
    { name: 'textbook', run: () => intersectSpheres(scene.sphereRays, scene.spheres, out, { method: 'textbook' }) },
    { name: 'stable', run: () => intersectSpheres(scene.sphereRays, scene.spheres, out, { method: 'stable' }) },
    { name: 'robust', run: () => intersectSpheres(scene.sphereRays, scene.spheres, out, { method: 'robust' }) },
  ],
  n,
  rounds,
);
const triangle = timeInterleaved(
  [
    { name: 'three.js Ray.intersectTriangle', run: () => peerTriangles(peerT) },
    { name: 'cramer', run: () => intersectTriangles(scene.triangleRays, scene.triangles, out, { method: 'cramer' }) },
    {
      name: 'moller-trumbore',
      run: () => intersectTriangles(scene.triangleRays, scene.triangles, out, { method: 'moller-trumbore' }),
    },
    {
      name: 'watertight',
      run: () => intersectTriangles(scene.triangleRays, scene.triangles, out, { method: 'watertight' }),
    },
  ],
  n,
  rounds,
);

function table(title: string, rows: Timing[]): string {
  const peerRow = rows[0];
  const lines = [
    `${title}`,
    `${'method'.padEnd(32)} ${'M tests/s'.padStart(10)} ${'× three.js'.padStart(11)} ${'hits'.padStart(7)}`,
  ];
  for (const r of rows)
    lines.push(
      `${r.name.padEnd(32)} ${r.mTestsPerS.toFixed(1).padStart(10)} ${(peerRow.medianMs / r.medianMs).toFixed(2).padStart(11)} ${String(r.hits).padStart(7)}`,
    );
  return lines.join('\n');
}

const cpu = cpus()[0]?.model ?? 'unknown CPU';
console.log(`raylab bench: ${n} ray–primitive pairs, ${rounds} interleaved rounds after warm-up, medians`);
console.log(`node ${process.version}, ${cpu} (${cpus().length} cores), three.js r${THREE_REVISION}\n`);
console.log(table('Spheres', sphere));
console.log();
console.log(table('Triangles', triangle));

mkdirSync('bench-results', { recursive: true });
writeFileSync(
  'bench-results/report.json',
  JSON.stringify({ node: process.version, cpu, three: THREE_REVISION, n, rounds, sphere, triangle }, null, 2),
);
console.log('\nwrote bench-results/report.json');
