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
