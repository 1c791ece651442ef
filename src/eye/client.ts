// The main thread's side: asks the eye worker for images and always ends on
// the newest request. At most one request is in flight; requests made
// meanwhile overwrite one pending slot, sent when the answer arrives — so a
// drag never queues renders, and the last position dragged to is the last
// image drawn. Each image's buffer can be handed back (recycle) to travel with
// the next request, so steady dragging allocates no image per frame.
//
// When no worker can start — the constructor throws, the worker reports an
// error before it said 'ready' (a blocked blob URL), or it has not said
// 'ready' within startTimeoutMs (a worker that never runs: the watchdog) — it
// falls back to calling renderEye on the main thread, coalesced the same way,
// with the same answers, and says why (onFallback). A render the worker has
// not answered within stallMs is reported (onError) while the client keeps
// waiting for it: a slow or stuck worker is never a silent hang.

import { WORKER_TIMEOUT_MS, type EyeRenderRequest, type EyeRenderResult, type EyeWorkerReply } from './protocol';
import { createEyeImage, createEyeScratch, renderEye, type EyeOptions, type EyeScene } from './render';

/** What the client needs of a Worker (a real one, or a test's fake). */
export interface WorkerLike {
  postMessage(message: unknown, transfer: Transferable[]): void;
  onmessage: ((ev: MessageEvent) => void) | null;
  onerror: ((ev: ErrorEvent) => void) | null;
  terminate(): void;
}

export interface EyeClientOptions {
  /** Starts the worker; phase 2 passes `() => new EyeWorker()` from `import EyeWorker from './worker?worker&inline'`. Omit for the main thread. */
  createWorker?: () => WorkerLike;
  /** Called with each image, newest request last. */
  onImage(result: EyeRenderResult): void;
  /** Called when a request fails (a bad option: RangeError's message), or has gone unanswered for stallMs. */
  onError?(message: string, id: number): void;
  /** Called once, when rendering moves to the main thread, with why. */
  onFallback?(reason: string): void;
  /** The worker must say 'ready' within this many ms, or the client falls back (default 5000). */
  startTimeoutMs?: number;
  /** A render unanswered this long is reported through onError (default 5000). */
  stallMs?: number;
  /** How the main-thread fallback defers a render (default setTimeout 0), so pointer moves coalesce. */
  schedule?: (run: () => void) => void;
  now?: () => number;
}

export interface EyeClient {
  /** Asks for an image of this scene; the objects are copied now, so the caller may mutate them after. Returns the request's id (its image carries it). */
  request(scene: EyeScene, options: EyeOptions): number;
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
  /** The worker said 'ready' (or answered): it runs. */
  let started = false;
  let sentAt = 0;
  /** The request in flight was reported as stalled. */
  let stallReported = false;
  let watch: ReturnType<typeof setInterval> | null = null;
  let startTimer: ReturnType<typeof setTimeout> | null = null;
  const stallMs = opts.stallMs ?? WORKER_TIMEOUT_MS;
  const spare: ArrayBuffer[] = [];
  // Main-thread fallback state.
  let mainScheduled = false;
  const image = createEyeImage();
  const scratch = createEyeScratch();

  function stopTimers(): void {
    if (watch !== null) clearInterval(watch);
    if (startTimer !== null) clearTimeout(startTimer);
    watch = startTimer = null;
  }

  function fallBack(reason: string): void {
    if (mode === 'main-thread') return;
    if (worker !== null) worker.terminate();
    worker = null;
    mode = 'main-thread';
    stopTimers();
    opts.onFallback?.(reason);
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
    } catch (err) {
      fallBack(`the eye's worker could not take a request (${String((err as Error)?.message ?? err)})`);
      return;
    }
    sentAt = now();
    stallReported = false;
    // One watch timer while a request is in flight (not one per request).
    if (watch === null && started) watch = setInterval(checkStall, Math.min(1000, stallMs / 2));
  }

  function checkStall(): void {
    if (inFlight === null) {
      if (watch !== null) clearInterval(watch);
      watch = null;
    } else if (!stallReported && now() - sentAt >= stallMs) {
      stallReported = true;
      opts.onError?.(
        `the eye's worker has not answered for ${Math.round(stallMs / 1000)} s; waiting for it`,
        inFlight.id,
      );
    }
  }

  function onStart(): void {
    if (started) return;
    started = true;
    if (startTimer !== null) clearTimeout(startTimer);
    startTimer = null;
    if (inFlight !== null && watch === null) {
      // The request sent before 'ready' is timed from now: the start had its own watchdog.
      sentAt = now();
      watch = setInterval(checkStall, Math.min(1000, stallMs / 2));
    }
  }

  function onReply(m: EyeWorkerReply): void {
    onStart();
    if (m.type === 'ready') return;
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
      // An error before 'ready': the worker never started (blocked URL, syntax error); fall back.
      // After it, an error is a failed render of the in-flight request, reported and skipped.
      w.onerror = (ev) => {
        const what = (ev as ErrorEvent)?.message;
        if (!started) fallBack(`the eye's worker failed to start${what ? ` (${what})` : ''}`);
        else if (inFlight !== null) {
          const id = inFlight.id;
          inFlight = null;
          opts.onError?.(`the eye's worker failed${what ? `: ${what}` : ''}`, id);
          send();
        }
      };
      worker = w;
      mode = 'worker';
      const startMs = opts.startTimeoutMs ?? WORKER_TIMEOUT_MS;
      startTimer = setTimeout(() => {
        startTimer = null;
        if (!started) fallBack(`the eye's worker did not start within ${Math.round(startMs / 1000)} s`);
      }, startMs);
    } catch (err) {
      worker = null;
      mode = 'main-thread';
      opts.onFallback?.(`no worker could start (${String((err as Error)?.message ?? err)})`);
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
      return slot.id;
    },
    recycle(pixels) {
      if (pixels.byteLength > 0 && spare.length < 2) spare.push(pixels);
    },
    get mode() {
      return mode;
    },
    dispose() {
      stopTimers();
      worker?.terminate();
      worker = null;
      waiting = null;
      inFlight = null;
      mode = 'main-thread';
    },
  };
}
