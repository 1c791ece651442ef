// Writes tests/math/frozen/kernels.json: the hard-case family inputs (100
// cases each, from src/bench/hardcases.ts at the time of writing) and the
// digests of what the kernels and traces compute on them. Run with
// `npx tsx tests/math/frozen/write.ts` only to freeze a deliberate change;
// `--only PATTERN` rewrites just the digests whose key contains PATTERN
// (say which change, and why, in the commit).
import { readFileSync, writeFileSync } from 'node:fs';
import { sphereFamilies, triangleFamilies } from '../../../src/bench/hardcases';
import { computeDigests, pack, unpack, type FrozenFamily } from './digest';

const file = new URL('./kernels.json', import.meta.url);
const only = process.argv.indexOf('--only');
if (only >= 0) {
  const pattern = process.argv[only + 1];
  const frozen = JSON.parse(readFileSync(file, 'utf8')) as { families: string; digests: Record<string, string> };
  const now = computeDigests(unpack(frozen.families));
  let changed = 0;
  for (const k of Object.keys(now))
    if (k.includes(pattern) && frozen.digests[k] !== now[k]) {
      frozen.digests[k] = now[k];
      changed++;
    }
  writeFileSync(file, JSON.stringify(frozen, null, 2) + '\n');
  console.log(`rewrote ${changed} digests matching '${pattern}'`);
} else {
  const families: FrozenFamily[] = [
    ...sphereFamilies(100).map((f) => ({ id: f.id, kind: f.kind, tMin: f.tMin, rays: f.rays, prims: f.spheres })),
    ...triangleFamilies(100).map((f) => ({ id: f.id, kind: f.kind, tMin: 0, rays: f.rays, prims: f.triangles })),
  ];
  const packed = pack(families);
  const digests = computeDigests(unpack(packed));
  writeFileSync(file, JSON.stringify({ families: packed, digests }, null, 2) + '\n');
  console.log(`froze ${Object.keys(digests).length} digests`);
}
