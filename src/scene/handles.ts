// Drag handles for e, the tip of d (at e + d), the sphere's centre, a radius
// handle on its surface, and the triangle's vertices. Mouse, touch and pen
// alike (pointer events). A handle moves on the plane through it facing the
// camera; with Shift along the view direction; with X, Y or Z held down along
// that axis. Handles only write to the state (moveHandle), then tell their
// owner (`onMove`) so it schedules a frame; picking is done in screen space
// against the handles' projected positions, so nothing allocates per pointer move.

import {
  Mesh,
  MeshBasicMaterial,
  Plane,
  Raycaster,
  SphereGeometry,
  Vector2,
  Vector3,
  type PerspectiveCamera,
} from 'three';
import type { AppState } from '../state/state';
import type { LabelLayer } from './labels';
import { COLORS, HANDLE_LAYER, INSET, MAIN, shareBasicPrograms, type SceneView } from './view';

export type HandleKey = 'e' | 'dTip' | 'center' | 'radius' | 'a' | 'b' | 'c';
export const HANDLE_KEYS: readonly HandleKey[] = ['e', 'dTip', 'center', 'radius', 'a', 'b', 'c'];

/** Pick radius in CSS pixels: a fingertip. */
const PICK_PX = 18;
/** Handle size in CSS pixels on screen. */
const HANDLE_PX = 9;

export interface HandleCallbacks {
  /** A handle moved (the state has its new position): schedule a frame. */
  onMove(key: HandleKey): void;
  onDragStart(key: HandleKey): void;
  onDragEnd(key: HandleKey): void;
  /** The hovered handle changed (repaint its size). */
  onHover(): void;
}

const scratch = { x: 0, y: 0 };
const inset = { x: 0, y: 0, w: 0, h: 0 };

export class Handles {
  readonly meshes: Record<HandleKey, Mesh>;
  private dragging: HandleKey | null = null;
  private pointerId = -1;
  private readonly start = new Vector3();
  private readonly pos = new Vector3();
  private readonly plane = new Plane();
  private readonly ray = new Raycaster();
  private readonly ndc = new Vector2();
  private readonly forward = new Vector3();
  private readonly sight = new Vector3();
  private readonly axis = new Vector3();
  private readonly w0 = new Vector3();
  private startY = 0;
  private readonly keys = new Set<string>();
  private shift = false;
  hover: HandleKey | null = null;

  constructor(
    private readonly view: SceneView,
    private readonly state: AppState,
    private readonly cb: HandleCallbacks,
  ) {
    const geo = new SphereGeometry(1, 16, 12);
    const make = (color: number) => {
      // On top of the scene: drawn in their own layer over a cleared depth buffer (SceneView.drawPass).
      const m = new Mesh(geo, new MeshBasicMaterial({ color, transparent: true, opacity: 0.9 }));
      m.layers.set(HANDLE_LAYER);
      view.world.add(m);
      return m;
    };
    this.meshes = {
      e: make(COLORS.handle),
      dTip: make(COLORS.handle),
      center: make(COLORS.sphere),
      radius: make(COLORS.sphere),
      a: make(COLORS.triangle),
      b: make(COLORS.triangle),
      c: make(COLORS.triangle),
    };
    // unlit: the view's shared programs (they are transparent already; this drops their normals)
    for (const m of Object.values(this.meshes)) shareBasicPrograms(m);
    const el = view.canvas;
    // Capture phase: runs before OrbitControls' own listener on the canvas.
    el.addEventListener('pointerdown', this.down, { capture: true });
    el.addEventListener('pointermove', this.move);
    el.addEventListener('pointerup', this.up);
    el.addEventListener('pointercancel', this.up);
    window.addEventListener('keydown', this.key);
    window.addEventListener('keyup', this.key);
    window.addEventListener('blur', () => this.keys.clear());
  }

  get active(): HandleKey | null {
    return this.dragging;
  }

  /** World position of a handle from the state (the tip of d where it is drawn: e + d times the view's scale for d). */
  position(key: HandleKey, out: Vector3): Vector3 {
    const s = this.state;
    switch (key) {
      case 'e':
        return out.set(s.e.x, s.e.y, s.e.z);
      case 'dTip': {
        const k = this.view.dScale;
        return out.set(s.e.x + k * s.d.x, s.e.y + k * s.d.y, s.e.z + k * s.d.z);
      }
      case 'center':
        return out.set(s.center.x, s.center.y, s.center.z);
      case 'radius':
        return this.view.radiusHandle(s, out);
      default:
        return out.set(s[key].x, s[key].y, s[key].z);
    }
  }

  /** Places the handle meshes and shows those of the shown primitives. */
  update(): void {
    for (const k of HANDLE_KEYS) {
      const m = this.meshes[k];
      this.position(k, m.position);
      m.visible = this.visible(k);
    }
  }

  /** Sizes the handles for one view's camera (HANDLE_PX on screen): the view calls it before each pass. */
  sizeFor(cam: PerspectiveCamera, heightPx: number): void {
    const perPx = (2 * Math.tan((cam.fov * Math.PI) / 360)) / heightPx;
    for (const k of HANDLE_KEYS) {
      const m = this.meshes[k];
      const big = k === this.hover || k === this.dragging ? 1.5 : 1;
      m.scale.setScalar(m.position.distanceTo(cam.position) * perPx * HANDLE_PX * big);
    }
  }

  /** Each visible handle as a disc no label may cover (its hover size and a little room). */
  addObstacles(labels: LabelLayer): void {
    for (const k of HANDLE_KEYS) {
      if (!this.visible(k)) continue;
      if (!this.onScreen(k, scratch)) continue;
      labels.disc(scratch.x, scratch.y, HANDLE_PX * 1.5 + 2);
    }
  }

  /**
   * A handle's position on the canvas (CSS px) in the view that draws it;
   * false when it is behind that view's camera, or (in the main view) under
   * the inset.
   */
  private onScreen(k: HandleKey, out: { x: number; y: number }): boolean {
    const pass = this.view.passOf(k);
    if (!this.view.toScreen(this.position(k, this.pos), out, pass)) return false;
    if (pass === MAIN && this.view.insetRect(inset)) {
      const r = inset;
      if (out.x >= r.x && out.x <= r.x + r.w && out.y >= r.y && out.y <= r.y + r.h) return false;
    }
    return true;
  }

  private visible(k: HandleKey): boolean {
    const v = this.state.view;
    if (k === 'center' || k === 'radius') return v !== 'triangle';
    if (k === 'a' || k === 'b' || k === 'c') return v !== 'sphere';
    return true;
  }

  /** The nearest visible handle within PICK_PX of a canvas point, or null. */
  pick(x: number, y: number): HandleKey | null {
    let best: HandleKey | null = null;
    let bestD = PICK_PX;
    for (const k of HANDLE_KEYS) {
      if (!this.visible(k)) continue;
      if (!this.onScreen(k, scratch)) continue;
      const dd = Math.hypot(scratch.x - x, scratch.y - y);
      // Ties go to the later handle: the d tip and vertices sit on top of e's line.
      if (dd <= bestD) {
        bestD = dd;
        best = k;
      }
    }
    return best;
  }

  /** Screen position of a handle (for tests and for keyboard focus rings). */
  screenPosition(key: HandleKey): { x: number; y: number } {
    this.view.toScreen(this.position(key, this.pos), scratch, this.view.passOf(key));
    return { x: scratch.x, y: scratch.y };
  }

  private local(ev: PointerEvent): [number, number] {
    const r = this.view.canvas.getBoundingClientRect();
    // CSS-scaled canvases (slides): map through the on-screen size.
    const sx = this.view.width / (r.width || 1);
    const sy = this.view.height / (r.height || 1);
    return [(ev.clientX - r.left) * sx, (ev.clientY - r.top) * sy];
  }

  /** The pointer's ray at canvas point (x, y), through the camera of the view that draws the dragged handle. */
  private setRay(x: number, y: number): void {
    const pass = this.view.passOf(this.dragging ?? 'e');
    this.view.pointerNdc(x, y, pass, this.ndc);
    this.ray.setFromCamera(this.ndc, this.view.passCamera(pass));
  }

  private readonly down = (ev: PointerEvent) => {
    if (ev.button !== 0 && ev.pointerType === 'mouse') return;
    const [x, y] = this.local(ev);
    const k = this.pick(x, y);
    if (!k) return;
    ev.preventDefault();
    ev.stopImmediatePropagation(); // keep OrbitControls out of it
    this.dragging = k;
    this.pointerId = ev.pointerId;
    this.view.canvas.setPointerCapture(ev.pointerId);
    this.view.controls.enabled = false;
    this.position(k, this.start);
    const cam = this.view.passCamera(this.view.passOf(k));
    cam.getWorldDirection(this.forward);
    this.plane.setFromNormalAndCoplanarPoint(this.forward, this.start);
    // Shift-drags move along the line of sight through the handle, so it stays under the pointer.
    this.sight.subVectors(this.start, cam.position).normalize();
    this.startY = y;
    this.shift = ev.shiftKey;
    this.cb.onDragStart(k);
  };

  private readonly move = (ev: PointerEvent) => {
    const [x, y] = this.local(ev);
    if (this.dragging === null) {
      const k = this.pick(x, y);
      if (k !== this.hover) {
        this.hover = k;
        this.view.canvas.style.cursor = k ? 'grab' : '';
        this.cb.onHover();
      }
      return;
    }
    if (ev.pointerId !== this.pointerId) return;
    this.setRay(x, y);
    const p = this.pos;
    const axisKey = this.keys.has('x') ? 0 : this.keys.has('y') ? 1 : this.keys.has('z') ? 2 : -1;
    if (axisKey >= 0) {
      // Closest point on the axis line through the start to the pointer's ray.
      this.axis.set(axisKey === 0 ? 1 : 0, axisKey === 1 ? 1 : 0, axisKey === 2 ? 1 : 0);
      const r = this.ray.ray;
      this.w0.subVectors(this.start, r.origin);
      const b = this.axis.dot(r.direction);
      const dd = this.axis.dot(this.w0);
      const e = r.direction.dot(this.w0);
      const denom = 1 - b * b;
      const s = denom > 1e-9 ? (b * e - dd) / denom : 0;
      p.copy(this.start).addScaledVector(this.axis, s);
    } else if (ev.shiftKey || this.shift) {
      // Along the view direction (the line of sight): pixels dragged up move it away.
      const pass = this.view.passOf(this.dragging);
      const cam = this.view.passCamera(pass);
      const dist = this.start.distanceTo(cam.position);
      const heightPx = pass === INSET && this.view.insetRect(inset) ? inset.h : this.view.height;
      const worldPerPx = (2 * dist * Math.tan((cam.fov * Math.PI) / 360)) / heightPx;
      p.copy(this.start).addScaledVector(this.sight, (this.startY - y) * worldPerPx);
    } else if (this.ray.ray.intersectPlane(this.plane, p) === null) {
      return;
    }
    const snap = this.state.snap;
    if (snap > 0 && this.dragging !== 'radius') {
      p.set(Math.round(p.x / snap) * snap, Math.round(p.y / snap) * snap, Math.round(p.z / snap) * snap);
      // Clean the binary noise of k·0.1 so typed and dragged values agree.
      p.set(Number(p.x.toFixed(10)), Number(p.y.toFixed(10)), Number(p.z.toFixed(10)));
    }
    if (moveHandle(this.state, this.dragging, p, this.view.dScale)) this.cb.onMove(this.dragging);
  };

  private readonly up = (ev: PointerEvent) => {
    if (this.dragging === null || ev.pointerId !== this.pointerId) return;
    const k = this.dragging;
    this.dragging = null;
    this.view.controls.enabled = true;
    if (this.view.canvas.hasPointerCapture(ev.pointerId)) this.view.canvas.releasePointerCapture(ev.pointerId);
    this.cb.onDragEnd(k);
  };

  private readonly key = (ev: KeyboardEvent) => {
    const k = ev.key.toLowerCase();
    if (k !== 'x' && k !== 'y' && k !== 'z') return;
    if (ev.type === 'keydown') this.keys.add(k);
    else this.keys.delete(k);
  };
}

/**
 * Writes a handle's new world position p to the state; false when the state
 * refused it (d would be the zero vector, R not positive). The tip of d is
 * drawn at e + dScale·d (the view lengthens a d too short to see), so
 * d = (tip − e)/dScale.
 */
export function moveHandle(
  state: AppState,
  key: HandleKey,
  p: { x: number; y: number; z: number },
  dScale = 1,
): boolean {
  switch (key) {
    case 'dTip': {
      // d = (tip − e)/dScale; never the zero vector.
      const dx = (p.x - state.e.x) / dScale,
        dy = (p.y - state.e.y) / dScale,
        dz = (p.z - state.e.z) / dScale;
      if (dx === 0 && dy === 0 && dz === 0) return false;
      put(state.d, dx, dy, dz);
      return true;
    }
    case 'radius': {
      let R = Math.hypot(p.x - state.center.x, p.y - state.center.y, p.z - state.center.z);
      if (state.snap > 0) R = Math.max(state.snap, Number((Math.round(R / state.snap) * state.snap).toFixed(10)));
      if (!(R > 0)) return false;
      state.radius = R;
      return true;
    }
    default:
      put(state[key], p.x, p.y, p.z);
      return true;
  }
}

function put(v: { x: number; y: number; z: number }, x: number, y: number, z: number): void {
  v.x = x;
  v.y = y;
  v.z = z;
}
