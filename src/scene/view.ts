// The three.js view: one ray, one sphere, one triangle, their hit points,
// normals, labels and the barycentric tint, at any scale. Every three.js
// object is created once in the constructor and updated in place by
// update(); rendering happens only when render() is asked for (after a state
// change or a camera move).
//
// Scale (src/state/framing.ts): the main view frames what the model's
// framing says; in regime `far` a second camera draws an inset around e into
// a corner of the canvas, the two joined by the ray and a connector that says
// how far apart they are; in regime `huge` the sphere is drawn as its tangent
// plane at the view. Each view's grid square is a power of ten, written in
// the legend. Geometry is placed relative to a nearby origin (the sphere at
// its centre, the triangle at a, the ray's pieces at e and at the primitive)
// so the GPU's float32 never sees a coordinate of 10⁸ next to a size of 1:
// three.js forms each object's model-view matrix in doubles.

import {
  AmbientLight,
  ArrowHelper,
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  Group,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  Object3D,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { Vec3 } from '../math';
import type { Framing } from '../state/framing';
import type { Model } from '../state/model';
import { formatNumber, powerOfTen } from '../state/numbers';
import type { AppState } from '../state/state';
import { LabelLayer } from './labels';

/** Okabe–Ito colours: distinguishable with the common colour blindnesses. */
export const COLORS = {
  sphere: 0x0072b2,
  triangle: 0xe69f00,
  ray: 0x222222,
  rayDark: 0xeeeeee,
  hit: 0xd55e00,
  normal: 0x009e73,
  alpha: 0xd55e00,
  beta: 0x56b4e9,
  gamma: 0x009e73,
  handle: 0xcc79a7,
};

/** The axes x, y, z: the legend's colours (style.css .axis-x, .axis-y, .axis-z), lighter in the dark theme. */
const AXIS_COLORS = [0xd62020, 0x1f9e1f, 0x2050e0];
const AXIS_COLORS_DARK = [0xff6b6b, 0x4cd964, 0x6ea0ff];

/** The views drawn into the canvas: the main one, and the inset around e (regime far). */
export const MAIN = 0;
export const INSET = 1;

/** The labels, by index into the label layer. */
export const LABEL = { e: 0, tip: 1, center: 2, R: 3, a: 4, b: 5, c: 6, t0: 7, t1: 8, t: 9 } as const;
const LABEL_SPECS = [
  { text: 'e', cls: 'pt-label ray' },
  { text: 'e + d', cls: 'pt-label ray' },
  { text: 'centre c', cls: 'pt-label sphere' },
  { text: 'R', cls: 'pt-label sphere' },
  { text: 'a', cls: 'pt-label triangle' },
  { text: 'b', cls: 'pt-label triangle' },
  { text: 'vertex c', cls: 'pt-label triangle' },
  { text: 't₀', cls: 'hit-label' },
  { text: 't₁', cls: 'hit-label' },
  { text: 't', cls: 'hit-label' },
];
/** The hit labels first: they are the ones that pile up, and the point labels sit by their handles. */
const LABEL_ORDER = [LABEL.t0, LABEL.t1, LABEL.t, LABEL.e, LABEL.tip, LABEL.center, LABEL.R, LABEL.a, LABEL.b, LABEL.c];

/** Hit marks and their obstacle: a disc this many CSS px across on screen. */
const MARK_PX = 5;
/** The inset's share of the canvas (regime far), and its margin from the corner, in CSS px. */
const INSET_W = 0.32;
const INSET_H = 0.36;
const INSET_MARGIN = 8;
/** How much of the view the fitted scene fills (room for the labels). */
const FILL = 0.78;

/**
 * Lines share the unlit meshes' material type. A software WebGL (SwiftShader:
 * a deck's figure on a machine without a GPU, CI's Chromium) compiles a
 * pipeline for each distinct program × primitive × depth, cull and blend setup
 * the first frame draws, at tens of ms each (measured by skipping draws in the
 * page: without the 4 line pipelines the first frame's GPU work fell from ~670
 * to ~440 ms). Drawn with three.js's line materials, vertex colours and
 * dashes, and as line strips, the step figure's first frame had 7 of them;
 * every line here is a LineSegments with a MeshBasicMaterial, which the
 * meshes' program draws as well.
 */
function lines(positions: Float32Array, material: MeshBasicMaterial): LineSegments {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(positions, 3));
  return new LineSegments(g, material);
}

const segment = (material: MeshBasicMaterial): LineSegments => lines(new Float32Array(6), material);

/** How many dashes the ray behind e is drawn with (baked into its geometry, not a dashed material). */
const DASHES = 28;
/** A dash's share of its period (the old dashed material's 1/48 dash and 1/70 gap of the view). */
const DASH_SHARE = 70 / (48 + 70);

/** The grid's 20 × 20 squares of side 1 around the origin (GridHelper's lines): the two centre lines, or the others. */
function gridLines(centre: boolean): Float32Array {
  const out: number[] = [];
  for (let k = -10; k <= 10; k++) {
    if ((k === 0) !== centre) continue;
    out.push(-10, 0, k, 10, 0, k, k, 0, -10, k, 0, 10);
  }
  return new Float32Array(out);
}

/** An arrow whose shaft is a LineSegments with a MeshBasicMaterial (see `lines`): ArrowHelper's own is a line strip. */
function arrow(dir: Vector3, length: number, color: number, head: number, width: number): ArrowHelper {
  const a = new ArrowHelper(dir, new Vector3(), length, color, head, width);
  const shaft = new LineSegments(a.line.geometry, new MeshBasicMaterial({ color, toneMapped: false }));
  shaft.matrixAutoUpdate = false;
  shaft.matrix.copy(a.line.matrix);
  shaft.scale.copy(a.line.scale);
  (a.line.material as MeshBasicMaterial).dispose();
  a.remove(a.line);
  a.line = shaft;
  a.add(shaft);
  return a;
}

/** The layer the handles are drawn in: after the rest, over a cleared depth buffer (on top, in the same pipeline as the other unlit meshes). */
export const HANDLE_LAYER = 1;

/**
 * The segment p → q drawn from `origin` (the line's position: its vertices
 * are p − origin and q − origin, small next to the view when the origin is
 * near it).
 */
function setSegment(line: LineSegments, origin: Vec3, p: Vec3, q: Vec3): void {
  line.position.set(origin.x, origin.y, origin.z);
  const pos = line.geometry.getAttribute('position') as BufferAttribute;
  pos.setXYZ(0, p.x - origin.x, p.y - origin.y, p.z - origin.z);
  pos.setXYZ(1, q.x - origin.x, q.y - origin.y, q.z - origin.z);
  pos.needsUpdate = true;
  line.geometry.computeBoundingSphere();
}

/** The segment q → p in DASHES dashes, drawn from `origin` (as setSegment). */
function setDashes(line: LineSegments, origin: Vec3, p: Vec3, q: Vec3): void {
  line.position.set(origin.x, origin.y, origin.z);
  const pos = line.geometry.getAttribute('position') as BufferAttribute;
  const dx = p.x - q.x,
    dy = p.y - q.y,
    dz = p.z - q.z;
  for (let i = 0; i < DASHES; i++) {
    const s0 = i / DASHES,
      s1 = (i + DASH_SHARE) / DASHES;
    pos.setXYZ(2 * i, q.x - origin.x + s0 * dx, q.y - origin.y + s0 * dy, q.z - origin.z + s0 * dz);
    pos.setXYZ(2 * i + 1, q.x - origin.x + s1 * dx, q.y - origin.y + s1 * dy, q.z - origin.z + s1 * dz);
  }
  pos.needsUpdate = true;
  line.geometry.computeBoundingSphere();
}

function triangleMesh(color: number, opacity: number): Mesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(9), 3));
  const m = new MeshBasicMaterial({
    color,
    transparent: true,
    opacity,
    side: DoubleSide,
    depthWrite: false,
    forceSinglePass: true,
  });
  return new Mesh(g, m);
}

/**
 * Makes the unlit objects under `root` share shader programs. three.js
 * compiles one program per distinct material setup (opaque or transparent,
 * with or without vertex normals, …); a software renderer — a deck's figure on
 * a machine without a GPU, or CI's Chromium — spends tens of milliseconds on
 * each before the first frame shows. Unlit materials become transparent (an
 * opaque colour blends to itself, and renderOrder −1 keeps them drawn before
 * the see-through ones, as when they were opaque), and their geometries drop
 * the normals they never read. The lit sphere keeps its own geometry's.
 */
export function shareBasicPrograms(root: Object3D): void {
  root.traverse((o) => {
    const { material, geometry } = o as Mesh;
    if (!(material instanceof MeshBasicMaterial)) return;
    if (!material.transparent) {
      material.transparent = true;
      o.renderOrder = Math.min(o.renderOrder, -1);
    }
    if (geometry?.hasAttribute('normal')) geometry.deleteAttribute('normal');
  });
}

/** The triangle p, q, r drawn from `origin` (vertices relative to it). */
function setTriangle(mesh: Mesh, origin: Vec3, p: Vec3, q: Vec3, r: Vec3): void {
  mesh.position.set(origin.x, origin.y, origin.z);
  const pos = mesh.geometry.getAttribute('position') as BufferAttribute;
  pos.setXYZ(0, p.x - origin.x, p.y - origin.y, p.z - origin.z);
  pos.setXYZ(1, q.x - origin.x, q.y - origin.y, q.z - origin.z);
  pos.setXYZ(2, r.x - origin.x, r.y - origin.y, r.z - origin.z);
  pos.needsUpdate = true;
  mesh.geometry.computeBoundingSphere();
}

/** Is WebGL rendered in software here (SwiftShader, llvmpipe)? Probed once on a throwaway canvas. */
function softwareWebGL(): boolean {
  try {
    const gl = document.createElement('canvas').getContext('webgl');
    if (!gl) return false;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch {
    return false;
  }
}

/**
 * An arrow of any length: drawn at unit length and scaled, since
 * ArrowHelper.setLength keeps its shaft at least 10⁻⁴ long (a 10⁻¹³ edge
 * would get a shaft a billion times too long).
 */
function setArrow(arrow: ArrowHelper, length: number, head: number, width: number): void {
  if (!(length > 0) || !Number.isFinite(length)) return;
  arrow.setLength(1, head / length, width / length);
  arrow.scale.setScalar(length);
}

/** A sub-triangle's tint grows with its barycentric weight. */
function tint(m: Mesh, w: number): void {
  (m.material as MeshBasicMaterial).opacity = 0.1 + 0.6 * Math.min(1, Math.abs(w));
}

const el = (tag: string, cls: string, text = ''): HTMLElement => {
  const x = document.createElement(tag);
  x.className = cls;
  if (text) x.textContent = text;
  return x;
};

const tmpA = new Vector3();
const tmpB = new Vector3();
const tmpC = new Vector3();
const tmpD = new Vector3();
const tmpR = new Vector3();
const tmpU = new Vector3();
const tmpN = new Vector3();
const Z = new Vector3(0, 0, 1);
const tmpP: Vec3 = { x: 0, y: 0, z: 0 };
const tmpM: Vec3 = { x: 0, y: 0, z: 0 };
const tmpS = { x: 0, y: 0 };
const tmpS2 = { x: 0, y: 0 };
/** The default viewing direction: from the front, a little to the right and above. */
const VIEW_DIR = new Vector3(0.12, 0.45, 0.88).normalize();

/** A point the camera fit must keep in view (module scratch for frame()). */
const FIT = Array.from({ length: 16 }, () => new Vector3());

export class SceneView {
  readonly renderer: WebGLRenderer;
  readonly labels: LabelLayer;
  /** The main camera (orbit controls drive it). */
  readonly camera: PerspectiveCamera;
  /** The inset's camera: the main camera's orientation, around e. */
  readonly insetCamera: PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly scene = new Scene();
  /**
   * Everything but the lights. Each pass draws it scaled and moved so the
   * camera sits about one unit from the point it looks at (renderCamera):
   * the GPU's float32 then sees coordinates near 1 at any scale (a sliver
   * 10⁻¹³ wide, a sphere 10⁸ away), where software WebGL otherwise loses
   * vertices near w = 0 and real GPUs their last digits.
   */
  readonly world = new Group();
  private readonly renderCamera = new PerspectiveCamera(45, 1, 0.001, 100);
  readonly canvas: HTMLCanvasElement;
  /** The legend under the scene: tints, normal, axes, the grid's square. */
  readonly legend: HTMLElement;
  /** Set by the stage: sizes the handles for a pass's camera; adds their discs to the label layout. */
  beforePass: ((camera: PerspectiveCamera, heightPx: number) => void) | null = null;
  handleObstacles: ((labels: LabelLayer) => void) | null = null;

  private readonly sphereGroup = new Group();
  private readonly triangleGroup = new Group();
  private readonly sphereMesh: Mesh;
  private readonly sphereWire: Mesh;
  private readonly spherePatch: Mesh;
  private readonly triMesh: Mesh;
  private readonly subTris: [Mesh, Mesh, Mesh];
  private readonly rayNear: LineSegments;
  private readonly rayFar: LineSegments;
  private readonly rayBack: LineSegments;
  private readonly dArrow: ArrowHelper;
  private readonly e1Arrow: ArrowHelper;
  private readonly e2Arrow: ArrowHelper;
  private readonly hitMarks: Mesh[];
  private readonly normals: ArrowHelper[];
  private readonly rayMaterial: MeshBasicMaterial;
  private readonly rayBackMaterial: MeshBasicMaterial;
  /** The grid's centre lines and its other lines (GridHelper's two colours), and their group. */
  private readonly gridCentre = new MeshBasicMaterial();
  private readonly gridRest = new MeshBasicMaterial();
  private readonly grid = new Group();
  private readonly axes = new Group();
  private readonly axisMaterials: MeshBasicMaterial[] = [];
  private readonly insetFrame: HTMLElement;
  private readonly insetCaption: HTMLElement;
  private readonly mainCaption: HTMLElement;
  private readonly connector: SVGLineElement;
  private readonly connectorText: HTMLElement;
  private readonly gridText: HTMLElement;
  private readonly legendTri: HTMLElement;
  /** The model's framing as of the last update (the regime, each view's centre and size). */
  private framing: Framing | null = null;
  private state: AppState | null = null;
  /** Label text and visibility, kept from update() for the layout in render(). */
  private readonly markShown = [false, false, false];
  private readonly clearColor = new Color();
  private readonly gridTint = new Color();
  /** The canvas's CSS size, kept by resize(): reading clientWidth would force a layout. */
  width = 1;
  height = 1;
  /** The legend's box in the view (CSS px), measured on resize and when its text changes. */
  private legendBox = { x: 0, y: 0, w: 0, h: 0 };
  /** The inset's rectangle (regime far), placed by placeInsetRect each frame. */
  private readonly inset = { x: 0, y: 0, w: 0, h: 0 };
  private legendStale = true;
  /** The caption boxes, as the legend's. */
  private captionBox = { x: 0, y: 0, w: 0, h: 0 };
  private insetCaptionBox = { x: 0, y: 0, w: 0, h: 0 };

  constructor(container: HTMLElement) {
    // Multisampling is free on a GPU but costs a software rasteriser most of
    // a frame (measured in headless Chromium's SwiftShader: 47 ms per pointer
    // move with it, 34 without, and 50 ms long tasks only with it), so it is
    // off where WebGL is software-rendered; ?aa=1 or ?aa=0 overrides.
    const aa = new URLSearchParams(location.search).get('aa');
    this.renderer = new WebGLRenderer({
      antialias: aa === '1' || (aa !== '0' && !softwareWebGL()),
      alpha: true,
      preserveDrawingBuffer: true,
    });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.autoClear = false;
    this.canvas = this.renderer.domElement;
    this.canvas.setAttribute('aria-label', 'Three-dimensional view of the ray, the sphere and the triangle');
    this.canvas.setAttribute('role', 'img');
    container.append(this.canvas);
    this.labels = new LabelLayer(LABEL_SPECS);
    this.labels.setOrder(LABEL_ORDER);
    container.append(this.labels.el);

    // The overlays: the inset's frame and caption, the main view's caption,
    // the connector between them, and the legend.
    this.insetFrame = el('div', 'inset-frame hidden');
    this.insetCaption = el('p', 'view-caption inset-caption');
    this.insetFrame.append(this.insetCaption);
    this.mainCaption = el('p', 'view-caption main-caption hidden');
    this.connectorText = el('p', 'connector-text hidden');
    this.connector = document.createElementNS('http://www.w3.org/2000/svg', 'line');
    this.connector.setAttribute('class', 'connector');
    this.connector.style.display = 'none';
    this.labels.el.querySelector('svg')?.append(this.connector);
    this.gridText = el('span', 'legend-grid');
    this.legendTri = el('p', 'legend-line');
    const sw = (cls: string) => el('span', `sw ${cls}`);
    this.legendTri.append(
      sw('alpha'),
      'α ',
      sw('beta'),
      'β ',
      sw('gamma'),
      'γ: the sub-triangles opposite a, b, c; each one’s share of the area is its weight (negative outside)',
    );
    const normal = el('p', 'legend-line');
    normal.append(
      sw('normal'),
      'unit normal n ',
      sw('ray-back'),
      'ray behind e (t < 0) · axes ',
      el('span', 'axis-x', 'x'),
      ' ',
      el('span', 'axis-y', 'y'),
      ' ',
      el('span', 'axis-z', 'z'),
    );
    const grid = el('p', 'legend-line');
    grid.append(this.gridText);
    this.legend = el('div', 'legend');
    this.legend.setAttribute('data-legend', '');
    this.legend.append(this.legendTri, normal, grid);
    container.append(this.insetFrame, this.mainCaption, this.connectorText, this.legend);

    this.camera = new PerspectiveCamera(45, 1, 0.05, 500);
    this.camera.position.set(7, 6, 11);
    this.insetCamera = new PerspectiveCamera(45, 1, 0.05, 500);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.set(0.5, 0, -1);
    this.controls.update();

    this.scene.add(this.world);
    const ambient = new AmbientLight(0xffffff, 1.6);
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(4, 8, 6);
    // Lit in the handles' layer too: three.js keys a program on the lights a
    // pass sees, so without them the handles' pass would compile its own.
    ambient.layers.enable(HANDLE_LAYER);
    sun.layers.enable(HANDLE_LAYER);
    this.scene.add(ambient, sun);
    this.grid.add(lines(gridLines(true), this.gridCentre), lines(gridLines(false), this.gridRest));
    this.grid.position.y = -3;
    this.world.add(this.grid);
    // x, y, z from the grid's corner, in the legend's colours
    AXIS_COLORS.forEach((color, i) => {
      const tip = [0, 0, 0, 0, 0, 0];
      tip[3 + i] = 1.5;
      const m = new MeshBasicMaterial({ color });
      this.axisMaterials.push(m);
      this.axes.add(lines(new Float32Array(tip), m));
    });
    this.axes.position.set(-9.5, -3, -9.5);
    this.world.add(this.axes);

    // Sphere: translucent surface and a faint wireframe for depth; its tangent
    // plane for regime huge.
    const unit = new SphereGeometry(1, 48, 32);
    const sphereMaterial = new MeshLambertMaterial({
      color: COLORS.sphere,
      transparent: true,
      opacity: 0.28,
      depthWrite: false,
      side: DoubleSide,
      // One pass, not three.js's back-then-front pair for a transparent double-sided
      // material: each pair is another shader program, and a software renderer (a
      // deck's figure on a machine without a GPU) spends ~100 ms compiling each.
      forceSinglePass: true,
    });
    this.sphereMesh = new Mesh(unit, sphereMaterial);
    this.sphereWire = new Mesh(
      // its own copy of the sphere without normals (shareBasicPrograms)
      unit.clone(),
      new MeshBasicMaterial({ color: COLORS.sphere, wireframe: true, transparent: true, opacity: 0.18 }),
    );
    this.spherePatch = new Mesh(new CircleGeometry(1, 64), sphereMaterial);
    this.spherePatch.visible = false;
    this.sphereGroup.add(this.sphereMesh, this.sphereWire);
    this.world.add(this.sphereGroup, this.spherePatch);

    // Triangle, its barycentric sub-triangles and edge vectors.
    this.triMesh = triangleMesh(COLORS.triangle, 0.35);
    this.subTris = [triangleMesh(COLORS.alpha, 0.3), triangleMesh(COLORS.beta, 0.3), triangleMesh(COLORS.gamma, 0.3)];
    this.e1Arrow = arrow(new Vector3(1, 0, 0), 1, COLORS.triangle, 0.25, 0.12);
    this.e2Arrow = arrow(new Vector3(0, 1, 0), 1, COLORS.triangle, 0.25, 0.12);
    this.triangleGroup.add(this.triMesh, ...this.subTris, this.e1Arrow, this.e2Arrow);
    this.world.add(this.triangleGroup);

    // Ray: solid ahead of e (two pieces, one drawn from e and one from the
    // primitive), dashed behind it (t < 0); d as an arrow from e.
    this.rayMaterial = new MeshBasicMaterial({ color: COLORS.ray });
    this.rayBackMaterial = new MeshBasicMaterial({ color: COLORS.ray, transparent: true, opacity: 0.6 });
    this.rayNear = segment(this.rayMaterial);
    this.rayFar = segment(this.rayMaterial);
    this.rayBack = lines(new Float32Array(6 * DASHES), this.rayBackMaterial);
    this.dArrow = arrow(new Vector3(0, 0, -1), 1, COLORS.handle, 0.3, 0.15);
    this.world.add(this.rayNear, this.rayFar, this.rayBack, this.dArrow);

    // Hit marks: sphere entry, sphere exit, triangle; a normal at each.
    const markGeo = new SphereGeometry(1, 16, 12);
    const markMat = new MeshBasicMaterial({ color: COLORS.hit });
    this.hitMarks = [0, 1, 2].map(() => new Mesh(markGeo, markMat));
    this.normals = [0, 1, 2].map(() => arrow(new Vector3(0, 1, 0), 0.9, COLORS.normal, 0.2, 0.1));
    for (let i = 0; i < 3; i++) this.world.add(this.hitMarks[i], this.normals[i]);
    shareBasicPrograms(this.world);
  }

  /** Light or dark theme colours (in place). */
  setDark(dark: boolean): void {
    const ray = dark ? COLORS.rayDark : COLORS.ray;
    this.rayMaterial.color.setHex(ray);
    this.rayBackMaterial.color.setHex(ray);
    // GridHelper's vertex colours (0x888888 centre, 0xcccccc others) times the theme's tint, as it drew them
    const tint = this.gridTint.setHex(dark ? 0x555555 : 0xbbbbbb);
    this.gridCentre.color.setHex(0x888888).multiply(tint);
    this.gridRest.color.setHex(0xcccccc).multiply(tint);
    const axes = dark ? AXIS_COLORS_DARK : AXIS_COLORS;
    this.axisMaterials.forEach((m, i) => m.color.setHex(axes[i]));
  }

  /**
   * The canvas's CSS size and its device pixels per CSS pixel — the window's
   * ratio times any CSS scaling of the page (slides), so a scaled embed is
   * drawn at its on-screen resolution, not blurred.
   */
  resize(width: number, height: number, pixelRatio = window.devicePixelRatio || 1): void {
    this.width = width;
    this.height = height;
    this.renderer.setPixelRatio(Math.min(Math.max(pixelRatio, 0.5), 3));
    this.renderer.setSize(width, height, false);
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    this.labels.el.style.width = `${width}px`;
    this.labels.el.style.height = `${height}px`;
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
    this.labels.remeasure();
    this.legendStale = true;
  }

  /** The type size changed (projector mode, embed): labels and legend are measured again. */
  remeasure(): void {
    this.labels.remeasure();
    this.legendStale = true;
  }

  /** The inset's rectangle in CSS px (x, y from the top left); false outside regime far. */
  insetRect(out: { x: number; y: number; w: number; h: number }): boolean {
    if (this.framing?.regime !== 'far') return false;
    const r = this.inset;
    out.x = r.x;
    out.y = r.y;
    out.w = r.w;
    out.h = r.h;
    return true;
  }

  /**
   * Regime far: the inset sits on the canvas's edge where the ray enters the
   * main view, so the ray runs out of the inset and on into the main view.
   * (The legend's corner is kept clear.) Placed once per frame, before the
   * passes and the picking read it.
   */
  private placeInsetRect(): void {
    const r = this.inset;
    const W = this.width,
      H = this.height;
    r.w = Math.round(W * INSET_W);
    r.h = Math.round(H * INSET_H);
    r.x = INSET_MARGIN;
    r.y = INSET_MARGIN;
    const f = this.framing,
      s = this.state;
    if (!f || !s || f.regime !== 'far') return;
    const d = s.d;
    const len = Math.hypot(d.x, d.y, d.z);
    tmpA.set(f.closest.x, f.closest.y, f.closest.z);
    const k = f.mainSize / len;
    tmpB.set(f.closest.x - k * d.x, f.closest.y - k * d.y, f.closest.z - k * d.z);
    if (!this.project(tmpA, MAIN, tmpS) || !this.project(tmpB, MAIN, tmpS2)) return;
    let ux = tmpS2.x - tmpS.x,
      uy = tmpS2.y - tmpS.y;
    const ul = Math.hypot(ux, uy);
    if (!(ul > 0)) return;
    ux /= ul;
    uy /= ul;
    // From the primitive back along the ray to the canvas's edge.
    const t = exitDistance(tmpS.x, tmpS.y, ux, uy, 0, 0, W, H);
    if (!Number.isFinite(t)) return;
    const ex = tmpS.x + t * ux,
      ey = tmpS.y + t * uy;
    const legendTop = this.legendBox.h > 0 ? this.legendBox.y - INSET_MARGIN : H - INSET_MARGIN;
    const maxY = Math.max(INSET_MARGIN, Math.min(H - r.h - INSET_MARGIN, legendTop - r.h));
    const maxX = W - r.w - INSET_MARGIN;
    if (ex <= 1) {
      r.x = INSET_MARGIN;
      r.y = clampTo(ey - r.h / 2, INSET_MARGIN, maxY);
    } else if (ex >= W - 1) {
      r.x = maxX;
      r.y = clampTo(ey - r.h / 2, INSET_MARGIN, maxY);
    } else if (ey <= 1) {
      r.y = INSET_MARGIN;
      r.x = clampTo(ex - r.w / 2, INSET_MARGIN, maxX);
    } else {
      r.y = maxY;
      r.x = clampTo(ex - r.w / 2, INSET_MARGIN, maxX);
    }
    r.x = Math.round(r.x);
    r.y = Math.round(r.y);
  }

  /** Which view draws a handle: e and the tip of d are in the inset in regime far. */
  passOf(key: string): number {
    return this.framing?.regime === 'far' && (key === 'e' || key === 'dTip') ? INSET : MAIN;
  }

  /** A pass's camera. */
  passCamera(pass: number): PerspectiveCamera {
    return pass === INSET ? this.insetCamera : this.camera;
  }

  /** How many times its length d is drawn (the tip handle sits at the drawn tip). */
  get dScale(): number {
    return this.framing?.dScale ?? 1;
  }

  /**
   * Points the main camera at what the framing says — the scene in regime
   * one, the primitive in regime far, e and the hit in regime huge — from a
   * fixed three-quarter direction, then moves and scales it until the points
   * that matter fill the canvas (FILL of it) about its centre.
   */
  frame(model: Model): void {
    const f = model.framing;
    const s = model.state;
    this.framing = f;
    this.state = s;
    const cam = this.camera;
    const target = tmpA.set(f.main.x, f.main.y, f.main.z);
    const dir = this.viewDirection(s, f, tmpD);
    // The camera's orientation is fixed from here on; its right and up vectors place the sphere's silhouette.
    cam.position.copy(target).add(dir);
    cam.lookAt(target);
    cam.updateMatrixWorld();
    const n = this.fitPoints(s, f);
    if (n === 0) return;
    const vfov = (cam.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * cam.aspect);
    let dist = (0.5 * f.mainSize) / Math.tan(Math.min(vfov, hfov) / 2);
    const fill = f.regime === 'one' ? FILL : 0.62;
    // The legend's share of the canvas's height, in NDC's half-height units: the fit stays above it.
    if (this.legendStale) this.measureOverlays();
    const free = this.height > 0 ? Math.min(0.4, this.legendBox.h / this.height) : 0;
    // Three rounds of "centre it, then scale it": the perspective makes one round approximate.
    for (let round = 0; round < 3; round++) {
      cam.position.copy(target).addScaledVector(dir, dist);
      cam.updateMatrixWorld();
      let nx0 = Infinity,
        nx1 = -Infinity,
        ny0 = Infinity,
        ny1 = -Infinity;
      for (let i = 0; i < n; i++) {
        tmpB.copy(FIT[i]).applyMatrix4(cam.matrixWorldInverse);
        if (tmpB.z > -1e-9 * dist) continue; // behind the camera
        tmpB.applyMatrix4(cam.projectionMatrix);
        nx0 = Math.min(nx0, tmpB.x);
        nx1 = Math.max(nx1, tmpB.x);
        ny0 = Math.min(ny0, tmpB.y);
        ny1 = Math.max(ny1, tmpB.y);
      }
      if (nx0 === Infinity) break;
      // Shift the target by the box's centre (in the plane through the target), then scale the
      // distance; the box is centred in the canvas above the legend, which keeps the bottom strip.
      const cx = (nx0 + nx1) / 2,
        cy = (ny0 + ny1) / 2 - free;
      const halfH = dist * Math.tan(vfov / 2),
        halfW = halfH * cam.aspect;
      tmpC.setFromMatrixColumn(cam.matrixWorld, 0).multiplyScalar(cx * halfW);
      target.add(tmpC);
      tmpC.setFromMatrixColumn(cam.matrixWorld, 1).multiplyScalar(cy * halfH);
      target.add(tmpC);
      const extent = Math.max((nx1 - nx0) / 2, (ny1 - ny0) / 2 / (1 - free));
      if (extent > 0 && Number.isFinite(extent)) dist *= extent / fill;
    }
    // Never nearer than a third of the distance that shows the framing's whole size.
    dist = Math.max(dist, (0.5 * f.mainSize) / Math.tan(Math.min(vfov, hfov) / 2) / 3);
    if (!(dist > 0) || !Number.isFinite(dist)) return;
    this.controls.target.copy(target);
    cam.position.copy(target).addScaledVector(dir, dist);
    cam.near = dist / 1000;
    cam.far = dist * 100;
    cam.updateProjectionMatrix();
    this.controls.update();
  }

  /**
   * From the target towards the camera (unit): the fixed three-quarter view
   * for a scene that fits one view; at extreme scales a view from the side
   * of the ray, so that it runs left to right across the canvas, from the
   * inset around e to the primitive (or from e to the hit).
   */
  private viewDirection(s: AppState, f: Framing, out: Vector3): Vector3 {
    if (f.regime === 'one') return out.copy(VIEW_DIR);
    const d = s.d;
    const len = Math.hypot(d.x, d.y, d.z) || 1;
    tmpB.set(d.x / len, d.y / len, d.z / len);
    // w = d̂ × ŷ makes the camera's right vector d̂ (right = ŷ × w); a ray along ŷ uses x̂ instead.
    out.crossVectors(tmpB, tmpC.set(0, 1, 0));
    if (out.lengthSq() < 1e-6) out.crossVectors(tmpB, tmpC.set(1, 0, 0));
    out
      .normalize()
      .multiplyScalar(0.89)
      .addScaledVector(tmpC.set(0, 1, 0), 0.45);
    return out.normalize();
  }

  /** The points the main view must show, into FIT (the camera's orientation already set); returns how many. */
  private fitPoints(s: AppState, f: Framing): number {
    let n = 0;
    const put = (x: number, y: number, z: number) => {
      if (n < FIT.length && Number.isFinite(x + y + z)) FIT[n++].set(x, y, z);
    };
    const showSphere = s.view !== 'triangle',
      showTriangle = s.view !== 'sphere';
    // The sphere's silhouette: its centre ± R along the camera's right and up, widened for the
    // perspective (seen from three radii the silhouette's half-width is tan(asin(1/3)) = 1.06 R).
    const right = tmpR.setFromMatrixColumn(this.camera.matrixWorld, 0);
    const up = tmpU.setFromMatrixColumn(this.camera.matrixWorld, 1);
    const sphere = () => {
      const { x, y, z } = s.center,
        R = 1.1 * s.radius;
      put(x + R * right.x, y + R * right.y, z + R * right.z);
      put(x - R * right.x, y - R * right.y, z - R * right.z);
      put(x + R * up.x, y + R * up.y, z + R * up.z);
      put(x - R * up.x, y - R * up.y, z - R * up.z);
    };
    const tri = () => {
      put(s.a.x, s.a.y, s.a.z);
      put(s.b.x, s.b.y, s.b.z);
      put(s.c.x, s.c.y, s.c.z);
    };
    const k = f.dScale;
    if (f.regime === 'huge') {
      // e, the hit, and the view's size around them.
      const h = f.mainSize / 2;
      const m = f.main;
      put(m.x - h * right.x, m.y - h * right.y, m.z - h * right.z);
      put(m.x + h * right.x, m.y + h * right.y, m.z + h * right.z);
      put(s.e.x, s.e.y, s.e.z);
    } else if (f.regime === 'far') {
      // The primitives' box as a ball (a sliver seen end-on must not zoom the view in past its size).
      const r = 0.6 * f.primSize,
        p = f.prim;
      put(p.x + r * right.x, p.y + r * right.y, p.z + r * right.z);
      put(p.x - r * right.x, p.y - r * right.y, p.z - r * right.z);
      put(p.x + r * up.x, p.y + r * up.y, p.z + r * up.z);
      put(p.x - r * up.x, p.y - r * up.y, p.z - r * up.z);
      if (showSphere) sphere();
      if (showTriangle) tri();
    } else {
      put(s.e.x, s.e.y, s.e.z);
      put(s.e.x + k * s.d.x, s.e.y + k * s.d.y, s.e.z + k * s.d.z);
      if (showSphere) sphere();
      if (showTriangle) tri();
    }
    return n;
  }

  /** Where the radius handle sits: on the sphere, towards the camera's right. */
  radiusHandle(state: AppState, out: Vector3): Vector3 {
    out.setFromMatrixColumn(this.camera.matrixWorld, 0).normalize();
    return out.multiplyScalar(state.radius).add(tmpA.set(state.center.x, state.center.y, state.center.z));
  }

  /** Updates every object from the model (the state, its traces and its framing), in place. */
  update(model: Model): void {
    const state = model.state;
    const f = model.framing;
    this.framing = f;
    this.state = state;
    const { e, d } = state;
    const showSphere = state.view !== 'triangle';
    const showTriangle = state.view !== 'sphere';
    this.sphereGroup.visible = showSphere && f.regime !== 'huge';
    this.spherePatch.visible = showSphere && f.regime === 'huge';
    this.triangleGroup.visible = showTriangle;

    this.sphereGroup.position.set(state.center.x, state.center.y, state.center.z);
    this.sphereGroup.scale.setScalar(state.radius);
    if (f.regime === 'huge') {
      // The tangent plane at the view: at R/size ≥ 40 the sphere's sag across the view is under 1/160 of it.
      this.spherePatch.position.set(f.patch.x, f.patch.y, f.patch.z);
      this.spherePatch.quaternion.setFromUnitVectors(
        Z,
        tmpA.set(f.patchNormal.x, f.patchNormal.y, f.patchNormal.z).normalize(),
      );
      this.spherePatch.scale.setScalar(2 * f.mainSize);
    }

    // In step mode the hits appear with the step that finds them, the normals with the step that derives them.
    const step = state.step;
    const sphereRoots = step === 0 || step >= 6;
    const sphereNormals = step === 0 || step >= 7;
    const triangleHit = step === 0 || step >= 10;

    const A = state.a;
    setTriangle(this.triMesh, A, A, state.b, state.c);
    const tr = model.triangle.trace;
    const planeHit = Number.isFinite(tr.tPlane) && showTriangle && triangleHit;
    if (planeHit) {
      const p = model.triangle.planePoint;
      setTriangle(this.subTris[0], A, p, state.b, state.c); // opposite a: weight α
      setTriangle(this.subTris[1], A, p, state.c, A); // opposite b: weight β
      setTriangle(this.subTris[2], A, p, A, state.b); // opposite c: weight γ
      tint(this.subTris[0], tr.alpha);
      tint(this.subTris[1], tr.beta);
      tint(this.subTris[2], tr.gamma);
    }
    for (const m of this.subTris) m.visible = planeHit;
    this.legendTri.classList.toggle('hidden', !planeHit);
    tmpA.set(A.x, A.y, A.z);
    this.e1Arrow.position.copy(tmpA);
    this.e2Arrow.position.copy(tmpA);
    tmpB.set(state.b.x - A.x, state.b.y - A.y, state.b.z - A.z);
    const l1 = tmpB.length();
    if (l1 > 0) {
      this.e1Arrow.setDirection(tmpB.divideScalar(l1));
      setArrow(this.e1Arrow, l1, Math.min(0.3 * l1, 0.03 * f.mainSize), Math.min(0.15 * l1, 0.015 * f.mainSize));
    }
    tmpB.set(state.c.x - A.x, state.c.y - A.y, state.c.z - A.z);
    const l2 = tmpB.length();
    if (l2 > 0) {
      this.e2Arrow.setDirection(tmpB.divideScalar(l2));
      setArrow(this.e2Arrow, l2, Math.min(0.3 * l2, 0.03 * f.mainSize), Math.min(0.15 * l2, 0.015 * f.mainSize));
    }

    // The ray, in three pieces (t is in units of d): dashed behind e; solid
    // from e (drawn from e), and on through the primitive (drawn from the
    // point nearest it). In regime far each solid piece covers only its own
    // view — the stretch between them is on neither, and a vertex 10¹³ view
    // sizes away is more than software WebGL clips correctly.
    const len = Math.hypot(d.x, d.y, d.z);
    const valid = len > 0 && Number.isFinite(len);
    this.rayNear.visible = this.rayFar.visible = this.rayBack.visible = this.dArrow.visible = valid;
    if (valid) {
      const P = f.closest;
      const nearSize = f.regime === 'far' ? f.nearSize : f.mainSize;
      if (f.regime === 'far') {
        const k = (2 * nearSize) / len;
        tmpM.x = e.x + k * d.x;
        tmpM.y = e.y + k * d.y;
        tmpM.z = e.z + k * d.z;
        setSegment(this.rayNear, e, e, tmpM);
        const k2 = (2 * f.mainSize) / len;
        tmpM.x = P.x - k2 * d.x;
        tmpM.y = P.y - k2 * d.y;
        tmpM.z = P.z - k2 * d.z;
      } else {
        tmpM.x = (e.x + P.x) / 2;
        tmpM.y = (e.y + P.y) / 2;
        tmpM.z = (e.z + P.z) / 2;
        setSegment(this.rayNear, e, e, tmpM);
      }
      const ahead = (1.5 * f.mainSize) / len;
      tmpP.x = P.x + ahead * d.x;
      tmpP.y = P.y + ahead * d.y;
      tmpP.z = P.z + ahead * d.z;
      setSegment(this.rayFar, P, tmpM, tmpP);
      const back = nearSize / len;
      tmpP.x = e.x - back * d.x;
      tmpP.y = e.y - back * d.y;
      tmpP.z = e.z - back * d.z;
      setDashes(this.rayBack, e, tmpP, e);
      this.dArrow.position.set(e.x, e.y, e.z);
      this.dArrow.setDirection(tmpB.set(d.x / len, d.y / len, d.z / len));
      const drawn = len * f.dScale;
      setArrow(this.dArrow, drawn, Math.min(0.35 * drawn, nearSize * 0.04), Math.min(0.2 * drawn, nearSize * 0.02));
    }

    // Hit marks: the sphere's two roots (entry, exit), then the triangle's hit,
    // at the points and normals the model holds.
    const sm = model.sphere;
    const st = sm.trace;
    const show0 = sphereRoots && showSphere && Number.isFinite(st.t0);
    const show1 = sphereRoots && showSphere && Number.isFinite(st.t1) && st.t1 !== st.t0;
    this.mark(0, show0, sphereNormals, st.t0, 't₀', sm.rootPoints[0], sm.rootNormals[0], 1, LABEL.t0);
    this.mark(1, show1, sphereNormals, st.t1, 't₁', sm.rootPoints[1], sm.rootNormals[1], 1, LABEL.t1);
    // The triangle's unit normal, turned to face the ray's origin side.
    const facing = tr.normal.x * d.x + tr.normal.y * d.y + tr.normal.z * d.z > 0 ? -1 : 1;
    this.mark(2, triangleHit && showTriangle && tr.hit, triangleHit, tr.t, 't', tr.point, tr.normal, facing, LABEL.t);
    this.labels.setText(LABEL.tip, f.dScale === 1 ? 'e + d' : `tip of d (drawn ${scaleWord(f.dScale)})`);

    // The captions: the scale of each view, and how far apart the views are.
    const far = f.regime === 'far';
    this.insetFrame.classList.toggle('hidden', !far);
    this.mainCaption.classList.toggle('hidden', f.regime === 'one');
    this.connectorText.classList.toggle('hidden', !far);
    const what =
      showSphere && showTriangle ? 'the sphere and the triangle' : showSphere ? 'the sphere' : 'the triangle';
    if (far) {
      setText(this.insetCaption, `around e · grid square ${cellText(f.nearCell)}`);
      setText(this.mainCaption, `around ${what} · grid square ${cellText(f.mainCell)}`);
      setText(this.connectorText, `${what} is ${formatNumber(f.distance, 2)} from e along the ray`);
    } else if (f.regime === 'huge') {
      setText(
        this.mainCaption,
        `around e and the hit · grid square ${cellText(f.mainCell)} · the sphere (R = ${formatNumber(state.radius, 3)}) drawn as its tangent plane here`,
      );
    }
    setText(
      this.gridText,
      `grid square: ${cellText(f.mainCell)}${far ? ` (the inset’s: ${cellText(f.nearCell)})` : ''}`,
    );
    this.legendStale = true;
  }

  /** Hit mark i at point p, labelled `name = t`, with the normal n·sign when `showNormal`. */
  private mark(
    i: number,
    show: boolean,
    showNormal: boolean,
    t: number,
    name: string,
    p: Vec3,
    n: Vec3,
    sign: number,
    label: number,
  ) {
    const m = this.hitMarks[i];
    const arrow = this.normals[i];
    m.visible = show;
    this.markShown[i] = show;
    const zero = n.x === 0 && n.y === 0 && n.z === 0;
    arrow.visible = show && showNormal && !zero;
    if (!show) return;
    m.position.set(p.x, p.y, p.z);
    arrow.position.copy(m.position);
    if (!zero) arrow.setDirection(tmpB.set(sign * n.x, sign * n.y, sign * n.z).normalize());
    this.labels.setText(label, `${name} = ${formatNumber(t, 4)}`);
  }

  /** Sizes what keeps a constant size on screen or in the view, for one pass's camera and view size. */
  private applyPass(pass: number, heightPx: number): void {
    const f = this.framing;
    if (!f) return;
    const cam = this.passCamera(pass);
    const size = pass === INSET ? f.nearSize : f.mainSize;
    const cell = pass === INSET ? f.nearCell : f.mainCell;
    const centre = pass === INSET ? f.near : f.main;
    // The grid: 20 squares of `cell`, under the view's centre, on whole
    // multiples of the square — and pushed ahead of the camera far enough
    // that no line passes under or behind it (SwiftShader, Chromium's software
    // WebGL, drops a line with an end behind the camera instead of clipping it).
    const half = 10 * cell;
    tmpB.set(cam.position.x - centre.x, 0, cam.position.z - centre.z);
    const ground = tmpB.length();
    const push = ground > 0 ? Math.max(0, Math.SQRT2 * half + cell - ground) / ground : 0;
    const gx = centre.x - push * tmpB.x,
      gz = centre.z - push * tmpB.z;
    const gy = f.regime === 'one' && this.state ? gridFloor(this.state, cell) : centre.y - size / 2;
    this.grid.scale.setScalar(cell);
    this.grid.position.set(
      Math.round(gx / cell) * cell,
      Math.floor(gy / cell) * cell - (f.regime === 'one' ? cell / 2 : 0),
      Math.round(gz / cell) * cell,
    );
    this.axes.scale.setScalar(cell);
    this.axes.position.set(this.grid.position.x - 9.5 * cell, this.grid.position.y, this.grid.position.z - 9.5 * cell);
    // Hit marks: MARK_PX on screen; normals a fixed share of the view.
    const perPx = (2 * Math.tan((cam.fov * Math.PI) / 360)) / heightPx;
    for (let i = 0; i < 3; i++) {
      const m = this.hitMarks[i];
      if (!m.visible) continue;
      m.scale.setScalar(m.position.distanceTo(cam.position) * perPx * MARK_PX);
      const L = 0.09 * size;
      setArrow(this.normals[i], L, 0.25 * L, 0.12 * L);
    }
    this.beforePass?.(cam, heightPx);
  }

  /** Places the inset's camera: the main camera's orientation, framing the region around e. */
  private placeInset(w: number, h: number): void {
    const f = this.framing!;
    const cam = this.insetCamera;
    cam.aspect = w / Math.max(h, 1);
    const vfov = (cam.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * cam.aspect);
    const dist = (0.5 * f.nearSize) / Math.tan(Math.min(vfov, hfov) / 2) / FILL;
    cam.quaternion.copy(this.camera.quaternion);
    tmpB.set(0, 0, 1).applyQuaternion(this.camera.quaternion);
    cam.position.set(f.near.x, f.near.y, f.near.z).addScaledVector(tmpB, dist);
    cam.near = dist / 1000;
    cam.far = dist * 100;
    cam.updateProjectionMatrix();
    cam.updateMatrixWorld();
  }

  /**
   * The figure as a PNG at `scale`× its CSS size (2× for slides), with the
   * labels, their leader lines, the captions and the legend drawn in; the
   * live canvas is restored afterwards.
   */
  snapshot(scale = 2, background = '#ffffff'): Promise<Blob | null> {
    const ratio = this.renderer.getPixelRatio();
    this.renderer.setPixelRatio(scale);
    this.renderer.setSize(this.width, this.height, false);
    this.render();
    const out = document.createElement('canvas');
    out.width = Math.round(this.width * scale);
    out.height = Math.round(this.height * scale);
    const g = out.getContext('2d');
    if (g) {
      g.fillStyle = background;
      g.fillRect(0, 0, out.width, out.height);
      g.drawImage(this.canvas, 0, 0, out.width, out.height);
      const base = this.labels.el.getBoundingClientRect();
      const k = (scale * this.width) / (base.width || this.width);
      const text = (node: HTMLElement) => {
        const r = node.getBoundingClientRect();
        const cs = getComputedStyle(node);
        g.font = `${cs.fontWeight} ${parseFloat(cs.fontSize) * k}px ${cs.fontFamily}`;
        g.fillStyle = cs.color;
        g.textBaseline = 'top';
        g.fillText(node.textContent ?? '', (r.left - base.left) * k, (r.top - base.top) * k);
      };
      this.labels.forEachShown((node, leader) => {
        if (leader) {
          g.strokeStyle = getComputedStyle(node).color;
          g.lineWidth = k;
          g.beginPath();
          g.moveTo(leader.x * scale, leader.y * scale);
          g.lineTo((leader.x + leader.w) * scale, (leader.y + leader.h) * scale);
          g.stroke();
        }
        text(node);
      });
      const shown = (node: HTMLElement) => !node.closest('.hidden') && node.offsetParent !== null;
      if (shown(this.insetFrame)) {
        const r = this.insetFrame.getBoundingClientRect();
        g.strokeStyle = getComputedStyle(this.insetFrame).borderTopColor;
        g.lineWidth = k;
        g.strokeRect((r.left - base.left) * k, (r.top - base.top) * k, r.width * k, r.height * k);
      }
      for (const node of [this.insetCaption, this.mainCaption, this.connectorText]) if (shown(node)) text(node);
      for (const line of this.legend.querySelectorAll<HTMLElement>('.legend-line')) {
        if (!shown(line)) continue;
        for (const sw of line.querySelectorAll<HTMLElement>('.sw')) {
          const r = sw.getBoundingClientRect();
          g.fillStyle = getComputedStyle(sw).backgroundColor;
          g.fillRect((r.left - base.left) * k, (r.top - base.top) * k, r.width * k, r.height * k);
        }
        const r = line.getBoundingClientRect();
        const cs = getComputedStyle(line);
        g.font = `${cs.fontWeight} ${parseFloat(cs.fontSize) * k}px ${cs.fontFamily}`;
        g.fillStyle = cs.color;
        g.textBaseline = 'top';
        // The swatches' room at the line's start, then its words (the swatches drawn above).
        g.fillText(line.textContent ?? '', (r.left - base.left) * k + 14 * k, (r.top - base.top) * k);
      }
    }
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(this.width, this.height, false);
    this.render();
    return new Promise((resolve) => out.toBlob(resolve, 'image/png'));
  }

  render(): void {
    const r = this.renderer;
    const w = this.width,
      h = this.height;
    r.setScissorTest(false);
    r.setViewport(0, 0, w, h);
    r.setClearColor(this.clearColor.setHex(0), 0);
    r.clear();
    this.applyPass(MAIN, h);
    this.camera.updateMatrixWorld();
    if (this.legendStale) this.measureOverlays();
    this.placeInsetRect();
    this.drawPass(this.camera, this.controls.target);
    const inset = insetBox;
    const far = this.insetRect(inset);
    if (far) {
      this.placeInset(inset.w, inset.h);
      // three.js's viewport and scissor count from the bottom left, in CSS px.
      const y = h - inset.y - inset.h;
      r.setViewport(inset.x, y, inset.w, inset.h);
      r.setScissor(inset.x, y, inset.w, inset.h);
      r.setScissorTest(true);
      r.clear();
      this.applyPass(INSET, inset.h);
      tmpN.set(this.framing!.near.x, this.framing!.near.y, this.framing!.near.z);
      this.drawPass(this.insetCamera, tmpN);
      r.setScissorTest(false);
      r.setViewport(0, 0, w, h);
      this.applyPass(MAIN, h); // leave the handles sized for picking in the main view
      setBox(this.insetFrame, inset);
    }
    this.layoutLabels(far ? inset : null);
  }

  /**
   * Renders the world as `cam` sees it, in units of cam's distance to
   * `focus` and with `focus` at the origin (see `world`).
   */
  private drawPass(cam: PerspectiveCamera, focus: Vector3): void {
    const unit = cam.position.distanceTo(focus) || 1;
    const rc = this.renderCamera;
    this.world.scale.setScalar(1 / unit);
    this.world.position.copy(focus).multiplyScalar(-1 / unit);
    rc.fov = cam.fov;
    rc.aspect = cam.aspect;
    rc.near = cam.near / unit;
    rc.far = cam.far / unit;
    rc.updateProjectionMatrix();
    rc.position.copy(cam.position).sub(focus).divideScalar(unit);
    rc.quaternion.copy(cam.quaternion);
    rc.updateMatrixWorld();
    rc.layers.set(0);
    this.renderer.render(this.scene, rc);
    // The handles on top of everything: over a cleared depth buffer, not with
    // their depth test off (another pipeline for a software WebGL; see `lines`).
    // The first render has just updated every world matrix; nothing moved since.
    rc.layers.set(HANDLE_LAYER);
    this.renderer.clearDepth();
    this.scene.matrixWorldAutoUpdate = false;
    this.renderer.render(this.scene, rc);
    this.scene.matrixWorldAutoUpdate = true;
  }

  /** Lays out the labels, the captions' and legend's obstacles, and the connector between the views. */
  private layoutLabels(inset: { x: number; y: number; w: number; h: number } | null): void {
    const L = this.labels;
    const s = this.state;
    const f = this.framing;
    L.begin();
    L.setBounds(MAIN, 0, 0, this.width, this.height);
    if (!s || !f) return L.layout();
    if (this.legendStale) this.measureOverlays();
    const lb = this.legendBox;
    if (lb.w > 0) L.rect(lb.x - 2, lb.y - 2, lb.w + 4, lb.h + 4);
    const cb = this.captionBox;
    if (cb.w > 0 && f.regime !== 'one') L.rect(cb.x, cb.y, cb.w, cb.h);
    if (inset) {
      L.setBounds(INSET, inset.x, inset.y, inset.w, inset.h);
      L.rect(inset.x - 2, inset.y - 2, inset.w + 4, inset.h + 4, MAIN);
      const ib = this.insetCaptionBox;
      if (ib.w > 0) L.rect(ib.x, ib.y, ib.w, ib.h, INSET);
    }
    const showSphere = s.view !== 'triangle',
      showTriangle = s.view !== 'sphere';
    const at = (label: number, x: number, y: number, z: number, pass: number) => {
      tmpA.set(x, y, z);
      if (this.project(tmpA, pass, tmpS)) L.anchor(label, pass, tmpS.x, tmpS.y);
    };
    const ep = this.passOf('e');
    const k = f.dScale;
    at(LABEL.e, s.e.x, s.e.y, s.e.z, ep);
    at(LABEL.tip, s.e.x + k * s.d.x, s.e.y + k * s.d.y, s.e.z + k * s.d.z, ep);
    if (showSphere && f.regime !== 'huge') {
      at(LABEL.center, s.center.x, s.center.y, s.center.z, MAIN);
      this.radiusHandle(s, tmpC);
      at(LABEL.R, tmpC.x, tmpC.y, tmpC.z, MAIN);
    }
    if (showTriangle) {
      at(LABEL.a, s.a.x, s.a.y, s.a.z, MAIN);
      at(LABEL.b, s.b.x, s.b.y, s.b.z, MAIN);
      at(LABEL.c, s.c.x, s.c.y, s.c.z, MAIN);
    }
    const hits = [LABEL.t0, LABEL.t1, LABEL.t];
    for (let i = 0; i < 3; i++) {
      if (!this.markShown[i]) continue;
      const m = this.hitMarks[i].position;
      if (this.project(m, MAIN, tmpS)) {
        L.anchor(hits[i], MAIN, tmpS.x, tmpS.y);
        L.disc(tmpS.x, tmpS.y, MARK_PX + 2);
      }
    }
    this.handleObstacles?.(L);
    L.layout();
    this.connect(inset);
  }

  /** Regime far: a dashed line from where the ray leaves the inset to where it enters the main view. */
  private connect(inset: { x: number; y: number; w: number; h: number } | null): void {
    const f = this.framing;
    const s = this.state;
    const line = this.connector;
    if (!inset || !f || !s) {
      if (line.style.display !== 'none') line.style.display = 'none';
      return;
    }
    const d = s.d;
    const len = Math.hypot(d.x, d.y, d.z);
    // In the inset: where the ray leaves it; in the main view: where the ray comes out from under the inset.
    tmpA.set(s.e.x, s.e.y, s.e.z);
    const k1 = f.nearSize / len;
    tmpB.set(s.e.x + k1 * d.x, s.e.y + k1 * d.y, s.e.z + k1 * d.z);
    let ok = this.project(tmpA, INSET, tmpS) && this.project(tmpB, INSET, tmpS2);
    let x1 = NaN,
      y1 = NaN;
    if (ok) {
      const ux = tmpS2.x - tmpS.x,
        uy = tmpS2.y - tmpS.y;
      const ul = Math.hypot(ux, uy) || 1;
      const t = exitDistance(tmpS.x, tmpS.y, ux / ul, uy / ul, inset.x, inset.y, inset.w, inset.h);
      x1 = tmpS.x + (t * ux) / ul;
      y1 = tmpS.y + (t * uy) / ul;
    }
    tmpA.set(f.closest.x, f.closest.y, f.closest.z);
    const k2 = f.mainSize / len;
    tmpB.set(f.closest.x - k2 * d.x, f.closest.y - k2 * d.y, f.closest.z - k2 * d.z);
    let x2 = NaN,
      y2 = NaN;
    if (ok && this.project(tmpA, MAIN, tmpS) && this.project(tmpB, MAIN, tmpS2)) {
      // March from the primitive towards e until the ray meets the inset (or the canvas's edge).
      const ux = tmpS2.x - tmpS.x,
        uy = tmpS2.y - tmpS.y;
      const ul = Math.hypot(ux, uy) || 1;
      const tEdge = exitDistance(tmpS.x, tmpS.y, ux / ul, uy / ul, 0, 0, this.width, this.height);
      const tIn = entryDistance(tmpS.x, tmpS.y, ux / ul, uy / ul, inset.x, inset.y, inset.w, inset.h);
      const t = Math.min(tEdge, tIn);
      x2 = tmpS.x + (t * ux) / ul;
      y2 = tmpS.y + (t * uy) / ul;
    }
    ok = Number.isFinite(x1 + y1 + x2 + y2);
    line.style.display = ok ? '' : 'none';
    this.connectorText.style.visibility = ok ? '' : 'hidden';
    if (!ok) return;
    line.setAttribute('x1', x1.toFixed(1));
    line.setAttribute('y1', y1.toFixed(1));
    line.setAttribute('x2', x2.toFixed(1));
    line.setAttribute('y2', y2.toFixed(1));
    // The distance written by the inset: under it, or above it when it sits at the bottom.
    const t = this.connectorText;
    const below = inset.y + inset.h + 4 + 20 < this.height - this.legendBox.h;
    t.style.transform = `translate(${Math.round(inset.x)}px, ${Math.round(below ? inset.y + inset.h + 4 : inset.y - 20)}px)`;
  }

  /** Measures the legend and captions (a layout read), when their text or the type size changed. */
  private measureOverlays(): void {
    const box = (node: HTMLElement, out: { x: number; y: number; w: number; h: number }) => {
      const shown = !node.classList.contains('hidden');
      out.x = node.offsetLeft;
      out.y = node.offsetTop;
      out.w = shown ? node.offsetWidth : 0;
      out.h = shown ? node.offsetHeight : 0;
    };
    box(this.legend, this.legendBox);
    box(this.mainCaption, this.captionBox);
    box(this.insetCaption, this.insetCaptionBox);
    this.insetCaptionBox.x += this.insetFrame.offsetLeft;
    this.insetCaptionBox.y += this.insetFrame.offsetTop;
    this.legendStale = false;
  }

  /** Screen position (CSS px, relative to the canvas) of a world point in a pass; false when behind its camera. */
  project(p: Vector3, pass: number, out: { x: number; y: number }): boolean {
    const cam = this.passCamera(pass);
    tmpC.copy(p).applyMatrix4(cam.matrixWorldInverse);
    const front = tmpC.z < 0;
    tmpC.applyMatrix4(cam.projectionMatrix);
    let x = 0,
      y = 0,
      w = this.width,
      h = this.height;
    if (pass === INSET && this.insetRect(insetBox)) ({ x, y, w, h } = insetBox);
    out.x = x + ((tmpC.x + 1) / 2) * w;
    out.y = y + ((1 - tmpC.y) / 2) * h;
    return front && Number.isFinite(out.x) && Number.isFinite(out.y);
  }

  /** Screen position of a world point in the main view (CSS px, relative to the canvas); false when behind the camera. */
  toScreen(p: Vector3, out: { x: number; y: number }, pass = MAIN): boolean {
    return this.project(p, pass, out);
  }

  /** Sets `ray` through the canvas point (x, y) (CSS px) with the camera of `pass`. */
  pointerNdc(x: number, y: number, pass: number, out: { x: number; y: number }): void {
    let ox = 0,
      oy = 0,
      w = this.width,
      h = this.height;
    if (pass === INSET && this.insetRect(insetBox)) ({ x: ox, y: oy, w, h } = insetBox);
    out.x = ((x - ox) / w) * 2 - 1;
    out.y = 1 - ((y - oy) / h) * 2;
  }

  /** The distance between two views' points of interest is drawn from this; exposed for the tests. */
  get regime(): string {
    return this.framing?.regime ?? 'one';
  }
}

const insetBox = { x: 0, y: 0, w: 0, h: 0 };

function setBox(node: HTMLElement, b: { x: number; y: number; w: number; h: number }): void {
  const s = node.style;
  const px = (v: number) => `${v}px`;
  if (s.left !== px(b.x)) s.left = px(b.x);
  if (s.top !== px(b.y)) s.top = px(b.y);
  if (s.width !== px(b.w)) s.width = px(b.w);
  if (s.height !== px(b.h)) s.height = px(b.h);
}

function setText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

const clampTo = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));

/** How far from (x, y), inside the rectangle, along the unit (ux, uy) the rectangle's edge is. */
function exitDistance(x: number, y: number, ux: number, uy: number, rx: number, ry: number, rw: number, rh: number) {
  const tx = ux > 0 ? (rx + rw - x) / ux : ux < 0 ? (rx - x) / ux : Infinity;
  const ty = uy > 0 ? (ry + rh - y) / uy : uy < 0 ? (ry - y) / uy : Infinity;
  return Math.max(0, Math.min(tx, ty));
}

/** How far from (x, y) along the unit (ux, uy) the ray enters the rectangle (∞ when it misses it): the slab test. */
function entryDistance(x: number, y: number, ux: number, uy: number, rx: number, ry: number, rw: number, rh: number) {
  let t0 = 0,
    t1 = Infinity;
  if (ux === 0) {
    if (x < rx || x > rx + rw) return Infinity;
  } else {
    const a = (rx - x) / ux,
      b = (rx + rw - x) / ux;
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  if (uy === 0) {
    if (y < ry || y > ry + rh) return Infinity;
  } else {
    const a = (ry - y) / uy,
      b = (ry + rh - y) / uy;
    t0 = Math.max(t0, Math.min(a, b));
    t1 = Math.min(t1, Math.max(a, b));
  }
  return t0 <= t1 ? t0 : Infinity;
}

/** A grid square's side as a lecturer writes it: 1, 10⁻³, 10⁸. */
function cellText(cell: number): string {
  return powerOfTen(Math.round(Math.log10(cell)));
}

/** How d's drawing is scaled, in words: "10³× longer", "10⁻²× as long". */
function scaleWord(k: number): string {
  const p = Math.round(Math.log10(k));
  return p >= 0 ? `${powerOfTen(p)}× longer` : `${powerOfTen(-p)}× shorter`;
}

/** Regime one: the grid lies under everything (the lowest point, rounded down to the square). */
function gridFloor(s: AppState, cell: number): number {
  let y = s.e.y;
  if (s.view !== 'triangle') y = Math.min(y, s.center.y - s.radius);
  if (s.view !== 'sphere') y = Math.min(y, s.a.y, s.b.y, s.c.y);
  return Math.floor(y / cell) * cell;
}
