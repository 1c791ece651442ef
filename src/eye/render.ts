// The image the eye at e sees: one ray per pixel cast over the scene's sphere
// and triangle with the chosen methods and precision (castRays), the nearest
// hit shaded — the sphere by its normal under a point light (Lambert), the
// triangle by its barycentric coordinates (α, β, γ as three colours) — and
// misses left as background. Optional: "wrong pixels", every pixel whose
// verdict (which primitive, or none) differs from robust's, whose verdicts are
// exact's, painted magenta; and shadows, one shadow ray per lit hit towards
// the light, leaving the surface in one of three ways (spawn.ts), with the
// self-shadowed pixels it should not have ("acne") counted.
//
// Pure and synchronous: the worker (worker.ts) and the main-thread fallback
// call the same function. Nothing allocates per pixel; the scratch grows only
// with the image size.

import {
  castRays,
  createCastHits,
  createCastScratch,
  type CastHits,
  type CastOptions,
  type CastScene,
  type CastScratch,
  type CastSphereMethod,
  type CastTriangleMethod,
  type Precision,
  type Vec3,
} from '../math';
import { cameraBasis, createCamera, fillPixelRays, pixelOf, shownMiddle, type Camera, type EyeShow } from './camera';
import { ALPHA, AMBIENT, BACKGROUND, BETA, GAMMA, SPHERE, TRIANGLE_DARK, WRONG } from './palette';
import {
  createSurfacePoint,
  offsetOrigin,
  SHADOW_EPSILON,
  SHADOW_MODES,
  sphereSurfacePoint,
  triangleSurfacePoint,
  type ShadowMode,
} from './spawn';

/** The scene as the page's state holds it. */
export interface EyeScene {
  e: Vec3;
  /** The explained ray's direction: marks its pixel; the camera does not look along it. */
  d: Vec3;
  center: Vec3;
  radius: number;
  a: Vec3;
  b: Vec3;
  c: Vec3;
}

export { SHADOW_MODES, type ShadowMode } from './spawn';

export interface EyeOptions {
  sphereMethod?: CastSphereMethod;
  triangleMethod?: CastTriangleMethod;
  precision?: Precision;
  /** The primary rays' range, as for the explained ray (default [0, ∞)). */
  tMin?: number;
  tMax?: number;
  cullBackfaces?: boolean;
  /** Image size (256 × 144 by default; 512 × 288 for the large image). */
  width?: number;
  height?: number;
  /** Vertical field of view in degrees (default 50). */
  fovDeg?: number;
  /** Where the camera looks (default: the middle of the shown primitives, shownMiddle). */
  target?: Vec3;
  /**
   * Which primitives are cast (default both), as the page's `view` shows them:
   * a hidden one is not in the image, casts no shadow and is not in the wrong-pixel reference.
   */
  show?: EyeShow;
  /** Paint and count the pixels whose verdict differs from robust's. */
  wrongPixels?: boolean;
  /** Shadow rays and how they leave the surface (default 'off'). */
  shadows?: ShadowMode;
  /** The point light (default: defaultLight, above and to the right of the eye's view). */
  light?: Vec3;
}

export interface EyeCounts {
  /** Pixels whose nearest hit is the sphere, the triangle, or nothing. */
  sphere: number;
  triangle: number;
  background: number;
  /** Pixels whose verdict differs from robust's (0 unless wrongPixels). */
  wrong: number;
  /** Shadow rays cast (one per hit whose surface faces the light). */
  shadowRays: number;
  /** Of those, the blocked ones. */
  shadowed: number;
  /** Of those, the ones blocked by the primitive they leave where exact arithmetic says it cannot be: acne. */
  acne: number;
}

export interface EyeImage {
  width: number;
  height: number;
  /** RGBA, row by row from the top left (an ImageData's layout). */
  pixels: Uint8ClampedArray;
  counts: EyeCounts;
  /** The pixel the explained ray (e, d) passes through, or −1 when out of view. */
  explainedPixel: number;
  /** The light used. */
  light: Vec3;
}

export interface EyeScratch {
  cam: Camera;
  rays: Float64Array;
  hits: CastHits;
  ref: CastHits;
  shadowRays: Float64Array;
  shadowHits: CastHits;
  /** For each shadow ray, its pixel. */
  shadowPixel: Int32Array;
  /** Per pixel: NO_SHADOW_RAY, SELF_HIT_IMPOSSIBLE (exactly, the ray cannot meet the surface it leaves) or SELF_HIT_POSSIBLE. */
  shadowKind: Uint8Array;
  /** One hit point, for sphereSurfacePoint. */
  hit: Float64Array;
  /** A 32-bit view of the image's pixels, for the background fill. */
  words: Uint32Array | null;
  /** Per pixel: the Lambert factor n·l (sphere) for the shading after the shadow cast. */
  lambert: Float32Array;
  scene: CastScene;
  cast: CastScratch;
  castOptions: CastOptions;
  middle: Vec3;
  light: Vec3;
  point: ReturnType<typeof createSurfacePoint>;
}

export function createEyeScratch(): EyeScratch {
  return {
    cam: createCamera(),
    rays: new Float64Array(0),
    hits: createCastHits(0),
    ref: createCastHits(0),
    shadowRays: new Float64Array(0),
    shadowHits: createCastHits(0),
    shadowPixel: new Int32Array(0),
    shadowKind: new Uint8Array(0),
    lambert: new Float32Array(0),
    hit: new Float64Array(3),
    words: null,
    scene: { spheres: new Float64Array(4), triangles: new Float64Array(9) },
    cast: createCastScratch(),
    castOptions: {},
    middle: { x: 0, y: 0, z: 0 },
    light: { x: 0, y: 0, z: 0 },
    point: createSurfacePoint(),
  };
}

function grow(s: EyeScratch, n: number): void {
  if (s.hits.t.length >= n) return;
  s.rays = new Float64Array(6 * n);
  s.hits = createCastHits(n);
  s.ref = createCastHits(n);
  s.shadowRays = new Float64Array(6 * n);
  s.shadowHits = createCastHits(n);
  s.shadowPixel = new Int32Array(n);
  s.shadowKind = new Uint8Array(n);
  s.lambert = new Float32Array(n);
}

/**
 * The default light: behind the eye, above and to its right, so the sides the
 * eye sees are mostly lit (the whole lit side shows acne when there is acne),
 * the terminator shows near the sphere's lower left limb and shadows fall back
 * into the scene. D = |middle − e| (1 if e is the middle).
 *   L = e + D·(0.45·r + 0.55·v − 0.35·f)
 * (A light high above the eye, 0.6·r + 0.8·v + 0.2·f, left most of the
 * default sphere's visible side unlit: a dark disc on the page.)
 */
export function defaultLight(cam: Camera, middle: Vec3, out: Vec3): Vec3 {
  const D = Math.hypot(middle.x - cam.ex, middle.y - cam.ey, middle.z - cam.ez) || 1;
  out.x = cam.ex + D * (0.45 * cam.rx + 0.55 * cam.vx - 0.35 * cam.fx);
  out.y = cam.ey + D * (0.45 * cam.ry + 0.55 * cam.vy - 0.35 * cam.fy);
  out.z = cam.ez + D * (0.45 * cam.rz + 0.55 * cam.vz - 0.35 * cam.fz);
  return out;
}

function emptyCounts(): EyeCounts {
  return { sphere: 0, triangle: 0, background: 0, wrong: 0, shadowRays: 0, shadowed: 0, acne: 0 };
}

function resetCounts(c: EyeCounts): void {
  c.sphere = c.triangle = c.background = c.wrong = c.shadowRays = c.shadowed = c.acne = 0;
}

const id = (x: number): number => x;

/** An image to render into (reused: renderEye writes its pixels and counts in place when the size fits). */
export function createEyeImage(): EyeImage {
  return {
    width: 0,
    height: 0,
    pixels: new Uint8ClampedArray(0),
    counts: emptyCounts(),
    explainedPixel: -1,
    light: { x: NaN, y: NaN, z: NaN },
  };
}

const shared = createEyeScratch();

const NO_SHADOW_RAY = 0;
const SELF_HIT_IMPOSSIBLE = 1;
const SELF_HIT_POSSIBLE = 2;

/**
 * Renders the eye's image of the scene into `out` (its pixels reused when the
 * size matches, else replaced). Bad geometry (NaN, zero radius, a degenerate
 * triangle) never hits: background. An unknown method, precision, shadow mode
 * or an out-of-range size or field of view throws a RangeError.
 */
export function renderEye(
  scene: EyeScene,
  options: EyeOptions = {},
  out: EyeImage = createEyeImage(),
  s: EyeScratch = shared,
): EyeImage {
  const shadows = options.shadows ?? 'off';
  if (!SHADOW_MODES.includes(shadows)) throw new RangeError(`shadows must be one of ${SHADOW_MODES.join(', ')}`);
  const precision = options.precision ?? 'float64';
  const f32 = precision === 'float32';
  const r = f32 ? Math.fround : id;
  // (r only outside the pixel loop; inside it the two precisions are written out.)
  const { e, center, a, b, c } = scene;
  const show = options.show ?? 'both';
  if (show !== 'both' && show !== 'sphere' && show !== 'triangle')
    throw new RangeError(`show must be one of both, sphere, triangle (got ${String(show)})`);
  const middle = shownMiddle(scene, show, s.middle);
  const target = options.target ?? middle;
  const cam = cameraBasis(s.cam, e, target, options);
  const W = cam.width,
    H = cam.height,
    n = W * H;
  grow(s, n);
  if (out.pixels.length !== 4 * n) out.pixels = new Uint8ClampedArray(4 * n);
  out.width = W;
  out.height = H;
  out.explainedPixel = pixelOf(cam, scene.d);
  const L = options.light ?? defaultLight(cam, middle, s.light);
  out.light.x = L.x;
  out.light.y = L.y;
  out.light.z = L.z;

  const castScene = s.scene;
  const sp = castScene.spheres,
    tr = castScene.triangles;
  sp[0] = center.x;
  sp[1] = center.y;
  sp[2] = center.z;
  // A hidden primitive is made bad input, which never hits (the kernels' contract):
  // its index stays, so primitive 0 is the sphere and 1 the triangle either way.
  sp[3] = show === 'triangle' ? NaN : scene.radius;
  tr[0] = show === 'sphere' ? NaN : a.x;
  tr[1] = a.y;
  tr[2] = a.z;
  tr[3] = b.x;
  tr[4] = b.y;
  tr[5] = b.z;
  tr[6] = c.x;
  tr[7] = c.y;
  tr[8] = c.z;

  fillPixelRays(cam, s.rays);
  const o = s.castOptions;
  o.sphereMethod = options.sphereMethod ?? 'stable';
  o.triangleMethod = options.triangleMethod ?? 'watertight';
  o.precision = precision;
  o.tMin = options.tMin;
  o.tMax = options.tMax;
  o.cullBackfaces = options.cullBackfaces === true;
  o.barycentrics = true;
  o.count = n;
  o.scratch = s.cast;
  castRays(s.rays, castScene, s.hits, o);
  const { t, primitive: prim, beta, gamma } = s.hits;

  const counts = out.counts;
  resetCounts(counts);

  // The eye, its rays' directions and the scene as the precision sees them.
  const ex = r(e.x),
    ey = r(e.y),
    ez = r(e.z);
  const cx = r(center.x),
    cy = r(center.y),
    cz = r(center.z),
    R = r(scene.radius);
  const lightInside = Math.hypot(L.x - cx, L.y - cy, L.z - cz) < R;
  // The triangle's unit normal (b − a) × (c − a), for shading sides only.
  const e1x = b.x - a.x,
    e1y = b.y - a.y,
    e1z = b.z - a.z;
  const e2x = c.x - a.x,
    e2y = c.y - a.y,
    e2z = c.z - a.z;
  const tnx = e1y * e2z - e1z * e2y,
    tny = e1z * e2x - e1x * e2z,
    tnz = e1x * e2y - e1y * e2x;

  const rays = s.rays,
    px = out.pixels,
    kind = s.shadowKind,
    lam = s.lambert,
    sr = s.shadowRays,
    sIdx = s.shadowPixel,
    hp = s.hit;
  const pt = s.point;
  // Every pixel starts as background (one 32-bit fill); hits are drawn over it.
  backgroundFill(s, px);
  let m = 0;
  for (let k = 0; k < n; k++) {
    kind[k] = NO_SHADOW_RAY;
    const q = prim[k];
    if (q < 0) continue;
    const i = 6 * k;
    const tk = t[k];
    // The hit point as computed in the precision in use: p = e + t·d.
    let dx = rays[i + 3],
      dy = rays[i + 4],
      dz = rays[i + 5];
    let hx: number, hy: number, hz: number;
    if (f32) {
      dx = Math.fround(dx);
      dy = Math.fround(dy);
      dz = Math.fround(dz);
      hx = Math.fround(ex + Math.fround(tk * dx));
      hy = Math.fround(ey + Math.fround(tk * dy));
      hz = Math.fround(ez + Math.fround(tk * dz));
    } else {
      hx = ex + tk * dx;
      hy = ey + tk * dy;
      hz = ez + tk * dz;
    }
    let nx: number, ny: number, nz: number;
    if (q === 0) {
      counts.sphere++;
      nx = (hx - cx) / R;
      ny = (hy - cy) / R;
      nz = (hz - cz) / R;
    } else {
      counts.triangle++;
      nx = tnx;
      ny = tny;
      nz = tnz;
    }
    // The side the eye sees: the normal turned towards the incoming ray.
    const outer = nx * dx + ny * dy + nz * dz < 0;
    if (!outer) {
      nx = -nx;
      ny = -ny;
      nz = -nz;
    }
    const lx = L.x - hx,
      ly = L.y - hy,
      lz = L.z - hz;
    const nl = nx * lx + ny * ly + nz * lz;
    const facing = nl > 0;
    // Lambert's n·l̂ for the sphere (n·l over |n||l|: n is unit only to rounding).
    lam[k] = q === 0 && facing ? nl / Math.sqrt((nx * nx + ny * ny + nz * nz) * (lx * lx + ly * ly + lz * lz)) : 0;
    if (shadows === 'off' || !facing) {
      shade(px, k, q, beta, gamma, lam, facing || shadows === 'off', shadows !== 'off');
      continue;
    }
    // A shadow ray towards the light, d = L − origin (the light at t = 1).
    const j = 6 * m;
    if (shadows === 'offset') {
      if (q === 0) {
        hp[0] = hx;
        hp[1] = hy;
        hp[2] = hz;
        sphereSurfacePoint(hp, 0, sp, 0, precision, pt);
      } else triangleSurfacePoint(beta, gamma, k, tr, 0, precision, pt);
      // Leave on the lit side: along the normal oriented towards the light.
      offsetOrigin(pt, pt.nx * lx + pt.ny * ly + pt.nz * lz >= 0 ? 1 : -1, precision, sr, j);
    } else {
      sr[j] = hx;
      sr[j + 1] = hy;
      sr[j + 2] = hz;
    }
    sr[j + 3] = L.x - sr[j];
    sr[j + 4] = L.y - sr[j + 1];
    sr[j + 5] = L.z - sr[j + 2];
    sIdx[m] = k;
    // Exact arithmetic cannot self-hit leaving a flat triangle, or a sphere's outside,
    // towards the light; nor its inside towards a light inside it. From the inside
    // towards a light outside, the far wall is a real shadow.
    kind[k] = q === 0 && !outer && !lightInside ? SELF_HIT_POSSIBLE : SELF_HIT_IMPOSSIBLE;
    m++;
  }
  counts.background = n - counts.sphere - counts.triangle;

  if (m > 0) {
    o.tMin = shadows === 'epsilon' ? SHADOW_EPSILON : 0;
    o.tMax = 1;
    // A back face blocks light as well as a front face.
    o.cullBackfaces = false;
    o.barycentrics = false;
    o.count = m;
    castRays(sr, castScene, s.shadowHits, o);
    const sp2 = s.shadowHits.primitive;
    counts.shadowRays = m;
    for (let w = 0; w < m; w++) {
      const k = sIdx[w];
      const q = prim[k];
      const blocker = sp2[w];
      const blocked = blocker >= 0;
      if (blocked) {
        counts.shadowed++;
        if (blocker === q && kind[k] === SELF_HIT_IMPOSSIBLE) counts.acne++;
      }
      shade(px, k, q, beta, gamma, lam, !blocked, true);
    }
  }

  if (options.wrongPixels === true) counts.wrong = paintWrong(s, castScene, o, options, n, px);
  return out;
}

/**
 * Writes pixel k: the sphere Lambert-shaded (lam[k] = n·l̂), the triangle by
 * (α, β, γ) from betas[k], gammas[k]; lit false is in shadow (or facing away).
 * Arrays and flags in, no doubles: a call passing doubles boxes each one.
 */
function shade(
  px: Uint8ClampedArray,
  k: number,
  q: number,
  betas: Float64Array,
  gammas: Float64Array,
  lam: Float32Array,
  lit: boolean,
  lighting: boolean,
): void {
  const o = 4 * k;
  if (q === 0) {
    const f = lit ? AMBIENT + (1 - AMBIENT) * lam[k] : AMBIENT;
    px[o] = SPHERE[0] * f;
    px[o + 1] = SPHERE[1] * f;
    px[o + 2] = SPHERE[2] * f;
    px[o + 3] = 255;
    return;
  }
  // α, β, γ clamped to [0, 1] for colour only (an edge hit can compute 1 + ulp).
  const beta = betas[k],
    gamma = gammas[k];
  const B = beta > 0 ? (beta < 1 ? beta : 1) : 0;
  const G = gamma > 0 ? (gamma < 1 ? gamma : 1) : 0;
  const A = 1 - B - G > 0 ? 1 - B - G : 0;
  const f = lighting && !lit ? TRIANGLE_DARK : 1;
  px[o] = (A * ALPHA[0] + B * BETA[0] + G * GAMMA[0]) * f;
  px[o + 1] = (A * ALPHA[1] + B * BETA[1] + G * GAMMA[1]) * f;
  px[o + 2] = (A * ALPHA[2] + B * BETA[2] + G * GAMMA[2]) * f;
  px[o + 3] = 255;
}

/** The RGBA background as one 32-bit word, in this machine's byte order. */
const LITTLE = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
const BG32 = LITTLE
  ? ((255 << 24) | (BACKGROUND[2] << 16) | (BACKGROUND[1] << 8) | BACKGROUND[0]) >>> 0
  : ((BACKGROUND[0] << 24) | (BACKGROUND[1] << 16) | (BACKGROUND[2] << 8) | 255) >>> 0;

/** Fills the image with the background colour through a 32-bit view (kept while the buffer is the same). */
function backgroundFill(s: EyeScratch, px: Uint8ClampedArray): void {
  if (s.words === null || s.words.buffer !== px.buffer || s.words.length !== px.length >> 2)
    s.words = new Uint32Array(px.buffer, px.byteOffset, px.length >> 2);
  s.words.fill(BG32);
}

/**
 * Casts the same pixel rays with robust (float64: exact's verdicts) and paints
 * magenta every pixel whose verdict — which primitive, or none — differs;
 * returns how many. When both methods already are robust in float64 the image
 * is its own reference (castRays is deterministic), so nothing is recast.
 */
function paintWrong(
  s: EyeScratch,
  scene: CastScene,
  o: CastOptions,
  options: EyeOptions,
  n: number,
  px: Uint8ClampedArray,
): number {
  const mine = s.hits.primitive;
  const same =
    (options.sphereMethod ?? 'stable') === 'robust' &&
    (options.triangleMethod ?? 'watertight') === 'robust' &&
    (options.precision ?? 'float64') === 'float64';
  if (same) return 0;
  o.sphereMethod = 'robust';
  o.triangleMethod = 'robust';
  o.precision = 'float64';
  o.tMin = options.tMin;
  o.tMax = options.tMax;
  o.cullBackfaces = options.cullBackfaces === true;
  o.barycentrics = false;
  o.count = n;
  castRays(s.rays, scene, s.ref, o);
  const ref = s.ref.primitive;
  let wrong = 0;
  for (let k = 0; k < n; k++)
    if (mine[k] !== ref[k]) {
      wrong++;
      const o = 4 * k;
      px[o] = WRONG[0];
      px[o + 1] = WRONG[1];
      px[o + 2] = WRONG[2];
      px[o + 3] = 255;
    }
  return wrong;
}
