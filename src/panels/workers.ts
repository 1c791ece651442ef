// Starting a panel's Web Worker so that no failure is silent (issue 10: any
// worker failure shows a message in its panel within 5 s). The worker's code
// loads on demand (a dynamic import, inlined as a blob URL: `?worker&inline`,
// built as a classic IIFE worker by vite.config.ts, the kind that starts from
// file://). Each way of failing reaches the panel as one message, and the
// worker is terminated: the module fails to load, the constructor throws
// (blocked by a policy), an error event (the script failed, or a run threw
// outside its own try), a message that cannot be read, or no 'ready' within
// WORKER_TIMEOUT_MS (a worker that never runs). Every worker posts
// { type: 'ready' } once its script has run (src/bench/worker.ts,
// src/eye/worker.ts); the other messages go to the panel.

import { WORKER_TIMEOUT_MS } from '../eye/protocol';

/** A worker module as Vite's `?worker&inline` import gives it. */
export type WorkerModule = { default: new () => Worker };

/** The benchmark's worker (Speed vs error, Cracks). */
export const loadBenchWorker = (): Promise<WorkerModule> => import('../bench/worker?worker&inline');
/** The eye's worker. */
export const loadEyeWorker = (): Promise<WorkerModule> => import('../eye/worker?worker&inline');

export interface WorkerHandlers {
  /** A message from the worker (never 'ready'). */
  message(data: unknown): void;
  /** The worker failed (and was terminated): why, in a phrase for the panel's sentence. */
  fail(why: string): void;
}

const reason = (err: unknown) => String((err as Error)?.message ?? err);

/**
 * Loads and starts a worker; resolves to it, or to null when it could not be
 * built (fail was called). Messages may be posted at once: they wait in the
 * worker's queue until its script runs.
 */
export async function startWorker(
  load: () => Promise<WorkerModule>,
  on: WorkerHandlers,
  timeoutMs = WORKER_TIMEOUT_MS,
): Promise<Worker | null> {
  let Ctor: WorkerModule['default'];
  try {
    Ctor = (await load()).default;
  } catch (err) {
    on.fail(`its code did not load (${reason(err)})`);
    return null;
  }
  let w: Worker;
  try {
    w = new Ctor();
  } catch (err) {
    on.fail(`the browser refused to start it (${reason(err)})`);
    return null;
  }
  let started = false;
  let failed = false;
  const fail = (why: string) => {
    if (failed) return;
    failed = true;
    clearTimeout(timer);
    w.terminate();
    on.fail(why);
  };
  const timer = setTimeout(
    () => started || fail(`it did not start within ${Math.round(timeoutMs / 1000)} s`),
    timeoutMs,
  );
  w.onmessage = (ev: MessageEvent) => {
    if (failed) return;
    if (!started) {
      started = true;
      clearTimeout(timer);
    }
    if ((ev.data as { type?: unknown })?.type !== 'ready') on.message(ev.data);
  };
  w.onerror = (ev: ErrorEvent) => {
    ev.preventDefault?.();
    fail(started ? `it stopped with an error${ev.message ? ` (${ev.message})` : ''}` : 'it failed to start');
  };
  w.onmessageerror = () => fail('one of its messages could not be read');
  return w;
}
