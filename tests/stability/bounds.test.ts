// Every stated bound (src/math/bounds.ts) held on the very cases the
// benchmark's report measures: the ordinary scene (65,536 cases) and each
// hard-case family (400 cases each), every method × precision with a kernel.
// A measured figure above its bound fails; so does a kernel, a family or a
// figure without a stated bound.
import { describe, expect, test } from 'vitest';
import { basisOf, BOUNDS, boundOf, INF, SPHERE_FAMILY_IDS, TRIANGLE_FAMILY_IDS } from '../../src/math/bounds';
import { batchCombinations } from '../../src/math/registry';
import {
  measure,
  ORDINARY_CASES as ORDINARY,
  sphereFamilies,
  triangleFamilies,
  type Family,
  type FamilyStats,
} from '../../src/bench/hardcases';
import { boundsTable } from '../../src/bench/report';
import { errorRate, wrongOf } from '../../src/bench/summary';
import { scaled } from '../profile';

// The report's cases: buildEntries(…, 400) in src/bench/entries.ts, and the
// bench scene's 65,536 (fewer, the first of them, in the mutation profile).
const CASES = scaled(400, 100);
const ORDINARY_CASES = scaled(ORDINARY, 4096);
const families: Family[] = [...sphereFamilies(CASES, ORDINARY_CASES), ...triangleFamilies(CASES, ORDINARY_CASES)];
const kinds = { sphere: SPHERE_FAMILY_IDS, triangle: TRIANGLE_FAMILY_IDS } as const;

describe('the table covers what the report measures', () => {
  test('every family, of both kinds, has the ids the bounds name, in the same order', () => {
    for (const kind of ['sphere', 'triangle'] as const)
      expect(families.filter((f) => f.kind === kind).map((f) => f.id)).toEqual([...kinds[kind]]);
  });

  test('every batch kernel (method × precision) has one entry, with a bound on every family', () => {
    // every batch kernel of the registry: the benchmark's contestants
    const kernels = (['sphere', 'triangle'] as const).flatMap((kind) =>
      batchCombinations(kind).map((c) => `${kind} ${c.method} ${c.precision}`),
    );
    const entries = BOUNDS.map((b) => `${b.kind} ${b.method} ${b.precision}`);
    expect([...entries].sort()).toEqual([...kernels].sort());
    for (const b of BOUNDS) {
      expect(Object.keys(b.families).sort(), `${b.method} ${b.precision}`).toEqual([...kinds[b.kind]].sort());
      for (const [id, s] of Object.entries(b.families)) {
        const at = `${b.method} ${b.precision} ${id}`;
        // verdicts and cracks: none allowed, or not bounded
        expect([0, INF], at).toContain(s.wrong);
        if (s.cracks !== undefined) expect([0, INF], at).toContain(s.cracks);
        // closed meshes state cracks; triangles state β/γ; every family with a hit states t
        expect(s.cracks !== undefined, at).toBe(id.startsWith('fan') || id.startsWith('ico'));
        expect(s.bary !== undefined, at).toBe(b.kind === 'triangle');
        expect(s.t !== undefined, at).toBe(id !== 'behind');
      }
    }
  });
});

for (const b of BOUNDS)
  describe(`${b.kind} ${b.method} ${b.precision} (${b.basis})`, () => {
    test.each(families.filter((f) => f.kind === b.kind).map((f) => [f.id, f] as const))(
      '%s: measured within the stated bound',
      (id, f) => {
        const s = measure(f, b.method, b.precision);
        const bound = boundOf(b.kind, b.method, b.precision, id)!;
        expect(s.misclassified, 'wrong verdicts').toBeLessThanOrEqual(bound.wrong);
        if (bound.cracks !== undefined) expect(s.cracks, 'cracks').toBeLessThanOrEqual(bound.cracks);
        // NaN: no case both hit (a family with no hit states no t bound)
        if (!Number.isNaN(s.ulpMax)) expect(s.ulpMax, 't ulps').toBeLessThanOrEqual(bound.t!);
        if (!Number.isNaN(s.baryMax)) expect(s.baryMax, 'β/γ in u').toBeLessThanOrEqual(bound.bary!);
        // a family stated to have hits has hits both agree on
        if (bound.t !== undefined && bound.wrong === 0) expect(s.ulpMax, 'no common hit').not.toBeNaN();
      },
      // the ordinary scene's 65,536 cases (and β, γ by trace for triangles): a second or two alone, more on a busy machine
      60_000,
    );
  });

test('the report prints each stated bound beside its measured worst, and flags one exceeded', () => {
  const fs = families.filter((f) => f.kind === 'sphere').slice(0, 2);
  const stats = fs.map((f) => measure(f, 'stable', 'float64'));
  const entry = { name: 'stable float64', kind: 'sphere' as const, mTestsPerS: 1, ratio: 1, families: stats };
  const md = boundsTable([entry]).join('\n');
  const o = stats[0];
  expect(o.family).toBe('ordinary');
  expect(md).toContain(`| ordinary | stable float64 | measured | 0 / 0 | ${o.ulpMax} / 256 |`);
  // a figure over its bound is flagged, not hidden
  const worse = { ...entry, families: [{ ...o, ulpMax: 300, misclassified: 2 }] };
  expect(boundsTable([worse]).join('\n')).toContain('| 2 / 0 **exceeds** | 300 / 256 **exceeds** |');
  // three.js states no bounds: no row
  expect(
    boundsTable([{ ...entry, name: 'three.js Ray', families: [{ ...o, method: 'three.js' }] }]).join('\n'),
  ).not.toContain('three.js');
});

test('the plotted wrong-verdict rate counts the hard cases only, not the ordinary scene’s many easy ones', () => {
  const f = (family: string, misclassified: number, cases: number, cracks = 0) =>
    ({ family, method: 'm', precision: 'float64', cases, misclassified, cracks }) as FamilyStats;
  const e = {
    name: 'm',
    kind: 'sphere' as const,
    mTestsPerS: 1,
    ratio: 1,
    families: [f('ordinary', 5, 65536), f('tiny-far', 3, 400), f('fan-edges', 1, 100, 2)],
  };
  expect(wrongOf(e)).toEqual({ wrong: 6, cases: 500 });
  expect(errorRate(e)).toBe(6 / 500);
});

test('boundOf and basisOf find the entry of the kind, method and precision asked, and none for others', () => {
  expect(boundOf('sphere', 'stable', 'float64', 'ordinary')).toEqual({ wrong: 0, t: 256 });
  expect(boundOf('sphere', 'stable', 'float32', 'ordinary')).toEqual({ wrong: 0, t: 1024 });
  expect(boundOf('sphere', 'textbook', 'float64', 'ordinary')).toEqual({ wrong: 0, t: 2 ** 16 });
  expect(boundOf('triangle', 'robust', 'float64', 'ordinary')).toEqual({ wrong: 0, t: 4, bary: 1 });
  expect(boundOf('sphere', 'robust', 'float64', 'ordinary')).toEqual({ wrong: 0, t: 4 });
  expect(boundOf('triangle', 'stable', 'float64', 'ordinary')).toBeUndefined();
  expect(boundOf('sphere', 'three.js', 'float64', 'ordinary')).toBeUndefined();
  expect(boundOf('sphere', 'stable', 'float64', 'no-such-family')).toBeUndefined();
  expect(basisOf('triangle', 'watertight', 'float64', 'cracks')).toBe('derived');
  expect(basisOf('triangle', 'watertight', 'float32', 'cracks')).toBe('derived');
  expect(basisOf('triangle', 'watertight', 'float64', 't')).toBe('measured');
  expect(basisOf('triangle', 'cramer', 'float64', 'cracks')).toBe('measured');
  expect(basisOf('sphere', 'robust', 'float64', 't')).toBe('derived');
  expect(basisOf('triangle', 'robust', 'float64', 'cracks')).toBe('derived');
  expect(basisOf('sphere', 'watertight', 'float64', 'cracks')).toBeUndefined();
  expect(basisOf('sphere', 'three.js', 'float64', 'wrong')).toBeUndefined();
});
