// The main thread's side: asks the eye worker for images and always ends on
// the newest request. At most one request is in flight; requests made
// meanwhile overwrite one pending slot, sent when the answer arrives — so a
// drag never queues renders, and the last position dragged to is the last
// image drawn. Each image's buffer can be handed back (recycle) to travel with
// the next request, so steady dragging allocates no image per frame.
//
// When no worker can start (the constructor throws, or the worker reports an
// error before answering — e.g. a blocked blob URL), it falls back to calling
// renderEye on the main thread, coalesced the same way, with the same answers.

import type { EyeRenderRequest, EyeRenderResult, EyeWorkerReply } from './protocol';
import { createEyeImage, createEyeScratch, renderEye, type EyeOptions, type EyeScene } from './render';

/** What the client needs of a Worker (a real one, or a test's fake). */
export interface WorkerLike {
  postMessage(message: unknown, transfer: Transferable[]): void;
  onmessage: ((ev: MessageEvent) => void) | null;
  onerror: ((ev: ErrorEvent | Event) => void) | null;
  terminate(): void;
}

export interface EyeClientOptions {
  /** Starts the worker; phase 2 passes `() => new EyeWorker()` from `import EyeWorker from './worker?worker&inline'`. Omit for the main thread. */
  createWorker?: () => WorkerLike;
  /** Called with each image, newest request last. */
  onImage(result: EyeRenderResult): void;
  /** Called when a request fails (a bad option: RangeError's message). */
  onError?(message: string, id: number): void;
  /** How the main-thread fallback defers a render (default setTimeout 0), so pointer moves coalesce. */
  schedule?: (run: () => void) => void;
  now?: () => number;
}

export interface EyeClient {
  /** Asks for an image of this scene; the objects are copied now, so the caller may mutate them after. */
  request(scene: EyeScene, options: EyeOptions): void;
  /** Hands a drawn image's buffer back, to be drawn into again. */
  recycle(pixels: ArrayBuffer): void;
  /** 'worker', or 'main-thread' once no worker could start. */
  readonly mode: 'worker' | 'main-thread';
  dispose(): void;
}

type V = { x: number; y: number; z: number };
const vec = (): V => ({ x: 0, y: 0, z: 0 });
const setVec = (to: V, from: V): void => {
  to.x = from.x;
  to.y = from.y;
  to.z = from.z;
};

/** A request slot, reused: requests are copied into one (no allocation per pointer move). */
function createSlot(): EyeRenderRequest {
  return {
    type: 'render',
    id: 0,
    scene: { e: vec(), d: vec(), center: vec(), radius: 0, a: vec(), b: vec(), c: vec() },
    options: {},
  };
}

/**
 * Copies the caller's scene and options into a slot (detached from the
 * caller's state, which may change right after). Option values are numbers,
 * strings, booleans or vectors; vectors are copied into the slot's own.
 */
function copyInto(slot: EyeRenderRequest, scene: EyeScene, options: EyeOptions): void {
  const to = slot.scene;
  setVec(to.e, scene.e);
  setVec(to.d, scene.d);
  setVec(to.center, scene.center);
  to.radius = scene.radius;
  setVec(to.a, scene.a);
  setVec(to.b, scene.b);
  setVec(to.c, scene.c);
  const o = slot.options as Record<string, unknown>;
  const from = options as Record<string, unknown>;
  for (const k in o) if (!(k in from)) o[k] = undefined;
  for (const k in from) {
    const v = from[k];
    if (typeof v === 'object' && v !== null) {
      const mine = o[k];
      if (typeof mine === 'object' && mine !== null) setVec(mine as V, v as V);
      else o[k] = { x: (v as V).x, y: (v as V).y, z: (v as V).z };
    } else o[k] = v;
  }
  slot.pixels = undefined;
}

export function createEyeClient(opts: EyeClientOptions): EyeClient {
  const schedule = opts.schedule ?? ((run: () => void) => setTimeout(run, 0));
  const now = opts.now ?? (() => performance.now());
  let worker: WorkerLike | null = null;
  let mode: 'worker' | 'main-thread' = 'main-thread';
  let nextId = 1;
  /**
   * Two request slots: the one in flight (sent, unanswered; kept to redo on the
   * main thread if the worker dies) and the newest one waiting, whichever slot
   * is not in flight.
   */
  const slotA = createSlot(),
    slotB = createSlot();
  let inFlight: EyeRenderRequest | null = null;
  let waiting: EyeRenderRequest | null = null;
  let answered = false;
  const spare: ArrayBuffer[] = [];
  // Main-thread fallback state.
  let mainScheduled = false;
  const image = createEyeImage();
  const scratch = createEyeScratch();

  function fallBack(): void {
    if (worker !== null) worker.terminate();
    worker = null;
    mode = 'main-thread';
    // Whatever was in flight is redone here, unless something newer waits.
    if (inFlight !== null && waiting === null) waiting = inFlight;
    inFlight = null;
    kickMain();
  }

  function send(): void {
    if (worker === null || inFlight !== null || waiting === null) return;
    const req = waiting;
    waiting = null;
    const buf = spare.pop();
    req.pixels = buf;
    inFlight = req;
    try {
      worker.postMessage(req, buf !== undefined ? [buf] : []);
      req.pixels = undefined;
    } catch {
      fallBack();
    }
  }

  function onReply(m: EyeWorkerReply): void {
    answered = true;
    if (inFlight === null || m.id !== inFlight.id) {
      // A reply to a request this client no longer waits for: keep its buffer.
      if (m.type !== 'error' && m.pixels) spare.push(m.pixels);
      return;
    }
    inFlight = null;
    if (m.type === 'image') opts.onImage(m);
    else if (m.type === 'error') opts.onError?.(m.message, m.id);
    else if (m.pixels) spare.push(m.pixels);
    send();
  }

  function kickMain(): void {
    if (mainScheduled || waiting === null) return;
    mainScheduled = true;
    schedule(() => {
      mainScheduled = false;
      const req = waiting;
      waiting = null;
      if (req === null || mode !== 'main-thread') return;
      try {
        const buf = spare.pop();
        const W = req.options.width ?? 256,
          H = req.options.height ?? 144;
        image.pixels =
          buf !== undefined && buf.byteLength === 4 * W * H ? new Uint8ClampedArray(buf) : new Uint8ClampedArray(0);
        const t0 = now();
        renderEye(req.scene, req.options, image, scratch);
        const renderMs = now() - t0;
        opts.onImage({
          type: 'image',
          id: req.id,
          width: image.width,
          height: image.height,
          pixels: image.pixels.buffer as ArrayBuffer,
          counts: { ...image.counts },
          explainedPixel: image.explainedPixel,
          light: { ...image.light },
          renderMs,
        });
      } catch (err) {
        opts.onError?.(String((err as Error)?.message ?? err), req.id);
      }
      kickMain();
    });
  }

  if (opts.createWorker) {
    try {
      const w = opts.createWorker();
      w.onmessage = (ev) => onReply(ev.data as EyeWorkerReply);
      // An error before any answer: the worker never started (blocked URL, syntax error); fall back.
      // After answers, an error is a failed render of the in-flight request, reported and skipped.
      w.onerror = () => {
        if (!answered) fallBack();
        else if (inFlight !== null) {
          const id = inFlight.id;
          inFlight = null;
          opts.onError?.('the eye worker failed', id);
          send();
        }
      };
      worker = w;
      mode = 'worker';
    } catch {
      worker = null;
      mode = 'main-thread';
    }
  }

  return {
    request(scene, options) {
      // Never the slot in flight: the worker may die and it be redone here.
      const slot = inFlight === slotA ? slotB : slotA;
      copyInto(slot, scene, options);
      slot.id = nextId++;
      waiting = slot;
      if (mode === 'worker') send();
      else kickMain();
    },
    recycle(pixels) {
      if (pixels.byteLength > 0 && spare.length < 2) spare.push(pixels);
    },
    get mode() {
      return mode;
    },
    dispose() {
      worker?.terminate();
      worker = null;
      waiting = null;
      inFlight = null;
      mode = 'main-thread';
    },
  };
}
