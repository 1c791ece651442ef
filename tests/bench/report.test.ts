// The report's figure: robust's error knob drawn as one curve, in both rows
// (wrong verdicts and worst t error), text at 12 px or more, and the t-error
// row placing each entry by its worst ulps on the hard cases.
import { describe, expect, test } from 'vitest';
import { hardUlps, knobOf, svg } from '../../src/bench/report';
import type { FamilyStats } from '../../src/bench/hardcases';
import type { Entry } from '../../src/bench/summary';

function fam(family: string, misclassified: number, ulpMax: number): FamilyStats {
  return {
    family,
    method: 'm',
    precision: 'float64',
    cases: 100,
    misclassified,
    cracks: 0,
    ulpMedian: ulpMax / 2,
    ulpP99: ulpMax,
    ulpMax,
    baryMax: NaN,
  } as FamilyStats;
}

const entry = (name: string, speed: number, wrong: number, ulps: number, ordinaryUlps = 0): Entry => ({
  name,
  kind: 'sphere',
  mTestsPerS: speed,
  ratio: 1,
  families: [fam('tiny-far', wrong, ulps), fam('ordinary', 0, ordinaryUlps)],
});

const ENTRIES: Entry[] = [
  entry('three.js Ray', 30, 12, 1e8),
  entry('stable float64', 60, 0, 300),
  entry('robust float64 ≤1 ulps', 10, 0, 0),
  entry('robust float64 ≤4 ulps', 25, 0, 3),
  entry('robust float64 ≤16 ulps', 35, 0, 12),
  entry('robust float64 ≤64 ulps', 40, 0, 50),
];

describe('report figure', () => {
  test('knobOf reads the bound from robust entries only', () => {
    expect(knobOf(ENTRIES[2])).toBe(1);
    expect(knobOf(ENTRIES[5])).toBe(64);
    expect(knobOf(ENTRIES[1])).toBeUndefined();
    expect(knobOf(ENTRIES[0])).toBeUndefined();
  });

  test('hardUlps is the worst over the hard-case families, leaving the ordinary scene out', () => {
    expect(hardUlps(entry('x', 1, 0, 7, 9000))).toBe(7);
  });

  test("robust's knob is one green curve per row, its points in order of the bound", () => {
    const s = svg(ENTRIES, 'test');
    const curves = [...s.matchAll(/<polyline fill="none" stroke="#009e73"[^>]*points="([^"]+)"/g)].map((m) =>
      m[1].split(' ').map((p) => p.split(',').map(Number)),
    );
    expect(curves).toHaveLength(2); // wrong verdicts and t error, spheres only here
    for (const c of curves) expect(c).toHaveLength(4);
    // x grows with speed: 10, 25, 35, 40 M tests/s in order of the bound 1, 4, 16, 64.
    for (const c of curves) for (let i = 1; i < c.length; i++) expect(c[i][0]).toBeGreaterThan(c[i - 1][0]);
    // In the t-error row y falls as the error grows (SVG y points down): 0 (the floor), 3, 12, 50 ulps.
    const tRow = curves[1];
    for (let i = 1; i < tRow.length; i++) expect(tRow[i][1]).toBeLessThan(tRow[i - 1][1]);
  });

  test('every text is 12 px or more; the knob after its first point is labelled by its bound alone', () => {
    const s = svg(ENTRIES, 'test');
    const sizes = [...s.matchAll(/font-size="(\d+)"/g)].map((m) => Number(m[1]));
    expect(Math.min(...sizes)).toBeGreaterThanOrEqual(12);
    expect(s).toContain('≤4');
    expect(s).toContain('robust float64 ≤1 ulps');
  });
});
