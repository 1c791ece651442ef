// The page's size budget, which is deterministic: under 250 KB of gzipped
// JavaScript loaded before the first render. The timing budgets (first render,
// scripting per pointer move, long tasks) are measured and printed by the page
// benchmark, `npm run bench:page` (tests/e2e/page-bench.ts): times on a shared
// machine are not a test.
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, expect, inject, test } from 'vitest';
import type { Browser } from 'playwright-core';
import { launch } from './browser';

const base = inject('baseUrl');
let browser: Browser;
beforeAll(async () => {
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

test('the JavaScript loaded before the first render is under 250 KB gzipped', async () => {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const scripts: Promise<number>[] = [];
  let ready = false;
  page.on('response', (r) => {
    if (ready) return;
    if (r.request().resourceType() === 'script') scripts.push(r.body().then((b) => gzipSync(b, { level: 9 }).length));
  });
  await page.goto(base);
  await page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
  ready = true;
  const bytes = (await Promise.all(scripts)).reduce((a, b) => a + b, 0);
  console.log(`JavaScript before the first render: ${(bytes / 1000).toFixed(1)} KB gzipped`);
  expect(bytes).toBeGreaterThan(50_000); // the count saw the bundles
  expect(bytes).toBeLessThan(250_000);
  await page.close();
});
