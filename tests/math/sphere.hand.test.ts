// Hand-worked ray–sphere cases: every intermediate asserted, inputs exact in
// binary, the arithmetic in the comment. Every method must give these numbers.
import { describe, expect, test } from 'vitest';
import { methodsOf, precisionsOf, traceSphere, type Precision, type SphereMethod } from '../../src/math';
import { SPHERE_CASES } from './hand-cases';
import { ray, show, sphere, v } from './helpers';

const cases = SPHERE_CASES;

// Every input and intermediate here is exact in float32 too, so float32 must agree.
// Every method in every precision it exists in (the registry's).
const methods: [SphereMethod, Precision][] = methodsOf('sphere').flatMap((m) =>
  precisionsOf('sphere', m).map((p): [SphereMethod, Precision] => [m, p]),
);
test('every sphere method and precision is worked', () => expect(methods).toHaveLength(6));

describe.each(methods)('sphere, hand-worked, method %s, %s', (method, precision) => {
  test.each(cases)('$name', (k) => {
    const r = ray(v(...k.e), v(...k.d));
    const s = sphere(v(...k.c), k.R);
    const tr = traceSphere(r, s, { method, precision, tMin: k.tMin, tMax: k.tMax });
    const msg = show({ method, precision, ...k });
    expect(tr.invalid, msg).toBeUndefined();
    expect(tr.A, msg).toBe(k.A);
    expect(tr.B, msg).toBe(k.B);
    expect(tr.C, msg).toBe(k.C);
    expect(tr.discriminant, msg).toBe(k.disc);
    expect(tr.t0, msg).toBe(k.t0);
    expect(tr.t1, msg).toBe(k.t1);
    expect(tr.perpDistance, msg).toBe(method === 'textbook' ? NaN : k.l);
    expect(tr.hit, msg).toBe(!Number.isNaN(k.t));
    expect(tr.t, msg).toBe(k.t);
    expect(tr.root, msg).toBe(k.root);
    expect(tr.originInside, msg).toBe(k.inside);
    if (k.n) {
      const [nx, ny, nz] = k.n;
      // p = e + t d, exact here; n = (p − c)/R
      expect(tr.point, msg).toEqual(v(k.e[0] + k.t * k.d[0], k.e[1] + k.t * k.d[1], k.e[2] + k.t * k.d[2]));
      expect(tr.normal, msg).toEqual(v(nx, ny, nz));
    } else {
      expect(tr.point, msg).toEqual(v(NaN, NaN, NaN));
      expect(tr.normal, msg).toEqual(v(NaN, NaN, NaN));
    }
  });
});

// Edge cases of the root choice, worked by hand (each guards a line of the
// kernels that a mutant changed unseen: docs/mutation.md, sphere.ts).
describe('sphere, hand-worked edges of the root choice', () => {
  const unit = sphere(v(0, 0, 0), 1);

  // Origin at the centre, d = (1, 1, 1): f = 0, so h = d·f = 0 exactly, A = 3,
  // C = −1. stable takes q = −(h + √(h² − AC)) = −fl(√3) for h ≥ 0, so
  // t0 = q/A = −fl(√3)/3 and t1 = C/q = 1/fl(√3): one ulp above exact's √3/3
  // (0.5773502691896257), within stable's 32 ulps. A mutant that sends h = 0
  // down the other sign's branch returns fl(√3)/3 for t.
  test('h = 0 exactly: stable float64 gives t = C/q = 1/fl(√3), robust and exact the correctly rounded √3/3', () => {
    const r = ray(v(0, 0, 0), v(1, 1, 1));
    const st = traceSphere(r, unit, { method: 'stable' });
    expect(st.t).toBe(1 / Math.sqrt(3));
    expect(st.t0).toBe(-Math.sqrt(3) / 3);
    expect(st.originInside).toBe(true);
    expect(st.root).toBe(1);
    for (const method of ['robust', 'exact'] as const)
      expect(traceSphere(r, unit, { method }).t, method).toBe(0.5773502691896257);
  });

  // Origin on the sphere, ray tangent there: e = (1, 0, 0), d = (0, 1, 0):
  // A = 1, B = 0, C = 1 − 1 = 0, Δ = 0, so t0 = t1 = 0, and with tMin = 0 the
  // closed range [0, ∞) holds the root: a hit at t = 0 (±0), p = e, n = (1, 0, 0).
  test.each(methods)('origin on the sphere, tangent there: a hit at t = 0 (%s, %s)', (method, precision) => {
    const tr = traceSphere(ray(v(1, 0, 0), v(0, 1, 0)), unit, { method, precision, tMin: 0 });
    expect(tr.hit).toBe(true);
    expect(tr.t === 0).toBe(true); // +0 or −0 (textbook's −B − √Δ is −0)
    expect(tr.t0 === 0 && tr.t1 === 0).toBe(true);
    expect(tr.normal).toEqual(v(1, 0, 0));
  });

  // e = (0, 0, −5), d = +z: t0 = 4, t1 = 6 exactly (as 'two roots'). The range
  // is closed: a root exactly at tMax hits; with tMin = 5 the far root at 6 is
  // the hit when tMax = 6.
  test.each(methods)('a root exactly at tMax hits (closed range) (%s, %s)', (method, precision) => {
    const r = ray(v(0, 0, -5), v(0, 0, 1));
    const near = traceSphere(r, unit, { method, precision, tMax: 4 });
    expect([near.hit, near.t, near.root]).toEqual([true, 4, 0]);
    const far = traceSphere(r, unit, { method, precision, tMin: 5, tMax: 6 });
    expect([far.hit, far.t, far.root]).toEqual([true, 6, 1]);
    // just inside the roots' gap: no root in [4.5, 5.5]
    expect(traceSphere(r, unit, { method, precision, tMin: 4.5, tMax: 5.5 }).hit).toBe(false);
  });
});
