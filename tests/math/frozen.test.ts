// The kernels and traces compute today what they computed when the frozen
// copy was taken (tests/math/frozen/kernels.json, written from the kernels
// before the speed and single-source rewrites): every t of every kernel on
// the benchmark's scene, on seeded random cases and on the hard-case
// families, and every step value of the traces, bit for bit.
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { computeDigests, unpack } from './frozen/digest';

const frozen = JSON.parse(readFileSync(new URL('./frozen/kernels.json', import.meta.url), 'utf8')) as {
  families: string;
  digests: Record<string, string>;
};

test('every frozen digest is reproduced bit for bit', () => {
  const now = computeDigests(unpack(frozen.families));
  expect(Object.keys(now).sort()).toEqual(Object.keys(frozen.digests).sort());
  const differ = Object.keys(now).filter((k) => now[k] !== frozen.digests[k]);
  expect(differ).toEqual([]);
}, 120_000);
