// The wasm the page runs: one module with the math API and the renderer for the chosen backend
// (WebGPU, or WebGL2 where WebGPU is missing), or the small math-only module where neither exists.
// Each is downloaded at most once.

import type { BackendChoice } from './params';

export type Backend = 'webgpu' | 'webgl2';
type RenderModule = typeof import('../wasm/webgpu/anim_render_webgpu.js');
type MathModule = typeof import('../wasm/math/anim_math.js');
/** The JS math API (the same functions in every build). */
export type MathApi = Omit<MathModule, 'default' | 'initSync'>;
export type CanvasRendererClass = RenderModule['CanvasRenderer'];

const modules = new Map<string, Promise<unknown>>();
/** Every module instantiated so far (a page has one; the set is small either way). */
const instantiated: MathApi[] = [];

function once<T>(key: string, load: () => Promise<T>): Promise<T> {
  let p = modules.get(key) as Promise<T> | undefined;
  if (!p) {
    p = load();
    modules.set(key, p);
  }
  return p;
}

/** The module of `backend`, instantiated. */
export function loadRenderModule(backend: Backend): Promise<RenderModule> {
  return once(backend, async () => {
    if (backend === 'webgpu') {
      const m = await import('../wasm/webgpu/anim_render_webgpu.js');
      await m.default();
      instantiated.push(m);
      return m;
    }
    const m = (await import('../wasm/webgl/anim_render_webgl.js')) as unknown as RenderModule;
    await m.default();
    instantiated.push(m);
    return m;
  });
}

function loadMathOnly(): Promise<MathApi> {
  return once('math', async () => {
    const m = await import('../wasm/math/anim_math.js');
    await m.default();
    instantiated.push(m);
    return m;
  });
}

interface GpuNavigator {
  gpu?: { requestAdapter(): Promise<unknown> };
}

async function hasWebGpu(): Promise<boolean> {
  const gpu = (navigator as Navigator & GpuNavigator).gpu;
  if (!gpu) return false;
  try {
    return Boolean(await gpu.requestAdapter());
  } catch {
    return false;
  }
}

function hasWebGl2(): boolean {
  try {
    return Boolean(document.createElement('canvas').getContext('webgl2'));
  } catch {
    return false;
  }
}

/** The backends to try in order (forced ones alone), and the math API from the first one's module. */
export async function loadRuntime(choice: BackendChoice): Promise<{ order: Backend[]; math: MathApi }> {
  // Where the browser has WebGPU at all, fetch and compile its module while the adapter is asked for:
  // the two round trips overlap instead of adding up (the first frame's largest cost). Should there be
  // no adapter after all, that download was in vain and WebGL2 follows.
  if (choice !== 'webgl2' && (navigator as Navigator & GpuNavigator).gpu) void loadRenderModule('webgpu').catch(() => undefined);
  let order: Backend[];
  if (choice === 'webgpu') order = ['webgpu'];
  else if (choice === 'webgl2') order = ['webgl2'];
  else if (await hasWebGpu()) order = ['webgpu', 'webgl2'];
  else if (hasWebGl2()) order = ['webgl2'];
  else order = [];
  const first = order[0];
  const math = first ? await loadRenderModule(first) : await loadMathOnly();
  return { order, math };
}

/** The message of a Rust panic in any module this page instantiated, if one happened. */
export function lastPanic(): string | undefined {
  for (const m of instantiated) {
    const p = m.lastPanic();
    if (p) return p;
  }
  return undefined;
}
