// The eye's Web Worker entry: renders images on request (protocol.ts,
// server.ts). No import.meta, no dynamic import, no top-level await, so it
// bundles as a classic (IIFE) worker — the kind that starts from a blob URL
// in the offline single file under file://, where a module worker does not.
import { createEyeServer } from './server';

const scope = self as unknown as {
  postMessage(message: unknown, transfer: Transferable[]): void;
  onmessage: ((ev: MessageEvent) => void) | null;
};
const server = createEyeServer((m, transfer) => scope.postMessage(m, transfer));
scope.onmessage = (ev) => server.onMessage(ev.data);
// Alive and listening: the client's start watchdog waits for this (client.ts).
scope.postMessage({ type: 'ready' }, []);
