// The eye's image: verdicts per pixel, shading, wrong pixels against robust,
// shadow rays and acne, bad input.
import { describe, expect, test } from 'vitest';
import { castCombinations, castRays, createCastHits, traceSphere, traceTriangle, type Precision } from '../../src/math';
import { cameraBasis, createCamera, fillPixelRays, fovToFit, pixelOf, sceneMiddle } from '../../src/eye/camera';
import { createEyeImage, renderEye, type EyeOptions, type EyeScene } from '../../src/eye/render';
import { applyPreset, HARD_CASES, PRESETS } from '../../src/state/presets';
import { defaultState } from '../../src/state/state';

const v = (x: number, y: number, z: number) => ({ x, y, z });

/** The state holds an EyeScene's fields: the default scene, or a preset's (its ray and primitives). */
const defaultScene = (): EyeScene => defaultState();
function sceneOf(id: string): EyeScene {
  const s = defaultState();
  applyPreset(
    s,
    [...PRESETS, ...HARD_CASES].find((x) => x.id === id)!,
  );
  return s;
}

const rgb = (px: Uint8ClampedArray, k: number) => [px[4 * k], px[4 * k + 1], px[4 * k + 2], px[4 * k + 3]];

const ALL = castCombinations();

describe('verdicts and counts', { timeout: 120_000 }, () => {
  test('each pixel shows what castRays finds on its ray; the counts add up', () => {
    const scene = defaultScene();
    const img = renderEye(scene, {});
    const cam = cameraBasis(createCamera(), scene.e, sceneMiddle(scene.center, scene.a, scene.b, scene.c, v(0, 0, 0)));
    const rays = new Float64Array(6 * 36864);
    fillPixelRays(cam, rays);
    const hits = createCastHits(36864);
    castRays(
      rays,
      {
        spheres: new Float64Array([0, 0, 0, 1.5]),
        triangles: new Float64Array([3.5, -2.5, -2, 6, -2.5, 0, 4.5, 1, -1]),
      },
      hits,
    );
    let s = 0,
      t = 0;
    for (let k = 0; k < 36864; k++) {
      if (hits.primitive[k] === 0) s++;
      if (hits.primitive[k] === 1) t++;
    }
    expect(img.counts.sphere).toBe(s);
    expect(img.counts.triangle).toBe(t);
    expect(img.counts.sphere + img.counts.triangle + img.counts.background).toBe(36864);
    expect(img.pixels.length).toBe(4 * 36864);
    // Background pixels are the background colour, hit pixels are not.
    const bg = rgb(img.pixels, hits.primitive.indexOf(-1));
    expect(bg).toEqual([228, 225, 218, 255]);
    for (let k = 0; k < 36864; k += 97) expect(rgb(img.pixels, k).join() === bg.join()).toBe(hits.primitive[k] === -1);
  });

  test('the explained ray is marked by its pixel: the default d is in view and its pixel ray hits the sphere', () => {
    const scene = defaultScene();
    const img = renderEye(scene, {});
    const cam = cameraBasis(createCamera(), scene.e, sceneMiddle(scene.center, scene.a, scene.b, scene.c, v(0, 0, 0)));
    expect(img.explainedPixel).toBe(pixelOf(cam, scene.d));
    expect(img.explainedPixel).toBeGreaterThanOrEqual(0);
    // d = (2, −0.5, −1) enters the sphere at t = 5/3: its pixel shows the sphere.
    const o = 4 * img.explainedPixel;
    expect([img.pixels[o], img.pixels[o + 1], img.pixels[o + 2]]).not.toEqual([228, 225, 218]);
    // Turned around, d is behind the eye: no pixel.
    expect(renderEye({ ...scene, d: v(-2, 0.5, 1) }, {}).explainedPixel).toBe(-1);
  });

  test('shading: the sphere Lambert-lit, the triangle coloured by α, β, γ', () => {
    // The hand-worked scene of tests/math/cast.test.ts: centre pixel hits the unit
    // sphere at (0, 0, 1), normal (0, 0, 1); with the light at (0, 0, 10), n·l = 1: full colour.
    // Pixel (0, 1) meets the triangle at β = 1/15, γ = 1/3, α = 3/5.
    const scene: EyeScene = {
      e: v(0, 0, 5),
      d: v(0, 0, -1),
      center: v(0, 0, 0),
      radius: 1,
      a: v(-4, -4, -3),
      b: v(8, -4, -3),
      c: v(-4, 8, -3),
    };
    const img = renderEye(scene, {
      width: 5,
      height: 3,
      fovDeg: (2 * Math.atan(0.3) * 180) / Math.PI,
      light: v(0, 0, 10),
    });
    expect(rgb(img.pixels, 7)).toEqual([40, 140, 210, 255]);
    // Pixel (3, 1) hits at p with n·l̂ < 1: darker, never below the ambient 0.25.
    const side = rgb(img.pixels, 8);
    expect(side[2]).toBeLessThan(210);
    expect(side[2]).toBeGreaterThan(0.25 * 210);
    // α·vermilion + β·sky blue + γ·green = (3/5)(213, 94, 0) + (1/15)(86, 180, 233) + (1/3)(0, 158, 115).
    const want = [0, 1, 2].map((i) =>
      Math.round((3 / 5) * [213, 94, 0][i] + (1 / 15) * [86, 180, 233][i] + (1 / 3) * [0, 158, 115][i]),
    );
    expect(rgb(img.pixels, 5)).toEqual([...want, 255]);
    // s_x ∈ {±0.4, ±0.2, 0}, s_y ∈ {±0.2, 0}: the sphere where |s| < 0.204 (5 pixels); the triangle
    // where s_x + s_y ≤ 0.5 (β + γ ≤ 1 at t = 8) among the rest: all but (0.4, 0.2).
    expect(img.counts).toMatchObject({ sphere: 5, triangle: 9, background: 1 });
  });

  test('bad input: NaN e shows background everywhere, a negative radius shows no sphere, bad options throw', () => {
    const scene = defaultScene();
    const nan = renderEye({ ...scene, e: v(NaN, 1, 3) }, {});
    expect(nan.counts.background).toBe(36864);
    expect(nan.explainedPixel).toBe(-1);
    const noSphere = renderEye({ ...scene, radius: -1.5 }, {});
    expect(noSphere.counts.sphere).toBe(0);
    expect(noSphere.counts.triangle).toBeGreaterThan(100);
    expect(renderEye({ ...scene, a: v(0, 0, 0), b: v(1, 1, 1), c: v(2, 2, 2) }, {}).counts.triangle).toBe(0);
    for (const o of [
      { shadows: 'soft' },
      { width: 0 },
      { fovDeg: 200 },
      { sphereMethod: 'exact' },
      { triangleMethod: 'robust', precision: 'float32' },
    ])
      expect(() => renderEye(scene, o as EyeOptions), JSON.stringify(o)).toThrow(RangeError);
  });

  test('the image is drawn in place when its size fits, replaced when it does not', () => {
    const out = createEyeImage();
    renderEye(defaultScene(), {}, out);
    const px = out.pixels;
    renderEye(defaultScene(), { shadows: 'offset' }, out);
    expect(out.pixels).toBe(px);
    renderEye(defaultScene(), { width: 512, height: 288 }, out);
    expect(out.pixels.length).toBe(4 * 512 * 288);
    expect(out.counts.sphere + out.counts.triangle + out.counts.background).toBe(512 * 288);
  });
});

describe('wrong pixels: verdicts against robust', { timeout: 120_000 }, () => {
  /** The count by tracing each pixel's ray with both methods, independently of the renderer. */
  function wrongByTrace(scene: EyeScene, o: EyeOptions): number {
    const cam = cameraBasis(
      createCamera(),
      scene.e,
      o.target ?? sceneMiddle(scene.center, scene.a, scene.b, scene.c, v(0, 0, 0)),
      o,
    );
    const n = cam.width * cam.height;
    const rays = new Float64Array(6 * n);
    fillPixelRays(cam, rays);
    const verdict = (k: number, sm: string, tm: string, p: Precision) => {
      const ray = { origin: scene.e, direction: v(rays[6 * k + 3], rays[6 * k + 4], rays[6 * k + 5]) };
      const s = traceSphere(ray, { center: scene.center, radius: scene.radius }, { method: sm as never, precision: p });
      const t = traceTriangle(ray, { a: scene.a, b: scene.b, c: scene.c }, { method: tm as never, precision: p });
      if (s.hit && (!t.hit || s.t <= t.t)) return 0;
      return t.hit ? 1 : -1;
    };
    let wrong = 0;
    for (let k = 0; k < n; k++)
      if (
        verdict(k, o.sphereMethod ?? 'stable', o.triangleMethod ?? 'watertight', o.precision ?? 'float64') !==
        verdict(k, 'robust', 'robust', 'float64')
      )
        wrong++;
    return wrong;
  }

  // The tiny far sphere of the hard cases (R = 0.01 at distance 1000): at 50° it is
  // a 600th of a pixel and no pixel ray comes near it, so every method's image is
  // empty there. Looked at and zoomed (fovToFit) it fills 60% of the height.
  const tiny = sceneOf('hc-tiny-far-32');
  const zoom = { target: tiny.center, fovDeg: fovToFit(tiny.e, tiny.center, tiny.radius), wrongPixels: true };

  test('the tiny far sphere in float32 textbook tears: the whole background reads as sphere; robust and stable have none wrong', () => {
    const tb = renderEye(tiny, { ...zoom, sphereMethod: 'textbook', precision: 'float32' });
    // A: every pixel ray has A = 1 after rounding, C = 10⁶ − 10⁻⁴ rounds to 10⁶, B² − 4AC = 0: a graze everywhere.
    expect(tb.counts.sphere).toBe(36864);
    expect(tb.counts.wrong).toBeGreaterThan(20000);
    expect(tb.counts.wrong).toBe(wrongByTrace(tiny, { ...zoom, sphereMethod: 'textbook', precision: 'float32' }));
    // Every wrong pixel is magenta.
    let magenta = 0;
    for (let k = 0; k < 36864; k++) if (rgb(tb.pixels, k).join() === '255,0,255,255') magenta++;
    expect(magenta).toBe(tb.counts.wrong);
    for (const o of [
      { sphereMethod: 'robust' },
      { sphereMethod: 'stable', precision: 'float32' },
      { sphereMethod: 'robust', triangleMethod: 'robust' },
    ] as EyeOptions[]) {
      const img = renderEye(tiny, { ...zoom, ...o });
      expect(img.counts.wrong, JSON.stringify(o)).toBe(0);
      expect(img.counts.sphere).toBeGreaterThan(5000);
    }
    // At the default 50° view nothing is wrong because nothing is seen.
    expect(renderEye(tiny, { wrongPixels: true, sphereMethod: 'textbook', precision: 'float32' }).counts.sphere).toBe(
      0,
    );
  });

  test('the float64 tiny far sphere (distance/R = 1e8): textbook tears at the rim, robust has none', () => {
    const far = sceneOf('hc-tiny-far-64');
    const z = { target: far.center, fovDeg: fovToFit(far.e, far.center, far.radius), wrongPixels: true };
    const tb = renderEye(far, { ...z, sphereMethod: 'textbook' });
    expect(tb.counts.wrong).toBeGreaterThan(100);
    expect(tb.counts.wrong).toBe(wrongByTrace(far, { ...z, sphereMethod: 'textbook' }));
    expect(renderEye(far, { ...z, sphereMethod: 'robust' }).counts.wrong).toBe(0);
  });

  test('robust against itself: none; a partial robust (robust sphere, cramer triangle) counts like the traces', () => {
    const scene = defaultScene();
    expect(renderEye(scene, { sphereMethod: 'robust', triangleMethod: 'robust', wrongPixels: true }).counts.wrong).toBe(
      0,
    );
    const near = sceneOf('hc-near-edge');
    const o: EyeOptions = {
      sphereMethod: 'robust',
      triangleMethod: 'cramer',
      wrongPixels: true,
      width: 64,
      height: 36,
    };
    expect(renderEye(near, o).counts.wrong).toBe(wrongByTrace(near, o));
    // Off by default.
    expect(
      renderEye(sceneOf('hc-tiny-far-32'), {
        ...zoom,
        sphereMethod: 'textbook',
        precision: 'float32',
        wrongPixels: false,
      }).counts.wrong,
    ).toBe(0);
  });
});

describe('shadows and acne', { timeout: 120_000 }, () => {
  const scene = defaultScene();

  test.each(ALL.filter(([, , p]) => p === 'float32'))(
    'float32 %s + %s from the raw hit point: acne on a third or more of the lit pixels; none with the bounded offset',
    (sm, tm, p) => {
      const o: EyeOptions = { sphereMethod: sm, triangleMethod: tm, precision: p };
      const raw = renderEye(scene, { ...o, shadows: 'raw' }).counts;
      const off = renderEye(scene, { ...o, shadows: 'offset' }).counts;
      expect(raw.shadowRays).toBeGreaterThan(4000);
      expect(raw.acne).toBeGreaterThan(raw.shadowRays / 3);
      // In this scene nothing else stands between a lit point and the light: every blocked ray is acne.
      expect(raw.shadowed).toBe(raw.acne);
      expect(off.shadowRays).toBe(raw.shadowRays);
      expect(off.acne).toBe(0);
      expect(off.shadowed).toBe(0);
    },
  );

  test.each(ALL.filter(([, , p]) => p === 'float64'))(
    'float64 %s + %s: raw acne too, none offset or ε',
    (sm, tm, p) => {
      const o: EyeOptions = { sphereMethod: sm, triangleMethod: tm, precision: p };
      expect(renderEye(scene, { ...o, shadows: 'raw' }).counts.acne).toBeGreaterThan(1000);
      expect(renderEye(scene, { ...o, shadows: 'offset' }).counts.acne).toBe(0);
      expect(renderEye(scene, { ...o, shadows: 'epsilon' }).counts.acne).toBe(0);
    },
  );

  test.each(['tri-inside', 'edge', 'vertex', 'back-face', 'two-hits', 'hc-inside'])(
    'preset %s: no acne with the bounded offset in any method or precision',
    (id) => {
      const s = sceneOf(id);
      let rays = 0;
      for (const [sm, tm, p] of ALL) {
        const c = renderEye(s, {
          sphereMethod: sm,
          triangleMethod: tm,
          precision: p,
          shadows: 'offset',
          width: 128,
          height: 72,
        }).counts;
        expect(c.acne, `${sm}/${tm}/${p}`).toBe(0);
        rays += c.shadowRays;
      }
      expect(rays).toBeGreaterThan(1000);
    },
  );

  test('ε is tuned to one scale: the default scene moved 10⁵ away brings float32 acne back, the offset stays clean', () => {
    const T = 1e5;
    const moved: EyeScene = {
      e: v(scene.e.x + T, scene.e.y, scene.e.z),
      d: scene.d,
      center: v(T, 0, 0),
      radius: scene.radius,
      a: v(scene.a.x + T, scene.a.y, scene.a.z),
      b: v(scene.b.x + T, scene.b.y, scene.b.z),
      c: v(scene.c.x + T, scene.c.y, scene.c.z),
    };
    const o: EyeOptions = { precision: 'float32' };
    expect(renderEye(scene, { ...o, shadows: 'epsilon' }).counts.acne).toBe(0);
    expect(renderEye(moved, { ...o, shadows: 'epsilon' }).counts.acne).toBeGreaterThan(100);
    expect(renderEye(moved, { ...o, shadows: 'offset' }).counts.acne).toBe(0);
  });

  test('real shadows stay: the sphere shadows the triangle behind it, and that is not acne', () => {
    // Hand scene: e = (0, 0, 5), unit sphere at the origin, a large triangle in z = −3.
    // The light at (6, 0, 5): the ray from it through the centre, (−6, 0, −5), meets
    // z = −3 at t = 8/5, x = −3.6: a shadow disc on the triangle around (−3.6, 0, −3),
    // which the eye sees past the sphere.
    const s: EyeScene = {
      e: v(0, 0, 5),
      d: v(0, 0, -1),
      center: v(0, 0, 0),
      radius: 1,
      a: v(-6, -6, -3),
      b: v(8, -6, -3),
      c: v(-6, 8, -3),
    };
    const light = v(6, 0, 5);
    const img = renderEye(s, { shadows: 'offset', light, width: 128, height: 72, fovDeg: 70 });
    expect(img.counts.shadowed).toBeGreaterThan(50);
    expect(img.counts.acne).toBe(0);
    const cam = cameraBasis(createCamera(), s.e, sceneMiddle(s.center, s.a, s.b, s.c, v(0, 0, 0)), {
      width: 128,
      height: 72,
      fovDeg: 70,
    });
    // The disc's centre pixel is the triangle darkened (×0.4); without shadows it is full colour.
    const k = pixelOf(cam, v(-3.6, 0, -8));
    const lit = renderEye(s, { light, width: 128, height: 72, fovDeg: 70 });
    const dark = rgb(img.pixels, k),
      bright = rgb(lit.pixels, k);
    // Both are the same α, β, γ mix, rounded to bytes: dark = 0.4·bright to within one step of each rounding.
    for (let i = 0; i < 3; i++) expect(Math.abs(dark[i] - 0.4 * bright[i])).toBeLessThanOrEqual(1);
    expect(bright[0] + bright[1] + bright[2]).toBeGreaterThan(100);
  });
});
