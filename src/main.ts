// Wiring: state → model → scene + panels (docs/architecture.md). One plain
// state object is the single source of truth; handles, controls and presets
// write to it and schedule a frame. One requestAnimationFrame then computes
// the model from the state (computeModel: every trace and derived value),
// hands it to the 3D view and to each panel in the list, and renders.
// Nothing here computes geometry.

import './style.css';
import { Announcer } from './panels/announce';
import { HardCases, Presets, Settings, Values } from './panels/controls';
import { CrackPanel } from './panels/crackPanel';
import { EyePanel } from './panels/eyePanel';
import { h } from './panels/dom';
import { showFullValues } from './panels/number';
import type { PageContext, Panel } from './panels/panel';
import { Header, KeyStrip, StepBar } from './panels/share';
import { SlipsPanel } from './panels/slipsPanel';
import { SpeedPanel } from './panels/speedPanel';
import { SpherePanel } from './panels/spherePanel';
import { ThemeButton } from './panels/theme';
import { TrianglePanel } from './panels/trianglePanel';
import type { HandleKey } from './scene/handles';
import type { Stage } from './scene/stage';
import { parseHash, toHash } from './state/hash';
import { computeModel, createModel } from './state/model';
import { assignState } from './state/state';
import { STEPS } from './state/steps';

const { state, notices } = parseHash(location.hash);
const model = createModel();
let stage: Stage | null = null;

const page: PageContext = {
  state,
  changed(final) {
    schedule(true);
    if (final) writeHash();
  },
};

// ---- the page: the panels, in the order they appear ------------------------

const noticeEl = h('div', { class: 'notices', role: 'status' });
const showNotices = (list: string[]) => noticeEl.replaceChildren(...list.map((n) => h('p', { class: 'notice' }, n)));
const viewEl = h('div', { class: 'view', id: 'view' });
const viewMsg = h('p', { class: 'view-msg hidden' });
const reframe = () => stage?.frame();
let focusedHandle: string | null = null;
const theme = new ThemeButton((dark) => {
  stage?.setDark(dark);
  schedule(true);
});
const header = new Header(page, { link: writeHash, snapshot: () => stage?.snapshot() ?? null }, theme.el);
const announcer = new Announcer();
const stagePanels: Panel[] = [new StepBar(page), new Presets(page, reframe)];
// The live math first, then what edits it (issue 10: at 1280×720 the
// settings used to fill the first screen).
const sidePanels: Panel[] = [
  new KeyStrip(),
  new SpherePanel(),
  new TrianglePanel(),
  new Values(page, (key) => {
    focusedHandle = key;
    stage?.highlight(key);
    schedule(false);
  }),
  new Settings(page),
  new EyePanel(page),
  new HardCases(page, reframe),
  new SlipsPanel(),
  new SpeedPanel(),
  new CrackPanel(),
];
const panels: Panel[] = [header, announcer, ...stagePanels, ...sidePanels];

document.getElementById('app')!.append(
  header.el,
  noticeEl,
  announcer.el,
  h(
    'main',
    { class: 'layout' },
    h('div', { class: 'stage' }, viewEl, viewMsg, ...stagePanels.map((p) => p.el)),
    h(
      'div',
      // It scrolls on its own: focusable, so the keyboard can scroll it too (axe: scrollable-region-focusable).
      { class: 'side', tabindex: '0', role: 'region', 'aria-label': 'Formulas and numbers' },
      ...sidePanels.map((p) => p.el),
    ),
  ),
);
showNotices(notices);
showFullValues(document);

// ---- the URL: written when a drag or edit ends, read on load and on hashchange

let writtenHash = '';
/** Writes the state to the URL (when it changed); returns the link. */
function writeHash(): string {
  const hash = toHash(state);
  if (hash !== writtenHash) history.replaceState(null, '', (writtenHash = hash));
  return location.href;
}
window.addEventListener('hashchange', () => {
  if (location.hash === writtenHash) return;
  const parsed = parseHash(location.hash);
  assignState(state, parsed.state);
  showNotices(parsed.notices);
  reframe();
  schedule(true);
});

// ---- the frame --------------------------------------------------------------

let frame = 0;
let stateDirty = true;
/** Milliseconds of script per frame that recomputed the model (a ring, for the budget tests). */
const frameMs = new Float64Array(8192);
let frameCount = 0;

function schedule(stateChanged: boolean): void {
  stateDirty ||= stateChanged;
  if (frame === 0) frame = requestAnimationFrame(tick);
}

let slotDigits = -1;
/** Embed, lecture and step mode, which primitives are shown, and the number slots' width, for the CSS. */
function applyModes(): void {
  const root = document.documentElement;
  if (state.digits !== slotDigits) {
    // A number's slot: its digits, a sign and a point (src/style.css, .num).
    slotDigits = state.digits;
    root.style.setProperty('--num-ch', String(slotDigits + 3));
  }
  document.body.dataset.view = state.view;
  root.dataset.stepPanel = state.step > 0 ? STEPS[state.step - 1].panel : '';
  root.classList.toggle('embed', state.embed);
  root.classList.toggle('lecture', state.lecture && !state.embed);
  root.classList.toggle('stepping', state.step > 0);
}

function tick(): void {
  frame = 0;
  const t0 = performance.now();
  const retraced = stateDirty;
  if (stateDirty) {
    stateDirty = false;
    computeModel(state, model);
    // The modes first: step mode's scrolling (StepRows) measures the rows as the modes lay them out.
    applyModes();
    stage?.update(model);
    for (const p of panels) {
      p.update(model);
      p.applyStep?.(state.step);
    }
  }
  stage?.render();
  if (retraced) frameMs[frameCount++ % frameMs.length] = performance.now() - t0;
}

// ---- the 3D view (three.js loads with it) ----------------------------------

async function startScene(): Promise<void> {
  const { Stage } = await import('./scene/stage');
  stage = Stage.mount(viewEl, viewMsg, state, { schedule, dragEnded: writeHash });
  stage?.highlight(focusedHandle);
  stage?.setDark(theme.dark);
}

// A small API for the browser tests and for lecturers at the console.
declare global {
  interface Window {
    raylab: unknown;
  }
}
window.raylab = {
  state,
  model,
  schedule,
  traces: () => ({
    sphereTrace: model.sphere.trace,
    sphereExact: model.sphere.exact,
    triTrace: model.triangle.trace,
    triCramer: model.triangle.cramer,
    triExact: model.triangle.exact,
  }),
  /** A handle's position in client (page) pixels, or null before the 3D view is up. */
  handleScreen: (key: HandleKey) => stage?.handleScreen(key) ?? null,
  camera: () => stage?.view.camera.position.toArray() ?? null,
  /** How the 3D view frames the scene: 'one' view, 'far' (an inset around e) or 'huge' (a tangent plane). */
  regime: () => stage?.view.regime ?? null,
  /** three.js's resource counts (constant over a session: objects are created once). */
  renderInfo: () => stage?.renderInfo() ?? null,
  frameTimes: () => Array.from(frameMs.subarray(0, Math.min(frameCount, frameMs.length))),
  resetFrameTimes: () => {
    frameCount = 0;
  },
  ready: false as boolean,
  /** performance.now() when the first frame with the 3D view had rendered. */
  readyAt: NaN,
};

tick();
startScene().then(() => {
  schedule(true);
  // Loaded: the page and its 3D view are built. A deck loads its figures one
  // after another and starts the next on this: a figure on a slide not shown
  // draws no frame until it is (Chromium throttles an off-screen frame from
  // another origin, as every file:// page is), so it cannot wait for 'ready'.
  if (window.parent !== window) window.parent.postMessage({ raylab: 'loaded' }, '*');
  // Ready once the first full frame with the 3D view has run.
  requestAnimationFrame(() => {
    const api = window.raylab as { ready: boolean; readyAt: number };
    api.readyAt = performance.now();
    api.ready = true;
    // The first frame is drawn (src/deck/deck.ts times it).
    if (window.parent !== window) window.parent.postMessage({ raylab: 'ready' }, '*');
  });
});

// In a slide deck, Esc hands the keyboard back to the deck (its slide 1 says so).
window.addEventListener('keydown', (ev) => {
  if (ev.key !== 'Escape' || window.parent === window || ev.defaultPrevented) return;
  const t = ev.target as HTMLElement | null;
  if (t?.closest?.('input, select, textarea, form')) return; // Esc closes the value editor first
  (document.activeElement as HTMLElement | null)?.blur?.();
  window.parent.postMessage({ raylab: 'escape' }, '*');
});
