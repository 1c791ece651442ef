// A small live plot of f(t) = At² + Bt + C: the parabola whose zeros are the
// roots, with the t ≥ 0 half shaded and the roots marked. One canvas, created
// once; draw() allocates nothing. The traced A, B, C, t0, t1 are all it uses.

import { h } from './dom';

const W = 320;
const H = 150;

export class QuadraticPlot {
  readonly canvas: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D | null;
  private lo = 0;
  private hi = 1;
  private fmin = 0;
  private fmax = 1;
  private A = 0;
  private B = 0;
  private C = 0;
  /** Foreground and axis colours, read from the page's CSS when its theme changes. */
  private fg = '#222';
  private muted = '#888';
  private theme: string | undefined = '';

  constructor() {
    this.canvas = h('canvas', {
      width: W * 2,
      height: H * 2,
      class: 'plot-canvas',
      role: 'img',
      'aria-label': 'Plot of f(t) = At² + Bt + C',
    });
    this.ctx = this.canvas.getContext('2d');
  }

  private f(t: number): number {
    return (this.A * t + this.B) * t + this.C;
  }
  private X(t: number): number {
    return ((t - this.lo) / (this.hi - this.lo)) * W;
  }
  private Y(y: number): number {
    return H - ((y - this.fmin) / (this.fmax - this.fmin)) * H;
  }

  private root(g: CanvasRenderingContext2D, t: number): void {
    if (!Number.isFinite(t)) return;
    g.beginPath();
    g.arc(this.X(t), this.Y(0), 4, 0, 2 * Math.PI);
    g.fill();
  }

  /** The theme's colours, read once per theme change (reading computed style costs a style pass). */
  private colors(): void {
    const theme = document.documentElement.dataset.theme;
    if (theme === this.theme) return;
    this.theme = theme;
    const cs = getComputedStyle(document.documentElement);
    this.fg = cs.getPropertyValue('--fg').trim() || '#222';
    this.muted = cs.getPropertyValue('--muted').trim() || '#888';
  }

  draw(A: number, B: number, C: number, t0: number, t1: number): void {
    const g = this.ctx;
    if (!g) return;
    this.colors();
    g.setTransform(2, 0, 0, 2, 0, 0);
    g.clearRect(0, 0, W, H);
    if (!(Number.isFinite(A) && Number.isFinite(B) && Number.isFinite(C) && A > 0)) return;
    this.A = A;
    this.B = B;
    this.C = C;
    // The t range: both roots (or the vertex) and 0, with a margin.
    const vertex = -B / (2 * A);
    let lo = Math.min(0, Number.isFinite(t0) ? t0 : vertex);
    let hi = Math.max(0, Number.isFinite(t1) ? t1 : vertex);
    const span = Math.max(hi - lo, 1);
    lo -= 0.25 * span;
    hi += 0.25 * span;
    this.lo = lo;
    this.hi = hi;
    const fv = this.f(Math.min(hi, Math.max(lo, vertex)));
    const fmin = Math.min(this.f(lo), this.f(hi), fv, 0);
    const fmax = Math.max(this.f(lo), this.f(hi), 0);
    const pad = 0.1 * (fmax - fmin || 1);
    this.fmin = fmin - pad;
    this.fmax = fmax + pad;
    const x0 = this.X(0),
      y0 = this.Y(0);
    g.fillStyle = 'rgba(86, 180, 233, 0.18)';
    g.fillRect(x0, 0, W - x0, H);
    g.strokeStyle = this.muted;
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(0, y0);
    g.lineTo(W, y0);
    g.moveTo(x0, 0);
    g.lineTo(x0, H);
    g.stroke();
    g.strokeStyle = '#0072b2';
    g.lineWidth = 2;
    g.beginPath();
    for (let i = 0; i <= 64; i++) {
      const t = lo + ((hi - lo) * i) / 64;
      if (i === 0) g.moveTo(this.X(t), this.Y(this.f(t)));
      else g.lineTo(this.X(t), this.Y(this.f(t)));
    }
    g.stroke();
    g.fillStyle = '#d55e00';
    this.root(g, t0);
    this.root(g, t1);
    g.fillStyle = this.fg;
    g.font = '12px system-ui, sans-serif';
    g.fillText('t', W - 10, y0 - 4);
    g.fillText('f(t)', x0 + 4, 12);
  }
}
