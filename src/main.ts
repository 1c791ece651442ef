// Wiring: state → math → scene + panels. One plain state object is the
// single source of truth; handles, inputs and presets write to it and call
// schedule(); one requestAnimationFrame then retraces with the chosen methods
// (and `exact`, for the live error readout), updates the scene and the panels
// from the traces, and renders. Nothing here computes geometry.

import './style.css';
import {
  computeSlips,
  createSlips,
  createSphereTrace,
  createTriangleTrace,
  hasPrecision,
  traceSphere,
  traceTriangle,
  type Ray,
  type Sphere,
  type SphereOptions,
  type Triangle,
  type TriangleOptions,
} from './math';
import { Controls } from './panels/controls';
import { h, setText } from './panels/dom';
import { SlipsPanel } from './panels/slipsPanel';
import { sphereCase, SpherePanel } from './panels/spherePanel';
import { triangleCase, TrianglePanel } from './panels/trianglePanel';
import { copyText, KeyStrip, StepBar, valuesAsLatex } from './panels/share';
import { parseHash, toHash } from './state/hash';
import { assignState, type AppState } from './state/state';
import { SpeedPanel } from './panels/speedPanel';
import { CrackPanel } from './panels/crackPanel';
import { STEPS } from './state/steps';
import type { HandleKey, Handles } from './scene/handles';
import type { SceneView } from './scene/view';

const { state, notices } = parseHash(location.hash);

// The traces, created once and refilled every frame.
const ray: Ray = { origin: state.e, direction: state.d };
const sphere: Sphere = { center: state.center, radius: state.radius };
const triangle: Triangle = { a: state.a, b: state.b, c: state.c };
const sphereTrace = createSphereTrace();
const sphereExact = createSphereTrace();
const triTrace = createTriangleTrace();
const triCramer = createTriangleTrace();
const triExact = createTriangleTrace();
const slips = createSlips();

// Options objects, refilled in place (no allocation per frame).
const sphereOpts: SphereOptions = { method: 'stable', precision: 'float64' };
const exactSphereOpts: SphereOptions = { method: 'exact' };
const triOpts: TriangleOptions = { method: 'watertight', precision: 'float64', cullBackfaces: false };
const cramerOpts: TriangleOptions = { method: 'cramer', cullBackfaces: false };
const exactTriOpts: TriangleOptions = { method: 'exact', cullBackfaces: false };
const traces = { sphere: sphereTrace, triangle: triTrace };

function retrace(s: AppState): void {
  sphere.radius = s.radius;
  sphereOpts.method = s.sphereMethod;
  // A method that has no version in the chosen precision (robust, exact in
  // float32) runs in its own default: the math throws for combinations that do not exist.
  sphereOpts.precision = hasPrecision('sphere', s.sphereMethod, s.precision) ? s.precision : 'float64';
  sphereOpts.tMin = exactSphereOpts.tMin = s.tMin;
  traceSphere(ray, sphere, sphereOpts, sphereTrace);
  traceSphere(ray, sphere, exactSphereOpts, sphereExact);
  triOpts.method = s.triangleMethod;
  triOpts.precision = hasPrecision('triangle', s.triangleMethod, s.precision) ? s.precision : 'float64';
  triOpts.cullBackfaces = cramerOpts.cullBackfaces = exactTriOpts.cullBackfaces = s.cullBackfaces;
  triOpts.tMin = cramerOpts.tMin = exactTriOpts.tMin = s.tMin;
  traceTriangle(ray, triangle, triOpts, triTrace);
  traceTriangle(ray, triangle, cramerOpts, triCramer);
  traceTriangle(ray, triangle, exactTriOpts, triExact);
  computeSlips(ray, sphere, triangle, sphereTrace, triCramer, s.tMin, slips);
}

// ---- the page ---------------------------------------------------------------

const app = document.getElementById('app')!;
const noticeEl = h('div', { class: 'notices', role: 'status' });
const live = h('div', { class: 'sr-only', 'aria-live': 'polite' });
const viewEl = h('div', { class: 'view', id: 'view' });
const viewMsg = h('p', { class: 'view-msg hidden' });
const spherePanel = new SpherePanel();
const trianglePanel = new TrianglePanel();
const slipsPanel = new SlipsPanel();
const speedPanel = new SpeedPanel();
const crackPanel = new CrackPanel();
let scene: SceneView | null = null;
let handles: Handles | null = null;
let focusedHandle: string | null = null;

const controls = new Controls(state, {
  onChange: (final) => {
    schedule(true);
    if (final) writeHash();
  },
  onPreset: () => scene?.frame(state),
  onFocusHandle: (key) => {
    focusedHandle = key;
    if (handles) handles.hover = key as HandleKey | null;
    schedule(false);
  },
});

const themeBtn = h(
  'button',
  { type: 'button', class: 'theme', title: 'Light, dark, or as the system says' },
  'Theme: auto',
);
const themes = ['auto', 'light', 'dark'] as const;
let theme: (typeof themes)[number] = 'auto';
const dark = window.matchMedia?.('(prefers-color-scheme: dark)');
function applyTheme(): void {
  const isDark = theme === 'dark' || (theme === 'auto' && dark?.matches === true);
  document.documentElement.dataset.theme = isDark ? 'dark' : 'light';
  setText(themeBtn, `Theme: ${theme}`);
  scene?.setDark(isDark);
  const cs = getComputedStyle(document.documentElement);
  spherePanel.plot.fg = cs.getPropertyValue('--fg').trim() || '#222';
  spherePanel.plot.muted = cs.getPropertyValue('--muted').trim() || '#888';
  schedule(true);
}
themeBtn.addEventListener('click', () => {
  theme = themes[(themes.indexOf(theme) + 1) % themes.length];
  applyTheme();
});
dark?.addEventListener?.('change', applyTheme);

const stepBar = new StepBar(state, () => {
  schedule(true);
  writeHash();
});
const strip = new KeyStrip();
const status = h('span', { class: 'share-status', role: 'status' });
const button = (label: string, title: string, onClick: () => void) => {
  const b = h('button', { type: 'button', title }, label);
  b.addEventListener('click', onClick);
  return b;
};
const flash = (text: string) => {
  setText(status, text);
  setTimeout(() => setText(status, ''), 2500);
};
const lectureBtn = button('Lecture type', 'Large type and high contrast for a projector', () => {
  state.lecture = !state.lecture;
  schedule(true);
  writeHash();
});
const shareBar = h(
  'div',
  { class: 'share', role: 'group', 'aria-label': 'Share and export' },
  button('Step mode', 'Reveal the derivation one step at a time (→ and ←)', () => {
    state.step = state.step > 0 ? 0 : 1;
    schedule(true);
    writeHash();
  }),
  lectureBtn,
  button('Copy link', 'Copy a link to exactly this scene', async () => {
    writeHash();
    flash((await copyText(location.href)) ? 'Link copied.' : 'Copy failed: the link is in the address bar.');
  }),
  button('Copy LaTeX', 'Copy the current values as a LaTeX aligned block', async () => {
    flash((await copyText(valuesAsLatex(state, sphereTrace, triTrace))) ? 'LaTeX copied.' : 'Copy failed.');
  }),
  button('Save PNG', 'The figure at twice its size, for slides', async () => {
    if (!scene) return flash('No 3D view to save.');
    const bg = getComputedStyle(document.documentElement).getPropertyValue('--bg').trim() || '#ffffff';
    const blob = await scene.snapshot(2, bg);
    if (!blob) return flash('Saving the PNG failed.');
    const a = h('a', { href: URL.createObjectURL(blob), download: 'raylab.png' });
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
    flash('PNG saved.');
  }),
  status,
);

app.append(
  h(
    'header',
    { class: 'top' },
    h('h1', {}, 'raylab'),
    h(
      'p',
      { class: 'tagline' },
      'A ray p(t) = e + t d meets a sphere and a triangle — drag e, d and the shapes; every number is live.',
    ),
    shareBar,
    themeBtn,
  ),
  noticeEl,
  live,
  h(
    'main',
    { class: 'layout' },
    h('div', { class: 'stage' }, viewEl, viewMsg, stepBar.el, controls.presets),
    h(
      'div',
      { class: 'side' },
      strip.el,
      controls.toolbar,
      controls.values,
      spherePanel.el,
      trianglePanel.el,
      controls.hardCases,
      slipsPanel.el,
      speedPanel.el,
      crackPanel.el,
    ),
  ),
);

// ---- the URL: written when a drag or edit ends, read on load and on hashchange

let writtenHash = '';
function writeHash(): void {
  const hash = toHash(state);
  if (hash === writtenHash) return;
  writtenHash = hash;
  history.replaceState(null, '', hash);
}
window.addEventListener('hashchange', () => {
  if (location.hash === writtenHash) return;
  const parsed = parseHash(location.hash);
  assignState(state, parsed.state);
  noticeEl.replaceChildren(...parsed.notices.map((n) => h('p', { class: 'notice' }, n)));
  scene?.frame(state);
  schedule(true);
});

// ---- step mode keys: → / PageDown forward, ← / PageUp back (clickers send these)

window.addEventListener('keydown', (ev) => {
  if (state.step <= 0 || ev.defaultPrevented || ev.altKey || ev.ctrlKey || ev.metaKey) return;
  const t = ev.target as HTMLElement | null;
  if (t && (t.closest('input, select, textarea, [data-handle]') || t.isContentEditable)) return;
  const forward = ev.key === 'ArrowRight' || ev.key === 'PageDown' || ev.key === ' ';
  const back = ev.key === 'ArrowLeft' || ev.key === 'PageUp';
  if (!forward && !back) return;
  ev.preventDefault();
  if (stepBar.go(forward ? 1 : -1)) {
    schedule(true);
    writeHash();
  }
});

for (const n of notices) noticeEl.append(h('p', { class: 'notice' }, n));

// Every number's full value on hover or focus: the title is set when the
// pointer arrives, so a drag does not rewrite dozens of attributes per frame.
function fillTitle(ev: Event): void {
  const el = (ev.target as Element | null)?.closest?.('[data-value]');
  if (el) el.setAttribute('title', el.getAttribute('data-value') ?? '');
}
document.addEventListener('pointerover', fillTitle);
document.addEventListener('focusin', fillTitle);

// ---- the frame --------------------------------------------------------------

let frame = 0;
let stateDirty = true;
let lastRatio = window.devicePixelRatio;
let resizeView: (() => void) | null = null;
let lastCases = '';
/** Milliseconds of script per frame that retraced (a ring, for the budget tests). */
const frameMs = new Float64Array(8192);
let frameCount = 0;

function schedule(stateChanged: boolean): void {
  stateDirty ||= stateChanged;
  if (frame === 0) frame = requestAnimationFrame(tick);
}

function tick(): void {
  frame = 0;
  const t0 = performance.now();
  const retraced = stateDirty;
  if (stateDirty) {
    stateDirty = false;
    retrace(state);
    scene?.update(state, traces);
    spherePanel.update(state, sphereTrace, sphereExact);
    trianglePanel.update(state, triTrace, triCramer, triExact);
    slipsPanel.update(state, slips, sphereTrace, triCramer);
    controls.sync();
    stepBar.sync();
    strip.update(state, sphereTrace, triTrace);
    spherePanel.applyStep(state.step);
    trianglePanel.applyStep(state.step);
    document.body.dataset.view = state.view;
    const root = document.documentElement;
    root.dataset.stepPanel = state.step > 0 ? STEPS[state.step - 1].panel : '';
    root.classList.toggle('embed', state.embed);
    root.classList.toggle('lecture', state.lecture && !state.embed);
    root.classList.toggle('stepping', state.step > 0);
    lectureBtn.setAttribute('aria-pressed', String(state.lecture));
    // Announce case changes, not every number.
    const sc = sphereCase(sphereTrace),
      tc = triangleCase(triTrace);
    const cases = `${sc.id}/${tc.id}`;
    if (cases !== lastCases) {
      lastCases = cases;
      setText(live, `Sphere: ${sc.text} Triangle: ${tc.text}`);
    }
  }
  if (scene && handles) {
    // A device-pixel-ratio change (zoom, another screen, emulation) resizes the buffer.
    if (window.devicePixelRatio !== lastRatio) {
      lastRatio = window.devicePixelRatio;
      resizeView?.();
    }
    handles.update();
    scene.render();
  }
  if (retraced) frameMs[frameCount++ % frameMs.length] = performance.now() - t0;
}

// ---- the 3D view (three.js loads with it) ----------------------------------

let embedScale = 1;

async function startScene(): Promise<void> {
  const [{ SceneView }, { Handles }] = await Promise.all([import('./scene/view'), import('./scene/handles')]);
  try {
    scene = new SceneView(viewEl);
  } catch (err) {
    viewMsg.classList.remove('hidden');
    setText(
      viewMsg,
      `The 3D view needs WebGL, which this browser did not provide (${String((err as Error)?.message ?? err)}). The panels still work.`,
    );
    return;
  }
  const view = scene;
  // WebGL context loss (a GPU reset, too many contexts): three.js stops
  // drawing until the browser restores the context; the panels stay live.
  view.canvas.addEventListener('webglcontextlost', (ev) => {
    ev.preventDefault();
    viewMsg.classList.remove('hidden');
    setText(
      viewMsg,
      'The 3D view lost its WebGL context; it comes back when the browser restores it. The numbers stay live.',
    );
  });
  view.canvas.addEventListener('webglcontextrestored', () => {
    viewMsg.classList.add('hidden');
    schedule(true);
  });
  handles = new Handles(view, state, {
    onMove: (key, p) => {
      moveHandle(key, p.x, p.y, p.z);
      schedule(true);
    },
    onDragStart: () => schedule(false),
    onDragEnd: () => {
      schedule(true);
      writeHash();
    },
    onHover: () => schedule(false),
  });
  if (focusedHandle) handles.hover = focusedHandle as HandleKey;
  view.controls.addEventListener('change', () => schedule(true));
  let framed = false;
  const resize = () => {
    const r = viewEl.getBoundingClientRect();
    // CSS px as laid out (offsetWidth ignores transforms) against px on screen (the rect includes them).
    const cssW = viewEl.offsetWidth || r.width;
    const onScreen = r.width / (cssW || 1);
    view.resize(
      Math.max(1, Math.floor(cssW)),
      Math.max(1, Math.floor(viewEl.offsetHeight || r.height)),
      (window.devicePixelRatio || 1) * onScreen * embedScale,
    );
    // Frame the scene once the view has its size (until the user moves the camera).
    if (!framed) view.frame(state);
    schedule(true);
  };
  view.controls.addEventListener('start', () => (framed = true));
  resizeView = resize;
  // Some ratio changes fire no event at all (emulation, some zoom paths): a
  // once-a-second look at devicePixelRatio catches them (tick resizes).
  setInterval(() => {
    if (window.devicePixelRatio !== lastRatio) schedule(false);
  }, 1000);
  new ResizeObserver(resize).observe(viewEl);
  // A slide deck that scales its iframes tells us by how much, so the canvas
  // is drawn at its on-screen resolution: postMessage({ raylab: 'scale', scale }).
  window.addEventListener('message', (ev) => {
    const m = ev.data as { raylab?: string; scale?: number } | null;
    if (m && m.raylab === 'scale' && typeof m.scale === 'number' && m.scale > 0 && m.scale < 10) {
      embedScale = m.scale;
      resize();
    }
  });
  // Device-pixel-ratio changes (zoom, moving to another screen) resize the buffer.
  const watchRatio = () => {
    const mq = window.matchMedia?.(`(resolution: ${window.devicePixelRatio}dppx)`);
    mq?.addEventListener?.(
      'change',
      () => {
        resize();
        watchRatio();
      },
      { once: true },
    );
  };
  watchRatio();
  resize();
  applyTheme();
}

/** A handle's new world position, written to the state. */
function moveHandle(key: HandleKey, x: number, y: number, z: number): void {
  switch (key) {
    case 'e':
      state.e.x = x;
      state.e.y = y;
      state.e.z = z;
      break;
    case 'dTip': {
      // d = tip − e; never the zero vector.
      const dx = x - state.e.x,
        dy = y - state.e.y,
        dz = z - state.e.z;
      if (dx === 0 && dy === 0 && dz === 0) return;
      state.d.x = dx;
      state.d.y = dy;
      state.d.z = dz;
      break;
    }
    case 'center':
      state.center.x = x;
      state.center.y = y;
      state.center.z = z;
      break;
    case 'radius': {
      let R = Math.hypot(x - state.center.x, y - state.center.y, z - state.center.z);
      if (state.snap > 0) R = Math.max(state.snap, Number((Math.round(R / state.snap) * state.snap).toFixed(10)));
      if (R > 0) state.radius = R;
      break;
    }
    default:
      state[key].x = x;
      state[key].y = y;
      state[key].z = z;
  }
}

// A small API for the browser tests and for lecturers at the console.
declare global {
  interface Window {
    raylab: unknown;
  }
}
window.raylab = {
  state,
  schedule,
  traces: () => ({ sphereTrace, sphereExact, triTrace, triCramer, triExact }),
  /** A handle's position in client (page) pixels, or null before the 3D view is up. */
  handleScreen: (key: HandleKey) => {
    if (!handles || !scene) return null;
    const p = handles.screenPosition(key);
    const r = scene.canvas.getBoundingClientRect();
    const k = r.width / scene.width;
    return { x: r.left + p.x * k, y: r.top + p.y * k };
  },
  camera: () => (scene ? scene.camera.position.toArray() : null),
  /** three.js's resource counts (constant over a session: objects are created once). */
  renderInfo: () =>
    scene
      ? {
          geometries: scene.renderer.info.memory.geometries,
          textures: scene.renderer.info.memory.textures,
          programs: scene.renderer.info.programs?.length ?? 0,
        }
      : null,
  frameTimes: () => Array.from(frameMs.subarray(0, Math.min(frameCount, frameMs.length))),
  resetFrameTimes: () => {
    frameCount = 0;
  },
  ready: false as boolean,
  /** performance.now() when the first frame with the 3D view had rendered. */
  readyAt: NaN,
};

applyTheme();
tick();
startScene().then(() => {
  schedule(true);
  // Ready once the first full frame with the 3D view has run.
  requestAnimationFrame(() => {
    const api = window.raylab as { ready: boolean; readyAt: number };
    api.readyAt = performance.now();
    api.ready = true;
  });
});
