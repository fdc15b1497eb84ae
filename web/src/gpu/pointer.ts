// The 3D view's pointer and keys: press a handle and drag it in the plane through it that faces the camera
// (its screen depth kept), press elsewhere and drag to orbit, pinch or wheel to zoom, double-click or Home to
// reset, arrows and +/− from the keyboard. The view supplies the renderer and what a camera move does.

import type { CanvasRenderer } from '../wasm/webgpu/anim_render_webgpu.js';
import { project, unproject } from './project';

/**
 * Draggable points of the scene (IK targets). A press within `radius` CSS pixels of one picks it; the drag
 * moves it in the plane through it that faces the camera (its depth on the screen kept). The keyboard
 * equivalent is the demo's own (sliders for the same coordinates).
 */
export interface DragHandles {
  /** Where the handles are now, world coordinates. */
  points(): readonly (readonly number[])[];
  /** Handle `index` was dragged to world point `p`, by a pointer event at `time` (its `timeStamp`, ms). */
  drag(index: number, p: [number, number, number], time: number): void;
  /** The pointer let go of handle `index` (a drag ended): for a throw, which needs the pointer's last motion. */
  release?(index: number): void;
  /** Picking radius in CSS pixels (default 24). */
  radius?: number;
}

/** What the pointer code needs of its view. */
export interface PointerHost {
  handles: DragHandles | undefined;
  renderer(): CanvasRenderer | null;
  /** Applies a camera move and redraws. */
  camera(f: (r: CanvasRenderer) => void): void;
  resetCamera(): void;
  /** The demo's own pose (inside `camera`). */
  applyCamera(r: CanvasRenderer): void;
}

/** The handle under the pointer (nearest within the radius), with its clip depth, or null. */
function handleAt(host: PointerHost, canvas: HTMLCanvasElement, e: PointerEvent): { index: number; z: number } | null {
  const handles = host.handles;
  const renderer = host.renderer();
  if (!handles || !renderer) return null;
  const rect = canvas.getBoundingClientRect();
  const vp = renderer.viewProjection();
  const radius = handles.radius ?? 24;
  let best: { index: number; z: number } | null = null;
  let nearest = radius;
  const points = handles.points();
  for (let index = 0; index < points.length; index++) {
    const s = project(vp, points[index]!, rect.width, rect.height);
    // Behind the camera (w ≤ 0): not on the screen.
    if (s.w <= 0) continue;
    const d = Math.hypot(s.x - (e.clientX - rect.left), s.y - (e.clientY - rect.top));
    if (d <= nearest) {
      nearest = d;
      best = { index, z: s.z };
    }
  }
  return best;
}

function dragTo(host: PointerHost, canvas: HTMLCanvasElement, e: PointerEvent, d: { index: number; z: number }): void {
  const renderer = host.renderer();
  if (!renderer || !host.handles) return;
  const rect = canvas.getBoundingClientRect();
  const p = unproject(renderer.viewProjection(), e.clientX - rect.left, e.clientY - rect.top, d.z, rect.width, rect.height);
  if (p?.every(Number.isFinite)) host.handles.drag(d.index, p, e.timeStamp);
}

/** Binds the pointer, wheel and keys of `canvas` to `host`'s handles and camera. */
export function bindPointer(canvas: HTMLCanvasElement, host: PointerHost): void {
  const pointers = new Map<number, { x: number; y: number }>();
  /** The handle a pointer is dragging, and its clip depth (kept through the drag). */
  let dragging: { pointer: number; index: number; z: number } | null = null;
  canvas.style.touchAction = 'none';
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    const hit = pointers.size === 0 ? handleAt(host, canvas, e) : null;
    if (hit) {
      dragging = { pointer: e.pointerId, ...hit };
      canvas.style.cursor = 'grabbing';
      return;
    }
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
  });
  const release = (e: PointerEvent) => {
    if (dragging?.pointer === e.pointerId) {
      const index = dragging.index;
      dragging = null;
      canvas.style.cursor = '';
      host.handles?.release?.(index);
    }
    pointers.delete(e.pointerId);
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('pointermove', (e) => {
    if (dragging?.pointer === e.pointerId) {
      dragTo(host, canvas, e, dragging);
      return;
    }
    const prev = pointers.get(e.pointerId);
    if (!prev) {
      if (host.handles && e.pointerType === 'mouse') canvas.style.cursor = handleAt(host, canvas, e) ? 'grab' : '';
      return;
    }
    if (pointers.size === 2) {
      // Pinch: the ratio of the fingers' distances before and after this move.
      const other = [...pointers.entries()].find(([id]) => id !== e.pointerId)?.[1];
      if (other) {
        const before = Math.hypot(prev.x - other.x, prev.y - other.y);
        const after = Math.hypot(e.clientX - other.x, e.clientY - other.y);
        if (before > 0 && after > 0) host.camera((r) => r.zoom(before / after));
      }
    } else {
      const dx = (e.clientX - prev.x) * 0.008;
      const dy = (e.clientY - prev.y) * 0.008;
      host.camera((r) => r.orbit(dx, dy));
    }
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
  });
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      host.camera((r) => r.zoom(Math.exp(Math.max(-200, Math.min(200, e.deltaY)) * 0.0015)));
    },
    { passive: false },
  );
  canvas.addEventListener('dblclick', () => host.resetCamera());
  canvas.addEventListener('keydown', (e) => {
    const step = 0.08;
    const actions: Record<string, (r: CanvasRenderer) => void> = {
      ArrowLeft: (r) => r.orbit(-step, 0),
      ArrowRight: (r) => r.orbit(step, 0),
      ArrowUp: (r) => r.orbit(0, step),
      ArrowDown: (r) => r.orbit(0, -step),
      '+': (r) => r.zoom(1 / 1.1),
      '=': (r) => r.zoom(1 / 1.1),
      '-': (r) => r.zoom(1.1),
      '0': (r) => host.applyCamera(r),
      Home: (r) => host.applyCamera(r),
    };
    const a = actions[e.key];
    if (a) {
      e.preventDefault();
      host.camera(a);
    }
  });
}
