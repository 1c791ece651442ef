// Builds the page (and the offline single files) unless the build on disk is
// fresh (tests/e2e/build-once.ts), and serves dist/ with vite's preview server
// on a free port on 127.0.0.1; the tests read the address through
// inject('baseUrl').
import { preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';
import { buildOnce } from './build-once';

let server: PreviewServer | undefined;

export default async function setup(project: TestProject) {
  await buildOnce();
  server = await preview({ preview: { host: '127.0.0.1', port: 0, strictPort: false }, logLevel: 'warn' });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview did not report an address');
  project.provide('baseUrl', url);
  return async () => {
    await server?.close();
  };
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}
