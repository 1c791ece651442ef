// The worker's side of the protocol (protocol.ts), apart from `self` so that
// node tests drive it directly: requests are kept, newest first wins, and one
// render runs per scheduled turn. Messages that arrive while a render runs
// queue up as tasks; the render of the newest is scheduled behind them
// (setTimeout), so a drag that sent ten requests meanwhile costs one render.
// After its first image the worker warms up, while idle, the settings a
// lecturer switches to (float32, shadows, wrong pixels, robust), one small
// render per turn, so the first image after a switch is not a cold one.

import type { EyeRenderRequest, EyeWorkerReply } from './protocol';
import { DEFAULT_HEIGHT, DEFAULT_WIDTH } from './camera';
import { createEyeImage, createEyeScratch, renderEye, type EyeOptions } from './render';

/**
 * The warm-up renders: small (a ninth of the default image's pixels), each a
 * path the default image does not take. A fresh worker's first float32 image
 * took ~300 ms in Chromium, its first float64 one ~180 ms, while warm ones take
 * a few ms (tests/e2e/eye.test.ts prints the figures): the cost is V8 compiling
 * each path on first use, which a small image pays as well as a large one.
 */
const WARM_SETTINGS: EyeOptions[] = [
  { precision: 'float32' },
  { shadows: 'offset' },
  { precision: 'float32', shadows: 'offset' },
  { wrongPixels: true },
  { sphereMethod: 'robust', triangleMethod: 'robust' },
  { sphereMethod: 'textbook', triangleMethod: 'moller-trumbore', precision: 'float32', shadows: 'raw' },
];
export const WARM_UPS: readonly EyeOptions[] = WARM_SETTINGS.map((o) => ({ ...o, width: 85, height: 48 }));

export type Post = (message: EyeWorkerReply, transfer: Transferable[]) => void;

export interface EyeServer {
  /** Handles one message from the main thread. */
  onMessage(message: unknown): void;
}

const isRequest = (m: unknown): m is EyeRenderRequest =>
  typeof m === 'object' && m !== null && (m as { type?: unknown }).type === 'render';

export function createEyeServer(
  post: Post,
  schedule: (run: () => void) => void = (run) => setTimeout(run, 0),
  now: () => number = () => performance.now(),
): EyeServer {
  const image = createEyeImage();
  const scratch = createEyeScratch();
  let pending: EyeRenderRequest | null = null;
  let scheduled = false;
  // The warm-ups: drawn into an image of their own, with the last request's scene.
  const warmImage = createEyeImage();
  let last: EyeRenderRequest | null = null;
  let warmNext = 0;
  let warmScheduled = false;

  function scheduleWarm(): void {
    if (warmScheduled || warmNext >= WARM_UPS.length) return;
    warmScheduled = true;
    schedule(warm);
  }

  function warm(): void {
    warmScheduled = false;
    // A request waiting goes first; run() schedules the rest of the warm-ups after it.
    if (pending !== null || last === null || warmNext >= WARM_UPS.length) return;
    try {
      renderEye(last.scene, WARM_UPS[warmNext], warmImage, scratch);
    } catch {
      // The scene is the last request's, which rendered: a warm-up cannot fail on it; if it did, it is only skipped.
    }
    warmNext++;
    scheduleWarm();
  }

  function run(): void {
    scheduled = false;
    const req = pending;
    pending = null;
    if (req === null) return;
    try {
      const n = 4 * (req.options.width ?? DEFAULT_WIDTH) * (req.options.height ?? DEFAULT_HEIGHT);
      // Draw into the returned buffer when it fits (renderEye keeps pixels of the right length).
      if (req.pixels !== undefined && req.pixels.byteLength === n) image.pixels = new Uint8ClampedArray(req.pixels);
      const t0 = now();
      renderEye(req.scene, req.options, image, scratch);
      const renderMs = now() - t0;
      const pixels = image.pixels.buffer as ArrayBuffer;
      post(
        {
          type: 'image',
          id: req.id,
          width: image.width,
          height: image.height,
          pixels,
          counts: { ...image.counts },
          explainedPixel: image.explainedPixel,
          light: { ...image.light },
          renderMs,
        },
        [pixels],
      );
      last = req;
      scheduleWarm();
    } catch (err) {
      post({ type: 'error', id: req.id, message: String((err as Error)?.message ?? err) }, []);
    }
  }

  return {
    onMessage(message: unknown): void {
      if (!isRequest(message)) return;
      if (pending !== null) {
        // Superseded before it was rendered: say so, and hand its buffer back.
        const old = pending;
        post({ type: 'dropped', id: old.id, pixels: old.pixels }, old.pixels ? [old.pixels] : []);
      }
      pending = message;
      if (!scheduled) {
        scheduled = true;
        schedule(run);
      }
    },
  };
}
