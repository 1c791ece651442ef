// How the 3D view frames the scene at any scale (issue 10: the tiny far
// sphere showed an empty view — the camera framed e and a sphere 10⁸ apart,
// so neither was a pixel wide). Three regimes, decided from the state:
//
//   one   everything fits one view (every preset, most hard cases);
//   far   the primitive is tiny next to its distance from e: the main view
//         frames the primitive and an inset frames e, joined by the ray;
//   huge  the sphere is huge next to e's distance from it (e 10⁻³ above a
//         sphere of radius 10⁸): the view frames e and the hit, and the
//         sphere is drawn as its tangent plane there.
//
// Each view has a centre, a size (scene units) and a grid square (a power of
// ten) to write its scale with. d is drawn `dScale` times its length when it
// would otherwise be too short or too long to see. Written into one framing
// object the model keeps: nothing is allocated per call.

import type { Vec3 } from '../math';
import type { AppState } from './state';

/**
 * Two things whose sizes differ by more than this share no view: at 40× the
 * smaller is under 2.5% of the view — a few pixels of a 720-pixel canvas.
 */
export const SCALE_GAP = 40;

export type Regime = 'one' | 'far' | 'huge';

export interface Framing {
  regime: Regime;
  /** What the main view frames: its centre and size (the width it should show, in scene units). */
  main: Vec3;
  mainSize: number;
  /** Regime far: the inset around e. */
  near: Vec3;
  nearSize: number;
  /** The shown primitives' box: centre and largest extent. */
  prim: Vec3;
  primSize: number;
  /** From e to the primitives' centre. */
  distance: number;
  /** Where the ray's line passes closest to the primitives' centre (t ≥ 0): the ray is drawn through it. */
  closest: Vec3;
  /** d is drawn this many times its length (1 unless it would be too short or too long to see). */
  dScale: number;
  /** Regime huge: the sphere's surface point nearest the view, and the outward normal there. */
  patch: Vec3;
  patchNormal: Vec3;
  /** The grid square of the main view and of the inset: powers of ten. */
  mainCell: number;
  nearCell: number;
}

const v = (): Vec3 => ({ x: NaN, y: NaN, z: NaN });

export function createFraming(): Framing {
  return {
    regime: 'one',
    main: v(),
    mainSize: 1,
    near: v(),
    nearSize: 1,
    prim: v(),
    primSize: 1,
    distance: 0,
    closest: v(),
    dScale: 1,
    patch: v(),
    patchNormal: v(),
    mainCell: 1,
    nearCell: 1,
  };
}

/** A grid square for a view `size` wide: the power of ten nearest a fifth of it. */
export function gridCell(size: number): number {
  if (!(size > 0) || !Number.isFinite(size)) return 1;
  return Math.pow(10, Math.round(Math.log10(size / 5)));
}

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));

/** A length that makes a view: positive and finite (1 otherwise). */
const usable = (x: number) => (x > 0 && Number.isFinite(x) ? x : 1);

// The box being grown (module scratch: nothing allocated per call).
let x0 = 0,
  y0 = 0,
  z0 = 0,
  x1 = 0,
  y1 = 0,
  z1 = 0;
function reset(): void {
  x0 = y0 = z0 = Infinity;
  x1 = y1 = z1 = -Infinity;
}
function grow(x: number, y: number, z: number, r: number): void {
  if (!Number.isFinite(x + y + z + r)) return;
  x0 = Math.min(x0, x - r);
  y0 = Math.min(y0, y - r);
  z0 = Math.min(z0, z - r);
  x1 = Math.max(x1, x + r);
  y1 = Math.max(y1, y + r);
  z1 = Math.max(z1, z + r);
}
const empty = () => x0 === Infinity;

/** Fills `f` from the state and exact's sphere hit (its t, NaN on a miss: where the huge regime looks). */
export function computeFraming(s: AppState, sphereHitT: number, f: Framing): Framing {
  const { e, d, center, radius: R, a, b, c } = s;
  const showSphere = s.view !== 'triangle';
  const showTriangle = s.view !== 'sphere';
  const dLen = Math.sqrt(d.x * d.x + d.y * d.y + d.z * d.z);

  // The primitives' box.
  reset();
  if (showSphere) grow(center.x, center.y, center.z, R);
  if (showTriangle) {
    grow(a.x, a.y, a.z, 0);
    grow(b.x, b.y, b.z, 0);
    grow(c.x, c.y, c.z, 0);
  }
  if (empty()) grow(e.x, e.y, e.z, 0);
  f.prim.x = (x0 + x1) / 2;
  f.prim.y = (y0 + y1) / 2;
  f.prim.z = (z0 + z1) / 2;
  const primSize = usable(Math.max(x1 - x0, y1 - y0, z1 - z0));
  f.primSize = primSize;
  const px = f.prim.x - e.x,
    py = f.prim.y - e.y,
    pz = f.prim.z - e.z;
  f.distance = Math.sqrt(px * px + py * py + pz * pz);
  const tc = dLen > 0 ? Math.max(0, (px * d.x + py * d.y + pz * d.z) / (dLen * dLen)) : 0;
  f.closest.x = e.x + tc * d.x;
  f.closest.y = e.y + tc * d.y;
  f.closest.z = e.z + tc * d.z;

  // Regime huge: e close to a sphere far larger than e's distance from it and than d.
  const gap = showSphere ? Math.abs(Math.sqrt(sq(e.x - center.x, e.y - center.y, e.z - center.z)) - R) : Infinity;
  if (showSphere && !showTriangle && 2 * R > SCALE_GAP * Math.max(gap, dLen)) {
    // The view: e and the nearer of the sphere's points on the ray (or the surface point below e).
    const hit = sphereHitT;
    const reach = Number.isFinite(hit) ? hit * dLen : gap;
    const size = usable(4 * Math.max(gap, reach));
    f.regime = 'huge';
    f.mainSize = size;
    const t = Number.isFinite(hit) ? hit / 2 : 0;
    f.main.x = e.x + t * d.x;
    f.main.y = e.y + t * d.y;
    f.main.z = e.z + t * d.z;
    const mx = f.main.x - center.x,
      my = f.main.y - center.y,
      mz = f.main.z - center.z;
    const ml = Math.sqrt(mx * mx + my * my + mz * mz) || 1;
    f.patchNormal.x = mx / ml;
    f.patchNormal.y = my / ml;
    f.patchNormal.z = mz / ml;
    f.patch.x = center.x + R * f.patchNormal.x;
    f.patch.y = center.y + R * f.patchNormal.y;
    f.patch.z = center.z + R * f.patchNormal.z;
    f.dScale = dLen > 0 ? clamp(dLen, size / SCALE_GAP, size / 2) / dLen : 1;
    f.near.x = f.main.x;
    f.near.y = f.main.y;
    f.near.z = f.main.z;
    f.nearSize = size;
  } else if (f.distance > SCALE_GAP * primSize) {
    // Regime far: the primitive big in the main view, e in the inset.
    f.regime = 'far';
    f.main.x = f.prim.x;
    f.main.y = f.prim.y;
    f.main.z = f.prim.z;
    f.mainSize = 2.5 * primSize;
    const nearSize = 2 * clamp(usable(dLen), primSize, f.distance / SCALE_GAP);
    f.nearSize = nearSize;
    f.dScale = dLen > 0 ? clamp(dLen, nearSize / SCALE_GAP, nearSize / 2) / dLen : 1;
    const k = f.dScale / 2;
    f.near.x = e.x + k * d.x;
    f.near.y = e.y + k * d.y;
    f.near.z = e.z + k * d.z;
  } else {
    // Regime one: e, the drawn tip of d and the primitives in one box.
    f.regime = 'one';
    reset();
    grow(e.x, e.y, e.z, 0);
    if (showSphere) grow(center.x, center.y, center.z, R);
    if (showTriangle) {
      grow(a.x, a.y, a.z, 0);
      grow(b.x, b.y, b.z, 0);
      grow(c.x, c.y, c.z, 0);
    }
    const size0 = usable(Math.sqrt(sq(x1 - x0, y1 - y0, z1 - z0)));
    f.dScale = dLen > 0 ? clamp(dLen, size0 / SCALE_GAP, 2 * size0) / dLen : 1;
    grow(e.x + f.dScale * d.x, e.y + f.dScale * d.y, e.z + f.dScale * d.z, 0);
    f.main.x = (x0 + x1) / 2;
    f.main.y = (y0 + y1) / 2;
    f.main.z = (z0 + z1) / 2;
    f.mainSize = Math.max(1.5, Math.sqrt(sq(x1 - x0, y1 - y0, z1 - z0)));
    f.near.x = f.main.x;
    f.near.y = f.main.y;
    f.near.z = f.main.z;
    f.nearSize = f.mainSize;
  }
  if (f.regime !== 'huge') {
    f.patch.x = f.patch.y = f.patch.z = NaN;
    f.patchNormal.x = f.patchNormal.y = f.patchNormal.z = NaN;
  }
  f.mainCell = gridCell(f.mainSize);
  f.nearCell = gridCell(f.nearSize);
  return f;
}

function sq(x: number, y: number, z: number): number {
  return x * x + y * y + z * z;
}
