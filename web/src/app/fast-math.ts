// The single-call fast path for the JS math API. A documented function such as `quatMul(a, b)` converts
// each argument from JS inside wasm and returns a fresh Float64Array: about a microsecond a call. The
// wrappers here write finite numbers straight into a scratch area of wasm memory (crates/anim-wasm's
// math/scratch.rs), call one operation, and read the result back: the same meaning and the same numbers,
// and an optional last argument `out` (a Float64Array of the result's length) that is filled and returned
// instead of a new array, so a loop allocates nothing.
//
// Anything the wrapper does not recognise as plain finite numbers of the right shape, and anything the
// operation refuses (a zero quaternion, …), is passed to the documented function, which throws its usual
// Error naming the argument: one place for every check and message.

import type { MathApi } from './api-types';

type Api = MathApi & {
  ScratchOp: Record<string, number>;
  __scratch(): number;
  __scratchCall(op: number): number;
};

/** An argument's shape: an array (or typed array) of that many numbers, or 0 for one number. */
type Shape = 0 | 3 | 4;

/** Each fast function: its scratch operation, its arguments' shapes, and its result's length (0: a number). */
const FAST = {
  quatMul: ['QuatMul', [4, 4], 4],
  quatAdd: ['QuatAdd', [4, 4], 4],
  quatSub: ['QuatSub', [4, 4], 4],
  quatConj: ['QuatConj', [4], 4],
  quatInv: ['QuatInv', [4], 4],
  quatNorm: ['QuatNorm', [4], 0],
  quatDot: ['QuatDot', [4, 4], 0],
  quatRotate: ['QuatRotate', [4, 3], 3],
  lerp: ['Lerp', [4, 4, 0], 4],
  nlerp: ['Nlerp', [4, 4, 0], 4],
  slerp: ['Slerp', [4, 4, 0], 4],
  slerpShortest: ['SlerpShortest', [4, 4, 0], 4],
  quatToMat3: ['QuatToMat3', [4], 9],
  yprToQuat: ['YprToQuat', [0, 0, 0], 4],
  quatToYpr: ['QuatToYpr', [4], 3],
  quatFromAxisAngle: ['QuatFromAxisAngle', [3, 0], 4],
} as const satisfies Record<string, readonly [string, readonly Shape[], number]>;

/** The functions with a fast path. */
export const FAST_FUNCTIONS = Object.keys(FAST) as (keyof typeof FAST)[];

/** Where results start in the scratch area (scratch.rs's `OUT`), in f64s. */
const OUT = 16;
const LEN = 32;

/** Writes `a` (of `shape`) at `k`; the next index, or −1 when `a` is not plain finite numbers of that shape. */
function put(s: Float64Array, k: number, a: unknown, shape: Shape): number {
  if (shape === 0) {
    // x − x is 0 exactly for a finite number (NaN for NaN and ±∞).
    if (typeof a !== 'number' || a - a !== 0) return -1;
    s[k] = a;
    return k + 1;
  }
  if (!(Array.isArray(a) || a instanceof Float64Array || a instanceof Float32Array) || a.length !== shape) return -1;
  for (let i = 0; i < shape; i++) {
    const x: unknown = a[i];
    if (typeof x !== 'number' || x - x !== 0) return -1;
    s[k + i] = x;
  }
  return k + shape;
}

/**
 * `m` with the functions of `FAST` replaced by wrappers over its scratch area in `memory` (the module's
 * own memory, from its init). The view on the scratch area is made again whenever memory has grown.
 */
export function withFastCalls(m: MathApi, memory: WebAssembly.Memory): MathApi {
  const api = m as Api;
  const base = api.__scratch();
  // Taken out of the module namespace once: a property load from a namespace object on every call costs
  // more than the wasm call itself.
  const callOp = api.__scratchCall;
  let view = new Float64Array(memory.buffer, base, LEN);
  // Memory growth detaches the old buffer, and a view on a detached buffer has length 0 (cheaper to read
  // than `memory.buffer`, a getter into the engine).
  const scratch = () => {
    if (view.length === 0) view = new Float64Array(memory.buffer, base, LEN);
    return view;
  };
  const out: Record<string, unknown> = { ...m };
  for (const name of FAST_FUNCTIONS) {
    const [opName, shapes, outLen] = FAST[name];
    const op = api.ScratchOp[opName];
    const slow = m[name] as (...args: unknown[]) => unknown;
    if (op === undefined) throw new Error(`the wasm module has no scratch operation ${opName}`);
    const n = shapes.length;
    const [s0, s1, s2] = [shapes[0] ?? 0, shapes[1] ?? 0, shapes[2] ?? 0];
    const result = (dst: unknown): unknown => {
      // The view `scratch()` returned before the call is still valid: no scratch operation allocates.
      const s = view;
      if (outLen === 0) return s[OUT];
      const r = dst instanceof Float64Array && dst.length === outLen ? dst : new Float64Array(outLen);
      for (let i = 0; i < outLen; i++) r[i] = s[OUT + i]!;
      return r;
    };
    // One closure per arity (no rest arguments on the hot path): put each argument, call, read.
    if (n === 1) {
      out[name] = (a: unknown, dst?: unknown): unknown =>
        put(scratch(), 0, a, s0) >= 0 && callOp(op) !== 0 ? result(dst) : finish(slow(a), dst);
    } else if (n === 2) {
      out[name] = (a: unknown, b: unknown, dst?: unknown): unknown => {
        const s = scratch();
        const k = put(s, 0, a, s0);
        return k >= 0 && put(s, k, b, s1) >= 0 && callOp(op) !== 0 ? result(dst) : finish(slow(a, b), dst);
      };
    } else {
      out[name] = (a: unknown, b: unknown, c: unknown, dst?: unknown): unknown => {
        const s = scratch();
        let k = put(s, 0, a, s0);
        if (k >= 0) k = put(s, k, b, s1);
        return k >= 0 && put(s, k, c, s2) >= 0 && callOp(op) !== 0 ? result(dst) : finish(slow(a, b, c), dst);
      };
    }
  }
  return out as MathApi;
}

/** The documented function's result, copied into `dst` when that is a Float64Array of its length. */
function finish(result: unknown, dst: unknown): unknown {
  if (result instanceof Float64Array && dst instanceof Float64Array && dst.length === result.length) {
    dst.set(result);
    return dst;
  }
  return result;
}
