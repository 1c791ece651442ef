// The float64 and float32 kernels are generated from one template per
// primitive (build/kernels/, build/gen-kernels.ts). The modules are written at
// install (npm install's postinstall) and are not committed; this test fails
// when the ones on disk are not what the generator writes from today's
// templates (a template edited without npm run gen:kernels, or an output
// edited by hand).
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import { generate } from '../../build/gen-kernels';

test('the generated kernel modules are up to date (npm run gen:kernels)', async () => {
  const files = await generate();
  expect(Object.keys(files).sort()).toEqual([
    'src/math/sphere.ts',
    'src/math/sphere32.ts',
    'src/math/triangle.ts',
    'src/math/triangle32.ts',
  ]);
  for (const [path, content] of Object.entries(files))
    expect(readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8'), `${path} is stale`).toBe(content);
}, 30_000);
