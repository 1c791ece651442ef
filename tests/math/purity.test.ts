// src/math is pure TypeScript: it imports nothing outside its own folder (no
// DOM code, no three.js, no packages) and touches no browser globals.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test } from 'vitest';

const dir = join(__dirname, '../../src/math');
const files = readdirSync(dir).filter((f) => f.endsWith('.ts'));

test('src/math has the modules the design names', () => {
  for (const f of ['vec3.ts', 'sphere.ts', 'triangle.ts', 'exact.ts', 'batch.ts', 'index.ts'])
    expect(files).toContain(f);
});

test.each(files)('%s imports only from ./', (f) => {
  const src = readFileSync(join(dir, f), 'utf8');
  const specifiers = [
    ...src.matchAll(
      /(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)|require\(\s*['"]([^'"]+)['"]\s*\)/g,
    ),
  ].map((m) => m[1] ?? m[2] ?? m[3]);
  for (const s of specifiers) expect(s, `${f} imports ${s}`).toMatch(/^\.\/[\w-]+$/);
  expect(src, `${f} uses the DOM`).not.toMatch(/\b(document|window|HTMLElement|navigator)\b/);
});
