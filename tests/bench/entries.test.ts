// The bench's per-primitive table (BENCH_KINDS): one row per primitive the
// registry has, each timing every batch kernel of its kind, robust's base a
// batch kernel of the same kind; a kind it has no row for is a RangeError.
import { describe, expect, test } from 'vitest';
import { BENCH_KINDS, benchKind, perKind, ROBUST_ULPS } from '../../src/bench/entries';
import { batchCombinations, hasPrecision, methodsOf } from '../../src/math';

describe('BENCH_KINDS', () => {
  test('spheres, then triangles, titled as the report heads them', () => {
    expect(BENCH_KINDS.map((b) => [b.kind, b.title, b.bary])).toEqual([
      ['sphere', 'Spheres', false],
      ['triangle', 'Triangles', true],
    ]);
  });

  test.each(BENCH_KINDS.map((b) => [b.kind, b] as const))(
    '%s: every batch kernel, robust at each knob point',
    (kind, b) => {
      const expected = batchCombinations(kind).flatMap((c) =>
        c.method === 'robust' ? ROBUST_ULPS.map((maxUlps) => ({ ...c, maxUlps })) : [c],
      );
      expect(b.contenders).toEqual(expected);
      // robust's base is another batch method of the kind, in float64.
      const base = b.robust!.base;
      expect(base.method).not.toBe('robust');
      expect(methodsOf(kind, { batch: true })).toContain(base.method);
      expect(hasPrecision(kind, base.method, base.precision)).toBe(true);
    },
  );

  test('perKind: one value per row, keyed by kind', () => {
    expect(perKind((b) => b.title)).toEqual({ sphere: 'Spheres', triangle: 'Triangles' });
  });

  test('benchKind: the row, or a RangeError naming the kinds', () => {
    expect(benchKind('triangle')).toBe(BENCH_KINDS[1]);
    expect(() => benchKind('plane')).toThrow(RangeError);
    expect(() => benchKind('plane')).toThrow(/"plane".*sphere, triangle/);
  });
});
