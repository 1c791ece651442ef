// The math module as a library: `npm run build:lib` builds dist-lib (ESM and
// .d.ts), package.json exports it as "raylab", and the README's example —
// kept identical to examples/readme-example.mjs — runs in plain node.
import { execFileSync, execSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';

beforeAll(() => {
  execSync('npm run build:lib', { stdio: 'pipe' });
}, 120_000);

test('dist-lib holds the ES module and its type declarations', () => {
  expect(existsSync('dist-lib/raylab-math.js')).toBe(true);
  const dts = readFileSync('dist-lib/types/index.d.ts', 'utf8');
  for (const name of ['traceSphere', 'traceTriangle', 'intersectSpheres', 'intersectTriangles'])
    expect(dts).toContain(name);
  const pkg = JSON.parse(readFileSync('package.json', 'utf8'));
  expect(pkg.exports['.'].import).toBe('./dist-lib/raylab-math.js');
  expect(pkg.exports['.'].types).toBe('./dist-lib/types/index.d.ts');
});

test('the README shows the example, and it runs with the hand-worked numbers', () => {
  const readme = readFileSync('README.md', 'utf8');
  const example = readFileSync('examples/readme-example.mjs', 'utf8');
  const block = /```js\n([\s\S]*?)```/.exec(readme.slice(readme.indexOf('## The math as a library')))?.[1];
  expect(block).toBe(example);
  expect(example.split('\n').filter((l) => l.trim() && !l.startsWith('//')).length).toBeLessThanOrEqual(10);
  const out = execFileSync(process.execPath, ['examples/readme-example.mjs'], { encoding: 'utf8' });
  // e = (0,0,5), d = (0,0,−1), unit sphere: A = 1, B = −10, C = 24, disc = 4, t = 4 and 6
  expect(out).toContain('A = 1, B = -10, C = 24, B² − 4AC = 4, t = 4 and 6');
  // the triangle z = 0 with b − a = (2,0,0), c − a = (1,2,0): p = (0,0,0) ⇒ β = 1/4, γ = 1/2; t = 5
  expect(out).toContain('triangle: hit true at t = 5, β = 0.25, γ = 0.5, M = -4');
  // the exact root 1e9 + 5 − 1e-3, correctly rounded
  expect(out).toContain('hit true at t = 1000000004.999');
});
