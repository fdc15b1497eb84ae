// The math module (anim-core through its JS API), loaded once, lazily.

import init, * as api from '../wasm/math/anim_math.js';

export type MathApi = typeof api;

let loading: Promise<MathApi> | null = null;

/** The JS math API, after its wasm has been fetched and instantiated (once per page). */
export function loadMath(): Promise<MathApi> {
  loading ??= init().then(() => api);
  return loading;
}
