// The offline single file's worker panels (issue 10, item 2): from file://
// with the network off, "What the eye sees", "Cracks" and "Speed vs error"
// each finish in their worker; and a worker that fails — its constructor
// throws, its script fails, or it never runs — shows a message in its panel
// (the watchdog: no silent hang), the eye rendering on the main thread instead.
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { launch } from './browser';

const single = 'file://' + resolve('dist-single/index.html');
let browser: Browser;

beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

const EYE = '[data-panel="eye"]';

async function open(init?: string): Promise<{ ctx: BrowserContext; page: Page; errors: string[]; requests: string[] }> {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 }, offline: true });
  if (init) await ctx.addInitScript(init);
  const page = await ctx.newPage();
  const errors: string[] = [];
  const requests: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('request', (r) => !/^(file|data|blob):/.test(r.url()) && requests.push(r.url()));
  await page.goto(single + '#eye=1');
  await page.waitForFunction(
    () => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true,
    null,
    {
      timeout: 30_000,
    },
  );
  return { ctx, page, errors, requests };
}

/** The eye's image for its newest request is drawn. */
const eyeDrawn = (page: Page) =>
  page.waitForFunction(
    (sel) => {
      const el = document.querySelector(sel)!;
      const drawn = el.getAttribute('data-drawn');
      return drawn !== '0' && drawn === el.getAttribute('data-requested');
    },
    EYE,
    { timeout: 30_000 },
  );

/** Waits for a panel's status to match, and returns it. */
async function statusOf(page: Page, selector: string, pattern: RegExp, timeout = 30_000): Promise<string> {
  await page.waitForFunction(
    ({ selector, source }) => new RegExp(source).test(document.querySelector(selector)?.textContent ?? ''),
    { selector, source: pattern.source },
    { timeout },
  );
  return (await page.textContent(selector)) ?? '';
}

describe('the offline single file', () => {
  test('every worker panel finishes from file:// with the network off', { timeout: 300_000 }, async () => {
    const { ctx, page, errors, requests } = await open();
    await eyeDrawn(page);
    expect(await page.getAttribute(EYE, 'data-mode')).toBe('worker');
    expect(Number(await page.getAttribute(`${EYE} [data-quantity="render-ms"]`, 'data-value'))).toBeGreaterThan(0);
    // A second image, after an edit, from the same worker.
    await page.selectOption(`${EYE} [data-eye="shadows"]`, 'offset');
    await page.waitForFunction(
      (sel) => document.querySelector(sel)?.getAttribute('data-value') === '0',
      `${EYE} [data-quantity="acne-pixels"]`,
    );
    await page.click('[data-action="cast-cracks"]');
    await page.waitForFunction(
      () => document.querySelector('[data-quantity="cracks"]')?.getAttribute('data-value') !== 'NaN',
      null,
      { timeout: 60_000 },
    );
    expect(await page.textContent('[data-quantity="cracks"]')).toMatch(/^moller-trumbore float32: \d+ crack pixels/);
    await page.click('[data-action="run-bench"]');
    await page.waitForSelector('.speed-plot', { timeout: 240_000 });
    // A row per contender, three.js's Ray first (the contenders' list is the bench's: src/bench/entries.ts).
    expect(await page.locator('.speed-table tbody tr').count()).toBeGreaterThan(10);
    expect(await page.getAttribute('.speed-table tbody tr', 'data-entry')).toBe('sphere three.js Ray');
    await page.screenshot({ path: 'test-results/offline-workers.png' });
    expect(errors).toEqual([]);
    expect(requests).toEqual([]);
    await ctx.close();
  });

  // Each way a worker fails, made in the page before it runs.
  const FAILURES: [string, string, RegExp, RegExp][] = [
    [
      'its constructor throws',
      `window.Worker = class { constructor() { throw new DOMException('blocked by a planted policy', 'SecurityError'); } };`,
      /no worker could start \(blocked by a planted policy\)/,
      /the browser refused to start it \(blocked by a planted policy\)/,
    ],
    [
      'its script fails',
      `{ const Real = window.Worker;
         window.Worker = class extends Real {
           constructor(url, o) { super(URL.createObjectURL(new Blob(['throw new Error("planted failure")'], { type: 'text/javascript' })), o); }
         }; }`,
      /the eye's worker failed to start/,
      /it failed to start/,
    ],
    [
      'it never runs (no message, no error)',
      `window.Worker = class { constructor() { this.onmessage = null; this.onerror = null; } postMessage() {} terminate() {} };`,
      /the eye's worker did not start within 5 s/,
      /it did not start within 5 s/,
    ],
  ];

  test.each(FAILURES)(
    'a worker that fails — %s — says so in its panel; the eye renders on the main thread',
    { timeout: 120_000 },
    async (_what, init, eyeWhy, benchWhy) => {
      const { ctx, page } = await open(init);
      // The eye: its reason, then an image all the same, drawn on the main thread.
      expect(await statusOf(page, `${EYE} .eye-status`, eyeWhy)).toMatch(/^Rendering on the main thread: /);
      await eyeDrawn(page);
      expect(await page.getAttribute(EYE, 'data-mode')).toBe('main-thread');
      expect(Number(await page.getAttribute(`${EYE} [data-quantity="render-ms"]`, 'data-value'))).toBeGreaterThan(0);
      // Speed vs error and Cracks: their message, and their button back.
      await page.click('[data-action="run-bench"]');
      expect(await statusOf(page, '[data-panel="speed"] [role="status"]', benchWhy)).toMatch(
        /^The benchmark could not run: /,
      );
      expect(await page.isEnabled('[data-action="run-bench"]')).toBe(true);
      await page.click('[data-action="cast-cracks"]');
      expect(await statusOf(page, '[data-quantity="cracks"]', benchWhy)).toMatch(/^The crack view could not run: /);
      expect(await page.isEnabled('[data-action="cast-cracks"]')).toBe(true);
      await page
        .locator(EYE)
        .screenshot({ path: `test-results/offline-eye-fallback-${FAILURES.findIndex((f) => f[1] === init)}.png` });
      await ctx.close();
    },
  );
});
