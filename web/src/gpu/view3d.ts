// A 3D view on a canvas: picks WebGPU or WebGL2, loads that renderer build only, redraws on demand,
// turns pointer, wheel, touch and keys into camera moves, and shows a readable message instead of a
// blank canvas when there is no GPU access.

import type { CanvasRenderer } from '../wasm/webgpu/anim_render_webgpu.js';
import { describeError } from '../app/errors';
import { lastPanic, loadRenderModule, type Backend } from '../app/runtime';
import { t, type Lang } from '../app/i18n';
import { h, replaceChildren } from '../ui/dom';
import { button } from '../ui/controls';
import { LiveRegion } from '../ui/live';
import { bindPointer, type DragHandles } from './pointer';
import { project } from './project';
import { VIEWS } from './views';

export type { DragHandles } from './pointer';

export type { Backend };

/** Where the orbit camera starts and returns on reset. */
export interface CameraPose {
  target?: [number, number, number];
  azimuth?: number;
  elevation?: number;
  distance?: number;
  /** Half the width (about the target) of what must stay in the picture: the camera backs off to show it. */
  fit?: number;
}

export interface View3DOptions {
  /** The backends to try, in order (from the runtime); empty when the browser has none. */
  backends: readonly Backend[];
  lang: Lang;
  camera?: CameraPose;
  /** Ground grid and world axes (default shown). */
  grid?: boolean;
  /** Called once, after the first frame has been presented. */
  onFirstFrame?: (backend: Backend) => void;
  /** Accessible description of what the view shows. */
  label: string;
  /** The scene in words (gpu/summary.ts), kept in a polite live region that follows the state. */
  summarize?: (bodies: Float32Array) => string;
  /** Points the pointer can drag in 3D (an IK target); a press elsewhere orbits the camera as usual. */
  handles?: DragHandles;
}


/** How particles are drawn: soft discs blended over the scene, or lit opaque drops. */
export type ParticleStyle = 'soft' | 'solid';

/** The 3D view of one demo. Create with [`View3D.mount`]; feed it bodies; it draws when asked. */
export class View3D {
  private renderer: CanvasRenderer | null = null;
  private canvas: HTMLCanvasElement | null = null;
  private bodies: Float32Array = new Float32Array(0);
  private lines: Float32Array = new Float32Array(0);
  /** Lit world-space triangles (a cloth), `bodyLayout().surfaceVertexFloats` floats per vertex. */
  private surface: Float32Array = new Float32Array(0);
  /**
   * Particles, `bodyLayout().particleFloats` floats each, and how they are drawn. Often a view over the
   * bodies module's memory (`ParticleSystem.instances()`): handed to the renderer at once (which copies it
   * into its own), and after a restart only if it is still attached.
   */
  private particles: Float32Array = new Float32Array(0);
  /** The scene's lighting record (gpu/scene.ts's `lightingFloats`), or null for the renderer's own. */
  private lighting: Float32Array | null = null;
  private particleStyle: ParticleStyle = 'soft';
  private frameRequested = false;
  private firstFrameDone = false;
  /** Frames presented so far, mirrored in the canvas's `data-frames` (tests wait on it, not on time). */
  private framesPresented = 0;
  /** True until the student orbits or zooms: a resize then frames the scene again for the new shape. */
  private cameraAsPosed = true;
  private retries = 0;
  private readonly resizeObserver = new ResizeObserver(() => this.fitCanvas());
  /** The device or context was lost while the page was hidden: start again, quietly, once it is shown. */
  private lostWhileHidden = false;
  /** The text alternative of the picture, throttled (ui/live.ts). */
  private readonly summary = new LiveRegion({ 'data-value': 'view-summary' });

  private constructor(
    private readonly host: HTMLElement,
    private readonly opts: View3DOptions,
  ) {}

  /** Builds the view inside `host` (which sets its size through CSS). Never rejects: failures show in the page. */
  static async mount(host: HTMLElement, opts: View3DOptions): Promise<View3D> {
    const view = new View3D(host, opts);
    VIEWS.push(view);
    document.addEventListener('visibilitychange', () => view.onVisibility());
    // A device is lost asynchronously (wgpu's device-lost callback, WebGPU's `device.lost`): a page that
    // is not redrawing would only learn of it at its next frame. Once a second, a shown view that has no
    // frame pending asks; a lost one then draws, and the draw says so (one wasm call a second, no frame).
    const watch = setInterval(() => {
      if (!host.isConnected) clearInterval(watch);
      else if (!document.hidden && view.renderer?.lost && !view.frameRequested) view.requestRender();
    }, 1000);
    await view.start();
    return view;
  }

  /**
   * For the fault-injection tests: loses the GPU as a driver reset would: WebGPU's device destroyed,
   * WebGL2's context lost through `WEBGL_lose_context`.
   */
  loseForTests(): void {
    if (this.renderer?.backend === 'webgpu') this.renderer.__loseDeviceForTests();
    else this.canvas?.getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext();
    this.requestRender();
  }

  /** For the long-session tests: draws now, as fast as the page can, not at the display's rate. */
  drawNowForTests(): number {
    this.drawFrame();
    return this.framesPresented;
  }

  /**
   * For the long-session tests: whether the GPU has finished every frame submitted so far (see the
   * renderer's `__gpuIdleForTests`); a driver that draws in bursts yields until it is, as a display-paced
   * page never gets ahead of the GPU. True without a renderer.
   */
  gpuIdleForTests(): boolean {
    return this.renderer?.__gpuIdleForTests() ?? true;
  }

  /** For the drag tests: where the draggable handles are now (world coordinates). */
  handlePointsForTests(): readonly (readonly number[])[] {
    return this.opts.handles?.points() ?? [];
  }

  clientPointForTests(p: readonly number[]): { x: number; y: number } | null {
    if (!this.renderer || !this.canvas) return null;
    const rect = this.canvas.getBoundingClientRect();
    const s = project(this.renderer.viewProjection(), p, rect.width, rect.height);
    return { x: rect.left + s.x, y: rect.top + s.y };
  }

  /** Hidden: nothing is drawn. Shown again: a frame, or (lost meanwhile) a fresh start. */
  private onVisibility(): void {
    if (document.hidden || !this.host.isConnected) return;
    if (this.renderer?.lost) this.lostWhileHidden = true;
    if (this.lostWhileHidden) {
      this.lostWhileHidden = false;
      this.renderer?.free();
      this.renderer = null;
      void this.start();
      return;
    }
    this.requestRender();
  }

  /** The GPU went away: with the page shown, the message and Retry; hidden, a quiet restart when shown. */
  private onLost(body: string): void {
    if (document.hidden) {
      this.lostWhileHidden = true;
      return;
    }
    this.showMessage('gpuErrorTitle', body, []);
  }

  /** The backend drawing now, or null when none could start. */
  get backend(): Backend | null {
    return this.renderer ? (this.renderer.backend as Backend) : null;
  }

  /** Replaces the scene (see gpu/scene.ts for the layout) and schedules a frame. */
  setScene(scene: { bodies: Float32Array; lines: Float32Array; surface?: Float32Array; particles?: Float32Array; particleStyle?: ParticleStyle; lighting?: Float32Array }): void {
    this.bodies = scene.bodies;
    this.lines = scene.lines;
    this.surface = scene.surface ?? new Float32Array(0);
    this.particles = scene.particles ?? new Float32Array(0);
    this.particleStyle = scene.particleStyle ?? 'soft';
    if (scene.lighting) this.lighting = scene.lighting;
    const summarize = this.opts.summarize;
    // Built only when the (throttled) region announces, not every frame of a playing demo.
    if (summarize) this.summary.set(() => summarize(scene.bodies));
    if (this.renderer) {
      this.renderer.setBodies(scene.bodies);
      this.renderer.setLines(scene.lines);
      this.renderer.setSurface(this.surface);
      this.renderer.setParticles(this.particles, this.particleStyle);
      if (this.lighting) this.renderer.setLighting(this.lighting);
      this.requestRender();
    }
  }

  /** A new start pose (the scene changed size: another clip), and the camera put there. */
  setCameraPose(pose: CameraPose): void {
    (this.opts as { camera?: CameraPose }).camera = pose;
    this.resetCamera();
  }

  /** Moves the point the camera looks at, its orbit (azimuth, elevation, distance) kept: a camera that follows. */
  setCameraTarget(p: readonly number[]): void {
    this.camera((r) => r.setCameraTarget(p[0]!, p[1]!, p[2]!));
  }

  /** Puts the camera at the demo's start pose. */
  resetCamera(): void {
    this.camera((r) => this.applyCamera(r));
  }

  private applyCamera(r: CanvasRenderer): void {
    const c = this.opts.camera;
    r.resetCamera();
    if (!c) return;
    const t = c.target ?? [0, 0, 0];
    // What the pose leaves out, the renderer's default camera fills in (anim-render's OrbitCamera).
    r.setCamera(t[0], t[1], t[2], c.azimuth, c.elevation, c.distance);
    if (c.fit !== undefined) r.fitCamera(c.fit);
    this.cameraAsPosed = true;
  }

  /** Schedules one frame on the next animation frame (several requests in one frame draw once). */
  requestRender(): void {
    if (this.frameRequested || !this.renderer) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.drawFrame());
  }

  private async start(): Promise<void> {
    replaceChildren(this.host, h('div', { class: 'view-status' }, t(this.opts.lang, 'loading')));
    const failures: string[] = [];
    if (this.opts.backends.length === 0) failures.push('neither WebGPU nor WebGL2 is available');
    for (const backend of this.opts.backends) {
      // A canvas keeps the first context it gives out, so each attempt gets a fresh one.
      const canvas = h('canvas', { class: 'view3d', tabindex: 0, role: 'img', 'aria-label': this.opts.label });
      replaceChildren(this.host, canvas, this.summary.element);
      this.sizeCanvas(canvas);
      try {
        const { CanvasRenderer: Renderer } = await loadRenderModule(backend);
        this.renderer = await Renderer.create(canvas);
        // WebGL2 reports a lost context by this event (wgpu's GL backend does not): stop and say so.
        canvas.addEventListener('webglcontextlost', (e) => {
          e.preventDefault();
          if (this.canvas === canvas) this.onLost(t(this.opts.lang, 'gpuLostBody'));
        });
        // For the benchmarks, with 'wasm-ready' (runtime.ts) and 'first-frame': where the first frame's time goes.
        performance.mark('renderer-ready');
        this.canvas = canvas;
        break;
      } catch (e) {
        failures.push(`${backend}: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
    if (!this.renderer || !this.canvas) {
      this.showMessage('noGpuTitle', t(this.opts.lang, 'noGpuBody'), failures);
      return;
    }
    this.host.append(
      h('div', { class: 'view-tools' }, button(t(this.opts.lang, 'resetView'), () => this.resetCamera(), { class: 'small' })),
      h('p', { class: 'view-help' }, t(this.opts.lang, 'viewHelp')),
    );
    this.resizeObserver.observe(this.canvas);
    bindPointer(this.canvas, {
      handles: this.opts.handles,
      renderer: () => this.renderer,
      camera: (f) => this.camera(f),
      resetCamera: () => this.resetCamera(),
      applyCamera: (r) => this.applyCamera(r),
    });
    this.fitCanvas();
    this.renderer.setShowGrid(this.opts.grid ?? true);
    this.applyCamera(this.renderer);
    this.renderer.setBodies(this.bodies);
    this.renderer.setLines(this.lines);
    this.renderer.setSurface(this.surface);
    this.renderer.setParticles(this.particles, this.particleStyle);
    if (this.lighting) this.renderer.setLighting(this.lighting);
    this.requestRender();
  }

  private showMessage(titleKey: 'noGpuTitle' | 'gpuErrorTitle', body: string, details: string[]): void {
    this.resizeObserver.disconnect();
    this.renderer?.free();
    this.renderer = null;
    this.canvas = null;
    this.host.dataset.gpu = 'unavailable';
    replaceChildren(
      this.host,
      h(
        'div',
        { class: 'gpu-message', role: 'alert' },
        h('strong', {}, t(this.opts.lang, titleKey)),
        h('p', {}, body),
        details.length ? h('details', {}, h('summary', {}, t(this.opts.lang, 'details')), h('pre', {}, details.join('\n'))) : null,
        titleKey === 'gpuErrorTitle' ? button(t(this.opts.lang, 'retry'), () => void this.start()) : null,
      ),
      // Without a picture the words are all there is: the summary stays.
      this.summary.element,
    );
  }

  private sizeCanvas(canvas: HTMLCanvasElement): boolean {
    const dpr = Math.min(window.devicePixelRatio || 1, 3);
    // At most the device's largest texture a side (a huge canvas could not be configured); before a
    // renderer exists, WebGL2's guaranteed minimum.
    const max = this.renderer?.maxTextureSize ?? 2048;
    const w = Math.min(max, Math.max(0, Math.round(canvas.clientWidth * dpr)));
    const h_ = Math.min(max, Math.max(0, Math.round(canvas.clientHeight * dpr)));
    if (canvas.width === w && canvas.height === h_) return false;
    canvas.width = w;
    canvas.height = h_;
    return true;
  }

  private fitCanvas(): void {
    if (!this.canvas || !this.renderer) return;
    this.sizeCanvas(this.canvas);
    this.renderer.resize(this.canvas.width, this.canvas.height);
    if (this.cameraAsPosed && this.opts.camera?.fit !== undefined) this.applyCamera(this.renderer);
    this.requestRender();
  }

  private drawFrame(): void {
    this.frameRequested = false;
    const r = this.renderer;
    if (!r || !this.canvas) return;
    // A background tab draws nothing; visibilitychange asks for the frame when it is shown.
    if (document.hidden) return;
    let presented: boolean;
    try {
      presented = r.render();
    } catch (e) {
      if ((e as { code?: unknown }).code === 'device-lost') this.onLost(t(this.opts.lang, 'gpuLostBody'));
      else this.showMessage('gpuErrorTitle', describeError(e, this.opts.lang, lastPanic()), []);
      return;
    }
    if (!presented) {
      // Hidden, or the surface was busy: try again a few frames later, without spinning forever.
      if (this.retries++ < 120 && this.canvas.width > 0) this.requestRender();
      return;
    }
    this.retries = 0;
    this.canvas.dataset.frames = String(++this.framesPresented);
    // Each canvas says what drew it once it has (a restart after a lost device makes a new canvas).
    this.canvas.dataset.backend ??= r.backend;
    if (!this.firstFrameDone) {
      this.firstFrameDone = true;
      // For the benchmarks: navigation start to the first presented frame.
      performance.mark('first-frame');
      this.opts.onFirstFrame?.(r.backend as Backend);
    }
  }

  private camera(f: (r: CanvasRenderer) => void): void {
    if (!this.renderer) return;
    // Any move leaves the pose; a reset (applyCamera) inside f returns to it.
    this.cameraAsPosed = false;
    f(this.renderer);
    this.requestRender();
  }
}
