// The page benchmark (`npm run bench:page`): the timing budgets, measured in
// headless Chromium and printed — not a test, since times on a shared 2-core
// machine are noise (issue 11: a long-use test failed on 200 tasks over 50 ms).
// The browser tests keep what is deterministic (the JavaScript size, heap
// growth, renderer counts, nothing frozen for a second); these figures are
// for a person to read against the budgets, on a quiet machine:
//   first render ≤ 1.5 s from `vite preview` (median of three cold loads);
//   scripting per pointer move ≤ 4 ms at the 95th percentile;
//   no long task (> 50 ms) in 1,000 pointer moves;
//   the example deck from file:// (the single-file build), opened at its
//   first figure's slide (#/1): that figure's first frame ≤ 1.5 s after
//   navigation (issue 10, item 6), median of five, each in a fresh context of
//   a browser already running, as when a lecturer opens the file; and, for
//   comparison, each in a browser launched for it, whose own start-up pages
//   share the machine's cores for its first seconds.
// Writes bench-results/page.json.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { preview } from 'vite';
import type { Page } from 'playwright-core';
import { handleScreen, launch, settle } from './browser';
import { buildOnce } from './build-once';

const BUDGET = { firstRenderMs: 1500, scriptingPerMoveP95Ms: 4, longTasks: 0, deckFirstFigureMs: 1500 };
const DECK = 'file://' + resolve('dist-single/deck.html') + '#/1';

/** The deck's first figure: ms from navigation to its first frame (deck.ts's own record). */
async function deckFirstFigure(page: Page): Promise<number> {
  await page.goto(DECK);
  await page.waitForFunction(
    () => (window as unknown as { deckFigures?: { states(): string[] } }).deckFigures?.states()[0] === 'ready',
    null,
    { timeout: 60_000 },
  );
  return page.evaluate(
    () => (window as unknown as { deckFigures: { times: { ready: number }[] } }).deckFigures.times[0].ready,
  );
}

const q = (xs: number[], f: number) => [...xs].sort((a, b) => a - b)[Math.floor(f * (xs.length - 1))] ?? NaN;
const ready = (page: Page) =>
  page.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true, null, {
    timeout: 60_000,
  });

async function main(): Promise<void> {
  await buildOnce();
  const server = await preview({ preview: { host: '127.0.0.1', port: 0, strictPort: false }, logLevel: 'warn' });
  const base = server.resolvedUrls?.local[0];
  if (!base) throw new Error('vite preview did not report an address');
  const browser = await launch();
  const record: Record<string, number> = {};
  try {
    // First render: three cold loads, each in a fresh page.
    const times: number[] = [];
    for (let i = 0; i < 3; i++) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
      await page.goto(base + `?run=${i}`);
      await ready(page);
      times.push(await page.evaluate(() => (window as unknown as { raylab: { readyAt: number } }).raylab.readyAt));
      await page.close();
    }
    record.firstRenderMs = q(times, 0.5);

    // The deck from file://: a new tab in five fresh contexts of this browser
    // (running, idle a while), then five browsers launched for it.
    await new Promise((r) => setTimeout(r, 3000));
    const warm: number[] = [];
    for (let i = 0; i < 5; i++) {
      // a context with a tab open a while (a new context's first tab brings up its own processes)
      const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 } });
      await (await ctx.newPage()).goto('about:blank');
      await new Promise((r) => setTimeout(r, 1500));
      warm.push(await deckFirstFigure(await ctx.newPage()));
      await ctx.close();
    }
    record.deckFirstFigureMs = q(warm, 0.5);
    const cold: number[] = [];
    for (let i = 0; i < 5; i++) {
      const b = await launch();
      cold.push(await deckFirstFigure(await b.newPage({ viewport: { width: 1280, height: 720 } })));
      await b.close();
    }
    record.deckFirstFigureFreshBrowserMs = q(cold, 0.5);

    // Scripting per pointer move, and long tasks, over drags of four handles.
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    await page.addInitScript(() => {
      const w = window as unknown as { __long: number[] };
      w.__long = [];
      try {
        new PerformanceObserver((l) => l.getEntries().forEach((x) => w.__long.push(x.duration))).observe({
          type: 'longtask',
          buffered: true,
        });
      } catch {
        /* no long-task timing */
      }
    });
    await page.goto(base);
    await ready(page);
    await settle(page);
    await page.evaluate(() => {
      const w = window as unknown as { moveMs: number[]; __long: number[]; raylab: { resetFrameTimes(): void } };
      w.raylab.resetFrameTimes();
      w.__long.length = 0;
      w.moveMs = [];
      const canvas = document.querySelector('#view canvas')!;
      canvas.addEventListener('pointermove', () => w.moveMs.push(-performance.now()), { capture: true });
      canvas.addEventListener('pointermove', () => {
        w.moveMs[w.moveMs.length - 1] += performance.now();
      });
    });
    let moves = 0;
    for (const key of ['e', 'dTip', 'center', 'a']) {
      const p = await handleScreen(page, key);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      for (let i = 1; i <= 250; i++, moves++) {
        await page.mouse.move(p.x + 40 * Math.sin(i / 6), p.y + 30 * Math.cos(i / 9) - 30);
        if (i % 4 === 0) await settle(page);
      }
      await page.mouse.up();
      await settle(page);
    }
    const frames: number[] = await page.evaluate(() =>
      (window as unknown as { raylab: { frameTimes(): number[] } }).raylab.frameTimes(),
    );
    const handler: number[] = await page.evaluate(() => (window as unknown as { moveMs: number[] }).moveMs);
    const long: number[] = await page.evaluate(() => (window as unknown as { __long: number[] }).__long);
    record.frameP50Ms = q(frames, 0.5);
    record.frameP95Ms = q(frames, 0.95);
    record.pointerMoveHandlerP95Ms = q(handler, 0.95);
    record.scriptingPerMoveP95Ms = record.frameP95Ms + record.pointerMoveHandlerP95Ms;
    record.moves = moves;
    record.longTasks = long.filter((d) => d > 50).length;
    record.longestTaskMs = long.length ? Math.max(...long) : 0;
    await page.close();
  } finally {
    await browser.close();
    await server.close();
  }
  const row = (name: string, value: string, budget: string) =>
    console.log(`${name.padEnd(36)}${value.padStart(12)}   ${budget}`);
  console.log('page benchmark (headless Chromium, software WebGL; a shared machine makes these noisy)');
  row('first render (median of 3)', `${record.firstRenderMs.toFixed(0)} ms`, `budget ${BUDGET.firstRenderMs} ms`);
  row(
    'deck from file://, first figure (median of 5)',
    `${record.deckFirstFigureMs.toFixed(0)} ms`,
    `budget ${BUDGET.deckFirstFigureMs} ms`,
  );
  row('  … in a browser launched for it', `${record.deckFirstFigureFreshBrowserMs.toFixed(0)} ms`, '');
  row('per frame, p50', `${record.frameP50Ms.toFixed(2)} ms`, '');
  row('per frame, p95', `${record.frameP95Ms.toFixed(2)} ms`, '');
  row('pointermove handler, p95', `${record.pointerMoveHandlerP95Ms.toFixed(3)} ms`, '');
  row(
    'scripting per move, p95',
    `${record.scriptingPerMoveP95Ms.toFixed(2)} ms`,
    `budget ${BUDGET.scriptingPerMoveP95Ms} ms`,
  );
  row(`long tasks > 50 ms in ${record.moves} moves`, String(record.longTasks), `budget ${BUDGET.longTasks}`);
  row('longest task', `${record.longestTaskMs.toFixed(0)} ms`, '');
  mkdirSync('bench-results', { recursive: true });
  writeFileSync('bench-results/page.json', JSON.stringify({ budget: BUDGET, measured: record }, null, 2));
  console.log('written: bench-results/page.json');
}

main().catch((err) => {
  console.error(err);
  process.exit(1);
});
