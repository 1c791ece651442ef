// The small vector library the page's model and the library's users call:
// hand-worked values, and the outward unit normal n = (p − c)/R.
import { expect, test } from 'vitest';
import { copy, cross, dot, length, rayPoint, set, sphereNormal, sub, vec3 } from '../../src/math';

const xyz = (v: { x: number; y: number; z: number }) => [v.x, v.y, v.z];

test('vec3 defaults to the origin; set and copy write into out and return it', () => {
  expect(xyz(vec3())).toEqual([0, 0, 0]);
  expect(xyz(vec3(1, -2, 3))).toEqual([1, -2, 3]);
  const out = vec3(9, 9, 9);
  expect(set(out, 4, 5, 6)).toBe(out);
  expect(xyz(out)).toEqual([4, 5, 6]);
  const v = vec3(-1, 0.5, 2);
  expect(copy(out, v)).toBe(out);
  expect(xyz(out)).toEqual([-1, 0.5, 2]);
});

test('dot, sub and length by hand', () => {
  const u = vec3(1, 2, 3),
    v = vec3(4, -5, 6);
  expect(dot(u, v)).toBe(12); // 1·4 + 2·(−5) + 3·6
  expect(dot(vec3(2, 0, 0), vec3(3, 0, 0))).toBe(6);
  const out = vec3();
  expect(sub(out, u, v)).toBe(out);
  expect(xyz(out)).toEqual([-3, 7, -3]);
  expect(length(vec3(2, 3, 6))).toBe(7);
  expect(length(vec3(0, -4, 3))).toBe(5);
});

test('cross is right-handed and perpendicular to both factors', () => {
  const out = vec3();
  expect(xyz(cross(out, vec3(1, 0, 0), vec3(0, 1, 0)))).toEqual([0, 0, 1]);
  expect(xyz(cross(out, vec3(0, 1, 0), vec3(0, 0, 1)))).toEqual([1, 0, 0]);
  expect(xyz(cross(out, vec3(0, 0, 1), vec3(1, 0, 0)))).toEqual([0, 1, 0]);
  const u = vec3(1, 2, 3),
    v = vec3(4, 5, 6);
  // (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4) = (−3, 6, −3)
  expect(cross(out, u, v)).toBe(out);
  expect(xyz(out)).toEqual([-3, 6, -3]);
  expect([dot(out, u), dot(out, v)]).toEqual([0, 0]);
});

test('rayPoint is e + t·d, with t in units of d', () => {
  const out = vec3();
  const e = vec3(1, 2, 3),
    d = vec3(0, -2, 4);
  expect(rayPoint(out, e, d, 0.5)).toBe(out);
  expect(xyz(out)).toEqual([1, 1, 5]);
  expect(xyz(rayPoint(out, e, d, -1))).toEqual([1, 4, -1]);
  expect(xyz(rayPoint(out, vec3(0, 0, 5), vec3(3, 4, -1), 2))).toEqual([6, 8, 3]);
});

test('sphereNormal is (p − c)/R: unit length and pointing outward', () => {
  const out = vec3();
  const c = vec3(1, 2, 3);
  // p = c + (0, 0, 2) on the sphere of radius 2: n = (0, 0, 1)
  expect(sphereNormal(out, c, 2, vec3(1, 2, 5))).toBe(out);
  expect(xyz(out)).toEqual([0, 0, 1]);
  // p − c = (−3, 4, 0) on the sphere of radius 5: n = (−0.6, 0.8, 0)
  expect(xyz(sphereNormal(out, c, 5, vec3(-2, 6, 3)))).toEqual([-3 / 5, 4 / 5, 0]);
  expect(length(out)).toBeCloseTo(1, 15);
  // outward: from the centre towards p
  const p = vec3(1 + 6, 2 - 3, 3 + 2); // p − c = (6, −3, 2), |p − c| = 7
  sphereNormal(out, c, 7, p);
  expect(xyz(out)).toEqual([6 / 7, -3 / 7, 2 / 7]);
  expect(dot(out, sub(vec3(), p, c))).toBeGreaterThan(0);
});
