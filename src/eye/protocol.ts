// The eye worker's messages. The main thread asks for an image of a scene;
// the worker answers with its RGBA pixels (an ArrayBuffer, transferred, not
// copied), the counts and the time the render took. A buffer can travel back
// with the next request to be drawn into again, so steady dragging allocates
// no image per frame. At most one request is in flight from the client
// (client.ts); the worker also keeps only the newest of any that queue up
// (server.ts) and answers the others with 'dropped'. The worker says 'ready'
// once its script has run, so the page can tell a worker that never started
// (a blocked blob URL, a script error) from one that is busy (client.ts's watchdog).

import type { Vec3 } from '../math';
import type { EyeCounts, EyeOptions, EyeScene } from './render';

/**
 * How long a worker may take to say 'ready', and a render to be answered,
 * before the page says so: issue 10 asks that any worker failure show within
 * 5 s. A cold worker starts in well under a second; a render takes milliseconds.
 */
export const WORKER_TIMEOUT_MS = 5000;

/** main → worker: render this. */
export interface EyeRenderRequest {
  type: 'render';
  /** Increasing per request; the answer carries it back. */
  id: number;
  scene: EyeScene;
  options: EyeOptions;
  /** A pixel buffer from an earlier answer, returned to be drawn into again (transferred). */
  pixels?: ArrayBuffer;
}

/** worker → main: the image for request `id`. */
export interface EyeRenderResult {
  type: 'image';
  id: number;
  width: number;
  height: number;
  /** RGBA, width·height·4 bytes, row by row from the top left (transferred). */
  pixels: ArrayBuffer;
  counts: EyeCounts;
  /** The pixel the explained ray passes through, −1 when out of view. */
  explainedPixel: number;
  light: Vec3;
  /** Time spent in renderEye, in milliseconds (performance.now). */
  renderMs: number;
}

/** worker → main: request `id` was superseded by a newer one before it was rendered (its buffer, if any, comes back). */
export interface EyeRenderDropped {
  type: 'dropped';
  id: number;
  pixels?: ArrayBuffer;
}

/** worker → main: request `id` failed (a RangeError for a bad option, say). */
export interface EyeRenderError {
  type: 'error';
  id: number;
  message: string;
}

/** worker → main, once, when the worker's script has run and it listens. */
export interface EyeWorkerReady {
  type: 'ready';
}

export type EyeWorkerReply = EyeRenderResult | EyeRenderDropped | EyeRenderError | EyeWorkerReady;
