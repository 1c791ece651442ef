// The worker's side of the protocol (protocol.ts), apart from `self` so that
// node tests drive it directly: requests are kept, newest first wins, and one
// render runs per scheduled turn. Messages that arrive while a render runs
// queue up as tasks; the render of the newest is scheduled behind them
// (setTimeout), so a drag that sent ten requests meanwhile costs one render.

import type { EyeRenderRequest, EyeWorkerReply } from './protocol';
import { DEFAULT_HEIGHT, DEFAULT_WIDTH } from './camera';
import { createEyeImage, createEyeScratch, renderEye } from './render';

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
