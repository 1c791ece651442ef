// The 3D view's labels, laid out in screen space on every frame so that no
// two overlap and none covers a handle, a hit mark, the legend or an inset
// (issue 10: t₀, t₁ and t piled into one heap in large type). Each label has
// an anchor (a projected point); it is placed at the first free spot of a
// fixed list of candidates around its anchor — rings of growing radius, eight
// directions each, the right-hand side first — trying the spot it had on the
// previous frame first, so labels do not hop while a handle is dragged. A
// label placed beyond the first ring gets a leader line to its anchor.
//
// Everything is allocated once: the labels' numbers live in typed arrays, the
// DOM elements and leader lines are made in the constructor, and a frame only
// writes a transform when a label's pixel position changed.

/** Candidate distances from the anchor to the label's near edge, in CSS px. */
const RINGS = [6, 16, 30, 48, 72, 104, 144, 196];
/** Candidate directions (unit-ish): E, NE, SE, N, S, W, NW, SW. */
const DIRS_X = [1, 0.7071, 0.7071, 0, 0, -1, -0.7071, -0.7071];
const DIRS_Y = [0, -0.7071, 0.7071, -1, 1, 0, -0.7071, 0.7071];
const CANDIDATES = RINGS.length * DIRS_X.length;
/** Labels closer than this (px) count as touching: a gap a reader can see. */
const GAP = 2;

const SVG = 'http://www.w3.org/2000/svg';

export interface LabelSpec {
  /** Its text (hit labels change theirs with setText). */
  text: string;
  /** CSS classes besides 'label'. */
  cls: string;
}

/** A rectangle in CSS px relative to the view: x, y, width, height. */
export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

export class LabelLayer {
  /** The container (absolutely positioned over the canvas). */
  readonly el: HTMLDivElement;
  readonly elements: HTMLDivElement[];
  private readonly svg: SVGSVGElement;
  private readonly leaders: SVGLineElement[];
  private readonly n: number;
  // Per label: anchor, size, placement, state.
  private readonly ax: Float64Array;
  private readonly ay: Float64Array;
  private readonly w: Float64Array;
  private readonly h: Float64Array;
  private readonly px: Float64Array;
  private readonly py: Float64Array;
  private readonly shownX: Float64Array;
  private readonly shownY: Float64Array;
  private readonly wanted: Uint8Array;
  private readonly shown: Uint8Array;
  private readonly pass: Uint8Array;
  private readonly prev: Int16Array;
  private readonly led: Uint8Array;
  /** Sizes are measured again (offsetWidth forces a layout) only when a text or the type size changed. */
  private readonly stale: Uint8Array;
  // Obstacles: discs (handles, hit marks) and rectangles (legend, insets), each for one pass or all (255).
  private readonly discX = new Float64Array(32);
  private readonly discY = new Float64Array(32);
  private readonly discR = new Float64Array(32);
  private discs = 0;
  private readonly rects = new Float64Array(4 * 8);
  private readonly rectPass = new Uint8Array(8);
  private nRects = 0;
  /** Each pass's drawing area (labels stay inside it): x, y, w, h. */
  private readonly bounds = new Float64Array(4 * 4);
  /** The order labels are placed in (first placed wins its spot). */
  private readonly order: number[] = [];

  constructor(specs: LabelSpec[]) {
    this.n = specs.length;
    const n = this.n;
    this.ax = new Float64Array(n);
    this.ay = new Float64Array(n);
    this.w = new Float64Array(n);
    this.h = new Float64Array(n);
    this.px = new Float64Array(n);
    this.py = new Float64Array(n);
    this.shownX = new Float64Array(n).fill(NaN);
    this.shownY = new Float64Array(n).fill(NaN);
    this.wanted = new Uint8Array(n);
    this.shown = new Uint8Array(n);
    this.pass = new Uint8Array(n);
    this.prev = new Int16Array(n).fill(-1);
    this.led = new Uint8Array(n);
    this.stale = new Uint8Array(n).fill(1);
    for (let i = 0; i < n; i++) this.order.push(i);
    this.el = document.createElement('div');
    this.el.className = 'labels';
    this.svg = document.createElementNS(SVG, 'svg');
    this.svg.setAttribute('class', 'leaders');
    this.svg.setAttribute('aria-hidden', 'true');
    this.el.append(this.svg);
    this.elements = specs.map((s) => {
      const div = document.createElement('div');
      div.className = `label ${s.cls}`;
      div.textContent = s.text;
      div.style.display = 'none';
      this.el.append(div);
      return div;
    });
    this.leaders = specs.map((s) => {
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('class', `leader ${s.cls}`);
      line.style.display = 'none';
      this.svg.append(line);
      return line;
    });
  }

  /** Label i's text (measured again on the next layout when it changed). */
  setText(i: number, text: string): void {
    const el = this.elements[i];
    if (el.textContent === text) return;
    el.textContent = text;
    this.stale[i] = 1;
  }

  /** The type size may have changed (projector mode, embed, a resize): measure every label again. */
  remeasure(): void {
    this.stale.fill(1);
  }

  /** Places labels in this order (earlier ones keep the spot nearest their anchor). */
  setOrder(order: readonly number[]): void {
    for (let i = 0; i < this.n; i++) this.order[i] = order[i];
  }

  /** Starts a frame: no anchors, no obstacles. */
  begin(): void {
    this.wanted.fill(0);
    this.discs = 0;
    this.nRects = 0;
  }

  /** Pass p draws into (x, y, w, h) of the view; its labels stay inside. */
  setBounds(p: number, x: number, y: number, w: number, h: number): void {
    const b = this.bounds;
    b[4 * p] = x;
    b[4 * p + 1] = y;
    b[4 * p + 2] = w;
    b[4 * p + 3] = h;
  }

  /** Label i shows this frame, in pass p, anchored at (x, y). */
  anchor(i: number, p: number, x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    this.wanted[i] = 1;
    this.pass[i] = p;
    this.ax[i] = x;
    this.ay[i] = y;
  }

  /** A disc no label may cover (a handle, a hit mark). */
  disc(x: number, y: number, r: number): void {
    if (this.discs >= this.discX.length || !Number.isFinite(x) || !Number.isFinite(y)) return;
    this.discX[this.discs] = x;
    this.discY[this.discs] = y;
    this.discR[this.discs] = r;
    this.discs++;
  }

  /** A rectangle no label of pass p (255: of any pass) may cover (the legend, an inset). */
  rect(x: number, y: number, w: number, h: number, p = 255): void {
    if (this.nRects >= this.rectPass.length) return;
    const k = 4 * this.nRects;
    this.rects[k] = x;
    this.rects[k + 1] = y;
    this.rects[k + 2] = w;
    this.rects[k + 3] = h;
    this.rectPass[this.nRects++] = p;
  }

  /** Lays the labels out and writes their positions and leader lines. */
  layout(): void {
    const n = this.n;
    // Sizes: one layout read for every label whose text or type changed.
    for (let i = 0; i < n; i++) {
      const el = this.elements[i];
      const want = this.wanted[i] === 1;
      if (want !== (this.shown[i] === 1)) {
        el.style.display = want ? '' : 'none';
        this.shown[i] = want ? 1 : 0;
        if (want) this.stale[i] = 1;
        if (!want) {
          this.leaders[i].style.display = 'none';
          this.led[i] = 0;
          this.prev[i] = -1;
        }
      }
    }
    for (let i = 0; i < n; i++) {
      if (!this.wanted[i] || !this.stale[i]) continue;
      this.w[i] = this.elements[i].offsetWidth;
      this.h[i] = this.elements[i].offsetHeight;
      this.stale[i] = 0;
    }
    for (let k = 0; k < n; k++) {
      const i = this.order[k];
      if (this.wanted[i]) this.place(i, k);
    }
    for (let i = 0; i < n; i++) if (this.wanted[i]) this.write(i);
  }

  /** Where label i's candidate c would sit: writes its top-left to px/py[i]. */
  private candidate(i: number, c: number): void {
    const r = RINGS[(c / DIRS_X.length) | 0];
    const dx = DIRS_X[c % DIRS_X.length];
    const dy = DIRS_Y[c % DIRS_X.length];
    const w = this.w[i],
      h = this.h[i];
    // The rect's centre sits r beyond its half-extent along the direction.
    const cx = this.ax[i] + dx * (r + w / 2);
    const cy = this.ay[i] + dy * (r + h / 2);
    this.px[i] = cx - w / 2;
    this.py[i] = cy - h / 2;
  }

  /** How badly label i at its current px/py overlaps what is placed (0: a free spot). */
  private cost(i: number, placedBefore: number): number {
    const x = this.px[i],
      y = this.py[i],
      w = this.w[i],
      h = this.h[i];
    const p = this.pass[i];
    const b = 4 * p;
    let cost = 0;
    // Outside its pass's area.
    const bx = this.bounds[b],
      by = this.bounds[b + 1],
      bw = this.bounds[b + 2],
      bh = this.bounds[b + 3];
    const out =
      Math.max(0, bx - x) + Math.max(0, x + w - (bx + bw)) + Math.max(0, by - y) + Math.max(0, y + h - (by + bh));
    cost += out * 1000;
    // Labels placed before it.
    for (let k = 0; k < placedBefore; k++) {
      const j = this.order[k];
      if (!this.wanted[j]) continue;
      cost += overlap(x, y, w, h, this.px[j] - GAP, this.py[j] - GAP, this.w[j] + 2 * GAP, this.h[j] + 2 * GAP);
    }
    // Discs: the handles and hit marks.
    for (let k = 0; k < this.discs; k++) {
      const qx = Math.max(x, Math.min(this.discX[k], x + w));
      const qy = Math.max(y, Math.min(this.discY[k], y + h));
      const dx = qx - this.discX[k],
        dy = qy - this.discY[k];
      const r = this.discR[k];
      if (dx * dx + dy * dy < r * r) cost += r * r - (dx * dx + dy * dy) + 1;
    }
    // Rectangles (the legend, an inset) of this pass or of all.
    for (let k = 0; k < this.nRects; k++) {
      const rp = this.rectPass[k];
      if (rp !== 255 && rp !== p) continue;
      const q = 4 * k;
      cost += overlap(x, y, w, h, this.rects[q], this.rects[q + 1], this.rects[q + 2], this.rects[q + 3]);
    }
    return cost;
  }

  /**
   * Label i (the k-th placed): the first free candidate, nearest ring first;
   * its previous spot wins over any other on the same or a farther ring, so
   * a label does not hop between equally good spots. With no free spot, the
   * least bad one.
   */
  private place(i: number, k: number): void {
    const dirs = DIRS_X.length;
    const prev = this.prev[i];
    const prevRing = prev >= 0 ? (prev / dirs) | 0 : RINGS.length;
    let best = -1,
      bestCost = Infinity;
    if (prev >= 0) {
      this.candidate(i, prev);
      best = prev;
      bestCost = this.cost(i, k);
    }
    for (let c = 0; c < CANDIDATES; c++) {
      if (bestCost === 0 && ((c / dirs) | 0) >= prevRing) break;
      if (c === prev) continue;
      this.candidate(i, c);
      const cost = this.cost(i, k);
      if (cost < bestCost || (cost === 0 && best === prev)) {
        bestCost = cost;
        best = c;
        if (cost === 0) break;
      }
    }
    this.prev[i] = best;
    this.candidate(i, best);
    this.led[i] = best >= 2 * dirs ? 1 : 0;
  }

  /** Writes label i's transform and leader line (only what changed). */
  private write(i: number): void {
    const x = Math.round(this.px[i]),
      y = Math.round(this.py[i]);
    const el = this.elements[i];
    if (x !== this.shownX[i] || y !== this.shownY[i]) {
      this.shownX[i] = x;
      this.shownY[i] = y;
      el.style.transform = `translate(${x}px, ${y}px)`;
    }
    const line = this.leaders[i];
    if (!this.led[i]) {
      if (line.style.display !== 'none') line.style.display = 'none';
      return;
    }
    if (line.style.display === 'none') line.style.display = '';
    // From the anchor to the nearest point of the label's box.
    const qx = Math.max(x, Math.min(this.ax[i], x + this.w[i]));
    const qy = Math.max(y, Math.min(this.ay[i], y + this.h[i]));
    setNumber(line, 'x1', this.ax[i]);
    setNumber(line, 'y1', this.ay[i]);
    setNumber(line, 'x2', qx);
    setNumber(line, 'y2', qy);
  }

  /** The shown labels' boxes and leader lines, for the PNG export. */
  forEachShown(fn: (el: HTMLElement, leader: Rect | null) => void): void {
    for (let i = 0; i < this.n; i++) {
      if (!this.wanted[i]) continue;
      const x = this.shownX[i],
        y = this.shownY[i];
      if (!this.led[i]) fn(this.elements[i], null);
      else {
        const qx = Math.max(x, Math.min(this.ax[i], x + this.w[i]));
        const qy = Math.max(y, Math.min(this.ay[i], y + this.h[i]));
        fn(this.elements[i], { x: this.ax[i], y: this.ay[i], w: qx - this.ax[i], h: qy - this.ay[i] });
      }
    }
  }
}

/** Overlap area of two rectangles (0 when apart). */
function overlap(x: number, y: number, w: number, h: number, X: number, Y: number, W: number, H: number): number {
  const ox = Math.min(x + w, X + W) - Math.max(x, X);
  const oy = Math.min(y + h, Y + H) - Math.max(y, Y);
  return ox > 0 && oy > 0 ? ox * oy + 1 : 0;
}

/** Sets a numeric SVG attribute when its rounded value changed. */
function setNumber(el: Element, name: string, v: number): void {
  const s = String(Math.round(v * 2) / 2);
  if (el.getAttribute(name) !== s) el.setAttribute(name, s);
}
