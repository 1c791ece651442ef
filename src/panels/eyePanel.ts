// "What the eye sees": the scene ray-cast from e, one ray per pixel, with the
// chosen methods and precision (src/eye/render.ts), rendered in a Web Worker
// (src/eye/worker.ts) so a drag never waits for it: the client keeps one
// request in flight and the newest waiting (src/eye/client.ts). The image is
// drawn pixel for pixel into a canvas of its own size and scaled by CSS with
// no smoothing; the explained ray's pixel gets a crosshair drawn over it (not
// into the pixels). A click or drag on the image points d through that pixel,
// keeping |d|, through the state like any other edit. The camera, the
// options and the pixel arithmetic come from src/eye/view.ts: this panel
// computes no geometry. Its settings are state keys (eye, eyeSize, fov,
// eyeAim, wrong, shadows), so a link restores them.

import { createCamera } from '../eye/camera';
import { ALPHA, BETA, GAMMA, SPHERE, WRONG, type RGB } from '../eye/palette';
import type { EyeClient } from '../eye/client';
import type { EyeRenderResult } from '../eye/protocol';
import type { EyeOptions } from '../eye/render';
import { aimAtPixel, eyeCamera, EYE_NOTE, EYE_SIZES, eyeOptions, pixelAt, pixelStep } from '../eye/view';
import type { Model } from '../state/model';
import { keySpec, setFromText, type AppState, type StateKey } from '../state/state';
import { h, setAttr, setText, toggleClass } from './dom';
import { formatNumber } from './format';
import { NumberSlot } from './number';
import type { PageContext, Panel } from './panel';
import { loadEyeWorker } from './workers';

const SVG = 'http://www.w3.org/2000/svg';
const svg = (tag: string, attrs: Record<string, string>) => {
  const el = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
  return el;
};

const AIM_LABELS: Record<string, string> = {
  middle: 'the middle of the scene',
  sphere: 'zoom onto the sphere',
  triangle: 'zoom onto the triangle',
};
const SHADOW_LABELS: Record<string, string> = {
  off: 'off',
  raw: 'from the hit point (tMin 0)',
  epsilon: 'from the hit point, tMin = ε',
  offset: 'offset by the error bound',
};

/** What eyeOptions changed, in words: one sentence per combination of its bits, made once. */
const NOTE_TEXT: string[] = [];
for (let bits = 0; bits < 16; bits++) {
  const parts: string[] = [];
  if (bits & (EYE_NOTE.sphereExact | EYE_NOTE.triangleExact))
    parts.push(
      `exact has no batch kernel, so the ${
        bits & EYE_NOTE.sphereExact && bits & EYE_NOTE.triangleExact
          ? 'sphere and the triangle are'
          : bits & EYE_NOTE.sphereExact
            ? 'sphere is'
            : 'triangle is'
      } cast with robust (exact’s verdicts)`,
    );
  if (bits & EYE_NOTE.float64) parts.push('robust has no float32 version, so the image is cast in float64');
  if (bits & EYE_NOTE.noZoom) parts.push('e is inside what the zoom would fit, so the field of view is the setting’s');
  NOTE_TEXT.push(parts.length ? `Note: ${parts.join('; ')}.` : '');
}

function setLine(l: SVGLineElement, x1: number, y1: number, x2: number, y2: number): void {
  l.x1.baseVal.value = x1;
  l.y1.baseVal.value = y1;
  l.x2.baseVal.value = x2;
  l.y2.baseVal.value = y2;
}

const rgb = (c: RGB) => `rgb(${c[0]}, ${c[1]}, ${c[2]})`;

/** A swatch and its words, for the legend; the colour set through CSSOM (the CSP allows no style attributes). */
function swatch(colour: RGB | 'acne', words: string): HTMLElement {
  const box = h('span', { class: `eye-swatch${colour === 'acne' ? ' acne' : ''}`, 'aria-hidden': 'true' });
  if (colour !== 'acne') box.style.background = rgb(colour);
  return h('span', { class: 'eye-key' }, box, words);
}

export class EyePanel implements Panel {
  readonly el: HTMLElement;
  private readonly body: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D | null;
  private imageData: ImageData | null = null;
  private readonly cross: SVGSVGElement;
  private readonly crossBox: SVGRectElement;
  /** The arms: left, right, up, down of the pixel. */
  private readonly arms: SVGLineElement[];
  private shownPixel = NaN;
  private readonly status: HTMLElement;
  private readonly note: HTMLElement;
  private readonly caption: HTMLElement;
  private readonly toggle: HTMLButtonElement;
  private readonly fovInput: HTMLInputElement;
  private readonly fovOut: HTMLElement;
  private readonly sizeButtons: HTMLButtonElement[] = [];
  private readonly aimSelect: HTMLSelectElement;
  private readonly shadowSelect: HTMLSelectElement;
  private readonly wrongBox: HTMLInputElement;
  private readonly renderMs = new NumberSlot('render-ms');
  private readonly wrongPx = new NumberSlot('wrong-pixels');
  private readonly acnePx = new NumberSlot('acne-pixels');

  private readonly options: EyeOptions = {};
  private readonly target = { x: 0, y: 0, z: 0 };
  private readonly middle = { x: 0, y: 0, z: 0 };
  private readonly cam = createCamera();
  private notes = -1;
  private client: EyeClient | null = null;
  private starting = false;
  private on = false;
  /** The options' flags per request id (id & 7): wrong pixels (1) and shadows (2) were asked for. */
  private readonly asked = new Uint8Array(8);
  private failure = '';
  private fallbackWhy = '';
  // The drag: the image's size on screen, read once when it starts.
  private dragging = false;
  private dragW = 1;
  private dragH = 1;
  private shownFov = NaN;

  constructor(private readonly page: PageContext) {
    this.toggle = h('button', { type: 'button', 'data-action': 'eye', 'aria-pressed': 'false' }, 'Show the image');
    this.toggle.addEventListener('click', () => this.set('eye', this.page.state.eye ? '0' : '1'));

    this.canvas = h('canvas', {
      class: 'eye-canvas',
      width: 256,
      height: 144,
      role: 'img',
      tabindex: 0,
      'aria-label': 'What the eye sees: not rendered yet',
      'aria-describedby': 'eye-keys',
    });
    this.ctx = this.canvas.getContext('2d');
    this.crossBox = svg('rect', { class: 'eye-cross-box', width: '1', height: '1' }) as SVGRectElement;
    this.arms = [0, 1, 2, 3].map(() => svg('line', { class: 'eye-cross-arms' }) as SVGLineElement);
    this.cross = svg('svg', {
      class: 'eye-cross hidden',
      viewBox: '0 0 256 144',
      preserveAspectRatio: 'none',
      'aria-hidden': 'true',
      'data-pixel': '-1',
    }) as SVGSVGElement;
    this.cross.append(...this.arms, this.crossBox);
    const frame = h('div', { class: 'eye-frame' }, this.canvas);
    frame.append(this.cross);
    this.canvas.addEventListener('pointerdown', (ev) => this.pointerDown(ev));
    this.canvas.addEventListener('pointermove', (ev) => this.dragging && this.aim(ev));
    this.canvas.addEventListener('pointerup', (ev) => this.pointerUp(ev));
    this.canvas.addEventListener('pointercancel', (ev) => this.pointerUp(ev));
    this.canvas.addEventListener('keydown', (ev) => this.key(ev));

    // The controls, each a state key checked by the schema (a control refuses what a link refuses).
    this.fovInput = h('input', {
      type: 'range',
      min: 5,
      max: 120,
      step: 1,
      'data-eye': 'fov',
      'aria-label': 'Field of view (degrees)',
    });
    this.fovInput.addEventListener('input', () => this.set('fov', this.fovInput.value, false));
    this.fovInput.addEventListener('change', () => this.set('fov', this.fovInput.value));
    this.fovOut = h('span', { class: 'num eye-fov' });
    const size = h('span', { class: 'seg', role: 'group', 'aria-label': 'Image size' });
    for (const w of EYE_SIZES) {
      const b = h('button', { type: 'button', 'data-eye-size': w, 'aria-pressed': 'false' }, `${w} × ${(w * 9) / 16}`);
      b.addEventListener('click', () => this.set('eyeSize', String(w)));
      this.sizeButtons.push(b);
      size.append(b);
    }
    this.aimSelect = this.select('eyeAim', AIM_LABELS, 'Aim');
    this.shadowSelect = this.select('shadows', SHADOW_LABELS, 'Shadows');
    this.wrongBox = h('input', { type: 'checkbox', 'data-eye': 'wrong' });
    this.wrongBox.addEventListener('change', () => this.set('wrong', this.wrongBox.checked ? '1' : '0'));

    this.status = h('p', { class: 'eye-status', role: 'status' });
    this.note = h('p', { class: 'hint eye-note' });
    this.caption = h('p', { class: 'eye-caption' });
    const item = (label: string, slot: NumberSlot) => h('span', { class: 'eye-count' }, `${label} `, slot.el);
    this.body = h(
      'div',
      { class: 'eye-body hidden' },
      frame,
      h(
        'p',
        { class: 'eye-legend' },
        swatch(SPHERE, 'sphere'),
        swatch(ALPHA, 'α'),
        swatch(BETA, 'β'),
        swatch(GAMMA, 'γ'),
        swatch(WRONG, 'wrong verdict'),
        swatch('acne', 'acne: self-shadowed'),
      ),
      h(
        'p',
        { class: 'eye-numbers' },
        item('wrong pixels', this.wrongPx),
        item('acne pixels', this.acnePx),
        item('render ms', this.renderMs),
      ),
      this.caption,
      this.status,
      this.note,
      h(
        'div',
        { class: 'eye-controls' },
        h('label', { class: 'eye-control' }, h('span', {}, 'Field of view '), this.fovInput, this.fovOut),
        h('div', { class: 'eye-control' }, h('span', {}, 'Size '), size),
        h('label', { class: 'eye-control' }, h('span', {}, 'Aim '), this.aimSelect),
        h('label', { class: 'eye-control' }, h('span', {}, 'Shadows '), this.shadowSelect),
        h('label', { class: 'eye-control eye-check' }, this.wrongBox, ' Wrong pixels (magenta: not robust’s verdict)'),
      ),
    );
    this.el = h(
      'section',
      {
        class: 'panel eye-panel',
        'data-panel': 'eye',
        'data-mode': 'off',
        'data-requested': '0',
        'data-drawn': '0',
        'aria-labelledby': 'eye-title',
      },
      h('h2', { id: 'eye-title' }, 'What the eye sees'),
      h(
        'p',
        { class: 'hint', id: 'eye-keys' },
        'One ray per pixel from e, cast against the sphere and the triangle with the chosen methods: the sphere lit by a point light, the triangle coloured by α, β, γ. The crosshair marks the explained ray; click or drag on the image to point d through a pixel (or the arrow keys on it: one pixel, ten with Shift).',
      ),
      this.toggle,
      this.body,
    );
  }

  private select(key: StateKey, labels: Record<string, string>, name: string): HTMLSelectElement {
    const k = keySpec(key);
    const s = h('select', { 'data-eye': key, 'aria-label': name });
    if (k.kind === 'choice') for (const o of k.options) s.append(h('option', { value: String(o) }, labels[String(o)]));
    s.addEventListener('change', () => this.set(key, s.value));
    return s;
  }

  /** Sets a key from a control through the schema's checks; `final` writes the URL. */
  private set(key: StateKey, text: string, final = true): void {
    if (setFromText(this.page.state, key, [text]) === '') this.page.changed(final);
  }

  update(model: Model): void {
    const s = model.state;
    this.showControls(s);
    const on = s.eye || s.view === 'eye';
    if (on !== this.on) {
      this.on = on;
      toggleClass(this.body, 'hidden', !on);
      setText(this.toggle, on ? 'Hide the image' : 'Show the image');
      setAttr(this.toggle, 'aria-pressed', String(on));
    }
    if (!on) return;
    const notes = eyeOptions(s, s, this.options, this.target);
    if (notes !== this.notes) {
      this.notes = notes;
      setText(this.note, NOTE_TEXT[notes]);
    }
    const fov = this.options.fovDeg!;
    if (fov !== this.shownFov) {
      this.shownFov = fov;
      setText(
        this.fovOut,
        `${formatNumber(fov, 3)}°${s.eyeAim === 'middle' || notes & EYE_NOTE.noZoom ? '' : ' (fitted)'}`,
      );
    }
    this.request();
  }

  /** The controls show the state (no events fired). */
  private showControls(s: AppState): void {
    if (Number(this.fovInput.value) !== s.fov && !this.fovInput.matches(':active')) this.fovInput.value = String(s.fov);
    this.fovInput.disabled = s.eyeAim !== 'middle';
    for (const b of this.sizeButtons)
      setAttr(b, 'aria-pressed', String(b.getAttribute('data-eye-size') === String(s.eyeSize)));
    if (this.aimSelect.value !== s.eyeAim) this.aimSelect.value = s.eyeAim;
    if (this.shadowSelect.value !== s.shadows) this.shadowSelect.value = s.shadows;
    this.wrongBox.checked = s.wrong;
  }

  private request(): void {
    if (this.client === null) {
      if (!this.starting) void this.start();
      return;
    }
    const id = this.client.request(this.page.state, this.options);
    this.asked[id & 7] = (this.options.wrongPixels ? 1 : 0) | (this.options.shadows !== 'off' ? 2 : 0);
    setAttr(this.el, 'data-requested', String(id));
  }

  /** Loads the client and the worker (on first use); the first request goes when they are in. */
  private async start(): Promise<void> {
    this.starting = true;
    setText(this.status, 'Starting the eye’s worker…');
    let create: typeof import('../eye/client').createEyeClient;
    try {
      create = (await import('../eye/client')).createEyeClient;
    } catch (err) {
      this.starting = false;
      this.fail(`The eye’s code did not load (${String((err as Error)?.message ?? err)}).`);
      return;
    }
    let Ctor: (new () => Worker) | null = null;
    let why = '';
    try {
      Ctor = (await loadEyeWorker()).default;
    } catch (err) {
      why = `the worker’s code did not load (${String((err as Error)?.message ?? err)})`;
    }
    this.client = create({
      createWorker: Ctor ? () => new Ctor() : undefined,
      onImage: (r) => this.draw(r),
      onError: (message) => this.fail(`The eye’s image failed: ${message}.`),
      onFallback: (reason) => this.fellBack(reason),
    });
    if (Ctor === null) this.fellBack(why);
    else if (this.client.mode === 'worker') setAttr(this.el, 'data-mode', 'worker');
    this.starting = false;
    if (!this.fallbackWhy) setText(this.status, '');
    this.request();
  }

  private fellBack(reason: string): void {
    this.fallbackWhy = reason;
    setAttr(this.el, 'data-mode', 'main-thread');
    setText(this.status, `Rendering on the main thread: ${reason}. A drag may wait for each image.`);
  }

  private fail(message: string): void {
    this.failure = message;
    setText(this.status, message);
    setAttr(this.el, 'data-failed', 'true');
  }

  /** Draws an image pixel for pixel, moves the crosshair, shows the counts; hands the buffer back. */
  private draw(r: EyeRenderResult): void {
    const { width: W, height: H } = r;
    if (this.canvas.width !== W || this.canvas.height !== H) {
      this.canvas.width = W;
      this.canvas.height = H;
      setAttr(this.cross, 'viewBox', `0 0 ${W} ${H}`);
      this.shownPixel = NaN;
    }
    if (this.ctx) {
      if (this.imageData === null || this.imageData.width !== W || this.imageData.height !== H)
        this.imageData = this.ctx.createImageData(W, H);
      this.imageData.data.set(new Uint8ClampedArray(r.pixels));
      this.ctx.putImageData(this.imageData, 0, 0);
    }
    this.client?.recycle(r.pixels);
    const p = r.explainedPixel;
    if (p !== this.shownPixel) this.moveCross(p, W, H);
    const asked = this.asked[r.id & 7];
    const c = r.counts;
    this.wrongPx.set(asked & 1 ? c.wrong : NaN, 6);
    this.acnePx.set(asked & 2 ? c.acne : NaN, 6);
    this.renderMs.set(r.renderMs, 3);
    setAttr(this.el, 'data-drawn', String(r.id));
    if (this.failure) {
      this.failure = '';
      this.el.removeAttribute('data-failed');
      setText(this.status, this.fallbackWhy ? `Rendering on the main thread: ${this.fallbackWhy}.` : '');
    }
    if (!this.dragging) {
      const o = this.options;
      setText(
        this.caption,
        `${o.show === 'triangle' ? '' : `○ ${o.sphereMethod}`}${o.show === 'both' ? ' + ' : ''}${o.show === 'sphere' ? '' : `△ ${o.triangleMethod}`}, ${o.precision} · ${W} × ${H} · ${c.sphere} sphere, ${c.triangle} triangle pixels${p < 0 ? ' · d points out of view' : ''}${c.sphere + c.triangle === 0 && this.page.state.eyeAim === 'middle' ? ' · nothing is as large as a pixel here: try Aim, zoom onto the sphere or the triangle' : ''}`,
      );
      setAttr(
        this.canvas,
        'aria-label',
        `What the eye sees, ${W} × ${H} pixels: ${c.sphere} show the sphere, ${c.triangle} the triangle, ${c.background} the background${asked & 1 ? `; ${c.wrong} wrong` : ''}${asked & 2 ? `; ${c.acne} acne` : ''}.`,
      );
    }
  }

  /** The crosshair on pixel p (hidden when p < 0), set through the SVG DOM's numbers: no strings per image. */
  private moveCross(p: number, W: number, H: number): void {
    this.shownPixel = p;
    toggleClass(this.cross, 'hidden', p < 0);
    setAttr(this.cross, 'data-pixel', String(p));
    if (p < 0) return;
    const col = p % W,
      row = (p - col) / W;
    this.crossBox.x.baseVal.value = col;
    this.crossBox.y.baseVal.value = row;
    // Arms from the image's edges to a pixel short of the box, so the pixel itself stays visible.
    const a = this.arms;
    setLine(a[0], 0, row + 0.5, col - 1, row + 0.5);
    setLine(a[1], col + 2, row + 0.5, W, row + 0.5);
    setLine(a[2], col + 0.5, 0, col + 0.5, row - 1);
    setLine(a[3], col + 0.5, row + 2, col + 0.5, H);
  }

  // ---- click or drag on the image: d through that pixel ---------------------

  private pointerDown(ev: PointerEvent): void {
    if (ev.button !== 0) return;
    ev.preventDefault();
    this.canvas.setPointerCapture(ev.pointerId);
    this.dragging = true;
    // The image's size on screen (its content box): read once per drag, not per move.
    this.dragW = this.canvas.clientWidth || 1;
    this.dragH = this.canvas.clientHeight || 1;
    this.aim(ev);
  }

  /** Points d through the pixel under the pointer; the frame follows (the URL when the drag ends). */
  private aim(ev: PointerEvent): void {
    const s = this.page.state;
    eyeOptions(s, s, this.options, this.target);
    const cam = eyeCamera(s, this.options, this.cam, this.middle);
    const p = pixelAt(cam, ev.offsetX / this.dragW, ev.offsetY / this.dragH);
    if (p >= 0 && aimAtPixel(cam, p, s.d)) this.page.changed(false);
  }

  /** Arrow keys on the image: d one pixel over (ten with Shift), the URL written per press. */
  private key(ev: KeyboardEvent): void {
    const step = ev.shiftKey ? 10 : 1;
    const cols = ev.key === 'ArrowLeft' ? -step : ev.key === 'ArrowRight' ? step : 0;
    const rows = ev.key === 'ArrowUp' ? -step : ev.key === 'ArrowDown' ? step : 0;
    if (cols === 0 && rows === 0) return;
    ev.preventDefault();
    const s = this.page.state;
    eyeOptions(s, s, this.options, this.target);
    const cam = eyeCamera(s, this.options, this.cam, this.middle);
    if (aimAtPixel(cam, pixelStep(cam, s.d, cols, rows), s.d)) this.page.changed(true);
  }

  private pointerUp(ev: PointerEvent): void {
    if (!this.dragging) return;
    this.dragging = false;
    if (this.canvas.hasPointerCapture(ev.pointerId)) this.canvas.releasePointerCapture(ev.pointerId);
    this.page.changed(true);
  }
}
