// Slides, sharing and offline use: the URL round trip, step mode, embed mode
// (focus, keys, CSS-scaled picking, on-screen resolution), the lecture theme,
// export, the offline single files and the example deck, and an axe-core scan.
import { readFileSync, statSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, test } from 'vitest';
import type { Browser, Frame, Page } from 'playwright-core';
import { handleScreen, launch, openPage, pageState, revisit, settle } from './browser';

const base = inject('baseUrl');
const single = 'file://' + resolve('dist-single/index.html');
const deckFile = 'file://' + resolve('dist-single/deck.html');
let browser: Browser;

beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

const ready = (p: Page | Frame) =>
  p.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true, null, {
    timeout: 20_000,
  });
const value = (p: Page | Frame, panel: string, q: string) =>
  p.getAttribute(`[data-panel="${panel}"] [data-quantity="${q}"]`, 'data-value');

describe('sharing', () => {
  test('the hash is written when a drag ends and a reload restores the scene', async () => {
    const { page } = await openPage(browser, base);
    expect(await page.evaluate(() => location.hash)).toBe('');
    const p = await handleScreen(page, 'e');
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(p.x + 5 * i, p.y + 2 * i);
    // nothing is written during the drag
    expect(await page.evaluate(() => location.hash)).toBe('');
    await page.mouse.up();
    await settle(page);
    const hash = await page.evaluate(() => location.hash);
    const s = await pageState(page);
    expect(hash).toContain(`e=${s.e.x},${s.e.y},${s.e.z}`);
    await page.reload();
    await ready(page);
    expect((await pageState(page)).e).toEqual(s.e);
    await page.close();
  });

  test('Copy link and Copy LaTeX put the link and the values on the clipboard', async () => {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    await ctx.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(base).origin });
    const page = await ctx.newPage();
    await page.goto(base + '#e=0,0,5&d=0,0,-1&center=0,0,0&radius=1');
    await ready(page);
    await page.click('text=Copy link');
    await expect
      .poll(() => page.evaluate(() => navigator.clipboard.readText()))
      .toBe(await page.evaluate(() => location.href));
    await page.click('text=Copy LaTeX');
    const tex = await page.evaluate(() => navigator.clipboard.readText());
    // e = (0,0,5), d = (0,0,−1), unit sphere: A = 1, B = −10, C = 24, B² − 4AC = 4, t = 4 and 6
    expect(tex).toContain('\\begin{aligned}');
    expect(tex).toContain('A &= 1, & B &= -10');
    expect(tex).toContain('B^2 - 4AC &= 4');
    expect(tex).toContain('t_0 &= 4, & t_1 &= 6');
    await ctx.close();
  });

  test('Save PNG downloads the figure at twice the canvas size', async () => {
    const { page } = await openPage(browser, base);
    const css = await page.locator('#view canvas').boundingBox();
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('text=Save PNG')]);
    const path = await download.path();
    const png = readFileSync(path!);
    expect(png.subarray(1, 4).toString()).toBe('PNG');
    // width and height from the IHDR chunk
    expect(png.readUInt32BE(16)).toBe(Math.floor(css!.width) * 2);
    expect(png.readUInt32BE(20)).toBe(Math.floor(css!.height) * 2);
    await page.close();
  });

  test('bad values in the link fall back to defaults with a visible notice; unknown keys are ignored', async () => {
    const { page, log } = await openPage(browser, base + '#radius=-3&e=1,2&zoom=9&sphereMethod=textbook');
    const notices = await page.locator('.notice').allTextContents();
    expect(notices.join(' ')).toMatch(/radius/);
    expect(notices.join(' ')).toMatch(/e=/);
    expect(notices.join(' ')).toMatch(/zoom/);
    const s = await pageState(page);
    expect(s.radius).toBe(1.5);
    expect(s.sphereMethod).toBe('textbook');
    expect(log.errors).toEqual([]);
    await page.close();
  });
});

describe('step mode', () => {
  test('step=3 shows the first three steps; → and ← move, and the URL follows', async () => {
    const { page } = await openPage(browser, base + '#step=3');
    const visible = (step: string) => page.locator(`[data-panel="sphere"] [data-step="${step}"]`).first().isVisible();
    expect(await visible('ray')).toBe(true);
    expect(await visible('subst')).toBe(true);
    expect(await visible('A')).toBe(false);
    expect(await page.textContent('.step-label')).toMatch(/Step 3 of 11/);
    await page.keyboard.press('ArrowRight');
    await settle(page);
    expect(await visible('A')).toBe(true);
    expect(await visible('disc')).toBe(false);
    expect(await page.evaluate(() => location.hash)).toContain('step=4');
    await page.keyboard.press('PageDown');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('PageUp');
    await settle(page);
    expect(await page.evaluate(() => location.hash)).toContain('step=3');
    // the triangle's steps replace the sphere's panel
    await revisit(page, base + '#step=9');
    expect(await page.locator('[data-panel="triangle"] .matrix').isVisible()).toBe(true);
    expect(await page.locator('[data-panel="sphere"]').isVisible()).toBe(false);
    await page.close();
  });
});

describe('embed mode and the lecture theme', () => {
  test('embed=1 at 480×270: canvas and key numbers, no chrome, no focus taken', async () => {
    const { page, log } = await openPage(browser, base + '#embed=1&e=0,0,5&d=0,0,-1&center=0,0,0&radius=1', 480, 270);
    expect(await page.locator('header.top').isVisible()).toBe(false);
    expect(await page.locator('.strip').isVisible()).toBe(true);
    expect(await value(page, 'strip', 'discriminant')).toBe('4');
    const box = await page.locator('#view canvas').boundingBox();
    expect(box!.width).toBeGreaterThan(240);
    expect(box!.height).toBeGreaterThan(200);
    expect(await page.evaluate(() => document.activeElement === document.body)).toBe(true);
    // type scales with the frame
    const small = await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
    await page.setViewportSize({ width: 1920, height: 1080 });
    const big = await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
    expect(big).toBeGreaterThan(2.5 * small);
    await page.screenshot({ path: 'test-results/embed-1920x1080.png' });
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('in a CSS-scaled iframe, dragging picks the right handle and the canvas matches its on-screen size', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    await page.setContent(`<!doctype html><body style="margin:0">
      <div style="transform: scale(0.5); transform-origin: 0 0; position: absolute; left: 100px; top: 50px">
        <iframe id="f" src="${base}#embed=1" style="width: 1600px; height: 900px; border: 0"></iframe>
      </div></body>`);
    const frame = page.frames()[1];
    await ready(frame);
    await frame.evaluate(() => window.postMessage({ raylab: 'scale', scale: 0.5 }, '*'));
    await settle(page);
    const before = await frame.evaluate(() =>
      JSON.parse(JSON.stringify((window as unknown as { raylab: { state: unknown } }).raylab.state)),
    );
    const p = await frame.evaluate(() =>
      (window as unknown as { raylab: { handleScreen(k: string): { x: number; y: number } } }).raylab.handleScreen(
        'center',
      ),
    );
    // frame px → page px: scale 0.5 about (100, 50)
    const x = 100 + p.x * 0.5,
      y = 50 + p.y * 0.5;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(x + 5 * i, y);
    await page.mouse.up();
    const after = await frame.evaluate(() =>
      JSON.parse(JSON.stringify((window as unknown as { raylab: { state: unknown } }).raylab.state)),
    );
    expect(after.center).not.toEqual(before.center);
    expect(after.e).toEqual(before.e);
    // drawn at on-screen resolution: buffer width = CSS width × 0.5 (× device pixel ratio 1)
    const buf = await frame.evaluate(() => {
      const c = document.querySelector('#view canvas') as HTMLCanvasElement;
      return { w: c.width, css: c.clientWidth };
    });
    expect(Math.abs(buf.w - buf.css * 0.5)).toBeLessThanOrEqual(1);
    await page.close();
  });

  test('lecture=1: body type at least 24 px on a 1280×720 frame, light and dark', async () => {
    for (const scheme of ['light', 'dark'] as const) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
      await page.emulateMedia({ colorScheme: scheme, reducedMotion: 'reduce' });
      await page.goto(base + '#lecture=1&step=5');
      await ready(page);
      const px = await page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('.side')!).fontSize));
      expect(px).toBeGreaterThanOrEqual(24);
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe(scheme);
      await page.screenshot({ path: `test-results/lecture-${scheme}.png` });
      await page.close();
    }
  });
});

describe('offline', () => {
  test('the single-file build works from file:// with the network off, and is under 1.5 MB', async () => {
    const size = statSync(resolve('dist-single/index.html')).size;
    console.log(`single file: ${(size / 1e6).toFixed(2)} MB`);
    expect(size).toBeLessThan(1.5e6);
    const html = readFileSync(resolve('dist-single/index.html'), 'utf8');
    expect(html).not.toMatch(/<script[^>]+src=/);
    expect(html).not.toMatch(/<link[^>]+stylesheet/);
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 }, offline: true });
    const page = await ctx.newPage();
    const errors: string[] = [];
    const requests: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('request', (r) => !r.url().startsWith('file:') && !r.url().startsWith('data:') && requests.push(r.url()));
    await page.goto(single + '#e=0,0,5&d=0,0,-1&center=0,0,0&radius=1');
    await ready(page);
    expect(await value(page, 'sphere', 't')).toBe('4');
    // KaTeX's fonts came inline: the formula font is loaded
    expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
    expect(errors).toEqual([]);
    expect(requests).toEqual([]);
    await ctx.close();
  });

  test('the example deck works offline; arrows drive the deck until the reader clicks into a frame', async () => {
    // reduced motion: the deck then switches slides without a transition
    const ctx = await browser.newContext({
      viewport: { width: 1280, height: 720 },
      offline: true,
      reducedMotion: 'reduce',
    });
    const page = await ctx.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(deckFile);
    await page.waitForFunction(() => (window as unknown as { deck?: { isReady(): boolean } }).deck?.isReady());
    const slide = () =>
      page.evaluate(() => (window as unknown as { deck: { getIndices(): { h: number } } }).deck.getIndices().h);
    expect(await slide()).toBe(0);
    const frames = page.frames().slice(1);
    expect(frames).toHaveLength(3);
    // → goes to the step-mode figure; its frame renders
    await page.keyboard.press('ArrowRight');
    await expect.poll(slide).toBe(1);
    await ready(frames[0]);
    expect(await value(frames[0], 'sphere', 'discriminant')).toBe('4');
    expect(await frames[0].evaluate(() => document.hasFocus())).toBe(false);
    // click into the frame: now → steps the derivation, not the deck
    const stepBefore = await frames[0].evaluate(
      () => (window as unknown as { raylab: { state: { step: number } } }).raylab.state.step,
    );
    const box = await page.locator('section.present iframe').boundingBox();
    await page.mouse.click(box!.x + box!.width * 0.8, box!.y + box!.height * 0.1);
    await page.keyboard.press('ArrowRight');
    await settle(page);
    expect(await slide()).toBe(1);
    expect(
      await frames[0].evaluate(() => (window as unknown as { raylab: { state: { step: number } } }).raylab.state.step),
    ).toBe(stepBefore + 1);
    // back to the deck: the next slides' figures render too
    await page.evaluate(() => (window as unknown as { deck: { slide(h: number): void } }).deck.slide(2));
    await ready(frames[1]);
    expect(await value(frames[1], 'strip', 'discriminant')).toBe('0');
    await page.evaluate(() => (window as unknown as { deck: { slide(h: number): void } }).deck.slide(3));
    await ready(frames[2]);
    expect(await value(frames[2], 'strip', 'beta')).toBe('0.5');
    expect(await value(frames[2], 'strip', 'gamma')).toBe('0.5');
    await page.screenshot({ path: 'test-results/deck-edge.png' });
    expect(errors).toEqual([]);
    await ctx.close();
  });
});

describe('offline deck, with slide transitions', () => {
  test('a neighbour starts loading only once the figure on screen has drawn its first frame', async () => {
    // With transitions the next slide sits off-screen, where a file:// figure
    // draws no frames: it is 'loaded', not 'ready', until its slide shows.
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 }, offline: true });
    const page = await ctx.newPage();
    await page.goto(deckFile);
    type T = { loading: number; loaded: number; ready: number };
    const deckFigures = () =>
      page.evaluate(() => {
        const f = (window as unknown as { deckFigures: { states(): string[]; times: T[] } }).deckFigures;
        return { states: f.states(), times: f.times };
      });
    await expect.poll(async () => (await deckFigures()).states[0], { timeout: 30_000 }).toBe('loaded');
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await deckFigures()).states[1], { timeout: 30_000 }).not.toBe('waiting');
    const { times } = await deckFigures();
    // 'loaded' came from the figure, not from the deck's 15 s give-up (which records no time)
    expect(Number.isFinite(times[0].loaded)).toBe(true);
    expect(Number.isFinite(times[0].ready)).toBe(true);
    expect(times[1].loading).toBeGreaterThanOrEqual(times[0].ready);
    await ctx.close();
  });
});

describe('accessibility', () => {
  test('axe-core finds no serious or critical violations: full page, embed and lecture, light and dark', async () => {
    for (const [scheme, hash] of [
      ['light', ''],
      ['dark', ''],
      ['light', '#embed=1'],
      ['dark', '#lecture=1&step=10'],
    ] as const) {
      // bypassCSP: the page's policy (rightly) refuses the injected axe script
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, bypassCSP: true });
      await page.emulateMedia({ colorScheme: scheme });
      await page.goto(base + hash);
      await ready(page);
      await page.addScriptTag({ path: resolve('node_modules/axe-core/axe.min.js') });
      const violations = await page.evaluate(async () => {
        const axe = (
          window as unknown as {
            axe: {
              run(
                o?: unknown,
              ): Promise<{ violations: { id: string; impact: string; nodes: { target: string[] }[] }[] }>;
            };
          }
        ).axe;
        const r = await axe.run();
        return r.violations
          .filter((v) => v.impact === 'serious' || v.impact === 'critical')
          .map(
            (v) =>
              `${v.id} (${v.impact}): ${v.nodes
                .slice(0, 3)
                .map((n) => n.target.join(' '))
                .join(', ')}`,
          );
      });
      expect(violations, `${scheme} ${hash}`).toEqual([]);
      await page.close();
    }
  });

  test('the live region announces case changes, not every number', async () => {
    const { page } = await openPage(browser, base);
    const live = () => page.textContent('[aria-live="polite"].sr-only');
    const first = await live();
    expect(first).toMatch(/Sphere: Two hits/);
    // a small drag that keeps both cases: no new announcement
    const p = await handleScreen(page, 'e');
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 2, p.y + 1);
    await page.mouse.up();
    await settle(page);
    expect(await live()).toBe(first);
    await page.click('[data-preset="miss"]');
    await settle(page);
    expect(await live()).toMatch(/Sphere: Miss/);
    await page.close();
  });

  test('every control is reachable with Tab and shows a focus ring', async () => {
    const { page } = await openPage(browser, base);
    const seen = new Set<string>();
    for (let i = 0; i < 80; i++) {
      await page.keyboard.press('Tab');
      const info = await page.evaluate(() => {
        const el = document.activeElement as HTMLElement | null;
        if (!el || el === document.body) return null;
        const cs = getComputedStyle(el);
        return {
          key: el.getAttribute('data-handle') ?? el.getAttribute('data-preset') ?? el.id ?? el.textContent,
          ring: cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 2,
        };
      });
      if (!info) continue;
      expect(info.ring, `focus ring on ${info.key}`).toBe(true);
      seen.add(String(info.key));
    }
    for (const k of ['e', 'dTip', 'center', 'radius', 'two-hits', 'set-sphereMethod', 'set-digits'])
      expect(seen.has(k), k).toBe(true);
    await page.close();
  });
});
