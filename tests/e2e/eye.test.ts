// "What the eye sees" in a real browser: the image is node's renderEye pixel
// for pixel; a click on a pixel points d through it (the panels, the 3D view
// and the URL follow); wrong and acne pixels on the hard cases; the view=eye
// embed; and a page benchmark (render ms per method, images per second while
// dragging), printed and written to test-results/eye-bench.json, never asserted.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, test } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { createCamera, pixelOf } from '../../src/eye/camera';
import { renderEye, type EyeOptions } from '../../src/eye/render';
import { aimAtPixel, eyeCamera, eyeOptions } from '../../src/eye/view';
import { traceSphere, traceTriangle } from '../../src/math';
import { parseHash, toHash } from '../../src/state/hash';
import { applyHardCase, HARD_CASES } from '../../src/state/presets';
import { defaultState, type AppState } from '../../src/state/state';
import { handleScreen, launch, openPage, settle } from './browser';

const base = inject('baseUrl');
let browser: Browser;
const bench: Record<string, unknown> = {};

beforeAll(async () => {
  mkdirSync('test-results', { recursive: true });
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  if (Object.keys(bench).length) writeFileSync('test-results/eye-bench.json', JSON.stringify(bench, null, 2));
});

const EYE = '[data-panel="eye"]';

/** Waits until a frame has run and the image for the newest request is drawn. */
async function imageDrawn(page: Page): Promise<number> {
  await settle(page);
  await page.waitForFunction(
    (sel) => {
      const el = document.querySelector(sel)!;
      const drawn = el.getAttribute('data-drawn');
      return drawn !== '0' && drawn === el.getAttribute('data-requested');
    },
    EYE,
    { timeout: 30_000 },
  );
  return Number(await page.getAttribute(EYE, 'data-drawn'));
}

const count = async (page: Page, q: string) =>
  Number(await page.getAttribute(`${EYE} [data-quantity="${q}"]`, 'data-value'));
const value = (page: Page, panel: string, q: string) =>
  page.getAttribute(`[data-panel="${panel}"] [data-quantity="${q}"]`, 'data-value');

function pageStateOf(page: Page): Promise<AppState> {
  return page
    .evaluate(() => {
      const s = (window as unknown as { raylab: { state: Record<string, unknown> } }).raylab.state;
      // +∞ does not survive JSON: tMax goes as text.
      return JSON.parse(JSON.stringify({ ...s, tMax: String(s.tMax) }));
    })
    .then((s) => ({ ...s, tMax: Number(s.tMax) }) as AppState);
}

/** What node renders for the page's state: the options and the image. */
function nodeImage(s: AppState): { o: EyeOptions; img: ReturnType<typeof renderEye> } {
  const o: EyeOptions = {};
  eyeOptions(s, s, o, { x: 0, y: 0, z: 0 });
  return { o, img: renderEye(s, o) };
}

/** The page position of the centre of image pixel p (the canvas's content box, scaled). */
async function pixelPoint(page: Page, p: number): Promise<{ x: number; y: number }> {
  await page.locator(`${EYE} canvas`).scrollIntoViewIfNeeded();
  return page.evaluate((p) => {
    const c = document.querySelector('[data-panel="eye"] canvas') as HTMLCanvasElement;
    const r = c.getBoundingClientRect();
    const col = p % c.width,
      row = Math.floor(p / c.width);
    return {
      x: r.left + c.clientLeft + ((col + 0.5) * c.clientWidth) / c.width,
      y: r.top + c.clientTop + ((row + 0.5) * c.clientHeight) / c.height,
    };
  }, p);
}

async function canvasPixels(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const c = document.querySelector('[data-panel="eye"] canvas') as HTMLCanvasElement;
    return Array.from(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data);
  });
}

describe('the image and a click on it', () => {
  test('the worker’s image is node’s, pixel for pixel; clicking a sphere pixel makes the sphere hit, a background pixel makes both miss; the crosshair and the URL follow', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1');
    await imageDrawn(page);
    expect(await page.getAttribute(EYE, 'data-mode')).toBe('worker');
    const s = await pageStateOf(page);
    const { o, img } = nodeImage(s);
    const shown = await canvasPixels(page);
    expect(shown.length).toBe(4 * 256 * 144);
    expect(shown).toEqual(Array.from(img.pixels));
    expect(Number(await page.getAttribute(`${EYE} .eye-cross`, 'data-pixel'))).toBe(img.explainedPixel);
    expect(await count(page, 'render-ms')).toBeGreaterThan(0);

    // A pixel inside the sphere's disc (towards its centre) and the top-left corner (the background).
    const cam = eyeCamera(s, o, createCamera(), { x: 0, y: 0, z: 0 });
    const sp = pixelOf(cam, { x: s.center.x - s.e.x, y: s.center.y - s.e.y, z: s.center.z - s.e.z });
    expect(sp).toBeGreaterThanOrEqual(0);
    const trace = (d: { x: number; y: number; z: number }) => ({
      sphere: traceSphere({ origin: s.e, direction: d }, { center: s.center, radius: s.radius }).hit,
      triangle: traceTriangle({ origin: s.e, direction: d }, { a: s.a, b: s.b, c: s.c }).hit,
    });
    const dSphere = { ...s.d },
      dCorner = { ...s.d };
    aimAtPixel(cam, sp, dSphere);
    aimAtPixel(cam, 0, dCorner);
    expect(trace(dSphere).sphere).toBe(true);
    expect(trace(dCorner)).toEqual({ sphere: false, triangle: false });

    const tipBefore = await handleScreen(page, 'dTip');
    const hashBefore = await page.evaluate(() => location.hash);
    const at = await pixelPoint(page, sp);
    await page.mouse.click(at.x, at.y);
    await imageDrawn(page);
    let now = await pageStateOf(page);
    // d through that pixel, |d| kept (the default |d| = √5.25)
    expect(Math.hypot(now.d.x, now.d.y, now.d.z)).toBeCloseTo(Math.sqrt(5.25), 12);
    expect(pixelOf(cam, now.d)).toBe(sp);
    expect(Number(await page.getAttribute(`${EYE} .eye-cross`, 'data-pixel'))).toBe(sp);
    expect(await page.textContent('[data-panel="sphere"] .case')).not.toMatch(/miss/i);
    expect(Number(await value(page, 'sphere', 't'))).toBeGreaterThan(0);
    // The 3D view's d tip moved; the URL was written when the click ended.
    expect(await handleScreen(page, 'dTip')).not.toEqual(tipBefore);
    const hash = await page.evaluate(() => location.hash);
    expect(hash).not.toBe(hashBefore);
    expect(parseHash(hash).state.d).toEqual(now.d);

    // The background corner: both miss.
    const corner = await pixelPoint(page, 0);
    await page.mouse.click(corner.x, corner.y);
    await imageDrawn(page);
    now = await pageStateOf(page);
    expect(pixelOf(cam, now.d)).toBe(0);
    expect(await value(page, 'sphere', 't')).toBe('NaN');
    expect(await value(page, 'triangle', 't')).toBe('NaN');
    expect(await page.getAttribute(`${EYE} .eye-cross`, 'data-pixel')).toBe('0');
    await page.locator(EYE).screenshot({ path: 'test-results/eye-panel.png' });
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('a drag on the image: d follows the pointer, the URL is written only when it ends', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1');
    await imageDrawn(page);
    const s = await pageStateOf(page);
    const cam = eyeCamera(s, nodeImage(s).o, createCamera(), { x: 0, y: 0, z: 0 });
    const hashBefore = await page.evaluate(() => location.hash);
    const from = await pixelPoint(page, 40 * 256 + 60);
    const to = await pixelPoint(page, 100 * 256 + 200);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++)
      await page.mouse.move(from.x + ((to.x - from.x) * i) / 10, from.y + ((to.y - from.y) * i) / 10);
    await settle(page);
    const during = await pageStateOf(page);
    expect(pixelOf(cam, during.d)).toBe(100 * 256 + 200);
    expect(await page.evaluate(() => location.hash)).toBe(hashBefore);
    // Leaving the image keeps d on its edge.
    await page.mouse.move(to.x + 2000, to.y);
    await settle(page);
    expect(pixelOf(cam, (await pageStateOf(page)).d)).toBe(100 * 256 + 255);
    await page.mouse.up();
    await imageDrawn(page);
    expect(parseHash(await page.evaluate(() => location.hash)).state.d).toEqual((await pageStateOf(page)).d);
    expect(Number(await page.getAttribute(`${EYE} .eye-cross`, 'data-pixel'))).toBe(100 * 256 + 255);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('the settings are state keys: a link restores them and the controls set them', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1&eyeSize=512&fov=30&shadows=offset&wrong=1');
    await imageDrawn(page);
    const c = await page.evaluate(() => {
      const cv = document.querySelector('[data-panel="eye"] canvas') as HTMLCanvasElement;
      return [cv.width, cv.height, getComputedStyle(cv).imageRendering];
    });
    expect(c).toEqual([512, 288, 'pixelated']);
    expect(await page.inputValue(`${EYE} [data-eye="fov"]`)).toBe('30');
    expect(await page.inputValue(`${EYE} [data-eye="shadows"]`)).toBe('offset');
    expect(await page.isChecked(`${EYE} [data-eye="wrong"]`)).toBe(true);
    const s = await pageStateOf(page);
    expect(await canvasPixels(page)).toEqual(Array.from(nodeImage(s).img.pixels));
    // The default scene in float64 with the bounded offset: no acne, no wrong pixel.
    expect(await count(page, 'acne-pixels')).toBe(0);
    expect(await count(page, 'wrong-pixels')).toBe(nodeImage(s).img.counts.wrong);
    // Back to the small image from its button, shadows off from the select: the URL follows.
    await page.click(`${EYE} [data-eye-size="256"]`);
    await page.selectOption(`${EYE} [data-eye="shadows"]`, 'off');
    await imageDrawn(page);
    expect(await count(page, 'acne-pixels')).toBeNaN();
    const hash = await page.evaluate(() => location.hash);
    expect(hash).not.toMatch(/eyeSize|shadows/);
    expect(hash).toMatch(/eye=1.*fov=30.*wrong=1/);
    // Hidden, nothing is asked of the worker.
    await page.click(`${EYE} [data-action="eye"]`);
    await settle(page);
    expect(await page.locator(`${EYE} canvas`).isVisible()).toBe(false);
    const requested = await page.getAttribute(EYE, 'data-requested');
    const tip = await handleScreen(page, 'dTip');
    await page.mouse.move(tip.x, tip.y);
    await page.mouse.down();
    await page.mouse.move(tip.x + 30, tip.y + 10, { steps: 5 });
    await page.mouse.up();
    await settle(page);
    expect(await page.getAttribute(EYE, 'data-requested')).toBe(requested);
    expect(log.errors).toEqual([]);
    await page.close();
  });
});

describe('keyboard and accessibility', () => {
  test('the arrow keys on the image move d one pixel (ten with Shift); axe finds nothing serious, light and dark', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1');
    await imageDrawn(page);
    const s = await pageStateOf(page);
    const cam = eyeCamera(s, nodeImage(s).o, createCamera(), { x: 0, y: 0, z: 0 });
    const p0 = pixelOf(cam, s.d);
    await page.focus(`${EYE} canvas`);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowDown');
    await imageDrawn(page);
    const now = await pageStateOf(page);
    expect(pixelOf(cam, now.d)).toBe(p0 + 1 + 10 * 256);
    expect(Number(await page.getAttribute(`${EYE} .eye-cross`, 'data-pixel'))).toBe(p0 + 1 + 10 * 256);
    expect(parseHash(await page.evaluate(() => location.hash)).state.d).toEqual(now.d);
    expect(log.errors).toEqual([]);
    await page.close();

    for (const [scheme, hash] of [
      ['light', '#eye=1&wrong=1&shadows=offset'],
      ['dark', '#eye=1&wrong=1&shadows=offset'],
      ['light', '#embed=1&view=eye'],
    ] as const) {
      // bypassCSP: the page's policy (rightly) refuses the injected axe script
      const pg = await browser.newPage({ viewport: { width: 1280, height: 720 }, bypassCSP: true });
      await pg.emulateMedia({ colorScheme: scheme });
      await pg.goto(base + hash);
      await pg.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
      await imageDrawn(pg);
      await pg.addScriptTag({ path: resolve('node_modules/axe-core/axe.min.js') });
      const violations = await pg.evaluate(async () => {
        const axe = (
          window as unknown as {
            axe: {
              run(
                context: unknown,
              ): Promise<{ violations: { id: string; impact: string; nodes: { target: string[] }[] }[] }>;
            };
          }
        ).axe;
        const r = await axe.run(document.querySelector('[data-panel="eye"]'));
        return r.violations
          .filter((v) => v.impact === 'serious' || v.impact === 'critical')
          .map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
      });
      expect(violations, `${scheme} ${hash}`).toEqual([]);
      await pg.close();
    }
  });
});

describe('the hard cases', () => {
  const linkOf = (id: string, extra: string) => {
    const s = defaultState();
    applyHardCase(
      s,
      HARD_CASES.find((h) => h.id === id)!,
    );
    return toHash(s) + extra;
  };

  test('the tiny far sphere in float32 textbook, zoomed: wrong pixels, magenta and counted; robust and stable have none', async () => {
    const { page, log } = await openPage(browser, base + linkOf('hc-tiny-far-32', '&eye=1&eyeAim=sphere&wrong=1'));
    await imageDrawn(page);
    const s = await pageStateOf(page);
    const want = nodeImage(s).img;
    const wrong = await count(page, 'wrong-pixels');
    expect(wrong).toBe(want.counts.wrong);
    expect(wrong).toBeGreaterThan(20000);
    const px = await canvasPixels(page);
    let magenta = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] === 255 && px[i + 1] === 0 && px[i + 2] === 255) magenta++;
    expect(magenta).toBe(wrong);
    expect(await page.textContent(`${EYE} .eye-fov`)).toMatch(/fitted/);
    await page.locator(EYE).screenshot({ path: 'test-results/eye-tiny-far-textbook32.png' });
    // The settings' sphere method: robust (float64 only: the image says so), then stable in float32.
    await page.selectOption('#set-sphereMethod', 'robust');
    await imageDrawn(page);
    expect(await count(page, 'wrong-pixels')).toBe(0);
    await page.selectOption('#set-sphereMethod', 'stable');
    await imageDrawn(page);
    expect(await count(page, 'wrong-pixels')).toBe(0);
    // Not zoomed, the sphere is a 600th of a pixel: nothing seen, nothing wrong.
    await page.selectOption('#set-sphereMethod', 'textbook');
    await page.selectOption(`${EYE} [data-eye="eyeAim"]`, 'middle');
    await imageDrawn(page);
    expect(await count(page, 'wrong-pixels')).toBe(0);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('acne: many pixels in float32 from the raw hit point, none with the bounded offset', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1&precision=float32&shadows=raw');
    await imageDrawn(page);
    const s = await pageStateOf(page);
    const raw = nodeImage(s).img.counts;
    const acne = await count(page, 'acne-pixels');
    expect(acne).toBe(raw.acne);
    expect(acne).toBeGreaterThan(raw.shadowRays / 3);
    await page.locator(EYE).screenshot({ path: 'test-results/eye-acne-raw-float32.png' });
    await page.selectOption(`${EYE} [data-eye="shadows"]`, 'epsilon');
    await imageDrawn(page);
    expect(await count(page, 'acne-pixels')).toBe(0);
    await page.selectOption(`${EYE} [data-eye="shadows"]`, 'offset');
    await imageDrawn(page);
    expect(await count(page, 'acne-pixels')).toBe(0);
    expect(await canvasPixels(page)).toEqual(Array.from(nodeImage(await pageStateOf(page)).img.pixels));
    await page.locator(EYE).screenshot({ path: 'test-results/eye-offset-float32.png' });
    expect(log.errors).toEqual([]);
    await page.close();
  });
});

describe('embed', () => {
  test('view=eye in embed mode: the image in the canvas’s place, with its numbers and the key strip', async () => {
    for (const scheme of ['light', 'dark'] as const) {
      const ctx = await browser.newContext({ viewport: { width: 960, height: 540 }, colorScheme: scheme });
      const page = await ctx.newPage();
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(base + '#embed=1&view=eye&precision=float32&shadows=raw');
      await page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
      await imageDrawn(page);
      const eye = await page.locator(`${EYE} canvas`).boundingBox();
      expect(eye!.width).toBeGreaterThan(0.5 * 960);
      expect(eye!.y + eye!.height).toBeLessThanOrEqual(540);
      expect(await page.locator('#view').isVisible()).toBe(false);
      expect(await page.locator('.strip').isVisible()).toBe(true);
      for (const q of ['render-ms', 'wrong-pixels', 'acne-pixels'])
        expect(await page.locator(`${EYE} [data-quantity="${q}"]`).isVisible(), q).toBe(true);
      expect(await page.locator(`${EYE} .eye-controls`).isVisible()).toBe(false);
      expect(await page.locator('header.top').isVisible()).toBe(false);
      // Every visible element lies inside the frame: nothing to scroll to.
      const overflow = await page.evaluate(() => document.documentElement.scrollHeight - innerHeight);
      expect(overflow).toBeLessThanOrEqual(0);
      await page.screenshot({ path: `test-results/eye-embed-960x540-${scheme}.png` });
      expect(errors).toEqual([]);
      await ctx.close();
    }
  });
});

describe('page benchmark (printed, not asserted)', () => {
  test('render ms per method in this browser’s worker; images per second while d and e are dragged', async () => {
    const { page, log } = await openPage(browser, base + '#eye=1');
    await imageDrawn(page);
    const medianOf = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor((xs.length - 1) / 2)];
    /** Sets state keys and jiggles d a little per round, so every round is a fresh render. */
    const renderMs = async (set: Record<string, unknown>, rounds = 7) => {
      const ms: number[] = [];
      for (let i = 0; i < rounds; i++) {
        await page.evaluate(
          ({ set, i }) => {
            const api = (
              window as unknown as { raylab: { state: Record<string, unknown>; schedule(b: boolean): void } }
            ).raylab;
            Object.assign(api.state, set);
            (api.state.d as { y: number }).y = -0.5 + 1e-3 * i;
            api.schedule(true);
          },
          { set, i },
        );
        await imageDrawn(page);
        ms.push(await count(page, 'render-ms'));
      }
      return medianOf(ms.slice(1));
    };
    const rows: Record<string, number> = {};
    const combos: [string, Record<string, unknown>][] = [
      ['stable + watertight float64', { sphereMethod: 'stable', triangleMethod: 'watertight', precision: 'float64' }],
      ['stable + watertight float32', { precision: 'float32' }],
      ['textbook + cramer float32', { sphereMethod: 'textbook', triangleMethod: 'cramer', precision: 'float32' }],
      ['textbook + moller-trumbore float64', { triangleMethod: 'moller-trumbore', precision: 'float64' }],
      ['robust + robust float64', { sphereMethod: 'robust', triangleMethod: 'robust' }],
      [
        'stable + watertight float64, shadows offset',
        { sphereMethod: 'stable', triangleMethod: 'watertight', shadows: 'offset' },
      ],
      ['stable + watertight float32, shadows offset', { precision: 'float32' }],
      [
        'robust + robust float64, shadows offset',
        { sphereMethod: 'robust', triangleMethod: 'robust', precision: 'float64' },
      ],
      [
        'stable + watertight float64, wrong pixels',
        { sphereMethod: 'stable', triangleMethod: 'watertight', shadows: 'off', wrong: true },
      ],
      ['tri-inside scene, robust + robust float64', { wrong: false, sphereMethod: 'robust', triangleMethod: 'robust' }],
    ];
    for (const [label, set] of combos) {
      if (label.startsWith('tri-inside'))
        await page.evaluate(() => {
          const s = (window as unknown as { raylab: { state: Record<string, { x: number; y: number; z: number }> } })
            .raylab.state;
          Object.assign(s.e, { x: 0, y: 0, z: 3 });
          Object.assign(s.a, { x: -4, y: -3, z: -1 });
          Object.assign(s.b, { x: 4, y: -3, z: -1 });
          Object.assign(s.c, { x: 0, y: 4, z: -1 });
        });
      rows[label] = await renderMs(set);
    }
    // Images per second while the state's d (then e) moves every animation frame for 3 s, as a drag does.
    await page.evaluate(() => {
      const api = (window as unknown as { raylab: { state: Record<string, unknown>; schedule(b: boolean): void } })
        .raylab;
      Object.assign(api.state, { sphereMethod: 'stable', triangleMethod: 'watertight', precision: 'float64' });
      Object.assign(api.state.e as object, { x: -4, y: 1, z: 3 });
      Object.assign(api.state.a as object, { x: 3.5, y: -2.5, z: -2 });
      Object.assign(api.state.b as object, { x: 6, y: -2.5, z: 0 });
      Object.assign(api.state.c as object, { x: 4.5, y: 1, z: -1 });
      api.schedule(true);
    });
    await imageDrawn(page);
    const drag = (key: 'd' | 'e') =>
      page.evaluate(
        (key) =>
          new Promise<{ frames: number; images: number; seconds: number }>((done) => {
            const api = (
              window as unknown as {
                raylab: { state: Record<string, { x: number; y: number }>; schedule(b: boolean): void };
              }
            ).raylab;
            const el = document.querySelector('[data-panel="eye"]')!;
            const v = api.state[key];
            const x0 = v.x,
              y0 = v.y;
            const t0 = performance.now();
            let frames = 0,
              images = 0,
              last = el.getAttribute('data-drawn');
            const tick = () => {
              const t = (performance.now() - t0) / 1000;
              const drawn = el.getAttribute('data-drawn');
              if (drawn !== last) {
                images++;
                last = drawn;
              }
              if (t >= 3) return done({ frames, images, seconds: t });
              v.x = x0 + 0.3 * Math.sin(2 * t);
              v.y = y0 + 0.2 * Math.cos(3 * t);
              api.schedule(true);
              frames++;
              requestAnimationFrame(tick);
            };
            requestAnimationFrame(tick);
          }),
        key,
      );
    const dragD = await drag('d');
    const dragE = await drag('e');
    const fps = (r: { images: number; seconds: number }) => r.images / r.seconds;
    console.log(
      'eye render ms (median, this browser’s worker, 256 × 144):\n' +
        Object.entries(rows)
          .map(([k, v]) => `  ${k}: ${v.toFixed(1)} ms`)
          .join('\n') +
        `\nwhile dragging: d ${fps(dragD).toFixed(1)} images/s over ${dragD.frames} frames (${(dragD.frames / dragD.seconds).toFixed(1)} frames/s); e ${fps(dragE).toFixed(1)} images/s over ${dragE.frames} frames (${(dragE.frames / dragE.seconds).toFixed(1)} frames/s)`,
    );
    Object.assign(bench, {
      renderMs: rows,
      dragD: { ...dragD, imagesPerS: fps(dragD) },
      dragE: { ...dragE, imagesPerS: fps(dragE) },
    });
    // Only that images came at all while dragging: time is not asserted on a shared machine.
    expect(dragD.images).toBeGreaterThan(0);
    expect(dragE.images).toBeGreaterThan(0);
    expect(log.errors).toEqual([]);
    await page.close();
  });
});
