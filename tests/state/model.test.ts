// The model step (src/state/model.ts), run in node: the default scene's
// hand-worked numbers, each case name on a scene that produces it, and a
// reused model that keeps nothing from the state before.
import { describe, expect, test } from 'vitest';
import { ulpDistance } from '../../src/math';
import type { SphereCaseId, TriangleCaseId } from '../../src/state/cases';
import { computeModel, createModel, type Model } from '../../src/state/model';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../../src/state/presets';
import { defaultState, type AppState } from '../../src/state/state';

const preset = (id: string, edit?: (s: AppState) => void): AppState => {
  const s = defaultState();
  applyPreset(
    s,
    PRESETS.find((p) => p.id === id)!,
  );
  edit?.(s);
  return s;
};

describe('the default scene, by hand', () => {
  // e = (−4, 1, 3), d = (2, −0.5, −1), c = 0, R = 1.5; f = e − c = e:
  // A = d·d = 4 + 0.25 + 1 = 5.25, B = 2 d·f = 2(−8 − 0.5 − 3) = −23,
  // C = f·f − R² = 26 − 2.25 = 23.75, Δ = 529 − 4·5.25·23.75 = 529 − 498.75 = 30.25 = 5.5²,
  // t = (23 ∓ 5.5)/10.5 = 5/3 and 19/7.
  const m = createModel();
  const sm = m.sphere;

  test('sphere: A, B, C, Δ exactly; the roots; the case', () => {
    expect([sm.trace.A, sm.trace.B, sm.trace.C]).toEqual([5.25, -23, 23.75]);
    // stable forms Δ as 4A(R − |l|)(R + |l|), a few roundings from 30.25; exact's is 30.25 itself
    expect(sm.trace.discriminant).toBeCloseTo(30.25, 13);
    expect(sm.exact.discriminant).toBe(30.25);
    expect(sm.trace.t0).toBeCloseTo(5 / 3, 15);
    expect(sm.trace.t1).toBeCloseTo(19 / 7, 15);
    expect(sm.trace.hit).toBe(true);
    expect(sm.exact.t).toBe(5 / 3); // exact's t is correctly rounded: the double nearest 5/3
    expect(sm.case.id).toBe('two-hits');
    expect(sm.case.text).toBe('Two hits: the ray enters at t₀ and leaves at t₁.');
    expect(sm.errorUlps).toBe(ulpDistance(sm.trace.t, 5 / 3));
    expect(sm.errorUlps).toBeLessThanOrEqual(2);
  });

  test("sphere: each root's point and outward unit normal", () => {
    // p(5/3) = (−2/3, 1/6, 4/3), n = p/1.5 = (−4/9, 1/9, 8/9);
    // p(19/7) = (10/7, −5/14, 2/7), n = (20/21, −5/21, 4/21).
    const want = [
      [-2 / 3, 1 / 6, 4 / 3, -4 / 9, 1 / 9, 8 / 9],
      [10 / 7, -5 / 14, 2 / 7, 20 / 21, -5 / 21, 4 / 21],
    ];
    for (const i of [0, 1]) {
      const p = sm.rootPoints[i],
        n = sm.rootNormals[i];
      [p.x, p.y, p.z, n.x, n.y, n.z].forEach((x, j) => expect(x).toBeCloseTo(want[i][j], 14));
    }
    // the hit root carries the trace's own point and normal
    expect(sm.rootPoints[0]).toEqual(sm.trace.point);
    expect(sm.rootNormals[0]).toEqual(sm.trace.normal);
  });

  test("triangle: Shirley's entries and Cramer's rule, by hand", () => {
    // a = xa − xb = −2.5, b = 0, c = −2; d = xa − xc = −1, e = −3.5, f = −1; g, h, i = d = (2, −0.5, −1);
    // j, k, l = a − e = (7.5, −3.5, −5). ei − hf = 3, gf − di = −3, dh − eg = 7.5;
    // M = −2.5·3 + 0 − 2·7.5 = −22.5; β = (22.5 + 10.5 − 37.5)/M = 0.2;
    // ak − jb = 8.75, jc − al = −27.5, bl − kc = −7: γ = (−8.75 + 13.75 − 14)/M = 0.4,
    // t = −(−8.75 + 96.25 + 7)/M = 4.2.
    const cr = m.triangle.cramer;
    expect([cr.a, cr.b, cr.c, cr.d, cr.e, cr.f, cr.g, cr.h, cr.i, cr.j, cr.k, cr.l, cr.M]).toEqual([
      -2.5, 0, -2, -1, -3.5, -1, 2, -0.5, -1, 7.5, -3.5, -5, -22.5,
    ]);
    expect(cr.beta).toBeCloseTo(0.2, 15);
    expect(cr.gamma).toBeCloseTo(0.4, 15);
    expect(cr.t).toBeCloseTo(4.2, 15);
  });

  test('triangle: the chosen method (watertight) hits at t = 4.2, β = 0.2, γ = 0.4, α = 0.4, front face', () => {
    const t = m.triangle.trace;
    expect(t.method).toBe('watertight');
    expect(t.hit).toBe(true);
    expect(t.t).toBeCloseTo(4.2, 14);
    expect(t.beta).toBeCloseTo(0.2, 14);
    expect(t.gamma).toBeCloseTo(0.4, 14);
    expect(t.alpha).toBeCloseTo(0.4, 14);
    expect(m.triangle.case.text).toBe('Inside: β ≥ 0, γ ≥ 0, β + γ ≤ 1 — a hit on the front face.');
    expect(m.triangle.checks).toEqual({ beta: true, gamma: true, sum: true, range: true, face: true });
    expect(m.triangle.exact.t).toBe(4.2);
    expect(m.triangle.errorUlps).toBe(ulpDistance(t.t, 4.2));
    // the plane point is e + 4.2 d = (4.4, −1.1, −1.2)
    const p = m.triangle.planePoint;
    [p.x, p.y, p.z].forEach((x, j) => expect(x).toBeCloseTo([4.4, -1.1, -1.2][j], 14));
  });

  test('slips: the classic mistakes, for this ray', () => {
    // h = d·f = −11.5, f·f = 26: the slipped root's argument h² − A f·f = 132.25 − 136.5 = −4.25 < 0.
    expect(m.slips.rootArgWithoutR2).toBe(-4.25);
    expect(m.slips.tWithoutR2).toBeNaN();
    const n = m.slips.inwardNormal;
    [n.x, n.y, n.z].forEach((x, j) => expect(x).toBeCloseTo([4 / 9, -1 / 9, -8 / 9][j], 14));
    expect(m.slips.tWrongSign).toBeCloseTo(-4.2, 14);
    expect([m.slips.insideRight, m.slips.insideWithAlpha, m.slips.unguardedHit]).toEqual([true, true, true]);
  });
});

describe('each case name, on a scene that produces it', () => {
  const sphere: [SphereCaseId, string, AppState][] = [
    ['two-hits', 'two hits', preset('two-hits')],
    ['tangent', 'tangent', preset('tangent')],
    ['miss', 'miss', preset('miss')],
    ['inside', 'origin inside', preset('inside')],
    ['behind', 'sphere behind', preset('behind')],
    ['behind', 'tangent behind the origin', preset('tangent', (s) => (s.d.z = 1))],
    ['out-of-range', 'two hits beyond tMax = 3 (roots 4 and 6)', preset('two-hits', (s) => (s.tMax = 3))],
    ['invalid', 'a zero radius', preset('two-hits', (s) => (s.radius = 0))],
  ];
  test.each(sphere)('sphere %s: %s', (id, _what, s) => {
    const m = computeModel(s, createModel());
    expect(m.sphere.case.id).toBe(id);
  });
  test('the invalid case says why', () => {
    const m = computeModel(
      preset('two-hits', (s) => (s.radius = 0)),
      createModel(),
    );
    expect(m.sphere.case.text).toBe('Invalid input: the radius must be a positive number.');
  });

  const triangle: [TriangleCaseId, string, AppState][] = [
    ['inside', 'the interior', preset('tri-inside')],
    ['edge', 'an edge (closed triangle)', preset('edge')],
    ['vertex', 'a vertex', preset('vertex')],
    ['inside', 'the back face, not culled', preset('back-face')],
    ['culled', 'the back face, culled', preset('back-face', (s) => (s.cullBackfaces = true))],
    ['parallel', 'a parallel ray', preset('parallel')],
    ['in-plane', 'a ray in the plane', preset('in-plane')],
    ['outside', 'beside the triangle', preset('tri-inside', (s) => (s.e.x = 5))],
    ['behind', 'the triangle behind e', preset('tri-inside', (s) => (s.d.z = 1))],
    ['behind', 'the hit beyond tMax = 3 (t = 4)', preset('tri-inside', (s) => (s.tMax = 3))],
    ['degenerate', 'collinear vertices', preset('tri-inside', (s) => Object.assign(s.c, { x: 5, y: -1 }))],
    ['invalid', 'a NaN coordinate', preset('tri-inside', (s) => (s.a.x = NaN))],
  ];
  test.each(triangle)('triangle %s: %s', (id, _what, s) => {
    const m = computeModel(s, createModel());
    expect(m.triangle.case.id).toBe(id);
  });

  test('edge and vertex hits are named by their own β, γ: edge b–c (β + γ = 1), vertex b (β = 1, γ = 0), vertex a, edges c–a and a–b', () => {
    // The triangle presets: β = (x + 1)/3, γ = (y + 1)/3 on the plane z = −3.
    const at = (x: number, y: number) =>
      computeModel(
        preset('tri-inside', (s) => ((s.e.x = x), (s.e.y = y))),
        createModel(),
      );
    expect(at(0.5, 0.5).triangle.place).toBe('edge-bc');
    expect(at(0.5, 0.5).triangle.case.text).toMatch(/^On edge b–c: β \+ γ = 1 — a hit on the front face/);
    expect(at(2, -1).triangle.place).toBe('vertex-b');
    expect(at(2, -1).triangle.case.text).toMatch(/^At vertex b: β = 1, γ = 0/);
    expect(at(-1, -1).triangle.place).toBe('vertex-a');
    expect(at(-1, 2).triangle.place).toBe('vertex-c');
    expect(at(-1, 0).triangle.place).toBe('edge-ca');
    expect(at(0, -1).triangle.place).toBe('edge-ab');
    expect(at(0, 0).triangle.place).toBe('interior');
    // One inside test, written the same way in every banner.
    expect(at(0, 0).triangle.case.text).toContain('β ≥ 0, γ ≥ 0, β + γ ≤ 1');
    expect(at(5, 0).triangle.case.text).toContain('β ≥ 0, γ ≥ 0, β + γ ≤ 1');
  });

  test('M = 0 is told apart: parallel and off the plane, or in the plane (decided exactly)', () => {
    const off = computeModel(preset('parallel'), createModel()).triangle;
    expect([off.plane, off.trace.M, off.case.id]).toEqual(['parallel', NaN, 'parallel']);
    expect(off.case.text).toMatch(/never meets the plane/);
    const inPlane = computeModel(preset('in-plane'), createModel()).triangle;
    expect([inPlane.plane, inPlane.case.id]).toEqual(['in-plane', 'in-plane']);
    expect(inPlane.case.text).toMatch(/lies in the triangle’s plane/);
    expect(inPlane.case.text).not.toMatch(/never/);
    // One ulp off the plane z = −3 is off it: parallel, not in the plane.
    const ulpOff = computeModel(
      preset('in-plane', (s) => (s.e.z = -3 + 2 ** -51)),
      createModel(),
    ).triangle;
    expect(ulpOff.plane).toBe('parallel');
    // A crossing ray is neither.
    expect(computeModel(preset('tri-inside'), createModel()).triangle.plane).toBe('crosses');
  });

  test('a degenerate triangle keeps Shirley’s a..l and M (M = 0), and says why there is no unique solution', () => {
    // a = (−1, −1, −3), b = (2, −1, −3), c = (5, −1, −3): collinear; e = (0, 0, 1), d = (0, 0, −1).
    const m = computeModel(
      preset('tri-inside', (s) => Object.assign(s.c, { x: 5, y: -1 })),
      createModel(),
    ).triangle;
    expect(m.degenerate).toBe(true);
    expect(m.cramer.invalid).toMatch(/degenerate/);
    expect(m.trace.hit).toBe(false);
    // a = xa − xb, b = ya − yb, c = za − zb; d, e, f = a − c; g, h, i = d; j, k, l = a − e.
    const { a, b, c, d, e, f, g, h, i, j, k, l, M } = m.cramer;
    expect([a, b, c, d, e, f, g, h, i, j, k, l]).toEqual([-3, 0, 0, -6, 0, 0, 0, 0, -1, -1, -1, -4]);
    expect(M).toBe(0);
    expect(m.case.text).toMatch(/collinear.*M = 0 for every ray.*no unique solution/);
  });

  test('the inside test is checked against [tMin, tMax]', () => {
    // tri-inside: t = 4, β = γ = 1/3
    const c = computeModel(
      preset('tri-inside', (s) => (s.tMax = 3)),
      createModel(),
    ).triangle.checks;
    expect(c).toEqual({ beta: true, gamma: true, sum: true, range: false, face: true });
    const d = computeModel(
      preset('tri-inside', (s) => (s.tMin = 4.5)),
      createModel(),
    ).triangle.checks;
    expect(d.range).toBe(false);
    const p = computeModel(preset('parallel'), createModel()).triangle.checks;
    expect(p).toEqual({ beta: null, gamma: null, sum: null, range: null, face: null });
  });
});

test('the model’s derived values: f = e − c, what Δ says, a zero normal, the precision that ran', () => {
  const m = computeModel(defaultState(), createModel());
  expect(m.sphere.f).toEqual({ x: -4, y: 1, z: 3 });
  expect(m.sphere.roots).toBe('two');
  expect(computeModel(preset('tangent'), createModel()).sphere.roots).toBe('double');
  expect(computeModel(preset('miss'), createModel()).sphere.roots).toBe('none');
  expect(m.sphere.zeroNormal).toBe(false);
  expect(m.sphere.precisionFallback).toBe(false);
  // The float32 tiny far sphere: textbook grazes through the centre, p rounds onto c and n = (0, 0, 0).
  const s = defaultState();
  applyHardCase(
    s,
    HARD_CASES.find((c) => c.id === 'hc-tiny-far-32')!,
  );
  const z = computeModel(s, createModel()).sphere;
  expect(z.trace.normal).toEqual({ x: 0, y: 0, z: 0 });
  expect(z.zeroNormal).toBe(true);
});

test('a method with no float32 version (robust, exact) runs in float64 instead of throwing', () => {
  const s = defaultState();
  s.precision = 'float32';
  s.sphereMethod = 'robust';
  s.triangleMethod = 'exact';
  const m = computeModel(s, createModel());
  expect([m.sphere.trace.method, m.sphere.trace.precision]).toEqual(['robust', 'float64']);
  expect([m.triangle.trace.method, m.triangle.trace.precision]).toEqual(['exact', 'float64']);
  expect(m.sphere.trace.t).toBe(5 / 3);
  expect(m.triangle.trace.t).toBe(4.2);
  expect([m.sphere.precisionFallback, m.triangle.precisionFallback]).toEqual([true, true]);
  s.sphereMethod = 'textbook';
  expect(computeModel(s, m).sphere.trace.precision).toBe('float32');
});

describe('one model, refilled', () => {
  test('a second call with another state keeps nothing of the first', () => {
    // Every preset and hard case in turn through one model, each compared with a fresh model of the same state.
    const reused = createModel();
    const traces = [reused.sphere.trace, reused.triangle.trace, reused.slips];
    const scenes: AppState[] = [
      ...PRESETS.map((p) => preset(p.id)),
      ...HARD_CASES.map((c) => {
        const s = defaultState();
        applyHardCase(s, c);
        return s;
      }),
      preset('two-hits', (s) => (s.radius = 0)),
      preset('tri-inside', (s) => ((s.precision = 'float32'), (s.sphereMethod = 'textbook'), (s.tMin = 1e-3))),
      defaultState(),
    ];
    for (const s of scenes) {
      computeModel(s, reused);
      const fresh = computeModel(s, createModel());
      expect(strip(reused)).toEqual(strip(fresh));
      expect(reused.state).toBe(s);
      expect(reused.inputs.ray.origin).toBe(s.e);
      expect(reused.inputs.triangle.c).toBe(s.c);
    }
    // refilled, not replaced
    expect([reused.sphere.trace, reused.triangle.trace, reused.slips]).toEqual(traces);
    expect(reused.sphere.trace).toBe(traces[0]);
  });

  test('the model follows the state it is given, not the one it was created with', () => {
    const m = createModel();
    const s = preset('miss');
    computeModel(s, m);
    expect(m.sphere.case.id).toBe('miss');
    expect(m.sphere.trace.t).toBeNaN();
    expect(m.sphere.errorUlps).toBeNaN();
    expect(m.sphere.rootPoints[0].x).toBeNaN();
    s.e.y = 0; // now through the centre: t = 4 and 6
    computeModel(s, m);
    expect([m.sphere.trace.t0, m.sphere.trace.t1]).toEqual([4, 6]);
  });
});

/** The model's values, without the identities of the state's objects (compared separately). */
function strip(m: Model) {
  return {
    sphere: m.sphere,
    triangle: m.triangle,
    slips: m.slips,
    options: { ...m.inputs, ray: 0, sphere: 0, triangle: 0 },
  };
}
