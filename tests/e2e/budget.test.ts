// The page's budgets, measured in headless Chromium on this machine:
// scripting per pointer move under 4 ms at the 95th percentile, first render
// under 1.5 s from `vite preview`, and under 250 KB of gzipped JavaScript
// loaded before the first render. The figures are printed and written to
// test-results/budget.json. The size is deterministic and held to its budget;
// times are not asserted against the budget itself (these machines are
// shared and noisy) but against three times it, which only a real regression
// reaches.
import { mkdirSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, expect, inject, test } from 'vitest';
import type { Browser } from 'playwright-core';
import { handleScreen, launch, settle } from './browser';

const base = inject('baseUrl');
let browser: Browser;
const record: Record<string, number> = {};
beforeAll(async () => {
  mkdirSync('test-results', { recursive: true });
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  writeFileSync('test-results/budget.json', JSON.stringify(record, null, 2));
});

test('first render under 1.5 s; JavaScript before it under 250 KB gzipped', async () => {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const scripts: Promise<number>[] = [];
  let ready = false;
  page.on('response', (r) => {
    if (ready) return;
    if (r.request().resourceType() === 'script') scripts.push(r.body().then((b) => gzipSync(b, { level: 9 }).length));
  });
  // A cold start: a fresh page each time; the median of three loads.
  const times: number[] = [];
  for (let i = 0; i < 3; i++) {
    await page.goto(base + `?run=${i}`);
    await page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
    times.push(await page.evaluate(() => (window as unknown as { raylab: { readyAt: number } }).raylab.readyAt));
    if (i === 0) ready = true;
  }
  const bytes = (await Promise.all(scripts)).reduce((a, b) => a + b, 0);
  times.sort((a, b) => a - b);
  console.log(
    `first render: ${times.map((t) => t.toFixed(0)).join(', ')} ms; JS before it: ${(bytes / 1000).toFixed(1)} KB gzipped`,
  );
  record.firstRenderMs = times[1];
  record.jsGzipBytes = bytes;
  expect(times[1]).toBeLessThan(3 * 1500);
  expect(bytes).toBeGreaterThan(50_000); // the count saw the bundles
  expect(bytes).toBeLessThan(250_000);
  await page.close();
});

test('scripting per pointer move under 4 ms at the 95th percentile', async () => {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(base);
  await page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
  await settle(page);
  await page.evaluate(() => (window as unknown as { raylab: { resetFrameTimes(): void } }).raylab.resetFrameTimes());
  // The pointermove handlers' own time, measured around dispatch.
  await page.evaluate(() => {
    const w = window as unknown as { moveMs: number[] };
    w.moveMs = [];
    const canvas = document.querySelector('#view canvas')!;
    canvas.addEventListener('pointermove', () => w.moveMs.push(-performance.now()), { capture: true });
    canvas.addEventListener('pointermove', () => {
      const i = w.moveMs.length - 1;
      w.moveMs[i] += performance.now();
    });
  });
  for (const key of ['e', 'dTip', 'center', 'a']) {
    const p = await handleScreen(page, key);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 60; i++) {
      await page.mouse.move(p.x + 40 * Math.sin(i / 6), p.y + 30 * Math.cos(i / 9) - 30);
      if (i % 4 === 0) await settle(page);
    }
    await page.mouse.up();
    await settle(page);
  }
  const frames: number[] = await page.evaluate(() =>
    (window as unknown as { raylab: { frameTimes(): number[] } }).raylab.frameTimes(),
  );
  const moves: number[] = await page.evaluate(() => (window as unknown as { moveMs: number[] }).moveMs);
  const q = (xs: number[], f: number) => [...xs].sort((a, b) => a - b)[Math.floor(f * (xs.length - 1))];
  const p95 = (xs: number[]) => q(xs, 0.95);
  console.log(
    `per frame (retrace + scene + panels + render): p50 ${q(frames, 0.5).toFixed(2)}, p95 ${p95(frames).toFixed(2)}, max ${q(frames, 1).toFixed(2)} ms over ${frames.length} frames; pointermove handler p95 ${p95(moves).toFixed(3)} ms over ${moves.length}`,
  );
  expect(frames.length).toBeGreaterThan(40);
  expect(moves.length).toBeGreaterThan(200);
  record.frameP50Ms = q(frames, 0.5);
  record.frameP95Ms = p95(frames);
  record.pointerMoveHandlerP95Ms = p95(moves);
  record.scriptingPerMoveP95Ms = p95(frames) + p95(moves);
  expect(record.scriptingPerMoveP95Ms).toBeLessThan(3 * 4);
  await page.close();
});
