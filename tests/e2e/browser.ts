// Launching Debian's Chromium with playwright-core (its own browser download
// is not reachable here), and small helpers shared by the browser tests.
import { chromium, type Browser, type Page } from 'playwright-core';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export function launch(): Promise<Browser> {
  return chromium.launch({
    executablePath: CHROMIUM,
    args: [
      '--no-sandbox',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--no-first-run',
      '--disable-dev-shm-usage',
    ],
  });
}

export interface PageLog {
  errors: string[];
}

/** Opens the page at `hash` and waits until the 3D view is ready. */
export async function openPage(
  browser: Browser,
  url: string,
  width = 1280,
  height = 720,
  /** Runs on the page before it loads (an init script, say). */
  before?: (page: Page) => Promise<unknown>,
): Promise<{ page: Page; log: PageLog }> {
  const page = await browser.newPage({ viewport: { width, height } });
  await before?.(page);
  const log: PageLog = { errors: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`pageerror: ${e.message}`));
  await page.goto(url);
  await whenReady(page);
  return { page, log };
}

/**
 * Loads url afresh in a page that already shows raylab, and waits until it is
 * ready. A goto that changes only the hash is a same-document navigation:
 * raylab.ready is still true from the last load while the new hash is being
 * applied, so a test could read the previous state's panels (a fifth
 * fresh-clone CI run did). Going by about:blank makes it a new document.
 */
export async function revisit(page: Page, url: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(url);
  await whenReady(page);
}

/** Waits until raylab says it is ready (up to 20 s), then two frames. */
async function whenReady(page: Page): Promise<void> {
  await page.waitForFunction(
    () => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true,
    null,
    { timeout: 20_000 },
  );
  await settle(page);
}

/** Waits for two animation frames, so a scheduled update has run. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
}

/** Every live number: [panel, quantity, value]. */
export async function quantities(page: Page): Promise<[string, string, number][]> {
  const raw = await page.$$eval('[data-panel] [data-quantity][data-value]', (els) =>
    els.map((el) => [
      el.closest('[data-panel]')!.getAttribute('data-panel')!,
      el.getAttribute('data-quantity')!,
      el.getAttribute('data-value')!,
    ]),
  );
  return raw.map(([p, q, v]) => [p, q, v === 'NaN' ? NaN : Number(v)]);
}

export interface StateJSON {
  e: { x: number; y: number; z: number };
  d: { x: number; y: number; z: number };
  center: { x: number; y: number; z: number };
  radius: number;
  a: { x: number; y: number; z: number };
  b: { x: number; y: number; z: number };
  c: { x: number; y: number; z: number };
  sphereMethod: string;
  triangleMethod: string;
  precision?: string;
  cullBackfaces: boolean;
  tMin?: number;
  /** +∞ (the default) comes back from JSON as null. */
  tMax?: number | null;
}

export function pageState(page: Page): Promise<StateJSON> {
  return page.evaluate(() =>
    JSON.parse(JSON.stringify((window as unknown as { raylab: { state: unknown } }).raylab.state)),
  );
}

export function handleScreen(page: Page, key: string): Promise<{ x: number; y: number }> {
  return page.evaluate(
    (k) =>
      (window as unknown as { raylab: { handleScreen(k: string): { x: number; y: number } } }).raylab.handleScreen(k),
    key,
  );
}
