// Builds the page (and the offline single files) once and serves dist/ with
// vite's preview server on a free port on 127.0.0.1; the tests read the
// address through inject('baseUrl').
import { build, preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';

let server: PreviewServer | undefined;

export default async function setup(project: TestProject) {
  await build({ logLevel: 'warn' });
  // The offline single files: the page, then the deck (emptyOutDir false for the second).
  delete process.env.RAYLAB_ENTRY;
  await build({ configFile: 'vite.single.config.ts', logLevel: 'warn' });
  process.env.RAYLAB_ENTRY = 'deck';
  await build({ configFile: 'vite.single.config.ts', logLevel: 'warn' });
  delete process.env.RAYLAB_ENTRY;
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
