// The rule for src/math, whatever files it holds: it imports nothing from
// outside its own folder (no three.js, no packages, no node built-ins, no
// other layer of the app) and touches no DOM or browser global. Files may be
// added, moved or split; the rule holds for each.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, test } from 'vitest';

const root = resolve(__dirname, '../../src/math');

/** Every .ts file under src/math, subfolders included. */
function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sources(join(dir, e.name)) : e.name.endsWith('.ts') ? [join(dir, e.name)] : [],
  );
}

/** Every module specifier in a source: static, type-only, re-export, side-effect, dynamic and require. */
function specifiers(src: string): string[] {
  const re =
    /\b(?:import|export)\s[^'"]*?\bfrom\s*['"]([^'"]+)['"]|\bimport\s*['"]([^'"]+)['"]|\bimport\(\s*['"]([^'"]+)['"]\s*\)|\brequire\(\s*['"]([^'"]+)['"]\s*\)/g;
  return [...src.matchAll(re)].map((m) => m[1] ?? m[2] ?? m[3] ?? m[4]);
}

/** What breaks the rule in one file (its path from src/math's parent), or nothing. */
function violations(file: string, src: string): string[] {
  const out: string[] = [];
  for (const s of specifiers(src)) {
    // relative, and resolving inside src/math
    const target = resolve(dirname(file), s);
    const inside = /^\.\.?\//.test(s) && !relative(root, target).startsWith('..');
    if (!inside) out.push(`imports ${s}`);
  }
  // the DOM and browser globals, in code (a comment may name them)
  const code = src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
  for (const g of code.match(/\b(document|window|HTMLElement|navigator|globalThis|self|localStorage)\b/g) ?? [])
    out.push(`uses ${g}`);
  return out;
}

const files = sources(root);

test('src/math has sources to check', () => {
  expect(files.length).toBeGreaterThan(5);
});

test.each(files.map((f) => [relative(root, f), f]))('%s imports only from src/math, uses no DOM', (_name, f) => {
  expect(violations(f, readFileSync(f, 'utf8'))).toEqual([]);
});

describe('the checker finds what breaks the rule', () => {
  const f = join(root, 'sub', 'x.ts');
  test.each([
    ["import * as THREE from 'three';", 'imports three'],
    ["import { Vector3 } from 'three/src/math/Vector3.js';", 'imports three/src/math/Vector3.js'],
    ["import type { AppState } from '../../state/schema';", 'imports ../../state/schema'],
    ["export { h } from '../../panels/dom';", 'imports ../../panels/dom'],
    ["import 'node:fs';", 'imports node:fs'],
    ["const m = await import('fast-check');", 'imports fast-check'],
    ["const fs = require('fs');", 'imports fs'],
    ['const w = window.innerWidth;', 'uses window'],
    ["document.createElement('div');", 'uses document'],
  ])('%s', (src, why) => {
    expect(violations(f, src)).toContain(why);
  });
  test('imports inside src/math, from any depth, and DOM words in comments pass', () => {
    const src = [
      "import { dot } from '../vec3';",
      "import type { Ray } from './types';",
      "export * from '../bits';",
      '// the page (not the math) draws into the document window',
    ].join('\n');
    expect(violations(f, src)).toEqual([]);
  });
});
