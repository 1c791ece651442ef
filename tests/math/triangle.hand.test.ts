// Hand-worked ray–triangle cases. The triangle a = (0,0,0), b = (1,0,0),
// c = (0,1,0) lies in z = 0 with n = (b − a) × (c − a) = (0,0,1); a ray from
// e = (x, y, 2) along d = (0,0,−1) sees its front face. Shirley's entries:
//   a = xa − xb = −1, b = ya − yb = 0, c = za − zb = 0,
//   d = xa − xc = 0,  e = ya − yc = −1, f = za − zc = 0,
//   g, h, i = d = 0, 0, −1;  j, k, l = a − e = −x, −y, −2.
//   ei − hf = 1, gf − di = 0, dh − eg = 0  ⇒  M = a·1 = −1 (= d·n: front face)
//   β = (j·1)/M = x;  ak − jb = y, jc − al = −2, bl − kc = 0
//   γ = (i·y)/M = y;  t = −(e·(−2))/M = −2/(−1) = 2.
import { describe, expect, test } from 'vitest';
import { methodsOf, precisionsOf, traceTriangle, type Precision, type TriangleMethod } from '../../src/math';
import { base, TRIANGLE_CASES } from './hand-cases';
import { ray, show, tri, v } from './helpers';

const cases = TRIANGLE_CASES;

const methods = methodsOf('triangle');
// Every input and intermediate here is exact in float32 too, so float32 must
// agree: every method in every precision it exists in (the registry's).
const runs: [TriangleMethod, Precision][] = methods.flatMap((m) =>
  precisionsOf('triangle', m).map((p): [TriangleMethod, Precision] => [m, p]),
);
test('every triangle method and precision is worked', () => expect(runs).toHaveLength(8));

describe.each(runs)('triangle, hand-worked, method %s, %s', (method, precision) => {
  test.each(cases)('$name', (k) => {
    const [a, b, c] = k.tri ?? base;
    const T = tri(v(...a), v(...b), v(...c));
    const tr = traceTriangle(ray(v(...k.e), v(...k.d)), T, { method, precision, tMin: k.tMin, cullBackfaces: k.cull });
    const msg = show({ method, precision, ...k });
    expect(tr.invalid, msg).toBeUndefined();
    expect(tr.hit, msg).toBe(k.hit);
    expect(tr.beta, msg).toBe(k.beta);
    expect(tr.gamma, msg).toBe(k.gamma);
    expect(tr.alpha, msg).toBe(1 - k.beta - k.gamma);
    expect(tr.tPlane, msg).toBe(k.tPlane);
    expect(tr.t, msg).toBe(k.hit ? k.tPlane : NaN);
    expect(tr.culled, msg).toBe(k.culled ?? false);
    if (!Number.isNaN(k.tPlane)) expect(tr.frontFace, msg).toBe(k.front);
    // zero determinant exactly when the ray is parallel to the plane
    expect(tr.det === 0, msg).toBe(Number.isNaN(k.tPlane));
    if (k.hit)
      expect(tr.point, msg).toEqual(
        v(k.e[0] + k.tPlane * k.d[0], k.e[1] + k.tPlane * k.d[1], k.e[2] + k.tPlane * k.d[2]),
      );
    else expect(tr.point, msg).toEqual(v(NaN, NaN, NaN));
    expect(tr.normal, msg).toEqual(v(0, 0, 1));
  });
});

describe("Shirley's entries (cramer)", () => {
  test('a..l and M for the inside case, as worked above', () => {
    const tr = traceTriangle(ray(v(0.25, 0.25, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0)), {
      method: 'cramer',
    });
    expect([tr.a, tr.b, tr.c, tr.d, tr.e, tr.f]).toEqual([-1, 0, 0, 0, -1, 0]);
    expect([tr.g, tr.h, tr.i, tr.j, tr.k, tr.l]).toEqual([0, 0, -1, -0.25, -0.25, -2]);
    expect(tr.M).toBe(-1);
    expect(tr.det).toBe(-1);
  });

  test('a..l are NaN for the other methods', () => {
    const tr = traceTriangle(ray(v(0.25, 0.25, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 0, 0), v(0, 1, 0)), {
      method: 'watertight',
    });
    expect(tr.M).toBeNaN();
    expect(tr.a).toBeNaN();
    expect(tr.l).toBeNaN();
  });

  test('degenerate triangle: collinear vertices are invalid for every method', () => {
    for (const method of methods) {
      const tr = traceTriangle(ray(v(0.5, 0.5, 2), v(0, 0, -1)), tri(v(0, 0, 0), v(1, 1, 1), v(2, 2, 2)), { method });
      expect(tr.hit).toBe(false);
      expect(tr.invalid).toMatch(/degenerate/);
    }
  });
});
