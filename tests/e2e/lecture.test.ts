// Issue 10 (lecture-ready), item by item: what a lecturer and a student meet
// on the served page, in embed and step mode, and in the example deck. Each
// test names the item it holds; each was checked by planting the bug it
// guards against (the commit messages say which).
import { mkdirSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, inject, test } from 'vitest';
import type { Browser, Frame, Page } from 'playwright-core';
import { traceTriangle } from '../../src/math';
import { launch, openPage, pageState, revisit, settle } from './browser';

const base = inject('baseUrl');
let browser: Browser;

beforeAll(async () => {
  mkdirSync('test-results', { recursive: true });
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
});

const ready = (p: Page | Frame) =>
  p.waitForFunction(() => (window as unknown as { raylab?: { ready: boolean } }).raylab?.ready === true, null, {
    timeout: 30_000,
  });
const value = (p: Page | Frame, panel: string, q: string) =>
  p.getAttribute(`[data-panel="${panel}"] [data-quantity="${q}"]`, 'data-value');
/** Clicks a preset or hard-case button even where it is hidden (embed mode hides the presets). */
const pick = async (page: Page, attr: 'data-preset' | 'data-hard-case', id: string) => {
  await page.evaluate(([a, v]) => (document.querySelector(`[${a}="${v}"]`) as HTMLButtonElement).click(), [attr, id]);
  await settle(page);
};
/** The [data-panel] children of the side column that are shown. */
const shownPanels = (page: Page) =>
  page.$$eval('.side > [data-panel]', (els) =>
    els.filter((e) => (e as HTMLElement).offsetParent !== null).map((e) => e.getAttribute('data-panel')!),
  );

describe('item 1: one viewport tall', () => {
  test('wheeling the side column to its end scrolls the column, never the window (1280×720, normal and projector)', async () => {
    for (const hash of ['', '#lecture=1']) {
      const { page } = await openPage(browser, base + hash, 1280, 720);
      const doc = await page.evaluate(() => ({
        scroll: document.scrollingElement!.scrollHeight,
        inner: innerHeight,
      }));
      expect(doc.scroll, `document height ${hash}`).toBeLessThanOrEqual(doc.inner);
      const side = (await page.locator('.side').boundingBox())!;
      await page.mouse.move(side.x + side.width / 2, side.y + side.height / 2);
      for (let i = 0; i < 30; i++) await page.mouse.wheel(0, 1500);
      await page.waitForTimeout(300);
      const after = await page.evaluate(() => {
        const s = document.querySelector('.side') as HTMLElement;
        return { win: scrollY, col: s.scrollTop, end: s.scrollHeight - s.clientHeight };
      });
      expect(after.col, 'the column scrolled to its end').toBeGreaterThanOrEqual(after.end - 1);
      expect(after.col).toBeGreaterThan(0);
      expect(after.win, `the window did not scroll ${hash}`).toBe(0);
      await page.close();
    }
  });
});

/** Loads the page afresh at hash (revisit: not a same-document hash change). */
const visit = (page: Page, hash: string) => revisit(page, base + hash);

describe('item 3 and the eye panel: what embed and step mode show', () => {
  test('embed shows the key strip only; step mode the current step’s panel only; the eye only with view=eye in embed', async () => {
    const { page } = await openPage(browser, base + '#embed=1', 960, 540);
    expect(await shownPanels(page)).toEqual(['strip']);
    await visit(page, '#step=3');
    expect(await shownPanels(page)).toEqual(['sphere']);
    await visit(page, '#step=9&view=eye');
    expect(await shownPanels(page)).toEqual(['triangle']);
    await visit(page, '#step=6&embed=1');
    expect(await shownPanels(page)).toEqual(['sphere']);
    await visit(page, '#embed=1&view=eye');
    expect(await shownPanels(page)).toEqual(['strip', 'eye']);
    // every deck figure (embed, with or without step)
    for (const hash of ['#view=sphere&step=6&embed=1', '#view=sphere&embed=1', '#view=triangle&embed=1']) {
      await visit(page, hash);
      const shown = await shownPanels(page);
      expect(shown, hash).not.toContain('cracks');
      expect(shown, hash).not.toContain('eye');
      expect(shown, hash).not.toContain('speed');
    }
    await page.close();
  });
});

/** The deck served over http: its window's helpers. */
const deckSlide = (page: Page) =>
  page.evaluate(() => (window as unknown as { deck: { getIndices(): { h: number } } }).deck.getIndices().h);
const figureStates = (page: Page) =>
  page.evaluate(() => (window as unknown as { deckFigures: { states(): string[] } }).deckFigures.states());

async function openDeck(hash = ''): Promise<{ page: Page; close(): Promise<void> }> {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 }, reducedMotion: 'reduce' });
  const page = await ctx.newPage();
  await page.goto(base + 'deck.html' + hash);
  await page.waitForFunction(() => (window as unknown as { deck?: { isReady(): boolean } }).deck?.isReady());
  return { page, close: () => ctx.close() };
}

describe('items 4 and 6: the deck', () => {
  test('item 4: after a click into a figure, Esc hands the arrow keys back to the deck', async () => {
    const { page, close } = await openDeck();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => deckSlide(page)).toBe(1);
    const frame = page.frames()[1];
    await ready(frame);
    const step = () =>
      frame.evaluate(() => (window as unknown as { raylab: { state: { step: number } } }).raylab.state.step);
    const before = await step();
    const box = (await page.locator('section.present iframe').boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.8, box.y + box.height * 0.1);
    await page.keyboard.press('ArrowRight');
    await settle(page);
    expect(await step()).toBe(before + 1);
    expect(await deckSlide(page)).toBe(1);
    await page.keyboard.press('Escape');
    await settle(page);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => deckSlide(page)).toBe(2);
    expect(await step()).toBe(before + 1);
    await close();
  });

  test('item 6: figures load one at a time and only near the current slide; far ones have no src', async () => {
    const { page, close } = await openDeck();
    // item 10 in the deck: the sphere's centre is named as on the page
    expect(await page.textContent('.slides > section:first-child')).toMatch(/the sphere with centre c and radius R/);
    // slide 0: its neighbour's figure (slide 1) alone loads; slides 2 and 3 are two and three away
    await page.waitForFunction(
      () => (window as unknown as { deckFigures: { states(): string[] } }).deckFigures.states()[0] === 'ready',
      null,
      { timeout: 30_000 },
    );
    expect(await figureStates(page)).toEqual(['ready', 'waiting', 'waiting']);
    expect(await page.$$eval('.reveal iframe', (fs) => fs.map((f) => f.hasAttribute('src')))).toEqual([
      true,
      false,
      false,
    ]);
    const t = await page.evaluate(
      () => (window as unknown as { deckFigures: { times: { ready: number }[] } }).deckFigures.times[0].ready,
    );
    // Printed, not asserted (the machine is shared): the target is 1.5 s on a quiet machine.
    console.log(`deck: first figure ready ${t.toFixed(0)} ms after navigation`);
    // slide 1: the figure of slide 2 loads next; slide 3's is still two slides away
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => deckSlide(page)).toBe(1);
    await expect.poll(() => figureStates(page), { timeout: 30_000 }).toEqual(['ready', 'ready', 'waiting']);
    expect(await page.$$eval('.reveal iframe', (fs) => fs[2].hasAttribute('src'))).toBe(false);
    await close();
  });
});

describe('item 6: a figure is quick to draw first', () => {
  /**
   * Counts, in the page, the shader programs created and the distinct
   * pipelines its first frame draws with: program × primitive × blend, depth
   * test, depth write and culling. A software WebGL (ANGLE on SwiftShader: a
   * deck's figure on a machine without a GPU, and CI's Chromium) compiles a
   * routine for each such pipeline while the first frame is drawn.
   */
  function countPipelines(): void {
    const log = { programs: 0, states: new Set<string>(), frame: -1 };
    (window as unknown as { pipelines: typeof log }).pipelines = log;
    const ids = new WeakMap<WebGLProgram, number>();
    for (const C of [WebGL2RenderingContext, WebGLRenderingContext]) {
      const P = C.prototype as WebGL2RenderingContext;
      const current = new WeakMap<object, number>();
      const create = P.createProgram;
      P.createProgram = function (this: WebGL2RenderingContext) {
        const p = create.call(this)!;
        ids.set(p, ++log.programs);
        return p;
      };
      const use = P.useProgram;
      P.useProgram = function (this: WebGL2RenderingContext, p: WebGLProgram | null) {
        current.set(this, p ? (ids.get(p) ?? 0) : 0);
        return use.call(this, p);
      };
      for (const name of ['drawArrays', 'drawElements'] as const) {
        const draw = P[name] as (...a: unknown[]) => void;
        (P as unknown as Record<string, unknown>)[name] = function (
          this: WebGL2RenderingContext,
          mode: number,
          ...rest: unknown[]
        ) {
          // only the first frame's draws: every draw until the frame's task ends
          if (log.frame < 0) {
            log.frame = 0;
            setTimeout(() => (log.frame = 1));
          }
          if (log.frame === 0)
            log.states.add(
              [
                current.get(this),
                mode,
                this.isEnabled(this.BLEND),
                this.getParameter(this.DEPTH_WRITEMASK),
                this.isEnabled(this.DEPTH_TEST),
                this.isEnabled(this.CULL_FACE),
                this.getParameter(this.CULL_FACE_MODE),
              ].join(),
            );
          return draw.call(this, mode, ...rest);
        };
      }
    }
  }

  test("the deck's step figure: 2 shader programs and 3 pipelines in its first frame; the whole page at most 3 and 4", async () => {
    // Unlit objects, lines among them, share one program (shareBasicPrograms,
    // and lines drawn as LineSegments with a MeshBasicMaterial); the handles
    // are drawn over a cleared depth buffer, not with their depth test off;
    // transparent double-sided materials take one pass. Before: 5 programs and
    // 7 pipelines for this figure (vertex-coloured, dashed and strip lines).
    const count = async (hash: string) => {
      const { page } = await openPage(browser, base + hash, 1280, 720, (p) => p.addInitScript(countPipelines));
      const n = await page.evaluate(() => {
        const w = window as unknown as {
          raylab: { renderInfo(): { programs: number } };
          pipelines: { programs: number; states: Set<string> };
        };
        return {
          programs: w.raylab.renderInfo().programs,
          created: w.pipelines.programs,
          pipelines: w.pipelines.states.size,
        };
      });
      await page.close();
      return n;
    };
    const step = await count(
      '#e=0,0,5&d=0,0,-1&center=0,0,0&radius=1&a=2.5,-2.5,-2&b=4.5,-2.5,-2&c=2.5,-0.5,-2&view=sphere&step=6&embed=1',
    );
    expect(step).toEqual({ programs: 2, created: 2, pipelines: 3 });
    const whole = await count('');
    expect(whole.programs).toBeLessThanOrEqual(3);
    expect(whole.pipelines).toBeLessThanOrEqual(4);
  });
});

/** Every shown label of the 3D view and every shown handle, in page px. */
async function labelsAndHandles(page: Page) {
  return page.evaluate(() => {
    const r = (window as unknown as { raylab: { handleScreen(k: string): { x: number; y: number } | null } }).raylab;
    const view = document.querySelector('#view')!.getBoundingClientRect();
    const labels = [...document.querySelectorAll<HTMLElement>('#view .label')]
      .filter((l) => l.style.display !== 'none' && l.offsetParent !== null)
      .map((l) => {
        const b = l.getBoundingClientRect();
        return { text: l.textContent ?? '', x: b.x, y: b.y, w: b.width, h: b.height };
      });
    const handles = ['e', 'dTip', 'center', 'radius', 'a', 'b', 'c']
      .map((k) => ({ k, p: r.handleScreen(k) }))
      .filter(
        (h) =>
          h.p !== null &&
          Number.isFinite(h.p.x) &&
          h.p.x > view.left &&
          h.p.x < view.right &&
          h.p.y > view.top &&
          h.p.y < view.bottom,
      )
      .map((h) => ({ k: h.k, x: h.p!.x, y: h.p!.y }));
    return { labels, handles };
  });
}

/** Handles the view does not draw in this scene (view=sphere hides the triangle's, and the other way round). */
function drawnHandles(view: string, handles: { k: string; x: number; y: number }[]) {
  const tri = ['a', 'b', 'c'],
    sph = ['center', 'radius'];
  return handles.filter(
    (h) => !(view === 'sphere' && tri.includes(h.k)) && !(view === 'triangle' && sph.includes(h.k)),
  );
}

describe('item 5: labels never overlap', () => {
  // The drawn handle's radius (src/scene/handles.ts, HANDLE_PX): no label may cover its disc.
  const HANDLE_R = 9;
  const SIZES: [number, number][] = [
    [1280, 720],
    [1920, 1080],
    [960, 540],
  ];
  for (const [w, h] of SIZES)
    test(`every preset, in normal, projector and embed mode, at ${w}×${h}: no two labels overlap, none covers a handle`, async () => {
      const { page } = await openPage(browser, base, w, h);
      const ids = await page.$$eval('[data-preset]', (els) => els.map((e) => e.getAttribute('data-preset')!));
      expect(ids.length).toBeGreaterThanOrEqual(12);
      let checked = 0;
      for (const mode of ['', 'lecture=1', 'embed=1']) {
        await revisit(page, base + '#' + mode);
        for (const id of ids) {
          await pick(page, 'data-preset', id);
          await settle(page);
          const s = await pageState(page);
          const { labels, handles } = await labelsAndHandles(page);
          const where = `${id} ${mode || 'normal'} ${w}×${h}`;
          expect(labels.length, where).toBeGreaterThanOrEqual(3);
          for (let i = 0; i < labels.length; i++)
            for (let j = i + 1; j < labels.length; j++) {
              const a = labels[i],
                b = labels[j];
              const ox = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
              const oy = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
              expect(ox > 0.5 && oy > 0.5, `${where}: “${a.text}” overlaps “${b.text}”`).toBe(false);
            }
          const view = (s as unknown as { view?: string }).view ?? 'both';
          for (const l of labels)
            for (const hd of drawnHandles(view, handles)) {
              // the nearest point of the label's box to the handle's centre
              const nx = Math.max(l.x, Math.min(hd.x, l.x + l.w)),
                ny = Math.max(l.y, Math.min(hd.y, l.y + l.h));
              expect(Math.hypot(nx - hd.x, ny - hd.y), `${where}: “${l.text}” covers handle ${hd.k}`).toBeGreaterThan(
                HANDLE_R - 1,
              );
            }
          checked++;
        }
        if (w === 1280) await page.screenshot({ path: `test-results/labels-${mode || 'normal'}-${w}x${h}.png` });
      }
      expect(checked).toBe(3 * ids.length);
      await page.close();
    });
});

describe('items 7–12: what the triangle panel says', () => {
  test('item 7: ray in the plane and parallel ray, both M = 0, told apart in the banner, under the checks and in the slips', async () => {
    const { page } = await openPage(browser, base);
    const said = async () => ({
      caseId: await page.getAttribute('[data-panel="triangle"] .case', 'data-case'),
      banner: (await page.textContent('[data-panel="triangle"] .case'))!,
      plane: await page.getAttribute('[data-panel="triangle"] .plane-note', 'data-plane'),
      note: (await page.textContent('[data-panel="triangle"] .plane-note'))!,
      slip: await page.getAttribute('[data-panel="slips"] .slip-here', 'data-plane'),
      slipText: (await page.textContent('[data-panel="slips"] .slip-here'))!,
      strip: (await page.textContent('.strip-triangle .strip-case'))!,
      M: await value(page, 'triangle', 'M'),
    });
    await pick(page, 'data-preset', 'in-plane');
    const inPlane = await said();
    expect(inPlane.M).toBe('0');
    expect(inPlane.caseId).toBe('in-plane');
    expect(inPlane.banner).toMatch(/lies in the triangle’s plane/);
    expect(inPlane.banner).not.toMatch(/never/);
    expect(inPlane.strip).toBe(inPlane.banner);
    expect(inPlane.plane).toBe('in-plane');
    expect(inPlane.note).toMatch(/lies in the plane/);
    expect(inPlane.slip).toBe('in-plane');
    expect(inPlane.slipText).toMatch(/in the plane: every numerator is 0/);
    await pick(page, 'data-preset', 'parallel');
    const parallel = await said();
    expect(parallel.M).toBe('0');
    expect(parallel.caseId).toBe('parallel');
    expect(parallel.banner).toMatch(/never meets the plane/);
    expect(parallel.plane).toBe('parallel');
    expect(parallel.note).toMatch(/beside the plane/);
    expect(parallel.slip).toBe('parallel');
    expect(parallel.slipText).toMatch(/beside the plane/);
    // both checks not evaluated, neither a hit
    for (const k of ['beta', 'gamma', 'sum'])
      expect(await page.textContent(`[data-check="${k}"] .sr-only`)).toBe(' (not evaluated)');
    expect(await value(page, 'triangle', 't')).toBe('NaN');
    await page.close();
  });

  test('item 8: one inside test (≥, ≤) everywhere, tooltips included; edge and vertex hits named', async () => {
    const { page } = await openPage(browser, base);
    const texts = async () =>
      page.evaluate(() => {
        const out: string[] = [document.body.innerText];
        for (const el of document.querySelectorAll('[title], [aria-label]'))
          out.push(el.getAttribute('title') ?? '', el.getAttribute('aria-label') ?? '');
        for (const a of document.querySelectorAll('annotation')) out.push(a.textContent ?? '');
        return out.join('\n');
      });
    const STRICT =
      /β\s*>\s*0|γ\s*>\s*0|β\s*\+\s*γ\s*<\s*1|\\beta\s*>\s*0|\\gamma\s*>\s*0|\\beta\s*\+\s*\\gamma\s*<\s*1/;
    for (const id of ['tri-inside', 'edge', 'vertex', 'parallel']) {
      await pick(page, 'data-preset', id);
      const all = await texts();
      expect(all, id).not.toMatch(STRICT);
      expect(all, id).toMatch(/β ≥ 0, γ ≥ 0, β \+ γ ≤ 1/);
    }
    await pick(page, 'data-preset', 'edge');
    expect(await page.getAttribute('[data-panel="triangle"] .case', 'data-case')).toBe('edge');
    expect(await page.textContent('[data-panel="triangle"] .case')).toMatch(/^On edge b–c: β \+ γ = 1 — a hit/);
    expect(await page.textContent('.strip-triangle .strip-case')).toMatch(/^On edge b–c/);
    await pick(page, 'data-preset', 'vertex');
    expect(await page.getAttribute('[data-panel="triangle"] .case', 'data-case')).toBe('vertex');
    expect(await page.textContent('[data-panel="triangle"] .case')).toMatch(/^At vertex b: β = 1, γ = 0 — a hit/);
    await pick(page, 'data-preset', 'tri-inside');
    expect(await page.textContent('[data-panel="triangle"] .case')).toMatch(/^Inside: β ≥ 0, γ ≥ 0, β \+ γ ≤ 1/);
    await page.close();
  });

  test('item 9: Cramer’s rows carry Cramer’s own numbers; the chosen method’s verdict is apart and labelled', async () => {
    // Two ulps outside an edge: cramer hits, watertight (the default) misses. A nearly parallel ray: both
    // hit, and watertight's β, γ differ from Cramer's in the last bits. The page shows both, each in its place.
    const { page } = await openPage(browser, base);
    let verdicts = 0,
      bits = 0;
    for (const id of ['hc-near-edge', 'hc-parallel']) {
      await pick(page, 'data-hard-case', id);
      await page.selectOption('#set-triangleMethod', 'watertight');
      await page.selectOption('#set-precision', 'float64');
      await settle(page);
      const s = await pageState(page);
      const ray = { origin: s.e, direction: s.d },
        tri = { a: s.a, b: s.b, c: s.c };
      const opts = { cullBackfaces: s.cullBackfaces, tMin: s.tMin ?? 0, tMax: s.tMax ?? Infinity };
      const cr = traceTriangle(ray, tri, { ...opts, method: 'cramer' });
      const wt = traceTriangle(ray, tri, { ...opts, method: 'watertight' });
      if (cr.hit !== wt.hit) verdicts++;
      if (cr.beta !== wt.beta) bits++;
      expect(await value(page, 'triangle', 'cramer.beta'), id).toBe(String(cr.beta + 0));
      expect(await value(page, 'triangle', 'cramer.gamma'), id).toBe(String(cr.gamma + 0));
      expect(await value(page, 'triangle', 'cramer.tPlane'), id).toBe(String(cr.tPlane + 0));
      expect(await value(page, 'triangle', 'beta'), id).toBe(String(wt.beta + 0));
      expect(await value(page, 'triangle', 'gamma'), id).toBe(String(wt.gamma + 0));
    }
    // the two cases do tell the methods apart: one by its verdict, one by β's last bits
    expect(verdicts).toBe(1);
    expect(bits).toBeGreaterThanOrEqual(1);
    expect(await page.textContent('[data-panel="triangle"] .cramer-title')).toMatch(
      /Cramer’s rule, with its own numbers/,
    );
    expect(await page.textContent('[data-panel="triangle"] .method-title')).toBe(
      'The verdict: watertight, float64 — the method chosen in the settings',
    );
    // the verdict's box holds the method's β, γ and the inside test; Cramer's rows are outside it
    expect(await page.locator('.method-box [data-quantity="beta"]').count()).toBe(1);
    expect(await page.locator('.method-box [data-quantity="cramer.beta"]').count()).toBe(0);
    expect(await page.locator('.method-box .checks').count()).toBe(1);
    await page.close();
  });
});

describe('items 10–12: symbols, notation, a degenerate triangle', () => {
  test('item 10: every symbol unambiguous — centre c vs vertex c by name and colour, the tip e + d, f defined, Shirley’s entries sans-serif with a legend, LaTeX names both c', async () => {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    await ctx.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(base).origin });
    const page = await ctx.newPage();
    await page.goto(base);
    await ready(page);
    // the 3D view's labels: no bare c or d
    const labels = await page.$$eval('#view .label', (els) =>
      els.filter((e) => (e as HTMLElement).style.display !== 'none').map((e) => e.textContent),
    );
    expect(labels).toEqual(expect.arrayContaining(['e', 'e + d', 'centre c', 'vertex c', 'a', 'b', 'R']));
    expect(labels).not.toContain('c');
    expect(labels).not.toContain('d');
    const colour = (sel: string) => page.$eval(sel, (e) => getComputedStyle(e).color);
    expect(await colour('#view .label.sphere')).not.toBe(await colour('#view .label.triangle'));
    // the handle buttons and the value buttons: each name once, both c's named apart, in different colours
    const handles = await page.$$eval('[data-handle]', (els) => els.map((e) => e.textContent!.trim()));
    expect(new Set(handles).size).toBe(handles.length);
    expect(handles).toEqual(expect.arrayContaining(['centre c', 'vertex c', 'tip e + d']));
    const edits = await page.$$eval('[data-edit]', (els) => els.map((e) => e.textContent!.trim()));
    expect(edits.filter((t) => /^c\b/.test(t))).toEqual([]);
    const mark = (sel: string) => page.$eval(sel, (e) => getComputedStyle(e).borderLeftColor);
    expect(await mark('[data-handle="center"]')).not.toBe(await mark('[data-handle="c"]'));
    expect(await mark('[data-edit="center"]')).not.toBe(await mark('[data-edit="c"]'));
    // f = e − c is defined on the page, with its numbers, before B uses it
    const fRow = page.locator('[data-panel="sphere"] .row', { hasText: 'write' });
    expect(await fRow.locator('[data-quantity="f.x"]').getAttribute('data-value')).toBe('-4');
    const order = await page.evaluate(() => {
      const rows = [...document.querySelectorAll('[data-panel="sphere"] .row')];
      return {
        f: rows.findIndex((r) => r.querySelector('[data-vector="f"]')),
        B: rows.findIndex((r) => r.getAttribute('data-step') === 'B'),
      };
    });
    expect(order.f).toBeGreaterThanOrEqual(0);
    expect(order.f).toBeLessThan(order.B);
    // Shirley's a..l: sans-serif letters in the matrix and formulas, a legend saying what they are
    const entryFont = await page.$eval('.matrix .entry', (e) => getComputedStyle(e).fontFamily);
    expect(entryFont).toMatch(/SansSerif|sans-serif/);
    expect(await page.$eval('.matrix .entry', (e) => getComputedStyle(e).fontStyle)).toBe('normal');
    expect(await page.locator('[data-panel="triangle"] [data-step="M"] .mathsf').count()).toBeGreaterThanOrEqual(9);
    expect(await page.textContent('.legend-entries')).toMatch(/not the points a, b, c or the eye e/);
    // Copy LaTeX names the centre and the vertex apart
    await page.click('text=Copy LaTeX');
    const tex = await page.evaluate(() => navigator.clipboard.readText());
    expect(tex).toContain('c_{\\text{centre}} &= (0,\\ 0,\\ 0)');
    expect(tex).toMatch(/c_\{\\text\{vertex\}\} &= \(/);
    await ctx.close();
  });

  test('item 11: the system in brackets, not determinant bars; roots as (−B ± √Δ)/2A with t₀ the minus', async () => {
    const { page } = await openPage(browser, base);
    const bracket = await page.$eval('.matrix .m3', (m) => {
      const b = getComputedStyle(m, '::before'),
        a = getComputedStyle(m, '::after');
      return {
        before: [b.borderTopWidth, b.borderLeftWidth, b.borderBottomWidth, b.borderRightWidth],
        after: [a.borderTopWidth, a.borderRightWidth, a.borderBottomWidth, a.borderLeftWidth],
      };
    });
    // [ : the left side and the two serifs, open on the right (a bar | would have no serifs)
    expect(bracket.before.slice(0, 3).every((w) => parseFloat(w) > 0)).toBe(true);
    expect(parseFloat(bracket.before[3])).toBe(0);
    expect(bracket.after.slice(0, 3).every((w) => parseFloat(w) > 0)).toBe(true);
    expect(parseFloat(bracket.after[3])).toBe(0);
    expect(await page.locator('.matrix .bmat').count()).toBe(3);
    const roots = page.locator('[data-panel="sphere"] [data-step="roots"].row');
    expect(await roots.locator('annotation').first().textContent()).toMatch(
      /\\dfrac\{-B \\pm \\sqrt\{\\Delta\}\}\{2A\}/,
    );
    // "t₀ (−) = 1.66667, t₁ (+) = 2.71429", each t typeset (its annotation t_0, t_1)
    const vals = roots.locator('.vals');
    expect(await vals.locator('annotation').allTextContents()).toEqual(['t_0', 't_1']);
    // t₀ = (23 − 5.5)/10.5 < t₁ = (23 + 5.5)/10.5: the minus gives the smaller root (A > 0)
    expect(Number(await vals.locator('[data-quantity="t0"]').getAttribute('data-value'))).toBeCloseTo(17.5 / 10.5, 12);
    expect(Number(await vals.locator('[data-quantity="t1"]').getAttribute('data-value'))).toBeCloseTo(28.5 / 10.5, 12);
    expect(await vals.evaluate((e) => e.querySelector('[data-quantity="t0"]')!.previousSibling!.textContent)).toBe(
      ' (−) = ',
    );
    expect(await vals.evaluate((e) => e.querySelector('[data-quantity="t1"]')!.previousSibling!.textContent)).toBe(
      ' (+) = ',
    );
    await page.close();
  });

  test('item 12: a degenerate triangle shows Shirley’s a..l and M = 0, and says why there is no unique solution', async () => {
    // collinear vertices: b − a = (1, 1, 0), c − a = (2, 2, 0)
    const { page } = await openPage(browser, base + '#a=0,0,-3&b=1,1,-3&c=2,2,-3');
    expect(await page.getAttribute('[data-panel="triangle"] .case', 'data-case')).toBe('degenerate');
    expect(await page.textContent('[data-panel="triangle"] .case')).toMatch(/collinear.*no unique solution/);
    // e = (−4, 1, 3), d = (2, −0.5, −1): a..c = a − b, d..f = a − c, g..i = d, j..l = a − e
    const want: Record<string, string> = {
      a: '-1',
      b: '-1',
      c: '0',
      d: '-2',
      e: '-2',
      f: '0',
      g: '2',
      h: '-0.5',
      i: '-1',
      j: '4',
      k: '-1',
      l: '-6',
      M: '0',
    };
    for (const [k, v] of Object.entries(want)) {
      expect(await value(page, 'triangle', k), k).toBe(v);
      expect(
        await page.textContent(`.matrix [data-quantity="${k}"], [data-step="M"] [data-quantity="${k}"]`),
        k,
      ).not.toBe('—');
    }
    // still a miss, its verdict not evaluated
    expect(await value(page, 'triangle', 't')).toBe('NaN');
    expect(await value(page, 'triangle', 'cramer.beta')).toBe('NaN');
    await page.close();
  });
});

/** Every number the page writes, as shown. */
const shownNumbers = (page: Page) =>
  page.$$eval('.num, .label, .view-caption, .connector-text, .legend', (els) =>
    els.filter((e) => (e as HTMLElement).offsetParent !== null).map((e) => e.textContent ?? ''),
  );

describe('items 14 and 15: hard cases and precisions', () => {
  test('item 14: the tiny far sphere: an inset around e joined to the sphere with the scale written, a zero normal explained, powers as 10⁶', async () => {
    const { page } = await openPage(browser, base);
    await pick(page, 'data-hard-case', 'hc-tiny-far-32');
    await settle(page);
    expect(await page.evaluate(() => (window as unknown as { raylab: { regime(): string } }).raylab.regime())).toBe(
      'far',
    );
    expect(await page.locator('.inset-frame').isVisible()).toBe(true);
    const captions = await page.$$eval('.view-caption, .connector-text', (els) =>
      els.filter((e) => (e as HTMLElement).offsetParent !== null).map((e) => e.textContent),
    );
    expect(captions).toEqual(
      expect.arrayContaining(['around e · grid square 1', 'the sphere is 10³ from e along the ray']),
    );
    expect(captions.join(' ')).toMatch(/grid square 10⁻²/);
    // e, its tip and the sphere's centre are all labelled in view
    const labels = await page.$$eval('#view .label', (els) =>
      els.filter((e) => (e as HTMLElement).style.display !== 'none').map((e) => e.textContent),
    );
    expect(labels).toEqual(expect.arrayContaining(['e', 'e + d', 'centre c']));
    // float32 textbook rounds p onto c: n = (0, 0, 0), and the page says why
    expect(
      await page.getAttribute('[data-panel="sphere"] [data-vector="normal"] [data-quantity="normal.x"]', 'data-value'),
    ).toBe('0');
    expect(await page.locator('[data-panel="sphere"] .zero-note').isVisible()).toBe(true);
    expect(await page.textContent('[data-panel="sphere"] .zero-note')).toMatch(
      /^n = \(0, 0, 0\): p = e \+ t d rounded onto the centre c/,
    );
    expect(await page.textContent('[data-panel="sphere"] [data-quantity="C"]')).toBe('10⁶');
    // every hard case: numbers as 10ⁿ, never 1e+6 or 1×10^6
    const hard = await page.$$eval('[data-hard-case]', (els) => els.map((e) => e.getAttribute('data-hard-case')!));
    for (const id of hard) {
      await pick(page, 'data-hard-case', id);
      const nums = await shownNumbers(page);
      for (const n of nums) expect(n, id).not.toMatch(/\de[+-]?\d|\^|×10\d|x10/i);
      // a zero normal is always explained, and only then
      const zero = await page.evaluate(() =>
        ['x', 'y', 'z'].every(
          (k) =>
            document
              .querySelector(`[data-panel="sphere"] [data-quantity="normal.${k}"]`)!
              .getAttribute('data-value') === '0',
        ),
      );
      expect(await page.locator('[data-panel="sphere"] .zero-note').isVisible(), id).toBe(zero);
    }
    await page.screenshot({ path: 'test-results/hard-case-last.png' });
    await page.close();
  });

  test('item 15: robust and exact with float32 run in float64 with a notice — never “Invalid input” or a verdict that differs', async () => {
    const { page } = await openPage(browser, base);
    await page.selectOption('#set-precision', 'float32');
    for (const method of ['robust', 'exact']) {
      await page.selectOption('#set-sphereMethod', method);
      await page.selectOption('#set-triangleMethod', method);
      await settle(page);
      for (const panel of ['sphere', 'triangle']) {
        expect(await page.textContent(`[data-panel="${panel}"] .case`), `${panel} ${method}`).not.toMatch(/Invalid/);
        expect(await page.textContent(`[data-panel="${panel}"] .err-note`), `${panel} ${method}`).toBe('');
        const note = page.locator(`[data-panel="${panel}"] .precision-note`);
        expect(await note.isVisible()).toBe(true);
        expect(await note.textContent()).toBe(
          `${method} has no float32 version: it runs in float64 here (the precision setting applies to the methods that have it).`,
        );
      }
      expect(await page.locator('.settings-notice').isVisible()).toBe(true);
      expect(await page.textContent('.settings-notice')).toMatch(/no float32 version: computed in float64 instead/);
      const option = await page.$eval(`#set-sphereMethod option[value="${method}"]`, (o) => o.textContent);
      expect(option).toBe(`${method} (float64 only)`);
      // the float64 numbers: the sphere's two hits, t = 5/3 (e = (−4, 1, 3), d = (2, −0.5, −1), R = 1.5)
      expect(Number(await value(page, 'sphere', 't'))).toBeCloseTo(5 / 3, 14);
      expect(await value(page, 'triangle', 't')).toBe('4.2');
    }
    // back to a method that has float32: the notes go
    await page.selectOption('#set-sphereMethod', 'stable');
    await page.selectOption('#set-triangleMethod', 'watertight');
    await settle(page);
    expect(await page.locator('[data-panel="sphere"] .precision-note').isVisible()).toBe(false);
    expect(await page.locator('.settings-notice').isVisible()).toBe(false);
    await page.close();
  });
});

/** In step mode: are the current step's rows in the side column's view, and does any formula break inside a term? */
async function stepCheck(p: Page | Frame, n: number) {
  return p.evaluate((n) => {
    const side = document.querySelector('.side') as HTMLElement;
    const view = side.getBoundingClientRect();
    const panel = document.querySelector(`[data-panel="${n <= 7 ? 'sphere' : 'triangle'}"]`)!;
    const ROWS: Record<number, string[]> = {
      1: ['ray'],
      2: ['implicit'],
      3: ['subst'],
      4: ['A', 'B', 'C'],
      5: ['disc', 'stable'],
      6: ['roots', 't', 'point'],
      7: ['normal', 'plot'],
      8: ['bary'],
      9: ['system', 'matrix'],
      10: ['M', 'beta', 'gamma', 'tplane', 'alpha'],
      11: ['checks', 't'],
    };
    let top = Infinity,
      bottom = -Infinity;
    for (const name of ROWS[n])
      for (const row of panel.querySelectorAll<HTMLElement>(`[data-step="${name}"]`)) {
        if (row.classList.contains('case') || row.offsetParent === null) continue;
        const r = row.getBoundingClientRect();
        top = Math.min(top, r.top);
        bottom = Math.max(bottom, r.bottom);
      }
    // Terms: a KaTeX line breaks only between its base boxes (.base from KaTeX in the browser, .katex-base
    // from the build's typesetting); each box's parentheses must balance
    // (a bracket around three terms, as in Cramer's β = [… + … + …]/M, may break between them).
    const broken: string[] = [];
    let bases = 0;
    for (const base of panel.querySelectorAll<HTMLElement>('.katex-html > .base, .katex-html > .katex-base')) {
      if (base.offsetParent === null) continue;
      const t = base.textContent ?? '';
      let depth = 0;
      for (const ch of t) {
        if (ch === '(') depth++;
        if (ch === ')') depth--;
      }
      if (depth !== 0) broken.push(t);
      bases++;
    }
    return {
      top: top - view.top,
      bottom: view.bottom - bottom,
      fits: bottom - top <= view.height,
      broken,
      bases,
      banner: (panel.querySelector('.case') as HTMLElement).offsetParent !== null,
    };
  }, n);
}

describe('item 16: step mode', () => {
  for (const [w, h, mode] of [
    [960, 540, 'embed=1'],
    [1280, 720, 'lecture=1'],
    [1920, 1080, 'lecture=1'],
  ] as const)
    test(`${mode} at ${w}×${h}: each step’s new rows in view, no formula broken inside a term, the case named with the roots`, async () => {
      const { page } = await openPage(browser, base + `#${mode}&step=1&e=0,0,5&d=0,0,-1&center=0,0,0&radius=1`, w, h);
      for (let n = 1; n <= 11; n++) {
        if (n > 1) await page.keyboard.press('ArrowRight');
        await settle(page);
        await page.waitForTimeout(50);
        await settle(page);
        const c = await stepCheck(page, n);
        expect(c.top, `step ${n}: the rows' top in view`).toBeGreaterThanOrEqual(-1);
        if (c.fits) expect(c.bottom, `step ${n}: the rows' bottom in view`).toBeGreaterThanOrEqual(-1);
        expect(c.broken, `step ${n}`).toEqual([]);
        expect(c.bases, `step ${n}: formulas found`).toBeGreaterThan(0);
        // the sphere's case names the roots: from step 6 on; the triangle's its inside test: step 11
        expect(c.banner, `step ${n}: case banner`).toBe(n === 6 || n === 7 || n === 11);
        if (n === 6) expect(await page.textContent('[data-panel="sphere"] .case')).toMatch(/^Two hits/);
      }
      await page.close();
    });

  test('the deck’s step figure: the roots (step 6) in view inside the slide', async () => {
    const { page, close } = await openDeck('#/1');
    const frame = page.frames()[1];
    await ready(frame);
    await settle(page);
    const c = await stepCheck(frame, 6);
    expect(c.top).toBeGreaterThanOrEqual(-1);
    expect(c.bottom).toBeGreaterThanOrEqual(-1);
    expect(c.broken).toEqual([]);
    await close();
  });
});

describe('the smaller list', () => {
  test('1280×720: the live math comes before the settings, and A, B, C, Δ and the roots are on the first screen', async () => {
    const { page } = await openPage(browser, base, 1280, 720);
    const order = await page.$$eval('.side > [data-panel]', (els) => els.map((e) => e.getAttribute('data-panel')));
    expect(order.indexOf('sphere')).toBeLessThan(order.indexOf('settings'));
    expect(order.indexOf('triangle')).toBeLessThan(order.indexOf('settings'));
    for (const step of ['A', 'B', 'C', 'disc', 'roots']) {
      const box = (await page.locator(`[data-panel="sphere"] .row[data-step="${step}"]`).boundingBox())!;
      expect(box.y + box.height, step).toBeLessThanOrEqual(720);
    }
    await page.close();
  });

  test('the scene is framed to the canvas: its handles span half its width or height, centred above the legend (no empty strip of grid below)', async () => {
    for (const [w, h, hash] of [
      [1280, 720, ''],
      [1920, 1080, ''],
      [1280, 720, '#lecture=1'],
    ] as const) {
      const { page } = await openPage(browser, base + hash, w, h);
      const r = await page.evaluate(() => {
        const api = (window as unknown as { raylab: { handleScreen(k: string): { x: number; y: number } } }).raylab;
        const v = document.querySelector('#view canvas')!.getBoundingClientRect();
        const ps = ['e', 'dTip', 'center', 'radius', 'a', 'b', 'c'].map((k) => api.handleScreen(k));
        const ys = ps.map((p) => (p.y - v.top) / v.height),
          xs = ps.map((p) => (p.x - v.left) / v.width);
        return { lo: Math.max(...ys), hi: Math.min(...ys), wide: Math.max(...xs) - Math.min(...xs) };
      });
      // The scene fills the canvas: its handles span half its width or height, centred within 0.38–0.6 of
      // the height (the legend keeps a strip at the bottom). Before the fix the lower 40% was empty grid.
      const where = `${w}×${h}${hash}`;
      expect(Math.max(r.lo - r.hi, r.wide), where).toBeGreaterThan(0.5);
      expect((r.lo + r.hi) / 2, where).toBeGreaterThan(0.38);
      expect((r.lo + r.hi) / 2, where).toBeLessThan(0.6);
      await page.close();
    }
  });

  test('number slots keep their width while a value changes (the layout does not jump)', async () => {
    const { page } = await openPage(browser, base);
    const width = () =>
      page.$eval(
        '[data-panel="sphere"] .row[data-step="A"] [data-quantity="A"]',
        (e) => e.getBoundingClientRect().width,
      );
    const before = await width();
    // d = (30, −0.5, −1): A = 901.25 — more digits than 5.25
    await page.evaluate(() => {
      const api = (window as unknown as { raylab: { state: { d: { x: number } }; schedule(b: boolean): void } }).raylab;
      api.state.d.x = -30.123;
      api.schedule(true);
    });
    await settle(page);
    expect(await value(page, 'sphere', 'A')).not.toBe('5.25');
    expect(await width()).toBe(before);
    await page.close();
  });

  test('the legend names the α, β, γ areas, the normal, the axes and the grid', async () => {
    const { page } = await openPage(browser, base + '#e=3,3,1&d=0,0,-1');
    // a triangle miss: its plane is hit outside the triangle, the tinted areas reach outside
    expect(await page.getAttribute('[data-panel="triangle"] .case', 'data-case')).toBe('outside');
    const legend = page.locator('[data-legend]');
    expect(await legend.isVisible()).toBe(true);
    const text = (await legend.textContent())!;
    expect(text).toMatch(
      /α\s*β\s*γ: the sub-triangles opposite a, b, c; each one’s share of the area is its weight \(negative outside\)/,
    );
    expect(text).toMatch(/unit normal n/);
    expect(text).toMatch(/axes x y z/);
    expect(text).toMatch(/grid square: 1/);
    expect(await legend.locator('.sw.alpha, .sw.beta, .sw.gamma').count()).toBe(3);
    await page.close();
  });

  test('tMax has a control and a URL key: a hit beyond it is a miss', async () => {
    const { page } = await openPage(browser, base);
    expect(await value(page, 'triangle', 't')).toBe('4.2');
    await page.fill('#set-tMax', '3');
    await page.press('#set-tMax', 'Enter');
    await settle(page);
    expect(await value(page, 'triangle', 't')).toBe('NaN');
    expect(await page.getAttribute('[data-check="range"]', 'class')).toMatch(/fail/);
    expect(Number(await value(page, 'sphere', 't'))).toBeCloseTo(5 / 3, 14);
    expect(await page.evaluate(() => location.hash)).toMatch(/tMax=3(&|$)/);
    await page.goto(base + '#tMax=2');
    await page.reload();
    await ready(page);
    expect(await page.inputValue('#set-tMax')).toBe('2');
    expect(Number(await value(page, 'sphere', 't'))).toBeCloseTo(5 / 3, 14);
    expect(await value(page, 'triangle', 't')).toBe('NaN');
    await page.close();
  });

  test('projector mode: named so, and Cramer’s fractions grow with its type', async () => {
    const { page } = await openPage(browser, base + '#step=10', 1280, 720);
    const size = () =>
      page.$eval('[data-panel="triangle"] .row[data-step="beta"] .katex-html', (e) => e.getBoundingClientRect().height);
    const normal = await size();
    const btn = page.locator('header.top button', { hasText: 'Projector mode' });
    expect(await btn.getAttribute('aria-pressed')).toBe('false');
    expect(await page.textContent('body')).not.toMatch(/Lecture type/i);
    await btn.click();
    await settle(page);
    expect(await btn.getAttribute('aria-pressed')).toBe('true');
    expect(await size()).toBeGreaterThan(1.4 * normal);
    await page.close();
  });
});
