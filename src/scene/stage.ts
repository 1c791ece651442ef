// The 3D view on the page: the SceneView and its drag handles, mounted in
// their container, kept at the container's size and device-pixel ratio, and
// told about WebGL context loss. main.ts loads this module (and three.js with
// it) after the first paint of the panels.

import { HANDLE_KEYS, Handles, type HandleKey } from './handles';
import { SceneView } from './view';
import type { Model } from '../state/model';
import type { AppState } from '../state/state';

export interface StageHooks {
  /** Schedule a frame; `retrace` when the state changed or the camera moved (it places the R handle). */
  schedule(retrace: boolean): void;
  /** A drag ended: the state is final (write the URL). */
  dragEnded(): void;
}

export class Stage {
  readonly view: SceneView;
  readonly handles: Handles;
  /** Until the user moves the camera, each resize frames the scene anew. */
  private framed = false;
  /** Frame the camera on the next update (the model then holds the new framing). */
  private pendingFrame = true;
  /** The type-size modes last seen (lecture, embed, step): a change makes the labels measure themselves again. */
  private lecture = false;
  private embed = false;
  private stepping = false;
  /** How much a slide deck scales this page (postMessage({ raylab: 'scale', scale })). */
  private embedScale = 1;

  private constructor(
    private readonly container: HTMLElement,
    private readonly message: HTMLElement,
    state: AppState,
    hooks: StageHooks,
  ) {
    const view = (this.view = new SceneView(container));
    // WebGL context loss (a GPU reset, too many contexts): three.js stops
    // drawing until the browser restores the context; the panels stay live.
    view.canvas.addEventListener('webglcontextlost', (ev) => {
      ev.preventDefault();
      this.say(
        'The 3D view lost its WebGL context; it comes back when the browser restores it. The numbers stay live.',
      );
    });
    view.canvas.addEventListener('webglcontextrestored', () => {
      message.classList.add('hidden');
      hooks.schedule(true);
    });
    this.handles = new Handles(view, state, {
      onMove: () => hooks.schedule(true),
      onDragStart: () => hooks.schedule(false),
      onDragEnd: () => {
        hooks.schedule(true);
        hooks.dragEnded();
      },
      onHover: () => hooks.schedule(false),
    });
    view.beforePass = (cam, heightPx) => this.handles.sizeFor(cam, heightPx);
    view.handleObstacles = (labels) => this.handles.addObstacles(labels);
    view.controls.addEventListener('change', () => hooks.schedule(true));
    view.controls.addEventListener('start', () => (this.framed = true));
    const resize = () => {
      this.resize();
      hooks.schedule(true);
    };
    new ResizeObserver(resize).observe(container);
    // The one device-pixel-ratio watcher (zoom, another screen, emulation): a
    // look at devicePixelRatio twice a second. Some ratio changes fire no event
    // at all — neither a resize, a media query nor a ResizeObserver fires when
    // only the ratio is emulated (tests/e2e/reliability.test.ts) — so a poll is
    // the one watcher that sees them all; reading a number costs nothing.
    let ratio = window.devicePixelRatio;
    setInterval(() => {
      if (window.devicePixelRatio === ratio) return;
      ratio = window.devicePixelRatio;
      resize();
    }, 500);
    // A slide deck that scales its iframes tells us by how much, so the canvas
    // is drawn at its on-screen resolution.
    window.addEventListener('message', (ev) => {
      const m = ev.data as { raylab?: string; scale?: number } | null;
      if (m && m.raylab === 'scale' && typeof m.scale === 'number' && m.scale > 0 && m.scale < 10) {
        this.embedScale = m.scale;
        resize();
      }
    });
    this.resize();
  }

  /** The stage in `container`, or null (with the reason in `message`) when this browser gives no WebGL. */
  static mount(container: HTMLElement, message: HTMLElement, state: AppState, hooks: StageHooks): Stage | null {
    try {
      return new Stage(container, message, state, hooks);
    } catch (err) {
      message.classList.remove('hidden');
      message.textContent = `The 3D view needs WebGL, which this browser did not provide (${String((err as Error)?.message ?? err)}). The panels still work.`;
      return null;
    }
  }

  private say(text: string): void {
    this.message.classList.remove('hidden');
    this.message.textContent = text;
  }

  private resize(): void {
    const el = this.container;
    const r = el.getBoundingClientRect();
    // CSS px as laid out (offsetWidth ignores transforms) against px on screen (the rect includes them).
    const cssW = el.offsetWidth || r.width;
    const onScreen = r.width / (cssW || 1);
    this.view.resize(
      Math.max(1, Math.floor(cssW)),
      Math.max(1, Math.floor(el.offsetHeight || r.height)),
      (window.devicePixelRatio || 1) * onScreen * this.embedScale,
    );
    if (!this.framed) this.pendingFrame = true;
  }

  /** Points the camera at the scene on the next frame (after a preset or a new link), when the model has its framing. */
  frame(): void {
    this.pendingFrame = true;
  }

  update(model: Model): void {
    this.view.update(model);
    const s = model.state;
    if (s.lecture !== this.lecture || s.embed !== this.embed || s.step > 0 !== this.stepping) {
      this.lecture = s.lecture;
      this.embed = s.embed;
      this.stepping = s.step > 0;
      this.view.remeasure();
    }
    if (this.pendingFrame) {
      this.pendingFrame = false;
      this.handles.update();
      this.view.frame(model);
    }
  }

  render(): void {
    this.handles.update();
    this.view.render();
  }

  setDark(dark: boolean): void {
    this.view.setDark(dark);
  }

  /** Shows which handle a keyboard handle button has focused (null: none). */
  highlight(key: string | null): void {
    this.handles.hover = HANDLE_KEYS.find((k) => k === key) ?? null;
  }

  /** The figure as a PNG at twice its size, on the page's background. */
  snapshot(): Promise<Blob | null> {
    const bg = getComputedStyle(document.documentElement).getPropertyValue('--bg').trim() || '#ffffff';
    return this.view.snapshot(2, bg);
  }

  /** three.js's resource counts (constant over a session: objects are created once). */
  renderInfo(): { geometries: number; textures: number; programs: number } {
    const info = this.view.renderer.info;
    return { geometries: info.memory.geometries, textures: info.memory.textures, programs: info.programs?.length ?? 0 };
  }

  /** A handle's position in client (page) pixels. */
  handleScreen(key: HandleKey): { x: number; y: number } {
    const p = this.handles.screenPosition(key);
    const r = this.view.canvas.getBoundingClientRect();
    const k = r.width / this.view.width;
    return { x: r.left + p.x * k, y: r.top + p.y * k };
  }
}
