// The three.js view: one ray, one sphere, one triangle, their hit points,
// normals, labels and the barycentric tint. Every three.js object is created
// once in the constructor and updated in place by update(); rendering happens
// only when render() is asked for (after a state change or a camera move).

import {
  AmbientLight,
  ArrowHelper,
  AxesHelper,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  GridHelper,
  Group,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import type { Vec3 } from '../math';
import { rayPoint } from '../math';
import type { Model } from '../state/model';
import type { AppState } from '../state/state';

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

const RAY_FORWARD = 40; // scene units drawn ahead of e
const RAY_BACK = 12; // scene units drawn behind e (dashed: t < 0)

function label(text: string, cls: string): CSS2DObject {
  const div = document.createElement('div');
  div.className = `label ${cls}`;
  div.textContent = text;
  const obj = new CSS2DObject(div);
  obj.center.set(-0.15, 1.1);
  return obj;
}

function segment(material: LineBasicMaterial | LineDashedMaterial): Line {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(6), 3));
  g.setAttribute('lineDistance', new BufferAttribute(new Float32Array(2), 1));
  return new Line(g, material);
}

function setSegment(line: Line, p: Vector3, q: Vector3): void {
  const pos = line.geometry.getAttribute('position') as BufferAttribute;
  pos.setXYZ(0, p.x, p.y, p.z);
  pos.setXYZ(1, q.x, q.y, q.z);
  pos.needsUpdate = true;
  // The dashes need distances along the line; set in place (computeLineDistances allocates).
  const dist = line.geometry.getAttribute('lineDistance') as BufferAttribute;
  dist.setX(0, 0);
  dist.setX(1, p.distanceTo(q));
  dist.needsUpdate = true;
  line.geometry.computeBoundingSphere();
}

function triangleMesh(color: number, opacity: number): Mesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(9), 3));
  const m = new MeshBasicMaterial({ color, transparent: true, opacity, side: DoubleSide, depthWrite: false });
  return new Mesh(g, m);
}

function setTriangle(mesh: Mesh, p: Vec3, q: Vec3, r: Vec3): void {
  const pos = mesh.geometry.getAttribute('position') as BufferAttribute;
  pos.setXYZ(0, p.x, p.y, p.z);
  pos.setXYZ(1, q.x, q.y, q.z);
  pos.setXYZ(2, r.x, r.y, r.z);
  pos.needsUpdate = true;
  mesh.geometry.computeBoundingSphere();
  mesh.geometry.computeVertexNormals();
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

/** A sub-triangle's tint grows with its barycentric weight. */
function tint(m: Mesh, w: number): void {
  (m.material as MeshBasicMaterial).opacity = 0.1 + 0.6 * Math.min(1, Math.abs(w));
}

const tmpA = new Vector3();
const tmpB = new Vector3();
const tmpP: Vec3 = { x: 0, y: 0, z: 0 };

export class SceneView {
  readonly renderer: WebGLRenderer;
  readonly labels: CSS2DRenderer;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly scene = new Scene();
  readonly canvas: HTMLCanvasElement;

  private readonly sphereGroup = new Group();
  private readonly triangleGroup = new Group();
  private readonly sphereMesh: Mesh;
  private readonly sphereWire: Mesh;
  private readonly triMesh: Mesh;
  private readonly subTris: [Mesh, Mesh, Mesh];
  private readonly rayForward: Line;
  private readonly rayBack: Line;
  private readonly dArrow: ArrowHelper;
  private readonly e1Arrow: ArrowHelper;
  private readonly e2Arrow: ArrowHelper;
  private readonly hitMarks: Mesh[];
  private readonly normals: ArrowHelper[];
  private readonly hitLabels: CSS2DObject[];
  private readonly pointLabels: Record<string, CSS2DObject>;
  private readonly rayMaterial: LineBasicMaterial;
  private readonly rayBackMaterial: LineDashedMaterial;
  private readonly grid: GridHelper;
  /** The canvas's CSS size, kept by resize(): reading clientWidth would force a layout. */
  width = 1;
  height = 1;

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
    this.canvas = this.renderer.domElement;
    this.canvas.setAttribute('aria-label', 'Three-dimensional view of the ray, the sphere and the triangle');
    this.canvas.setAttribute('role', 'img');
    container.append(this.canvas);
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = 'labels';
    container.append(this.labels.domElement);

    this.camera = new PerspectiveCamera(45, 1, 0.05, 500);
    this.camera.position.set(7, 6, 11);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.set(0.5, 0, -1);
    this.controls.update();

    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(4, 8, 6);
    this.scene.add(sun);
    this.grid = new GridHelper(20, 20, 0x888888, 0xcccccc);
    this.grid.position.y = -3;
    this.scene.add(this.grid);
    const axes = new AxesHelper(1.5);
    axes.position.set(-9.5, -3, -9.5);
    this.scene.add(axes);

    // Sphere: translucent surface and a faint wireframe for depth.
    const unit = new SphereGeometry(1, 48, 32);
    this.sphereMesh = new Mesh(
      unit,
      new MeshStandardMaterial({
        color: COLORS.sphere,
        transparent: true,
        opacity: 0.28,
        depthWrite: false,
        roughness: 0.5,
      }),
    );
    this.sphereWire = new Mesh(
      unit,
      new MeshBasicMaterial({ color: COLORS.sphere, wireframe: true, transparent: true, opacity: 0.18 }),
    );
    this.sphereGroup.add(this.sphereMesh, this.sphereWire);
    this.scene.add(this.sphereGroup);

    // Triangle, its barycentric sub-triangles and edge vectors.
    this.triMesh = triangleMesh(COLORS.triangle, 0.35);
    this.subTris = [triangleMesh(COLORS.alpha, 0.3), triangleMesh(COLORS.beta, 0.3), triangleMesh(COLORS.gamma, 0.3)];
    this.e1Arrow = new ArrowHelper(new Vector3(1, 0, 0), new Vector3(), 1, COLORS.triangle, 0.25, 0.12);
    this.e2Arrow = new ArrowHelper(new Vector3(0, 1, 0), new Vector3(), 1, COLORS.triangle, 0.25, 0.12);
    this.triangleGroup.add(this.triMesh, ...this.subTris, this.e1Arrow, this.e2Arrow);
    this.scene.add(this.triangleGroup);

    // Ray: solid ahead of e, dashed behind it (t < 0); d as an arrow from e.
    this.rayMaterial = new LineBasicMaterial({ color: COLORS.ray });
    this.rayBackMaterial = new LineDashedMaterial({
      color: COLORS.ray,
      dashSize: 0.25,
      gapSize: 0.18,
      transparent: true,
      opacity: 0.6,
    });
    this.rayForward = segment(this.rayMaterial);
    this.rayBack = segment(this.rayBackMaterial);
    this.dArrow = new ArrowHelper(new Vector3(0, 0, -1), new Vector3(), 1, COLORS.handle, 0.3, 0.15);
    this.scene.add(this.rayForward, this.rayBack, this.dArrow);

    // Hit marks: sphere entry, sphere exit, triangle; a normal and a label at each.
    const markGeo = new SphereGeometry(0.07, 16, 12);
    const markMat = new MeshBasicMaterial({ color: COLORS.hit });
    this.hitMarks = [0, 1, 2].map(() => new Mesh(markGeo, markMat));
    this.normals = [0, 1, 2].map(
      () => new ArrowHelper(new Vector3(0, 1, 0), new Vector3(), 0.9, COLORS.normal, 0.2, 0.1),
    );
    this.hitLabels = [0, 1, 2].map(() => label('', 'hit-label'));
    for (let i = 0; i < 3; i++) {
      this.hitMarks[i].add(this.hitLabels[i]);
      this.scene.add(this.hitMarks[i], this.normals[i]);
    }

    this.pointLabels = {
      e: label('e', 'pt-label ray'),
      d: label('d', 'pt-label ray'),
      center: label('c', 'pt-label sphere'),
      R: label('R', 'pt-label sphere'),
      a: label('a', 'pt-label triangle'),
      b: label('b', 'pt-label triangle'),
      c: label('c', 'pt-label triangle'),
    };
    for (const l of Object.values(this.pointLabels)) this.scene.add(l);
  }

  /** Light or dark theme colours (in place). */
  setDark(dark: boolean): void {
    const ray = dark ? COLORS.rayDark : COLORS.ray;
    this.rayMaterial.color.setHex(ray);
    this.rayBackMaterial.color.setHex(ray);
    const m = this.grid.material as LineBasicMaterial;
    (m.color as Color).setHex(dark ? 0x555555 : 0xbbbbbb);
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
    this.labels.setSize(width, height);
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
  }

  /**
   * Points the camera at the scene — e, e + d, the sphere and the triangle —
   * from a fixed three-quarter direction, at the distance where their bounding
   * sphere fits the view both ways.
   */
  frame(state: AppState): void {
    let x0 = Infinity,
      y0 = Infinity,
      z0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity,
      z1 = -Infinity;
    const add = (x: number, y: number, z: number, r: number) => {
      if (!Number.isFinite(x + y + z + r)) return;
      x0 = Math.min(x0, x - r);
      y0 = Math.min(y0, y - r);
      z0 = Math.min(z0, z - r);
      x1 = Math.max(x1, x + r);
      y1 = Math.max(y1, y + r);
      z1 = Math.max(z1, z + r);
    };
    const { e, d, center, a, b, c } = state;
    add(e.x, e.y, e.z, 0);
    add(e.x + d.x, e.y + d.y, e.z + d.z, 0);
    if (state.view !== 'triangle') add(center.x, center.y, center.z, state.radius);
    if (state.view !== 'sphere') {
      add(a.x, a.y, a.z, 0);
      add(b.x, b.y, b.z, 0);
      add(c.x, c.y, c.z, 0);
    }
    if (x0 === Infinity) return;
    const target = tmpA.set((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
    const radius = Math.max(1.5, 0.5 * Math.hypot(x1 - x0, y1 - y0, z1 - z0));
    const vfov = (this.camera.fov * Math.PI) / 180;
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const dist = (1.1 * radius) / Math.sin(Math.min(vfov, hfov) / 2);
    this.controls.target.copy(target);
    this.camera.position.copy(target).addScaledVector(tmpB.set(0.12, 0.45, 0.88).normalize(), dist);
    this.camera.near = Math.max(0.01, dist / 200);
    this.camera.far = dist * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.grid.position.y = Math.floor(y0) - 0.5;
  }

  /** Where the radius handle sits: on the sphere, towards the camera's right. */
  radiusHandle(state: AppState, out: Vector3): Vector3 {
    out.setFromMatrixColumn(this.camera.matrixWorld, 0).normalize();
    return out.multiplyScalar(state.radius).add(tmpA.set(state.center.x, state.center.y, state.center.z));
  }

  /** Updates every object from the model (the state and its traces), in place. */
  update(model: Model): void {
    const state = model.state;
    const { e, d } = state;
    const showSphere = state.view !== 'triangle';
    const showTriangle = state.view !== 'sphere';
    this.sphereGroup.visible = showSphere;
    this.triangleGroup.visible = showTriangle;

    this.sphereGroup.position.set(state.center.x, state.center.y, state.center.z);
    this.sphereGroup.scale.setScalar(state.radius);

    // In step mode the hits appear with the step that finds them, the normals with the step that derives them.
    const step = state.step;
    const sphereRoots = step === 0 || step >= 6;
    const sphereNormals = step === 0 || step >= 7;
    const triangleHit = step === 0 || step >= 10;

    setTriangle(this.triMesh, state.a, state.b, state.c);
    const tr = model.triangle.trace;
    const planeHit = Number.isFinite(tr.tPlane) && showTriangle && triangleHit;
    if (planeHit) {
      const p = model.triangle.planePoint;
      setTriangle(this.subTris[0], p, state.b, state.c); // opposite a: weight α
      setTriangle(this.subTris[1], p, state.c, state.a); // opposite b: weight β
      setTriangle(this.subTris[2], p, state.a, state.b); // opposite c: weight γ
      tint(this.subTris[0], tr.alpha);
      tint(this.subTris[1], tr.beta);
      tint(this.subTris[2], tr.gamma);
    }
    for (const m of this.subTris) m.visible = planeHit;
    tmpA.set(state.a.x, state.a.y, state.a.z);
    this.e1Arrow.position.copy(tmpA);
    this.e2Arrow.position.copy(tmpA);
    tmpB.set(state.b.x - state.a.x, state.b.y - state.a.y, state.b.z - state.a.z);
    const l1 = tmpB.length();
    if (l1 > 0) {
      this.e1Arrow.setDirection(tmpB.divideScalar(l1));
      this.e1Arrow.setLength(l1, Math.min(0.3, l1 * 0.3), Math.min(0.15, l1 * 0.15));
    }
    tmpB.set(state.c.x - state.a.x, state.c.y - state.a.y, state.c.z - state.a.z);
    const l2 = tmpB.length();
    if (l2 > 0) {
      this.e2Arrow.setDirection(tmpB.divideScalar(l2));
      this.e2Arrow.setLength(l2, Math.min(0.3, l2 * 0.3), Math.min(0.15, l2 * 0.15));
    }

    // The ray, in scene units ahead and behind (t is in units of d).
    const len = Math.hypot(d.x, d.y, d.z);
    const valid = len > 0 && Number.isFinite(len);
    this.rayForward.visible = this.rayBack.visible = this.dArrow.visible = valid;
    if (valid) {
      tmpA.set(e.x, e.y, e.z);
      rayPoint(tmpP, e, d, RAY_FORWARD / len);
      tmpB.set(tmpP.x, tmpP.y, tmpP.z);
      setSegment(this.rayForward, tmpA, tmpB);
      rayPoint(tmpP, e, d, -RAY_BACK / len);
      tmpB.set(tmpP.x, tmpP.y, tmpP.z);
      setSegment(this.rayBack, tmpB, tmpA);
      this.dArrow.position.copy(tmpA);
      this.dArrow.setDirection(tmpB.set(d.x / len, d.y / len, d.z / len));
      this.dArrow.setLength(len, Math.min(0.35, len * 0.35), Math.min(0.18, len * 0.2));
    }

    // Hit marks: the sphere's two roots (entry, exit), then the triangle's hit,
    // at the points and normals the model holds.
    const sm = model.sphere;
    const st = sm.trace;
    const show0 = sphereRoots && showSphere && Number.isFinite(st.t0);
    const show1 = sphereRoots && showSphere && Number.isFinite(st.t1) && st.t1 !== st.t0;
    this.mark(0, show0, sphereNormals, st.t0, 't₀', sm.rootPoints[0], sm.rootNormals[0], 1);
    this.mark(1, show1, sphereNormals, st.t1, 't₁', sm.rootPoints[1], sm.rootNormals[1], 1);
    // The triangle's unit normal, turned to face the ray's origin side.
    const facing = tr.normal.x * d.x + tr.normal.y * d.y + tr.normal.z * d.z > 0 ? -1 : 1;
    this.mark(2, triangleHit && showTriangle && tr.hit, triangleHit, tr.t, 't', tr.point, tr.normal, facing);

    // Labels at the points.
    const L = this.pointLabels;
    L.e.position.set(e.x, e.y, e.z);
    L.d.position.set(e.x + d.x, e.y + d.y, e.z + d.z);
    L.center.position.set(state.center.x, state.center.y, state.center.z);
    this.radiusHandle(state, L.R.position);
    L.a.position.set(state.a.x, state.a.y, state.a.z);
    L.b.position.set(state.b.x, state.b.y, state.b.z);
    L.c.position.set(state.c.x, state.c.y, state.c.z);
    L.center.visible = L.R.visible = showSphere;
    L.a.visible = L.b.visible = L.c.visible = showTriangle;
  }

  /** Hit mark i at point p, labelled `name = t`, with the normal n·sign when `showNormal`. */
  private mark(i: number, show: boolean, showNormal: boolean, t: number, name: string, p: Vec3, n: Vec3, sign: number) {
    const m = this.hitMarks[i];
    const arrow = this.normals[i];
    m.visible = show;
    arrow.visible = show && showNormal;
    this.hitLabels[i].visible = show;
    if (!show) return;
    m.position.set(p.x, p.y, p.z);
    arrow.position.copy(m.position);
    arrow.setDirection(tmpB.set(sign * n.x, sign * n.y, sign * n.z));
    const el = this.hitLabels[i].element;
    const text = `${name} = ${formatShort(t)}`;
    if (el.textContent !== text) el.textContent = text;
  }

  /**
   * The figure as a PNG at `scale`× its CSS size (2× for slides), with the
   * labels drawn in; the live canvas is restored afterwards.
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
      const base = this.labels.domElement.getBoundingClientRect();
      const k = (scale * this.width) / (base.width || this.width);
      for (const el of this.labels.domElement.querySelectorAll<HTMLElement>('.label')) {
        if (el.style.display === 'none' || !el.textContent) continue;
        const r = el.getBoundingClientRect();
        const cs = getComputedStyle(el);
        g.font = `${cs.fontWeight} ${parseFloat(cs.fontSize) * k}px ${cs.fontFamily}`;
        g.fillStyle = cs.color;
        g.textBaseline = 'top';
        g.fillText(el.textContent, (r.left - base.left) * k, (r.top - base.top) * k);
      }
    }
    this.renderer.setPixelRatio(ratio);
    this.renderer.setSize(this.width, this.height, false);
    this.render();
    return new Promise((resolve) => out.toBlob(resolve, 'image/png'));
  }

  render(): void {
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
  }

  /** Screen position (CSS px, relative to the canvas) of a world point; false when behind the camera. */
  toScreen(p: Vector3, out: { x: number; y: number }): boolean {
    tmpA.copy(p).project(this.camera);
    const w = this.width,
      h = this.height;
    out.x = ((tmpA.x + 1) / 2) * w;
    out.y = ((1 - tmpA.y) / 2) * h;
    return tmpA.z < 1 && tmpA.z > -1;
  }
}

/** Four significant digits for labels in the scene. */
function formatShort(t: number): string {
  if (!Number.isFinite(t)) return '—';
  return String(Number(t.toPrecision(4)) + 0);
}
