// The eye's camera: basis, the pixel rays, the explained ray's pixel and its inverse.
import { describe, expect, test } from 'vitest';
import {
  cameraBasis,
  createCamera,
  fillPixelRays,
  pixelDirection,
  pixelOf,
  sceneMiddle,
  type Camera,
} from '../../src/eye/camera';
import { defaultState } from '../../src/state/state';

const v = (x: number, y: number, z: number) => ({ x, y, z });
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const basis = (c: Camera) => ({ f: [c.fx, c.fy, c.fz], r: [c.rx, c.ry, c.rz], u: [c.vx, c.vy, c.vz] });

function expectOrthonormal(c: Camera) {
  const { f, r, u } = basis(c);
  for (const w of [f, r, u]) expect(dot(w, w)).toBeCloseTo(1, 14);
  expect(dot(f, r)).toBeCloseTo(0, 14);
  expect(dot(f, u)).toBeCloseTo(0, 14);
  expect(dot(r, u)).toBeCloseTo(0, 14);
  // Right-handed as a camera: r × v = −f (looking down −z, r = +x, v = +y).
  const rxv = [r[1] * u[2] - r[2] * u[1], r[2] * u[0] - r[0] * u[2], r[0] * u[1] - r[1] * u[0]];
  for (let i = 0; i < 3; i++) expect(rxv[i]).toBeCloseTo(-f[i], 14);
}

describe('camera basis', () => {
  test('the default scene: looks from e at the middle, halfway between the sphere centre and the triangle centroid', () => {
    const s = defaultState();
    const m = sceneMiddle(s.center, s.a, s.b, s.c, v(0, 0, 0));
    // centroid = (14/3, −4/3, −1); middle = (7/3, −2/3, −1/2)
    expect(m.x).toBeCloseTo(7 / 3, 14);
    expect(m.y).toBeCloseTo(-2 / 3, 14);
    expect(m.z).toBeCloseTo(-1 / 2, 14);
    const cam = cameraBasis(createCamera(), s.e, m);
    expectOrthonormal(cam);
    // f is along m − e; r is horizontal (up is +y), v has a positive y.
    const len = Math.hypot(m.x - s.e.x, m.y - s.e.y, m.z - s.e.z);
    expect(cam.fx).toBeCloseTo((m.x - s.e.x) / len, 14);
    expect(cam.ry).toBe(0);
    expect(cam.vy).toBeGreaterThan(0);
    expect(cam.width * cam.height).toBe(36864);
    // The middle lies on the optical axis: between the four centre pixels (127/128, 71/72).
    const p = pixelOf(cam, v(m.x - s.e.x, m.y - s.e.y, m.z - s.e.z));
    expect([127, 128]).toContain(p % 256);
    expect([71, 72]).toContain(Math.floor(p / 256));
  });

  test('field of view: the top row of pixels is (fov/2)·(1 − 1/H) above the axis', () => {
    const cam = cameraBasis(createCamera(), v(0, 0, 0), v(0, 0, -1), { fovDeg: 50 });
    const rays = new Float64Array(6 * 256 * 144);
    fillPixelRays(cam, rays);
    // Column 128 of row 0: s_x = ½·(2·halfW/256), s_y = tan 25°·(1 − 1/144).
    const i = 6 * 128;
    expect(rays[i + 4] / -rays[i + 5]).toBeCloseTo(Math.tan((25 * Math.PI) / 180) * (1 - 1 / 144), 14);
    expect(rays[i + 5]).toBe(-1);
    // Square pixels: row 72, column 0 is tan 25°·(256/144)·(1 − 1/256) to the left.
    const j = 6 * (72 * 256);
    expect(rays[j + 3] / -rays[j + 5]).toBeCloseTo(-Math.tan((25 * Math.PI) / 180) * (256 / 144) * (1 - 1 / 256), 14);
  });

  test.each([
    ['looking straight down', v(0, 5, 0), v(0, 0, 0), [0, 0, -1]],
    ['looking straight up', v(0, -5, 0), v(0, 0, 0), [0, 0, 1]],
  ])('%s (parallel to y): right is +x, up is the limit of a tilt from −z', (_, e, target, up) => {
    const cam = cameraBasis(createCamera(), e, target);
    expectOrthonormal(cam);
    expect([cam.rx, cam.ry, cam.rz]).toEqual([1, 0, 0]);
    expect([cam.vx, cam.vy, cam.vz]).toEqual(up);
    // The limit: tilting from −z towards the pole, up converges to the same vector.
    const tilted = cameraBasis(createCamera(), e, v(target.x, target.y, target.z - 1e-9));
    expect(tilted.vz).toBeCloseTo(up[2], 8);
    expect(tilted.rx).toBeCloseTo(1, 8);
  });

  test('a view 1e-300 off the y axis still has a basis (f × ŷ has no rounding)', () => {
    const cam = cameraBasis(createCamera(), v(0, 0, 0), v(1e-300, -1, 0));
    expectOrthonormal(cam);
    expect([cam.rx, cam.rz]).toEqual([-0, 1]);
  });

  test('e at the target: looks along −z', () => {
    const cam = cameraBasis(createCamera(), v(1, 2, 3), v(1, 2, 3));
    expect([cam.fx, cam.fy, cam.fz]).toEqual([0, 0, -1]);
    expectOrthonormal(cam);
  });

  test('non-finite e: the rays are NaN (every pixel misses)', () => {
    const cam = cameraBasis(createCamera(), v(NaN, 0, 0), v(0, 0, 0));
    const rays = new Float64Array(6 * 36864);
    fillPixelRays(cam, rays);
    expect(rays[3]).toBeNaN();
    expect(pixelOf(cam, v(1, 0, 0))).toBe(-1);
  });

  test.each([
    [{ width: 0 }],
    [{ height: 1.5 }],
    [{ width: 5000 }],
    [{ fovDeg: 0 }],
    [{ fovDeg: 180 }],
    [{ fovDeg: NaN }],
  ])('%j is a RangeError', (o) => {
    expect(() => cameraBasis(createCamera(), v(0, 0, 5), v(0, 0, 0), o)).toThrow(RangeError);
  });
});

describe('pixels and directions', () => {
  const s = defaultState();
  const cams = [
    cameraBasis(createCamera(), s.e, sceneMiddle(s.center, s.a, s.b, s.c, v(0, 0, 0))),
    cameraBasis(createCamera(), s.e, sceneMiddle(s.center, s.a, s.b, s.c, v(0, 0, 0)), { width: 512, height: 288 }),
    cameraBasis(createCamera(), v(3, -2, 7), v(-1, 4, 0.5), { width: 37, height: 23, fovDeg: 100 }),
  ];

  test.each(cams.map((c) => [`${c.width}×${c.height}`, c] as const))(
    '%s: every pixel round-trips: pixelOf(pixelDirection(p)) = p, with |d| kept',
    (_, cam) => {
      const out = v(0, 0, 0);
      const rays = new Float64Array(6 * cam.width * cam.height);
      fillPixelRays(cam, rays);
      let bad = 0;
      for (let p = 0; p < cam.width * cam.height; p++) {
        const L = 0.5 + (p % 7);
        if (!pixelDirection(cam, p, L, out)) bad++;
        if (pixelOf(cam, out) !== p) bad++;
        // |d| kept to rounding: hypot (≤ 1 ulp), L/hypot, the three products and the check's own hypot: 6u.
        if (Math.abs(Math.hypot(out.x, out.y, out.z) - L) > 6 * 2 ** -53 * L) bad++;
        // The same direction as the pixel's ray (scaled): the cross product vanishes.
        const i = 6 * p;
        const cx = out.y * rays[i + 5] - out.z * rays[i + 4];
        const cy = out.z * rays[i + 3] - out.x * rays[i + 5];
        if (Math.hypot(cx, cy) > 1e-14 * L) bad++;
        if (rays[i] !== cam.ex || rays[i + 1] !== cam.ey || rays[i + 2] !== cam.ez) bad++;
      }
      expect(bad).toBe(0);
    },
  );

  test('out of view: behind the eye, sideways, outside the frame, zero or NaN', () => {
    const cam = cams[0];
    const f = v(cam.fx, cam.fy, cam.fz);
    expect(pixelOf(cam, f)).toBeGreaterThanOrEqual(0);
    expect(pixelOf(cam, v(-f.x, -f.y, -f.z))).toBe(-1);
    expect(pixelOf(cam, v(cam.rx, cam.ry, cam.rz))).toBe(-1);
    // 30° up is beyond the half field of view (25°).
    const t30 = Math.tan(Math.PI / 6);
    expect(pixelOf(cam, v(f.x + t30 * cam.vx, f.y + t30 * cam.vy, f.z + t30 * cam.vz))).toBe(-1);
    // 24° up is inside: row 0..143, column in the middle.
    const t24 = Math.tan((24 * Math.PI) / 180);
    const p = pixelOf(cam, v(f.x + t24 * cam.vx, f.y + t24 * cam.vy, f.z + t24 * cam.vz));
    expect(Math.floor(p / 256)).toBe(Math.floor(((t24 - Math.tan((25 * Math.PI) / 180)) / (-2 * cam.halfH)) * 144));
    expect(pixelOf(cam, v(0, 0, 0))).toBe(-1);
    expect(pixelOf(cam, v(NaN, 1, 1))).toBe(-1);
  });

  test('pixelDirection refuses a non-pixel or a bad length', () => {
    const out = v(7, 7, 7);
    const cam = cams[0];
    for (const [p, L] of [
      [-1, 1],
      [36864, 1],
      [1.5, 1],
      [0, 0],
      [0, -1],
      [0, Infinity],
      [0, NaN],
    ])
      expect(pixelDirection(cam, p, L, out)).toBe(false);
    expect(out).toEqual(v(7, 7, 7));
  });
});
