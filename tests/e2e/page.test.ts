// The explainer in a real browser: it loads clean, draws the scene, shows the
// numbers the math module computes for any state, and answers drags, presets,
// method switches, typed values and the keyboard.
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, inject, test } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { handleScreen, launch, openPage, pageState, quantities, settle } from './browser';
import { expectedQuantities } from './expected';

const base = inject('baseUrl');
let browser: Browser;

beforeAll(async () => {
  mkdirSync('test-results', { recursive: true });
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

/** Every data-quantity of the sphere and triangle panels equals the node computation. */
async function expectPanelsMatchMath(page: Page): Promise<number> {
  const s = await pageState(page);
  const want = expectedQuantities(s);
  const got = await quantities(page);
  let compared = 0;
  for (const panel of ['sphere', 'triangle'] as const) {
    const shown = got.filter(([p]) => p === panel);
    const names = new Set(shown.map(([, q]) => q));
    for (const q of want[panel].keys()) expect(names.has(q), `${panel} shows ${q}`).toBe(true);
    for (const [, q, v] of shown) {
      const w = want[panel].get(q);
      expect(w, `${panel} ${q} is a known quantity`).not.toBeUndefined();
      // data-value is String(x): +0 and −0 both read 0.
      expect(v, `${panel} ${q} for ${JSON.stringify(s)}`).toBe(w! + 0);
      compared++;
    }
  }
  return compared;
}

describe('the page', () => {
  test('loads without console errors and draws the sphere and the triangle', async () => {
    const { page, log } = await openPage(browser, base);
    const pts = await page.evaluate(() => {
      const r = (window as unknown as { raylab: { handleScreen(k: string): { x: number; y: number } } }).raylab;
      return ['center', 'radius', 'a', 'b', 'c'].map((k) => r.handleScreen(k));
    });
    const [c, R, a, b, cc] = pts;
    const onSphere = { x: (c.x + R.x) / 2, y: (c.y + R.y) / 2 };
    const onTriangle = { x: (a.x + b.x + cc.x) / 3, y: (a.y + b.y + cc.y) / 3 };
    const alpha = await page.evaluate(
      ([p, q]) => {
        const gl = document.querySelector('#view canvas') as HTMLCanvasElement;
        const cv = document.createElement('canvas');
        cv.width = gl.width;
        cv.height = gl.height;
        const g = cv.getContext('2d')!;
        g.drawImage(gl, 0, 0);
        const k = gl.width / gl.clientWidth;
        const r = gl.getBoundingClientRect();
        const at = (x: number, y: number) => g.getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data[3];
        return { sphere: at(p.x - r.left, p.y - r.top), triangle: at(q.x - r.left, q.y - r.top), corner: at(3, 3) };
      },
      [onSphere, onTriangle],
    );
    expect(alpha.sphere, 'sphere pixels drawn').toBeGreaterThan(30);
    expect(alpha.triangle, 'triangle pixels drawn').toBeGreaterThan(30);
    expect(alpha.corner, 'empty sky is blank').toBe(0);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('a URL hash state shows exactly the numbers traceSphere/traceTriangle give', async () => {
    const hash =
      '#e=-3,0.5,2&d=1.5,-0.25,-0.75&center=0.5,0,-0.5&radius=1.25&a=3,-2,-2&b=3,-2,1&c=3,1.5,-1' +
      '&sphereMethod=textbook&triangleMethod=cramer&digits=8';
    const { page, log } = await openPage(browser, base + hash);
    const s = await pageState(page);
    expect(s.e).toEqual({ x: -3, y: 0.5, z: 2 });
    expect(s.sphereMethod).toBe('textbook');
    expect(await expectPanelsMatchMath(page)).toBeGreaterThanOrEqual(44);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('dragging e and the tip of d changes e and d; the panels follow the math', async () => {
    const { page, log } = await openPage(browser, base);
    const before = await pageState(page);
    for (const key of ['e', 'dTip']) {
      const p = await handleScreen(page, key);
      await page.mouse.move(p.x, p.y);
      await page.mouse.down();
      for (let i = 1; i <= 10; i++) await page.mouse.move(p.x + 4 * i, p.y + 3 * i);
      await page.mouse.up();
      await settle(page);
    }
    const after = await pageState(page);
    expect(after.e).not.toEqual(before.e);
    // d moved too (the tip moved relative to the moved e)
    expect(after.d).not.toEqual(before.d);
    expect(after.center).toEqual(before.center);
    await expectPanelsMatchMath(page);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('X held constrains a drag to the x axis; Shift moves along the view; the camera stays put', async () => {
    const { page, log } = await openPage(browser, base);
    const camera = () => page.evaluate(() => (window as unknown as { raylab: { camera(): number[] } }).raylab.camera());
    const cam0 = await camera();
    const before = await pageState(page);
    let p = await handleScreen(page, 'center');
    await page.keyboard.down('x');
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(p.x + 6 * i, p.y - 4 * i);
    await page.mouse.up();
    await page.keyboard.up('x');
    await settle(page);
    const mid = await pageState(page);
    expect(mid.center.x).not.toBe(before.center.x);
    expect(mid.center.y).toBe(before.center.y);
    expect(mid.center.z).toBe(before.center.z);
    // Shift: along the camera's view direction, so the handle stays under the pointer's start
    p = await handleScreen(page, 'a');
    await page.keyboard.down('Shift');
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(p.x, p.y - 5 * i);
    await page.mouse.up();
    await page.keyboard.up('Shift');
    await settle(page);
    const after = await pageState(page);
    expect(after.a).not.toEqual(mid.a);
    const q = await handleScreen(page, 'a');
    expect(Math.hypot(q.x - p.x, q.y - p.y)).toBeLessThan(2);
    // orbiting was off while the handles were dragged
    expect(await camera()).toEqual(cam0);
    await expectPanelsMatchMath(page);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('a preset, a method switch, a typed value and a keyboard nudge each change the page', async () => {
    const { page, log } = await openPage(browser, base);
    // preset: tangent, B² − 4AC = 0 exactly
    await page.click('[data-preset="tangent"]');
    await settle(page);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="discriminant"]', 'data-value')).toBe('0');
    expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/Tangent/);
    await expectPanelsMatchMath(page);
    // method switch: textbook has no perpendicular distance
    await page.selectOption('#set-sphereMethod', 'textbook');
    await settle(page);
    expect((await pageState(page)).sphereMethod).toBe('textbook');
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="perpDistance"]', 'data-value')).toBe('NaN');
    await expectPanelsMatchMath(page);
    // typed value: e = (0.1, 0.2, 5) round-trips exactly
    await page.click('[data-edit="e"]');
    const fields = page.locator('.editor input');
    await fields.nth(0).fill('0.1');
    await fields.nth(1).fill('0.2');
    await fields.nth(2).fill('5');
    await fields.nth(2).press('Enter');
    await settle(page);
    expect((await pageState(page)).e).toEqual({ x: 0.1, y: 0.2, z: 5 });
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="e.x"]', 'data-value')).toBe('0.1');
    await expectPanelsMatchMath(page);
    // a bad typed value is refused with a message, and the last good value kept
    await page.click('[data-edit="radius"]');
    await fields.nth(0).fill('abc');
    await fields.nth(0).press('Enter');
    await settle(page);
    expect(await page.textContent('.editor-msg')).toMatch(/Not set: R is not a finite number/);
    expect((await pageState(page)).radius).toBe(1);
    await fields.nth(0).fill('-2');
    await fields.nth(0).press('Enter');
    expect(await page.textContent('.editor-msg')).toMatch(/must be positive/);
    await fields.nth(0).press('Escape');
    // keyboard: Tab-reachable handle, arrows nudge by 0.1, Shift by 1
    await page.focus('[data-handle="e"]');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await settle(page);
    expect((await pageState(page)).e).toEqual({ x: 0.2, y: 1.2, z: 5 });
    await expectPanelsMatchMath(page);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('float32: a tiny far sphere defeats textbook’s discriminant, stable holds; ulps in float32 units', async () => {
    const { page, log } = await openPage(
      browser,
      base + '#e=0,0,0&d=0,0,1&center=0,0,1000&radius=0.01&sphereMethod=textbook',
    );
    await page.selectOption('#set-precision', 'float32');
    await settle(page);
    // f·f = 10⁶ and R² = 10⁻⁴: in float32 C rounds to 10⁶, B² − 4AC = 0 — a "graze" through the middle
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="discriminant"]', 'data-value')).toBe('0');
    expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/Tangent/);
    await expectPanelsMatchMath(page);
    await page.selectOption('#set-sphereMethod', 'stable');
    await settle(page);
    expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/Two hits/);
    await expectPanelsMatchMath(page);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('every preset and every hard case shows the math module’s numbers', async () => {
    const { page } = await openPage(browser, base);
    const ids = await page.$$eval('[data-preset]', (els) => els.map((e) => e.getAttribute('data-preset')!));
    expect(ids.length).toBeGreaterThanOrEqual(12);
    for (const id of ids) {
      await page.click(`[data-preset="${id}"]`);
      await settle(page);
      await expectPanelsMatchMath(page);
    }
    const hard = await page.$$eval('[data-hard-case]', (els) => els.map((e) => e.getAttribute('data-hard-case')!));
    expect(hard.length).toBeGreaterThanOrEqual(13);
    for (const id of hard) {
      await page.click(`[data-hard-case="${id}"]`);
      await settle(page);
      await expectPanelsMatchMath(page);
    }
    // the gallery's float32 tiny far sphere: textbook's discriminant is 0 and t is >100 float32 ulps off
    await page.click('[data-hard-case="hc-tiny-far-32"]');
    await settle(page);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="discriminant"]', 'data-value')).toBe('0');
    expect(
      Number(await page.getAttribute('[data-panel="sphere"] [data-quantity="tErrorUlps"]', 'data-value')),
    ).toBeGreaterThan(100);
    // the near-edge case: cramer hits where exact misses, and the panel says so
    await page.click('[data-hard-case="hc-near-edge"]');
    await settle(page);
    expect(await page.textContent('[data-panel="triangle"] .err-note')).toMatch(/exact misses/);
    // robust on the same ray: the bounds cannot decide, exact does, and the panel says so
    await page.selectOption('#set-triangleMethod', 'robust');
    await settle(page);
    expect(await page.getAttribute('[data-panel="triangle"] [data-quantity="t"]', 'data-value')).toBe('NaN');
    expect(await page.getAttribute('[data-panel="triangle"] .method-note', 'data-decided-by')).toBe('exact');
    // a ray spawned on the surface hits itself in float32 until tMin says otherwise
    await page.click('[data-hard-case="hc-surface-spawn"]');
    await settle(page);
    const t = Number(await page.getAttribute('[data-panel="sphere"] [data-quantity="t"]', 'data-value'));
    expect(t).toBeGreaterThan(0);
    expect(t).toBeLessThan(1e-6);
    expect(await page.textContent('[data-panel="sphere"] .err-note')).toMatch(/exact misses/);
    await page.fill('#set-tMin', '1e-4');
    await page.press('#set-tMin', 'Enter');
    await settle(page);
    expect(await page.getAttribute('[data-panel="sphere"] [data-quantity="t"]', 'data-value')).toBe('NaN');
    await expectPanelsMatchMath(page);
    expect(await page.evaluate(() => location.hash)).toMatch(/tMin=0\.0001/);
    await page.close();
  });

  test('Speed vs error runs the harness in a worker: progress, then the plot and a row per method', async () => {
    const { page, log } = await openPage(browser, base);
    // nothing of the benchmark is loaded until asked for
    const before = await page.evaluate(() => performance.getEntriesByType('resource').map((r) => r.name));
    expect(before.some((n) => /worker/.test(n))).toBe(false);
    await page.click('[data-action="run-bench"]');
    // the page stays responsive while it runs: a preset click is answered at once
    await page.click('[data-preset="miss"]');
    await settle(page);
    expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/Miss/);
    await page.waitForSelector('.speed-plot', { timeout: 120_000 });
    // Issue 10 (item 13 and the smaller list): the ratios' pairing said in the table, u explained, chart text ≥ 12 px.
    const caption = await page.textContent('.speed-table caption');
    expect(caption).toMatch(/two rows with equal M tests\/s can show different ratios/);
    expect(caption).toMatch(/u = 2⁻⁵³ for float64, 2⁻²⁴ for float32/);
    expect(await page.textContent('.speed-table thead')).toMatch(/× three\.js \(paired\).*worst β, γ \(in u\)/);
    const chart = await page.$eval('.speed-plot', (img) => {
      const svg = decodeURIComponent(
        (img as HTMLImageElement).src.slice((img as HTMLImageElement).src.indexOf(',') + 1),
      );
      const box = /viewBox="\s*[-\d.]+\s+[-\d.]+\s+([\d.]+)/.exec(svg);
      const fonts = [...svg.matchAll(/font-size="([\d.]+)"/g)].map((m) => Number(m[1]));
      return { css: img.getBoundingClientRect().width, width: box ? Number(box[1]) : 0, min: Math.min(...fonts) };
    });
    expect(chart.width).toBeGreaterThan(0);
    expect((chart.css * chart.min) / chart.width).toBeGreaterThanOrEqual(12 - 1e-6);
    const rows = await page.$$eval('.speed-table tbody tr', (trs) => trs.map((tr) => tr.getAttribute('data-entry')));
    expect(rows).toContain('sphere three.js Ray');
    expect(rows).toContain('sphere three.js Ray, reused (P2)');
    expect(rows).toContain('triangle three.js Ray, reused (P2)');
    // robust at each point of its error knob (t certified within 1, 4, 16, 64 ulps)
    for (const u of [1, 4, 16, 64]) {
      expect(rows).toContain(`sphere robust float64 ≤${u} ulps`);
      expect(rows).toContain(`triangle robust float64 ≤${u} ulps`);
    }
    expect(rows).toContain('triangle watertight float32');
    // both three.js peers and every method × precision with a batch kernel, robust four times
    expect(rows.length).toBe(2 + (4 + 4) + (2 + (6 + 4)));
    // robust: no wrong verdict on the sphere or the triangle hard cases, β and γ within 4 u
    const robust = await page.textContent('[data-entry="sphere robust float64 ≤4 ulps"] td:nth-child(4)');
    expect(robust).toMatch(/^0 \//);
    expect(await page.textContent('[data-entry="triangle robust float64 ≤4 ulps"] td:nth-child(4)')).toMatch(/^0 \//);
    const bary = Number(await page.textContent('[data-entry="triangle robust float64 ≤4 ulps"] td:nth-child(6)'));
    expect(bary).toBeLessThanOrEqual(4);
    // robust timed against the methods it refines, as the CLI does
    expect(await page.textContent('[data-panel="speed"] [role="status"]')).toMatch(
      /robust \(t certified within 4 ulps\) runs at \d\.\d\d× stable’s throughput and \d\.\d\d× watertight’s/,
    );
    await page.locator('[data-panel="speed"]').screenshot({ path: 'test-results/speed-vs-error.png' });
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test('crack view: Möller–Trumbore in float32 cracks at the fan’s apex, watertight and robust do not; red pixels counted', async () => {
    const { page, log } = await openPage(browser, base);
    const cast = async (method: string, precision: string) => {
      await page.selectOption('[data-crack="method"]', method);
      await page.selectOption('[data-crack="precision"]', precision);
      await page.click('[data-action="cast-cracks"]');
      await page.waitForFunction(
        (w) => {
          const el = document.querySelector('[data-quantity="cracks"]');
          return el?.getAttribute('data-value') !== 'NaN' && el?.textContent?.startsWith(w);
        },
        `${method} ${precision}`,
        { timeout: 60_000 },
      );
      const n = Number(await page.getAttribute('[data-quantity="cracks"]', 'data-value'));
      // the canvas's red pixels are the cracks (each one pixel of the 128 × 128 image)
      const red = await page.evaluate(() => {
        const cv = document.querySelector('.crack-canvas') as HTMLCanvasElement;
        const d = cv.getContext('2d')!.getImageData(0, 0, cv.width, cv.height).data;
        let k = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] === 230 && d[i + 1] === 0 && d[i + 2] === 0) k++;
        return k;
      });
      expect(red, `${method} ${precision}`).toBe(n);
      return n;
    };
    // the page's worker and node build the same mesh and rays, bit for bit: the same count
    const { castCracks } = await import('../../src/bench/cracks');
    const want = (method: 'moller-trumbore' | 'cramer', precision: 'float32' | 'float64') =>
      castCracks({ mesh: 'fan', aim: 'vertex', method, precision, ulpsPerPixel: 0.25, size: 128 }).cracks;
    const mt32 = await cast('moller-trumbore', 'float32');
    expect(mt32).toBeGreaterThan(10);
    expect(mt32).toBe(want('moller-trumbore', 'float32'));
    // Issue 10: every colour the crack view paints has its entry in the legend (the orange pixels are a face).
    const colours = await page.evaluate(() => {
      const cv = document.querySelector('.crack-canvas') as HTMLCanvasElement;
      const d = cv.getContext('2d')!.getImageData(0, 0, cv.width, cv.height).data;
      const seen = new Set<string>();
      for (let i = 0; i < d.length; i += 4) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
      return [...seen];
    });
    const legend = await page.$$eval('.crack-legend [data-rgb]', (els) => els.map((e) => e.getAttribute('data-rgb')));
    expect(colours.length).toBeGreaterThanOrEqual(3);
    for (const c of colours) expect(legend, `colour ${c} in the legend`).toContain(c);
    expect(await cast('cramer', 'float64')).toBe(want('cramer', 'float64'));
    await page.locator('[data-panel="cracks"]').screenshot({ path: 'test-results/cracks-mt-float32.png' });
    expect(await cast('watertight', 'float32')).toBe(0);
    expect(await cast('robust', 'float64')).toBe(0);
    expect(await page.textContent('[data-quantity="cracks"]')).toMatch(/0 crack pixels/);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  test.each([
    [1280, 720, 'light'],
    [1280, 720, 'dark'],
    [800, 450, 'light'],
    [800, 450, 'dark'],
  ] as const)('renders at %d×%d (%s); screenshot saved', async (w, h, scheme) => {
    const page0 = await browser.newPage({ viewport: { width: w, height: h } });
    await page0.emulateMedia({ colorScheme: scheme });
    await page0.goto(base);
    await page0.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true);
    await settle(page0);
    const box = await page0.locator('#view canvas').boundingBox();
    expect(box!.width).toBeGreaterThan(w * 0.5);
    // below 1000 px the panels fold under the canvas
    const side = await page0.locator('.side').boundingBox();
    if (w < 1000) expect(side!.y).toBeGreaterThan(box!.y + box!.height - 1);
    else expect(side!.x).toBeGreaterThanOrEqual(box!.x + box!.width - 1);
    expect(await page0.evaluate(() => document.documentElement.dataset.theme)).toBe(scheme);
    await page0.screenshot({ path: `test-results/page-${w}x${h}-${scheme}.png` });
    await page0.close();
  });
});
