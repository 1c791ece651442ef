// The crack view: a small closed mesh seen through a grid of parallel rays,
// zoomed onto a shared vertex or edge so far that one pixel is one ulp of the
// rays' origins (in the chosen precision). Each pixel is tested against every
// triangle with the chosen method; a pixel the method misses on every
// triangle while the reference hits one is a crack (painted red and counted),
// the reverse a false hit. The reference is `robust`, whose verdicts are
// `exact`'s (certified, with exact's BigInt fallback; tests/stability) —
// exact alone would take seconds per image. Pure: runs in the page's worker.

import { intersectTriangles, type Precision, type TriangleMethod } from '../math';
import { CRACK, FALSE_HIT, type CrackImage } from './crackImage';
import { fan, icosphere, unit } from './hardcases';

export type CrackMesh = 'fan' | 'icosphere';
export type CrackAim = 'vertex' | 'edge';

export interface CrackOptions {
  mesh: CrackMesh;
  aim: CrackAim;
  method: Exclude<TriangleMethod, 'exact'>;
  precision: Precision;
  /** ulps of the origin per pixel (a power of two; 1 by default) */
  ulpsPerPixel?: number;
  /** pixels per side */
  size?: number;
}

const cross = (a: number[], b: number[]) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

/** The spacing of doubles (or floats) at |x|. */
function ulpAt(x: number, precision: Precision): number {
  const e = Math.floor(Math.log2(Math.abs(x)));
  return 2 ** (e - (precision === 'float32' ? 23 : 52));
}

/** Aim point and view direction: a vertex (or a point on one of its edges) seen nearly head-on. */
function aimAt(mesh: CrackMesh, aim: CrackAim): { verts: number[][]; faces: number[][]; p: number[]; d: number[] } {
  const { verts, faces } = mesh === 'fan' ? fan() : icosphere();
  const v = mesh === 'fan' ? 0 : 3; // the fan's apex; an icosphere vertex of valence 5
  const q = verts[v];
  // An edge from v shared by two faces: the first face at v gives it.
  const f = faces.find((fc) => fc.includes(v))!;
  const w = f[(f.indexOf(v) + 1) % 3];
  const p = aim === 'vertex' ? q : [0, 1, 2].map((j) => q[j] + 0.37 * (verts[w][j] - q[j]));
  // Looking down −z at the fan; at the icosphere, towards its centre, slightly off-axis.
  const d: number[] = mesh === 'fan' ? unit(-0.15, 0.1, -1) : unit(0.13 - p[0], -0.07 - p[1], 0.05 - p[2]);
  return { verts, faces, p, d };
}

export function castCracks(o: CrackOptions): CrackImage {
  const size = Math.max(8, Math.min(256, Math.floor(o.size ?? 128)));
  const { verts, faces, p, d } = aimAt(o.mesh, o.aim);
  const up = Math.abs(d[2]) < 0.9 ? [0, 0, 1] : [0, 1, 0];
  const U = unit(...(cross(d, up) as [number, number, number])),
    V = cross(U, d);
  const e0 = [0, 1, 2].map((j) => p[j] - 3 * d[j]);
  const px = ulpAt(Math.max(...e0.map(Math.abs)), o.precision) * (o.ulpsPerPixel ?? 1);
  const halfWidth = (px * size) / 2;
  const n = size * size;
  const rays = new Float64Array(6 * n);
  for (let r = 0; r < size; r++)
    for (let c = 0; c < size; c++) {
      const x = (c + 0.5 - size / 2) * px,
        y = (size / 2 - r - 0.5) * px;
      rays.set(
        [e0[0] + x * U[0] + y * V[0], e0[1] + x * U[1] + y * V[1], e0[2] + x * U[2] + y * V[2], ...d],
        6 * (r * size + c),
      );
    }
  const tris = new Float64Array(9 * n);
  const out = new Float64Array(n);
  const best = new Float64Array(n).fill(Infinity);
  const face = new Int16Array(n).fill(-1);
  const ref = new Uint8Array(n);
  faces.forEach((f, k) => {
    const t = [...verts[f[0]], ...verts[f[1]], ...verts[f[2]]];
    for (let i = 0; i < n; i++) tris.set(t, 9 * i);
    intersectTriangles(rays, tris, out, { method: o.method, precision: o.precision });
    for (let i = 0; i < n; i++)
      if (out[i] < best[i]) {
        best[i] = out[i];
        face[i] = k;
      }
    intersectTriangles(rays, tris, out, { method: 'robust' });
    for (let i = 0; i < n; i++) if (out[i] !== Infinity) ref[i] = 1;
  });
  const pixels = new Uint8Array(n);
  let cracks = 0,
    falseHits = 0,
    referenceHits = 0;
  for (let i = 0; i < n; i++) {
    referenceHits += ref[i];
    if (face[i] >= 0) pixels[i] = ref[i] ? 1 + (face[i] % 253) : FALSE_HIT;
    else if (ref[i]) pixels[i] = CRACK;
    if (pixels[i] === CRACK) cracks++;
    if (pixels[i] === FALSE_HIT) falseHits++;
  }
  return { size, pixels, cracks, falseHits, referenceHits, halfWidth, aimPoint: p };
}
