// The eye's view as the page sets it (src/eye/view.ts): settings → renderEye's
// options, one camera for the image, the crosshair and a click; the pixel
// under the pointer; d through a clicked pixel; the hidden primitive left out.
import { describe, expect, test } from 'vitest';
import { createCamera, fovToFit, pixelOf, sceneMiddle } from '../../src/eye/camera';
import { renderEye, type EyeOptions } from '../../src/eye/render';
import { aimAtPixel, eyeCamera, EYE_NOTE, eyeOptions, pixelAt, pixelStep } from '../../src/eye/view';
import { applyHardCase, applyPreset, HARD_CASES, PRESETS } from '../../src/state/presets';
import { defaultState, type AppState } from '../../src/state/state';

const v = (x: number, y: number, z: number) => ({ x, y, z });

function stateOf(id?: string): AppState {
  const s = defaultState();
  const hard = HARD_CASES.find((x) => x.id === id);
  if (hard) applyHardCase(s, hard);
  else if (id)
    applyPreset(
      s,
      PRESETS.find((x) => x.id === id)!,
    );
  return s;
}

function optionsOf(s: AppState): { o: EyeOptions; notes: number } {
  const o: EyeOptions = {};
  const notes = eyeOptions(s, s, o, v(0, 0, 0));
  return { o, notes };
}

describe('settings → options', () => {
  test('the defaults: stable + watertight in float64, 256 × 144 at 50°, looking at the middle, nothing changed', () => {
    const s = defaultState();
    const { o, notes } = optionsOf(s);
    expect(notes).toBe(0);
    expect(o).toMatchObject({
      sphereMethod: 'stable',
      triangleMethod: 'watertight',
      precision: 'float64',
      width: 256,
      height: 144,
      fovDeg: 50,
      show: 'both',
      wrongPixels: false,
      shadows: 'off',
      tMin: 0,
      tMax: Infinity,
      cullBackfaces: false,
    });
    // The middle (7/3, −2/3, −1/2): tests/eye/camera.test.ts.
    expect(o.target).toEqual(sceneMiddle(s.center, s.a, s.b, s.c, v(0, 0, 0)));
  });

  test('the eye keys: 512 × 288, a field of view, wrong pixels, shadows, the range and culling pass through', () => {
    const s = defaultState();
    Object.assign(s, {
      eyeSize: 512,
      fov: 30,
      wrong: true,
      shadows: 'offset',
      tMin: 0.5,
      tMax: 9,
      cullBackfaces: true,
    });
    expect(optionsOf(s).o).toMatchObject({
      width: 512,
      height: 288,
      fovDeg: 30,
      wrongPixels: true,
      shadows: 'offset',
      tMin: 0.5,
      tMax: 9,
      cullBackfaces: true,
    });
  });

  test.each([
    // [sphere, triangle, precision, view] → [sphere, triangle, precision, notes]
    ['exact', 'watertight', 'float64', 'both', 'robust', 'watertight', 'float64', EYE_NOTE.sphereExact],
    ['stable', 'exact', 'float64', 'both', 'stable', 'robust', 'float64', EYE_NOTE.triangleExact],
    [
      'exact',
      'exact',
      'float32',
      'both',
      'robust',
      'robust',
      'float64',
      EYE_NOTE.sphereExact | EYE_NOTE.triangleExact | EYE_NOTE.float64,
    ],
    ['textbook', 'robust', 'float32', 'both', 'textbook', 'robust', 'float64', EYE_NOTE.float64],
    // The triangle hidden: its method is not cast, so float32 textbook stays float32.
    ['textbook', 'robust', 'float32', 'sphere', 'textbook', 'watertight', 'float32', 0],
    ['robust', 'cramer', 'float32', 'triangle', 'stable', 'cramer', 'float32', 0],
    ['robust', 'cramer', 'float32', 'eye', 'robust', 'cramer', 'float64', EYE_NOTE.float64],
  ] as const)('%s + %s in %s, view %s → %s + %s in %s', (sm, tm, p, view, wantS, wantT, wantP, wantNotes) => {
    const s = defaultState();
    Object.assign(s, { sphereMethod: sm, triangleMethod: tm, precision: p, view });
    const { o, notes } = optionsOf(s);
    expect([o.sphereMethod, o.triangleMethod, o.precision]).toEqual([wantS, wantT, wantP]);
    expect(notes).toBe(wantNotes);
    // Whatever was chosen, the image can be cast.
    expect(() => renderEye(s, { ...o, width: 16, height: 9 })).not.toThrow();
  });

  test('aim: the sphere zoomed to 60% of the height, the triangle to its bounding circle; the middle of what is shown', () => {
    const tiny = stateOf('hc-tiny-far-32');
    tiny.eyeAim = 'sphere';
    const { o, notes } = optionsOf(tiny);
    expect(notes).toBe(0);
    expect(o.target).toEqual(tiny.center);
    // 2·atan(R/(0.6·|c − e|)) = 2·atan(0.01/600) in degrees
    expect(o.fovDeg).toBeCloseTo((2 * Math.atan(0.01 / 600) * 180) / Math.PI, 15);
    expect(o.fovDeg).toBe(fovToFit(tiny.e, tiny.center, tiny.radius));

    const s = defaultState();
    s.eyeAim = 'triangle';
    const t = optionsOf(s).o;
    // Centroid g = (14/3, −4/3, −1); the farthest vertex from it is c: |c − g|² = (1/6)² + (7/3)² = 197/36
    // (|a − g|² = 134/36, |b − g|² = 149/36).
    expect(t.target!.x).toBeCloseTo(14 / 3, 14);
    expect(t.target!.y).toBeCloseTo(-4 / 3, 14);
    expect(t.target!.z).toBeCloseTo(-1, 14);
    const rho = Math.sqrt(197 / 36);
    expect(t.fovDeg).toBeCloseTo(fovToFit(s.e, v(14 / 3, -4 / 3, -1), rho), 12);

    // The middle of the shown primitives: the sphere's centre alone, the triangle's centroid alone.
    s.eyeAim = 'middle';
    s.view = 'sphere';
    expect(optionsOf(s).o.target).toEqual(s.center);
    s.view = 'triangle';
    expect(optionsOf(s).o.target!.x).toBeCloseTo(14 / 3, 14);
    // The triangle far from the origin (float32 hard case) is looked at, not the sphere 10⁸ away.
    const far = stateOf('hc-tri-offset-32');
    const img = renderEye(far, optionsOf(far).o);
    expect(img.counts.triangle).toBeGreaterThan(100);
  });

  test('no zoom from inside: e inside the sphere keeps the setting’s field of view and says so', () => {
    const s = stateOf('inside');
    s.eyeAim = 'sphere';
    s.fov = 70;
    const { o, notes } = optionsOf(s);
    expect(notes).toBe(EYE_NOTE.noZoom);
    expect(o.fovDeg).toBe(70);
    expect(o.target).toEqual(s.center);
  });
});

describe('one camera for the image, the crosshair and a click', () => {
  test.each(['default', 'two-hits', 'tri-inside', 'hc-tiny-far-32'])(
    '%s: eyeCamera is the camera renderEye used (its explained pixel)',
    (id) => {
      const s = id === 'default' ? defaultState() : stateOf(id);
      for (const aim of ['middle', 'sphere', 'triangle'] as const) {
        s.eyeAim = aim;
        const { o } = optionsOf(s);
        const cam = eyeCamera(s, o, createCamera(), v(0, 0, 0));
        expect(renderEye(s, o).explainedPixel, aim).toBe(pixelOf(cam, s.d));
      }
    },
  );

  test('pixelAt: fractions of the shown image to a pixel, clamped to the image', () => {
    const s = defaultState();
    const cam = eyeCamera(s, optionsOf(s).o, createCamera(), v(0, 0, 0));
    expect(pixelAt(cam, 0, 0)).toBe(0);
    // The centre of column 10, row 3: (10.5/256, 3.5/144).
    expect(pixelAt(cam, 10.5 / 256, 3.5 / 144)).toBe(3 * 256 + 10);
    expect(pixelAt(cam, 0.999999, 0.999999)).toBe(36863);
    // Outside (a drag that left the image) keeps to the edge.
    expect(pixelAt(cam, -0.2, 0.5)).toBe(72 * 256);
    expect(pixelAt(cam, 1.5, -3)).toBe(255);
    expect(pixelAt(cam, NaN, 0.5)).toBe(-1);
  });

  test('pixelStep: the arrow keys move from d’s pixel, clamped to the image; from the centre when d is out of view', () => {
    const s = defaultState();
    const cam = eyeCamera(s, optionsOf(s).o, createCamera(), v(0, 0, 0));
    const p = pixelOf(cam, s.d);
    const col = p % 256,
      row = Math.floor(p / 256);
    expect(pixelStep(cam, s.d, 1, 0)).toBe(p + 1);
    expect(pixelStep(cam, s.d, 0, -10)).toBe(p - 2560);
    expect(pixelStep(cam, s.d, -1000, 0)).toBe(row * 256);
    expect(pixelStep(cam, s.d, 0, 1000)).toBe(143 * 256 + col);
    // d turned around: behind the eye, so the step starts at the centre pixel (128, 72).
    expect(pixelStep(cam, v(-s.d.x, -s.d.y, -s.d.z), 1, 1)).toBe(73 * 256 + 129);
  });

  test('aimAtPixel: d through the pixel, |d| kept; the image marks that very pixel', () => {
    const s = defaultState();
    const len = Math.hypot(s.d.x, s.d.y, s.d.z);
    const { o } = optionsOf(s);
    const cam = eyeCamera(s, o, createCamera(), v(0, 0, 0));
    for (const p of [0, 255, 36863, 72 * 256 + 128, 40 * 256 + 100]) {
      expect(aimAtPixel(cam, p, s.d)).toBe(true);
      expect(Math.hypot(s.d.x, s.d.y, s.d.z)).toBeCloseTo(len, 14);
      expect(pixelOf(cam, s.d)).toBe(p);
      // The camera does not depend on d: the next image marks p.
      expect(renderEye(s, { ...o, width: 256, height: 144 }).explainedPixel).toBe(p);
    }
    const before = { ...s.d };
    expect(aimAtPixel(cam, -1, s.d)).toBe(false);
    expect(aimAtPixel(cam, 36864, s.d)).toBe(false);
    expect(s.d).toEqual(before);
  });
});

describe('renderEye: the shown primitives only', () => {
  test('view=sphere leaves the triangle out of the image and its shadows; view=triangle the sphere', () => {
    // From e = (0, 0, 5) looking at (0, 0, 0): the unit sphere in front of a large triangle at z = −3.
    const scene = {
      e: v(0, 0, 5),
      d: v(0, 0, -1),
      center: v(0, 0, 0),
      radius: 1,
      a: v(-6, -6, -3),
      b: v(8, -6, -3),
      c: v(-6, 8, -3),
    };
    const common: EyeOptions = { width: 64, height: 36, fovDeg: 70, target: v(0, 0, 0), light: v(6, 0, 5) };
    const both = renderEye(scene, { ...common, shadows: 'offset' });
    const sphere = renderEye(scene, { ...common, shadows: 'offset', show: 'sphere' });
    const tri = renderEye(scene, { ...common, shadows: 'offset', show: 'triangle' });
    expect(both.counts.sphere).toBeGreaterThan(50);
    expect(both.counts.triangle).toBeGreaterThan(500);
    // Each is the image of the scene with the other primitive moved out of sight (behind the eye,
    // and not between any point and the light): pixel for pixel, counts and all.
    const noTriangle = { ...scene, a: v(-6, -6, 50), b: v(8, -6, 50), c: v(-6, 8, 50) };
    const noSphere = { ...scene, center: v(0, 0, 100) };
    for (const [shown, alone] of [
      [sphere, renderEye(noTriangle, { ...common, shadows: 'offset' })],
      [tri, renderEye(noSphere, { ...common, shadows: 'offset' })],
    ]) {
      expect(shown.counts).toEqual(alone.counts);
      expect(shown.pixels).toEqual(alone.pixels);
    }
    expect(sphere.counts.triangle).toBe(0);
    expect(tri.counts.sphere).toBe(0);
    // The sphere stands in front of the triangle: the same sphere pixels with or without it;
    // without the sphere, nothing shadows the triangle.
    expect(sphere.counts.sphere).toBe(both.counts.sphere);
    expect(tri.counts.triangle).toBeGreaterThan(both.counts.triangle);
    expect(tri.counts.shadowed).toBe(0);
    expect(both.counts.shadowed).toBeGreaterThan(0);
    expect(() => renderEye(scene, { ...common, show: 'neither' as never })).toThrow(RangeError);
  });
});
