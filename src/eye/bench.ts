// npm run bench:eye: the eye's image timed per method × precision, shadows
// off, from the raw hit point (tMin 0: rays whose root lies within rounding
// of 0, which robust must decide) and with the error-bounded offset, on the
// default scene (or a preset: --scene=tri-inside, where the triangle fills
// the view; --large for 512 × 288).
// Prints ms per image and rays per second (primary + shadow rays). Never a
// test: the machine is shared, so each row also gives its time as a ratio to
// stable + watertight float64 without shadows, timed in the same interleaved
// rounds (src/bench/harness.ts).
import { loadavg, cpus } from 'node:os';
import { castCombinations } from '../math';
import { timeInterleaved, type Contestant } from '../bench/harness';
import { applyPreset, HARD_CASES, PRESETS } from '../state/presets';
import { defaultState } from '../state/state';
import { LARGE_HEIGHT, LARGE_WIDTH } from './camera';
import { createEyeImage, createEyeScratch, renderEye, type EyeOptions, type EyeScene } from './render';

const args = process.argv.slice(2);
const arg = (name: string) => args.find((a) => a.startsWith(`--${name}=`))?.split('=')[1];
const large = args.includes('--large');
const sceneId = arg('scene') ?? 'default';
const rounds = Number(arg('rounds') ?? 15);
/** Only rows whose label contains this (the reference row is always timed). */
const only = arg('only');

/** The default scene, or a preset's or hard case's (its ray and primitives only): the state holds an EyeScene's fields. */
function sceneFor(id: string): EyeScene {
  const s = defaultState();
  if (id === 'default') return s;
  const p = [...PRESETS, ...HARD_CASES].find((x) => x.id === id);
  if (!p) throw new RangeError(`unknown scene '${id}' (default, or a preset id)`);
  applyPreset(s, p);
  return s;
}

const scene = sceneFor(sceneId);
const size = large ? { width: LARGE_WIDTH, height: LARGE_HEIGHT } : {};

// The reference first: stable + watertight (the defaults) in float64.
const isRef = (c: readonly string[]) => c[0] === 'stable' && c[1] === 'watertight' && c[2] === 'float64';
const combos = castCombinations().sort((x, y) => Number(isRef(y)) - Number(isRef(x)));

interface Row {
  label: string;
  options: EyeOptions;
  rays: number;
}
const rows: Row[] = [];
const contestants: Contestant[] = [];
for (const [sm, tm, p] of combos)
  for (const shadows of ['off', 'raw', 'offset'] as const) {
    const label = `${sm} + ${tm}, ${p}, shadows ${shadows}`;
    if (only !== undefined && rows.length > 0 && !label.includes(only)) continue;
    const options: EyeOptions = { sphereMethod: sm, triangleMethod: tm, precision: p, shadows, ...size };
    // Each contestant its own image and scratch, as the worker has.
    const img = createEyeImage(),
      scratch = createEyeScratch();
    renderEye(scene, options, img, scratch);
    const rays = img.width * img.height + img.counts.shadowRays;
    rows.push({ label, options, rays });
    contestants.push({
      name: label,
      run: () => renderEye(scene, options, img, scratch).counts.sphere,
    });
  }

const t = timeInterleaved(contestants, 1, rounds, 5);
const ref = t[0].medianMs; // stable + watertight float64, shadows off
const budget = (r: Row) => {
  const o = r.options;
  if (size.width) return '';
  if (o.sphereMethod === 'robust' || o.triangleMethod === 'robust') return '≤ 20';
  if (o.sphereMethod === 'stable' && o.triangleMethod === 'watertight')
    return o.precision === 'float32' ? '≤ 16' : '≤ 8';
  return '';
};

const img0 = renderEye(scene, rows[0].options);
const [l1, l5] = loadavg();
console.log(
  `eye image ${img0.width}×${img0.height}, scene '${sceneId}' (${img0.counts.sphere} sphere, ${img0.counts.triangle} triangle pixels), ${rounds} interleaved rounds; ${cpus().length} cores, load ${l1.toFixed(2)} / ${l5.toFixed(2)} (1 / 5 min)`,
);
console.log(
  '| method + method, precision, shadows | ms/image (median) | min | M rays/s | × stable+watertight f64 | target ms |',
);
console.log('|---|---:|---:|---:|---:|---:|');
t.forEach((x, i) => {
  const r = rows[i];
  console.log(
    `| ${r.label} | ${x.medianMs.toFixed(2)} | ${x.minMs.toFixed(2)} | ${(r.rays / x.medianMs / 1e3).toFixed(1)} | ${(x.medianMs / ref).toFixed(2)} | ${budget(r)} |`,
  );
});
