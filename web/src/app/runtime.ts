// The wasm the page runs: one module with the math API and the renderer for the chosen backend
// (WebGPU, or WebGL2 where WebGPU is missing), or the math-only module where neither exists; and, for the
// demos of bodies alone, a small module with `Skeleton`, `Bvh`, `RigidBody`, `PlanarArm`, `MassSpring` and
// the particle systems (`ParticleSystem`, `Fluid`, `Flock`) and the `Sky` beside it.
// Each is downloaded at most once.

import type { BackendChoice } from './params';
import { withFastCalls } from './fast-math';

export type { Backend, BatchApi, Bodies, BodiesApi, CanvasRendererClass, MathApi } from './api-types';
import type { Backend, Bodies, BodiesApi, MathApi, RenderModule } from './api-types';

const modules = new Map<string, Promise<unknown>>();
/**
 * Every module instantiated so far (a page has one; the set is small either way), with its wasm memory
 * (for the single-call fast path's scratch area).
 */
const memories = new Map<{ lastPanic(): string | undefined }, WebAssembly.Memory>();

/** Records `m` once its init (`m.default(…)`) has resolved, and returns it. */
async function instantiated<M extends { lastPanic(): string | undefined }>(m: M, init: Promise<{ memory: WebAssembly.Memory }>): Promise<M> {
  memories.set(m, (await init).memory);
  return m;
}

function once<T>(key: string, load: () => Promise<T>): Promise<T> {
  let p = modules.get(key) as Promise<T> | undefined;
  if (!p) {
    p = load();
    modules.set(key, p);
  }
  return p;
}

/**
 * The render modules' wasm files (the same files the wasm-bindgen glue fetches by default; Vite emits
 * each once). `loadRuntime` starts the likely one's download before the glue's JS has even arrived, so
 * compiling it (streamed) overlaps loading the page's scripts.
 */
const WASM: Record<Backend, URL> = {
  webgpu: new URL('../wasm/webgpu/anim_render_webgpu_bg.wasm', import.meta.url),
  webgl2: new URL('../wasm/webgl/anim_render_webgl_bg.wasm', import.meta.url),
};
const fetched = new Map<Backend, Promise<Response>>();

function fetchWasm(backend: Backend): Promise<Response> {
  let r = fetched.get(backend);
  if (!r) {
    r = fetch(WASM[backend]);
    fetched.set(backend, r);
  }
  return r;
}

/** The module of `backend`, instantiated. */
export function loadRenderModule(backend: Backend): Promise<RenderModule> {
  return once(backend, async () => {
    const wasm = fetchWasm(backend);
    const m =
      backend === 'webgpu'
        ? await import('../wasm/webgpu/anim_render_webgpu.js')
        : ((await import('../wasm/webgl/anim_render_webgl.js')) as unknown as RenderModule);
    await instantiated(m, m.default({ module_or_path: wasm }));
    performance.mark('wasm-ready');
    return m;
  });
}

function loadMathOnly(): Promise<MathApi> {
  return once('math', async () => {
    const m = await import('../wasm/math/anim_math.js');
    return instantiated(m, m.default());
  });
}

/**
 * The classes of bodies, from the bodies module (downloaded and instantiated on the first call).
 * A demo that needs them calls this when its own code loads, so the download overlaps the render module's;
 * its `mount` then joins them to the page's math with `withBodies`. Their objects live in that module's
 * memory and are freed there.
 */
export function loadBodies(): Promise<Bodies> {
  return once('bodies', async () => {
    const m = await import('../wasm/bodies/anim_bodies.js');
    await instantiated(m, m.default());
    return { Skeleton: m.Skeleton, Bvh: m.Bvh, RigidBody: m.RigidBody, PlanarArm: m.PlanarArm, MassSpring: m.MassSpring, ParticleSystem: m.ParticleSystem, Fluid: m.Fluid, Flock: m.Flock, Sky: m.Sky, Skin: m.Skin, Retarget: m.Retarget };
  });
}

/** The page's math API with the classes of bodies. */
export function withBodies(math: MathApi, b: Bodies): BodiesApi {
  return { ...math, ...b };
}

function hasWebGpu(): boolean {
  return 'gpu' in navigator && Boolean((navigator as Navigator & { gpu?: unknown }).gpu);
}

function hasWebGl2(): boolean {
  try {
    return Boolean(document.createElement('canvas').getContext('webgl2'));
  } catch {
    return false;
  }
}

/**
 * The backends to try in order (forced ones alone), and the math API from the first one's module
 * (with the single-call fast path of `fast-math.ts`).
 * WebGPU is tried wherever the browser has the API: the renderer asks for the adapter itself, once, and a
 * browser without one (API present, no adapter) falls back to WebGL2 on a fresh canvas (`View3D`). Asking
 * for an adapter here first, as before, cost a second adapter request on the first frame's path.
 */
export async function loadRuntime(choice: BackendChoice): Promise<{ order: Backend[]; math: MathApi }> {
  let order: Backend[];
  if (choice === 'webgpu') order = ['webgpu'];
  else if (choice === 'webgl2') order = ['webgl2'];
  else if (hasWebGpu()) order = ['webgpu', 'webgl2'];
  else if (hasWebGl2()) order = ['webgl2'];
  else order = [];
  const first = order[0];
  const module = first ? await loadRenderModule(first) : await loadMathOnly();
  // The API the demos and the console get: the module's functions, the hot single calls through the
  // scratch area (fast-math.ts), same meaning and errors.
  return { order, math: withFastCalls(module, memories.get(module)!) };
}

/** The bytes of the wasm memories of the math and render modules instantiated so far (for the memory tests). */
export function wasmBytes(): number {
  let n = 0;
  for (const mem of memories.values()) n += mem.buffer.byteLength;
  return n;
}

/** The message of a Rust panic in any module this page instantiated, if one happened. */
export function lastPanic(): string | undefined {
  for (const m of memories.keys()) {
    const p = m.lastPanic();
    if (p) return p;
  }
  return undefined;
}
