// The crack view's lesson, held in node: zoomed onto the fan's apex (¼ ulp of
// the origin per pixel), Möller–Trumbore and Cramer let rays through in both
// precisions; watertight and robust let none through and hit nothing falsely.
import { afterAll, expect, test } from 'vitest';
import { castCracks } from '../../src/bench/cracks';
import { scaled } from '../profile';

// 128 × 128 pixels (32 × 32, the window's centre at the same zoom, in the mutation profile).
const SIZE = scaled(128, 32);
// Deterministic but heavy (robust casts 16k rays, exact on the hard ones): seconds alone, more on a busy machine.
const SLOW = 120_000;
const rows: string[] = [];
afterAll(() => console.log(rows.join('\n')));
const cast = (method: 'cramer' | 'moller-trumbore' | 'watertight' | 'robust', precision: 'float64' | 'float32') => {
  const r = castCracks({ mesh: 'fan', aim: 'vertex', method, precision, ulpsPerPixel: 0.25, size: SIZE });
  rows.push(`fan apex, ¼ ulp/pixel: ${method} ${precision}: ${r.cracks} cracks, ${r.falseHits} false hits`);
  // the window lies inside the fan: the reference hits every pixel
  expect(r.referenceHits).toBe(SIZE * SIZE);
  return r;
};

test.each(['cramer', 'moller-trumbore'] as const)(
  '%s cracks at the shared vertex, float32 and float64',
  (m) => {
    for (const p of ['float32', 'float64'] as const) expect(cast(m, p).cracks, p).toBeGreaterThan(0);
  },
  SLOW,
);

test(
  'watertight (both precisions) and robust: no cracks, no false hits',
  () => {
    for (const [m, p] of [
      ['watertight', 'float32'],
      ['watertight', 'float64'],
      ['robust', 'float64'],
    ] as const) {
      const r = cast(m, p);
      expect(r.cracks, `${m} ${p}`).toBe(0);
      expect(r.falseHits, `${m} ${p}`).toBe(0);
    }
  },
  SLOW,
);
