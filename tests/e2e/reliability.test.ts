// Reliability and security in the browser: hostile links and inputs never run
// anything, the Content-Security-Policy holds with no violations, WebGL loss
// and absence keep the page alive, long use leaks nothing, and picking stays
// right through resizes and device-pixel-ratio changes.
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, test } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { handleScreen, launch, pageState, settle } from './browser';

const base = inject('baseUrl');
let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

/** A page that records CSP violations, console errors, page errors and long tasks from the start. */
async function watched(url: string, init?: string, width = 1280, height = 720) {
  const page = await browser.newPage({ viewport: { width, height } });
  const errors: string[] = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.addInitScript(() => {
    const w = window as unknown as { __csp: string[]; __long: number[] };
    w.__csp = [];
    w.__long = [];
    document.addEventListener('securitypolicyviolation', (e) => w.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
    try {
      new PerformanceObserver((l) => l.getEntries().forEach((x) => w.__long.push(x.duration))).observe({
        type: 'longtask',
        buffered: true,
      });
    } catch {
      /* no long-task timing */
    }
  });
  if (init) await page.addInitScript(init);
  await page.goto(url);
  return { page, errors };
}
const ready = (page: Page) =>
  page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true, null, {
    timeout: 20_000,
  });
const csp = (page: Page) => page.evaluate(() => (window as unknown as { __csp: string[] }).__csp);

describe('hostile input', () => {
  test('HTML and script URLs in the link and in typed values never reach the DOM as HTML', async () => {
    const payload = encodeURIComponent('<img src=x onerror="window.__pwned=1">');
    const big = 'x'.repeat(1_000_000);
    const hash = `#e=${payload}&${payload}=1&radius=javascript:alert(1)&sphereMethod=${payload}&d=1,1,1&d=${big}&c=\u202e1,2,3`;
    const { page, errors } = await watched(base + hash);
    await ready(page);
    await settle(page);
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.locator('img').count()).toBe(0);
    const notices = await page.locator('.notice').allTextContents();
    expect(notices.length).toBeGreaterThanOrEqual(4);
    expect(notices.join(' ')).toContain('<img'); // shown as text, quoted
    // defaults where the values were bad, the good one kept, the page usable
    const s = await pageState(page);
    expect(s.d).toEqual({ x: 1, y: 1, z: 1 });
    expect(s.radius).toBe(1.5);
    await page.click('[data-preset="two-hits"]');
    await settle(page);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="t"]', 'data-value')).toBe('4');
    // typed: HTML, a script URL, unicode, a huge value: all refused as numbers
    for (const bad of [
      '<img src=x onerror="window.__pwned=2">',
      'javascript:alert(1)',
      '١٢٣',
      '1e999',
      'x'.repeat(10_000),
    ]) {
      await page.click('[data-edit="e"]');
      await page.locator('.editor input').nth(0).fill(bad);
      await page.locator('.editor input').nth(0).press('Enter');
      expect(await page.textContent('.editor-msg')).toMatch(/Not set/);
      await page.locator('.editor input').nth(0).press('Escape');
    }
    expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    expect(await page.locator('img').count()).toBe(0);
    expect(await csp(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('Content-Security-Policy', () => {
  test.each([
    ['the served build', ''],
    ['the single-file build', 'single'],
  ])('%s sets a policy and reports no violations while used', async (_name, kind) => {
    const url = kind === 'single' ? 'file://' + resolve('dist-single/index.html') : base;
    const { page, errors } = await watched(url);
    await ready(page);
    const meta = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    expect(meta).toMatch(
      kind === 'single'
        ? /default-src 'none'; script-src 'sha256-/
        : /default-src 'self'; script-src 'self'; style-src 'self'/,
    );
    expect(meta).not.toMatch(/unsafe-inline|unsafe-eval/);
    // use it: presets, a method switch, a drag, an edit, the PNG export
    for (const id of ['tangent', 'edge', 'two-hits']) await page.click(`[data-preset="${id}"]`);
    await page.selectOption('#set-triangleMethod', 'cramer');
    const p = await handleScreen(page, 'e');
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    await page.mouse.move(p.x + 20, p.y + 10);
    await page.mouse.up();
    await page.click('[data-edit="radius"]');
    await page.locator('.editor input').nth(0).fill('2');
    await page.locator('.editor input').nth(0).press('Enter');
    await settle(page);
    expect(await csp(page)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});

describe('WebGL', () => {
  test('context loss shows a notice; after restore the scene is back', async () => {
    const { page, errors } = await watched(base);
    await ready(page);
    const ext = await page.evaluateHandle(() =>
      (document.querySelector('#view canvas') as HTMLCanvasElement)
        .getContext('webgl2')!
        .getExtension('WEBGL_lose_context')!,
    );
    await ext.evaluate((x) => x.loseContext());
    await page.waitForSelector('.view-msg:not(.hidden)');
    expect(await page.textContent('.view-msg')).toMatch(/lost its WebGL context/);
    // the panels stay live meanwhile
    await page.click('[data-preset="miss"]');
    await settle(page);
    expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/Miss/);
    await ext.evaluate((x) => x.restoreContext());
    await page.waitForSelector('.view-msg.hidden', { state: 'attached' });
    await settle(page);
    await settle(page);
    const alpha = await page.evaluate(() => {
      const gl = document.querySelector('#view canvas') as HTMLCanvasElement;
      const c = document.createElement('canvas');
      c.width = gl.width;
      c.height = gl.height;
      const g = c.getContext('2d')!;
      g.drawImage(gl, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 3; i < d.length; i += 4 * 97) if (d[i] > 0) n++;
      return n;
    });
    expect(alpha, 'pixels drawn after restore').toBeGreaterThan(100);
    expect(errors.filter((e) => !/context lost/i.test(e))).toEqual([]);
    await page.close();
  });

  test('with no WebGL at all the panels work and say why the canvas is missing', async () => {
    const noGL = `(() => {
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
        return /webgl/.test(String(kind)) ? null : get.call(this, kind, ...rest);
      };
    })();`;
    const { page } = await watched(base + '#e=0,0,5&d=0,0,-1&center=0,0,0&radius=1', noGL);
    await page.waitForSelector('.view-msg:not(.hidden)');
    expect(await page.textContent('.view-msg')).toMatch(/needs WebGL/);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="t"]', 'data-value')).toBe('4');
    await page.click('[data-preset="tangent"]');
    await settle(page);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="discriminant"]', 'data-value')).toBe('0');
    await page.close();
  });
});

describe('long use', () => {
  test('2,000 pointer moves and every preset and method: the heap stays within 5 MB, renderer counts constant, no task of a second', async () => {
    const { page, errors } = await watched(base);
    await ready(page);
    const cdp = await page.context().newCDPSession(page);
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    const info = () =>
      page.evaluate(() => (window as unknown as { raylab: { renderInfo(): unknown } }).raylab.renderInfo());
    // warm up once through everything, then measure
    const cycle = async () => {
      for (const id of await page.$$eval('[data-preset]', (els) => els.map((e) => e.getAttribute('data-preset')!)))
        await page.click(`[data-preset="${id}"]`);
      for (const m of ['textbook', 'exact', 'stable']) await page.selectOption('#set-sphereMethod', m);
      for (const m of ['cramer', 'moller-trumbore', 'exact', 'watertight'])
        await page.selectOption('#set-triangleMethod', m);
      await page.click('[data-preset="two-hits"]');
      await settle(page);
    };
    await cycle();
    const heap0 = await heap();
    const info0 = await info();
    await page.evaluate(() => ((window as unknown as { __long: number[] }).__long.length = 0));
    let moves = 0;
    for (const key of ['e', 'dTip', 'center', 'radius', 'a']) {
      const p = await handleScreen(page, key);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      for (let i = 0; i < 400; i++, moves++)
        await page.mouse.move(p.x + 30 * Math.sin(i / 40), p.y + 20 * Math.sin(i / 23));
      await page.mouse.up();
    }
    await cycle();
    const heap1 = await heap();
    const info1 = await info();
    const long = await page.evaluate(() => (window as unknown as { __long: number[] }).__long);
    console.log(
      `long use: ${moves} moves; heap ${(heap0 / 1e6).toFixed(2)} → ${(heap1 / 1e6).toFixed(2)} MB; renderer ${JSON.stringify(info1)}; long tasks ${JSON.stringify(long)}`,
    );
    // 2,000 moves: a leak of even 2.5 KB per move would cross the 5 MB bound,
    // and the run stays well inside the timeout on a busy two-core machine
    // (5,000 moves took 188 s there, 300+ s under heavier load).
    expect(moves).toBe(2000);
    expect(heap1 - heap0).toBeLessThan(5e6);
    expect(info1).toEqual(info0);
    // Only what is deterministic is held here: the heap and three.js's
    // resources stay flat, and nothing froze the page for a second. How long
    // the tasks took is timing, which a busy 2-core machine decides (a CI run
    // saw 200 tasks over 50 ms, one of 543 ms): `npm run bench:page` measures
    // and prints it.
    expect(long.filter((d) => d >= 1000)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  }, 480_000);
});

describe('resize and device pixel ratio', () => {
  test('after a resize, a device-pixel-ratio change and an orientation change, a drag still picks the handle under the pointer', async () => {
    const { page } = await watched(base);
    await ready(page);
    const cdp = await page.context().newCDPSession(page);
    const drag = async (key: string) => {
      await settle(page);
      const before = await pageState(page);
      const p = await handleScreen(page, key);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      for (let i = 1; i <= 5; i++) await page.mouse.move(p.x + 6 * i, p.y + 3 * i);
      await page.mouse.up();
      await settle(page);
      const after = await pageState(page);
      return { before, after };
    };
    await page.setViewportSize({ width: 1100, height: 800 });
    let r = await drag('center');
    expect(r.after.center).not.toEqual(r.before.center);
    expect(r.after.e).toEqual(r.before.e);
    await cdp.send('Emulation.setDeviceMetricsOverride', {
      width: 1100,
      height: 800,
      deviceScaleFactor: 2,
      mobile: false,
    });
    // the drawing buffer follows the new ratio within a second (no event fires under emulation)
    await expect
      .poll(() =>
        page.evaluate(() => {
          const c = document.querySelector('#view canvas') as HTMLCanvasElement;
          return Math.round((10 * c.width) / c.clientWidth) / 10;
        }),
      )
      .toBe(2);
    r = await drag('a');
    expect(r.after.a).not.toEqual(r.before.a);
    expect(r.after.center).toEqual(r.before.center);
    // portrait, as a phone turned
    await cdp.send('Emulation.setDeviceMetricsOverride', {
      width: 600,
      height: 900,
      deviceScaleFactor: 2,
      mobile: false,
      screenOrientation: { type: 'portraitPrimary', angle: 0 },
    });
    r = await drag('e');
    expect(r.after.e).not.toEqual(r.before.e);
    expect(r.after.a).toEqual(r.before.a);
    await page.close();
  });
});
