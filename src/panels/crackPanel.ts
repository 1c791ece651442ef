// The crack view: a small closed mesh rendered by casting a grid of rays with
// the chosen method, in the benchmark's worker (src/bench/cracks.ts), zoomed
// onto a shared vertex or edge until a pixel is a fraction of an ulp. Red
// pixels: the method misses every triangle where exact arithmetic hits one.

import { CRACK, FALSE_HIT, type CrackImage } from '../bench/crackImage';
import { methodsOf } from '../math';
import { h, setText } from './dom';
import type { Panel } from './panel';
import { loadBenchWorker, startWorker } from './workers';

/** Face colours (Okabe–Ito, red left out: red is a crack). */
const FACES = [
  [0, 114, 178],
  [0, 158, 115],
  [86, 180, 233],
  [230, 159, 0],
  [204, 121, 167],
  [240, 228, 66],
  [153, 153, 153],
  [0, 96, 96],
  [190, 150, 110],
];
const CRACK_RGB = [230, 0, 0];
const FALSE_RGB = [0, 0, 0];
const BACK_RGB = [250, 250, 250];

type Choice = [value: string, label: string];

const rgb = (c: number[]) => `rgb(${c[0]}, ${c[1]}, ${c[2]})`;

/** What every colour of the crack view means: each swatch carries its colour (data-rgb) for the tests. */
function legend(): HTMLElement {
  const swatch = (c: number[]) => h('span', { class: 'crack-swatch', 'data-rgb': c.join(','), 'aria-hidden': 'true' });
  const paint = (el: HTMLElement, c: number[]) => {
    el.style.background = rgb(c);
    return el;
  };
  const faces = h(
    'li',
    {},
    ...FACES.map((c) => paint(swatch(c), c)),
    ' a triangle of the mesh, one colour each (orange and yellow are faces too)',
  );
  return h(
    'ul',
    { class: 'crack-legend', 'aria-label': 'Colours of the crack view' },
    faces,
    h('li', {}, paint(swatch(CRACK_RGB), CRACK_RGB), ' red: a crack — the method misses, exact hits a triangle'),
    h('li', {}, paint(swatch(FALSE_RGB), FALSE_RGB), ' black: a false hit — the method hits, exact misses'),
    h('li', {}, paint(swatch(BACK_RGB), BACK_RGB), ' pale: no triangle there (exact agrees)'),
  );
}

function select(name: string, label: string, choices: Choice[], value: string): HTMLSelectElement {
  const s = h('select', { 'data-crack': name, 'aria-label': label });
  for (const [v, l] of choices) s.append(h('option', { value: v, selected: v === value }, l));
  return s;
}

export class CrackPanel implements Panel {
  readonly el: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly status: HTMLElement;
  private readonly castBtn: HTMLButtonElement;
  private readonly sel: Record<'mesh' | 'aim' | 'zoom' | 'method' | 'precision', HTMLSelectElement>;
  private worker: Worker | null = null;

  constructor() {
    this.sel = {
      mesh: select(
        'mesh',
        'Mesh',
        [
          ['fan', 'fan of 9 triangles'],
          ['icosphere', 'icosphere (80)'],
        ],
        'fan',
      ),
      aim: select(
        'aim',
        'Zoom onto',
        [
          ['vertex', 'a shared vertex'],
          ['edge', 'a shared edge'],
        ],
        'vertex',
      ),
      zoom: select(
        'zoom',
        'Pixel size',
        [
          ['0.25', '¼ ulp per pixel'],
          ['1', '1 ulp per pixel'],
          ['4', '4 ulps per pixel'],
        ],
        '0.25',
      ),
      method: select(
        'method',
        'Method',
        // Every triangle method with a batch kernel, from the registry (exact has none).
        methodsOf('triangle', { batch: true }).map((m): Choice => [m, m]),
        'moller-trumbore',
      ),
      precision: select(
        'precision',
        'Precision',
        [
          ['float32', 'float32'],
          ['float64', 'float64'],
        ],
        'float32',
      ),
    };
    this.castBtn = h('button', { type: 'button', 'data-action': 'cast-cracks' }, 'Cast rays');
    this.canvas = h('canvas', {
      class: 'crack-canvas',
      width: 128,
      height: 128,
      role: 'img',
      'aria-label': 'Crack view: not cast yet',
    });
    this.status = h('p', { class: 'hint', role: 'status', 'data-quantity': 'cracks', 'data-value': 'NaN' });
    this.castBtn.addEventListener('click', () => void this.cast());
    const row = (label: string, s: HTMLSelectElement) => h('label', { class: 'crack-choice' }, `${label} `, s);
    this.el = h(
      'section',
      { class: 'panel', 'data-panel': 'cracks', 'aria-labelledby': 'cracks-title' },
      h('h2', { id: 'cracks-title' }, 'Cracks'),
      h(
        'p',
        { class: 'hint' },
        'A closed mesh seen through a grid of parallel rays, zoomed onto a shared vertex or edge until one pixel is a fraction of an ulp of the rays’ origins. Colours: which triangle the method hit. Red: a crack — the method misses every triangle where exact arithmetic hits one. Black: a false hit.',
      ),
      h(
        'div',
        { class: 'crack-controls' },
        row('mesh', this.sel.mesh),
        row('at', this.sel.aim),
        row('pixel', this.sel.zoom),
        row('method', this.sel.method),
        row('precision', this.sel.precision),
        this.castBtn,
      ),
      this.canvas,
      legend(),
      this.status,
    );
  }

  /** Runs on demand (its button), not from the model. */
  update(): void {}

  private async cast(): Promise<void> {
    this.castBtn.disabled = true;
    setText(this.status, 'Casting…');
    this.status.setAttribute('data-value', 'NaN');
    if (this.worker === null) {
      this.worker = await startWorker(loadBenchWorker, {
        message: (data) => {
          const m = data as { type: 'cracks'; image: CrackImage } | { type: 'error'; message: string };
          this.castBtn.disabled = false;
          if (m.type === 'cracks') this.show(m.image);
          else setText(this.status, `The crack view failed: ${m.message}`);
        },
        fail: (why) => {
          // Whatever the cause (issue 10: never a silent hang), the panel says so; the next cast starts a new worker.
          setText(this.status, `The crack view could not run: ${why}.`);
          this.castBtn.disabled = false;
          this.worker = null;
        },
      });
      if (this.worker === null) return;
    }
    this.worker.postMessage({
      type: 'cracks',
      options: {
        mesh: this.sel.mesh.value,
        aim: this.sel.aim.value,
        ulpsPerPixel: Number(this.sel.zoom.value),
        method: this.sel.method.value,
        precision: this.sel.precision.value,
        size: 128,
      },
    });
  }

  private show(img: CrackImage): void {
    const { size, pixels } = img;
    this.canvas.width = size;
    this.canvas.height = size;
    const ctx = this.canvas.getContext('2d');
    if (ctx) {
      const data = ctx.createImageData(size, size);
      for (let i = 0; i < pixels.length; i++) {
        const p = pixels[i];
        const rgb =
          p === CRACK ? CRACK_RGB : p === FALSE_HIT ? FALSE_RGB : p === 0 ? BACK_RGB : FACES[(p - 1) % FACES.length];
        data.data[4 * i] = rgb[0];
        data.data[4 * i + 1] = rgb[1];
        data.data[4 * i + 2] = rgb[2];
        data.data[4 * i + 3] = 255;
      }
      ctx.putImageData(data, 0, 0);
    }
    const what = `${this.sel.method.value} ${this.sel.precision.value}`;
    const text = `${what}: ${img.cracks} crack pixel${img.cracks === 1 ? '' : 's'} (red) and ${img.falseHits} false hit${img.falseHits === 1 ? '' : 's'} among ${img.referenceHits} pixels on the mesh; window ${(2 * img.halfWidth).toExponential(2)} wide around (${img.aimPoint.map((x) => x.toFixed(3)).join(', ')}).`;
    setText(this.status, text);
    this.status.setAttribute('data-value', String(img.cracks));
    this.canvas.setAttribute('aria-label', `Crack view, ${text}`);
  }
}
