// Dependencies: the lock file pins every package to one version with an
// integrity hash, and nothing in the page loads from another origin.
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';

test('package-lock.json pins every package with a version and an integrity hash', () => {
  const lock = JSON.parse(readFileSync('package-lock.json', 'utf8'));
  expect(lock.lockfileVersion).toBeGreaterThanOrEqual(3);
  const entries = Object.entries(
    lock.packages as Record<string, { version?: string; integrity?: string; link?: boolean }>,
  ).filter(([k]) => k !== '');
  expect(entries.length).toBeGreaterThan(50);
  for (const [name, p] of entries) {
    if (p.link) continue;
    expect(p.version, name).toMatch(/^\d+\.\d+\.\d+/);
    expect(p.integrity, name).toMatch(/^sha(256|384|512)-/);
  }
  const pkg = JSON.parse(readFileSync('package.json', 'utf8'));
  for (const name of Object.keys(pkg.dependencies)) expect(lock.packages[`node_modules/${name}`], name).toBeDefined();
});

test('the page and its sources reference no CDN or other origin', () => {
  for (const f of ['index.html', 'deck.html']) {
    const html = readFileSync(f, 'utf8');
    expect(html, f).not.toMatch(/(src|href)="(https?:)?\/\//);
  }
});
