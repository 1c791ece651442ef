// The eye worker's protocol, driven in node: the worker side (server.ts) keeps
// the newest request and transfers the pixels; the main-thread side
// (client.ts) keeps one request in flight, sends the newest when the answer
// comes, recycles buffers, and falls back to rendering on the main thread.
import { afterEach, describe, expect, test, vi } from 'vitest';
import { createEyeClient, type WorkerLike } from '../../src/eye/client';
import {
  WORKER_TIMEOUT_MS,
  type EyeRenderRequest,
  type EyeRenderResult,
  type EyeWorkerReply,
} from '../../src/eye/protocol';
import { renderEye, type EyeScene } from '../../src/eye/render';
import { createEyeServer, WARM_UPS } from '../../src/eye/server';
import { defaultState } from '../../src/state/state';

function scene(): EyeScene {
  const s = defaultState();
  return { e: s.e, d: s.d, center: s.center, radius: s.radius, a: s.a, b: s.b, c: s.c };
}
const small = { width: 32, height: 18 };

function makeServer() {
  const posted: { m: EyeWorkerReply; transfer: Transferable[] }[] = [];
  const queue: (() => void)[] = [];
  const server = createEyeServer(
    (m, transfer) => posted.push({ m, transfer }),
    (run) => queue.push(run),
    () => 0,
  );
  const flush = () => {
    while (queue.length) queue.shift()!();
  };
  return { server, posted, flush, queue };
}

const req = (id: number, extra: Partial<EyeRenderRequest> = {}): EyeRenderRequest => ({
  type: 'render',
  id,
  scene: scene(),
  options: { ...small },
  ...extra,
});

describe('worker side', () => {
  test('renders a request and transfers its pixels', () => {
    const { server, posted, flush } = makeServer();
    server.onMessage(req(1));
    expect(posted).toHaveLength(0); // rendered on the scheduled turn, not inside onmessage
    flush();
    expect(posted).toHaveLength(1);
    const { m, transfer } = posted[0];
    expect(m.type).toBe('image');
    const r = m as EyeRenderResult;
    expect(r.id).toBe(1);
    expect(r.pixels.byteLength).toBe(4 * 32 * 18);
    expect(transfer).toEqual([r.pixels]);
    const direct = renderEye(scene(), small);
    expect(r.counts).toEqual(direct.counts);
    expect([...new Uint8ClampedArray(r.pixels)]).toEqual([...direct.pixels]);
    expect(r.explainedPixel).toBe(direct.explainedPixel);
    expect(typeof r.renderMs).toBe('number');
  });

  test('requests queued during a render: only the newest is rendered, the rest are dropped with their buffers', () => {
    const { server, posted, flush } = makeServer();
    const buf = new ArrayBuffer(4 * 32 * 18);
    server.onMessage(req(1));
    server.onMessage(req(2, { pixels: buf }));
    server.onMessage(req(3));
    flush();
    expect(posted.map((p) => [p.m.type, (p.m as { id: number }).id])).toEqual([
      ['dropped', 1],
      ['dropped', 2],
      ['image', 3],
    ]);
    expect((posted[1].m as { pixels?: ArrayBuffer }).pixels).toBe(buf);
    expect(posted[1].transfer).toEqual([buf]);
  });

  test('a returned buffer of the right size is drawn into', () => {
    const { server, posted, flush } = makeServer();
    const buf = new ArrayBuffer(4 * 32 * 18);
    server.onMessage(req(1, { pixels: buf }));
    flush();
    expect((posted[0].m as EyeRenderResult).pixels).toBe(buf);
  });

  test('after the first image the worker warms up, one small render per turn, and a request waiting goes first', () => {
    const { server, posted, queue } = makeServer();
    server.onMessage(req(1));
    queue.shift()!(); // the render
    expect(posted.map((p) => p.m.type)).toEqual(['image']);
    // One warm-up scheduled; it renders and schedules the next, posting nothing.
    expect(queue).toHaveLength(1);
    queue.shift()!();
    expect(queue).toHaveLength(1);
    expect(posted).toHaveLength(1);
    // A request arrives: the warm-up that runs first steps aside, the request is rendered.
    server.onMessage(req(2));
    expect(queue).toHaveLength(2);
    queue.shift()!(); // the warm-up: a request waits, so it does nothing and schedules nothing
    expect(queue).toHaveLength(1);
    queue.shift()!(); // the request
    expect(posted.map((p) => [p.m.type, (p.m as { id: number }).id])).toEqual([
      ['image', 1],
      ['image', 2],
    ]);
    // Then the remaining warm-ups, each once, and nothing more.
    let turns = 0;
    while (queue.length) {
      queue.shift()!();
      turns++;
    }
    expect(turns).toBe(WARM_UPS.length - 1);
    expect(posted).toHaveLength(2);
    server.onMessage(req(3));
    queue.shift()!();
    expect(queue).toHaveLength(0);
    // Each warm-up is small and takes a path the default image does not.
    for (const o of WARM_UPS) {
      expect(o.width! * o.height!).toBeLessThan(36864 / 8);
      expect(
        o.precision === 'float32' || (o.shadows ?? 'off') !== 'off' || o.wrongPixels || o.sphereMethod,
      ).toBeTruthy();
    }
  });

  test('a bad option answers with an error; other messages are ignored', () => {
    const { server, posted, flush } = makeServer();
    server.onMessage({ type: 'hello' });
    server.onMessage(null);
    server.onMessage(req(4, { options: { shadows: 'soft' as never } }));
    flush();
    expect(posted).toHaveLength(1);
    expect(posted[0].m).toMatchObject({ type: 'error', id: 4 });
    expect((posted[0].m as { message: string }).message).toMatch(/shadows/);
  });
});

/** A worker in the same thread: each post is cloned (as structured clone would) and answered on demand by a server. */
class FakeWorker implements WorkerLike {
  onmessage: ((ev: MessageEvent) => void) | null = null;
  onerror: ((ev: Event) => void) | null = null;
  sent: EyeRenderRequest[] = [];
  transfers: Transferable[][] = [];
  terminated = false;
  private queue: (() => void)[] = [];
  private server = createEyeServer(
    (m) => this.onmessage?.({ data: m } as MessageEvent),
    (run) => this.queue.push(run),
  );
  postMessage(message: unknown, transfer: Transferable[]): void {
    const copy = structuredClone(message) as EyeRenderRequest;
    this.sent.push(copy);
    this.transfers.push(transfer);
    this.server.onMessage(copy);
  }
  /** Lets the worker run the renders scheduled so far (not those its answers cause). */
  answer(): void {
    for (const run of this.queue.splice(0)) run();
  }
  fail(): void {
    this.onerror?.({} as Event);
  }
  terminate(): void {
    this.terminated = true;
  }
}

describe('main-thread side', () => {
  test('one request in flight; the newest waiting one goes when the answer comes', () => {
    const w = new FakeWorker();
    const images: EyeRenderResult[] = [];
    const client = createEyeClient({ createWorker: () => w, onImage: (r) => images.push(r) });
    expect(client.mode).toBe('worker');
    const s = scene();
    client.request(s, small);
    // A drag: three more moves while the first is rendered.
    for (const x of [-3, -2, -1]) {
      s.e.x = x;
      client.request(s, small);
    }
    expect(w.sent).toHaveLength(1);
    w.answer();
    expect(images.map((r) => r.id)).toEqual([1]);
    // Only the newest of the three was sent, with e as it was then.
    expect(w.sent).toHaveLength(2);
    expect(w.sent[1].id).toBe(4);
    expect(w.sent[1].scene.e.x).toBe(-1);
    w.answer();
    expect(images.map((r) => r.id)).toEqual([1, 4]);
    expect(images[1].counts).toEqual(renderEye({ ...scene(), e: { ...s.e } }, small).counts);
  });

  test('the request is copied when made: changing the state afterwards does not change what is rendered', () => {
    const w = new FakeWorker();
    const client = createEyeClient({ createWorker: () => w, onImage: () => {} });
    const s = scene();
    client.request(s, small);
    // While the first renders: one with a target, then the caller's objects change.
    const target = { x: 7, y: 7, z: 7 };
    s.e.x = 100;
    client.request(s, { ...small, target });
    target.x = 8;
    s.e.x = -7;
    w.answer();
    expect(w.sent[0].scene.e.x).toBe(-4);
    expect(w.sent[1].scene.e.x).toBe(100);
    expect(w.sent[1].options.target).toEqual({ x: 7, y: 7, z: 7 });
    // Twice more, so that both slots are reused with a target vector of their own.
    for (const x of [8, 9]) {
      target.x = x;
      client.request(s, { ...small, target });
      target.x = -1;
      w.answer();
    }
    w.answer();
    expect(w.sent.map((m) => m.options.target?.x)).toEqual([undefined, 7, 8, 9]);
    expect(w.sent[3].scene.e.x).toBe(-7);
  });

  test('a recycled buffer travels with the next request and comes back drawn', () => {
    const w = new FakeWorker();
    const images: EyeRenderResult[] = [];
    const client = createEyeClient({ createWorker: () => w, onImage: (r) => images.push(r) });
    client.request(scene(), small);
    w.answer();
    const buf = images[0].pixels;
    client.recycle(buf);
    client.request(scene(), small);
    expect(w.transfers[1]).toEqual([buf]);
    expect(w.sent[1].pixels).toBeInstanceOf(ArrayBuffer);
  });

  test('no worker (the constructor throws): renders on the main thread, newest only', () => {
    const runs: (() => void)[] = [];
    const images: EyeRenderResult[] = [];
    const client = createEyeClient({
      createWorker: () => {
        throw new Error('blocked');
      },
      onImage: (r) => images.push(r),
      schedule: (run) => runs.push(run),
    });
    expect(client.mode).toBe('main-thread');
    const s = scene();
    client.request(s, small);
    s.e.x = -3;
    client.request(s, small);
    expect(runs).toHaveLength(1);
    runs.shift()!();
    expect(images.map((r) => r.id)).toEqual([2]);
    expect(images[0].counts).toEqual(renderEye({ ...scene(), e: { x: -3, y: 1, z: 3 } }, small).counts);
    expect(images[0].pixels.byteLength).toBe(4 * 32 * 18);
  });

  test('a worker that fails before answering: the request in flight is redone on the main thread', () => {
    const w = new FakeWorker();
    const runs: (() => void)[] = [];
    const images: EyeRenderResult[] = [];
    const client = createEyeClient({
      createWorker: () => w,
      onImage: (r) => images.push(r),
      schedule: (run) => runs.push(run),
    });
    client.request(scene(), small);
    w.fail();
    expect(client.mode).toBe('main-thread');
    expect(w.terminated).toBe(true);
    runs.shift()!();
    expect(images.map((r) => r.id)).toEqual([1]);
  });

  test('a bad option is reported, and the next request still goes', () => {
    const w = new FakeWorker();
    const errors: string[] = [];
    const images: EyeRenderResult[] = [];
    const client = createEyeClient({
      createWorker: () => w,
      onImage: (r) => images.push(r),
      onError: (m) => errors.push(m),
    });
    client.request(scene(), { ...small, fovDeg: -1 });
    client.request(scene(), small);
    w.answer();
    w.answer();
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(/fovDeg/);
    expect(images.map((r) => r.id)).toEqual([2]);
  });
});

/** A worker that answers only when told: 'ready', a reply, or an error event. */
class QuietWorker implements WorkerLike {
  onmessage: ((ev: MessageEvent) => void) | null = null;
  onerror: ((ev: ErrorEvent) => void) | null = null;
  sent: EyeRenderRequest[] = [];
  terminated = false;
  postMessage(message: unknown): void {
    this.sent.push(structuredClone(message) as EyeRenderRequest);
  }
  say(m: EyeWorkerReply): void {
    this.onmessage?.({ data: m } as MessageEvent);
  }
  /** Renders the newest request sent, as the worker would. */
  answerLast(): void {
    const r = this.sent[this.sent.length - 1];
    const img = renderEye(r.scene, r.options);
    this.say({
      type: 'image',
      id: r.id,
      width: img.width,
      height: img.height,
      pixels: img.pixels.buffer as ArrayBuffer,
      counts: img.counts,
      explainedPixel: img.explainedPixel,
      light: img.light,
      renderMs: 1,
    });
  }
  terminate(): void {
    this.terminated = true;
  }
}

describe('the watchdog: no worker failure is silent', () => {
  afterEach(() => {
    vi.useRealTimers();
  });

  function quietClient(w: QuietWorker, clock: { t: number }) {
    const runs: (() => void)[] = [];
    const images: EyeRenderResult[] = [];
    const errors: string[] = [];
    const fallbacks: string[] = [];
    const client = createEyeClient({
      createWorker: () => w,
      onImage: (r) => images.push(r),
      onError: (m) => errors.push(m),
      onFallback: (why) => fallbacks.push(why),
      schedule: (run) => runs.push(run),
      now: () => clock.t,
    });
    /** Advances the clock and the timers together. */
    const wait = (ms: number) => {
      clock.t += ms;
      vi.advanceTimersByTime(ms);
    };
    return { client, runs, images, errors, fallbacks, wait };
  }

  test('a worker that never says ready: after 5 s the main thread takes over and redoes the request', () => {
    vi.useFakeTimers();
    const w = new QuietWorker();
    const { client, runs, images, fallbacks, wait } = quietClient(w, { t: 0 });
    expect(WORKER_TIMEOUT_MS).toBe(5000);
    client.request(scene(), small);
    expect(w.sent).toHaveLength(1);
    wait(WORKER_TIMEOUT_MS - 1);
    expect(client.mode).toBe('worker');
    expect(fallbacks).toEqual([]);
    wait(1);
    expect(client.mode).toBe('main-thread');
    expect(w.terminated).toBe(true);
    expect(fallbacks).toEqual(["the eye's worker did not start within 5 s"]);
    runs.shift()!();
    expect(images.map((r) => r.id)).toEqual([1]);
    expect(images[0].counts).toEqual(renderEye(scene(), small).counts);
    // A late 'ready' from the terminated worker changes nothing.
    w.say({ type: 'ready' });
    expect(client.mode).toBe('main-thread');
  });

  test('ready in time: no fallback; a render unanswered for 5 s is reported once, and its late image still drawn', () => {
    vi.useFakeTimers();
    const w = new QuietWorker();
    const { client, images, errors, fallbacks, wait } = quietClient(w, { t: 0 });
    client.request(scene(), small);
    wait(4000);
    w.say({ type: 'ready' });
    wait(2000);
    expect(client.mode).toBe('worker');
    expect(fallbacks).toEqual([]);
    // The request sent before 'ready' is timed from the start: 2 s so far.
    expect(errors).toEqual([]);
    wait(3000);
    expect(errors).toEqual(["the eye's worker has not answered for 5 s; waiting for it"]);
    wait(10_000);
    expect(errors).toHaveLength(1);
    w.answerLast();
    expect(images.map((r) => r.id)).toEqual([1]);
    // Answered promptly from now on: nothing more reported.
    client.request(scene(), small);
    wait(1000);
    w.answerLast();
    wait(10_000);
    expect(errors).toHaveLength(1);
    expect(images.map((r) => r.id)).toEqual([1, 2]);
  });

  test('an error event after ready is the request’s failure: reported, and the next request goes', () => {
    vi.useFakeTimers();
    const w = new QuietWorker();
    const { client, errors, fallbacks } = quietClient(w, { t: 0 });
    w.say({ type: 'ready' });
    client.request(scene(), small);
    w.onerror?.({ message: 'out of memory' } as ErrorEvent);
    expect(errors).toEqual(["the eye's worker failed: out of memory"]);
    expect(fallbacks).toEqual([]);
    client.request(scene(), small);
    expect(w.sent.map((r) => r.id)).toEqual([1, 2]);
  });

  test('an error event before ready, or a constructor that throws: the main thread, with the reason', () => {
    vi.useFakeTimers();
    const w = new QuietWorker();
    const { client, fallbacks } = quietClient(w, { t: 0 });
    w.onerror?.({ message: '' } as ErrorEvent);
    expect(client.mode).toBe('main-thread');
    expect(fallbacks).toEqual(["the eye's worker failed to start"]);
    // The start watchdog was stopped with it: no second reason later.
    vi.advanceTimersByTime(10_000);
    expect(fallbacks).toHaveLength(1);

    const why: string[] = [];
    const c2 = createEyeClient({
      createWorker: () => {
        throw new Error('blocked by policy');
      },
      onImage: () => {},
      onFallback: (r) => why.push(r),
    });
    expect(c2.mode).toBe('main-thread');
    expect(why).toEqual(['no worker could start (blocked by policy)']);
  });
});
