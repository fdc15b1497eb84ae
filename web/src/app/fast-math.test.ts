// The single-call fast path: for every wrapped function, the same numbers as the documented function (bit
// for bit), the same Errors for bad input, `out` filled and returned, and a scratch view that follows
// wasm memory when it grows.

import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { FAST_FUNCTIONS, withFastCalls } from './fast-math';
import type { MathApi } from './runtime';

let fast: MathApi;
let memory: WebAssembly.Memory;
beforeAll(async () => {
  const wasm = await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
  memory = wasm.memory;
  fast = withFastCalls(m, memory);
});

type Fn = (...args: unknown[]) => unknown;
const call = (api: MathApi, name: string, args: unknown[]) => (api[name as keyof MathApi] as unknown as Fn)(...args);

let seed = 7;
const rnd = () => {
  seed = (seed * 1103515245 + 12345) % 2147483648;
  return (seed / 2147483648) * 4 - 2;
};
const q = () => [rnd(), rnd(), rnd(), rnd()];
const v = () => [rnd(), rnd(), rnd()];

/** Valid arguments for each wrapped function. */
const ARGS: Record<string, () => unknown[]> = {
  quatMul: () => [q(), q()], quatAdd: () => [q(), q()], quatSub: () => [q(), q()], quatConj: () => [q()],
  quatInv: () => [q()], quatNorm: () => [q()], quatDot: () => [q(), q()], quatRotate: () => [q(), v()],
  lerp: () => [q(), q(), rnd()], nlerp: () => [q(), q(), rnd()], slerp: () => [q(), q(), rnd()],
  slerpShortest: () => [q(), q(), rnd()], quatToMat3: () => [q()], yprToQuat: () => [rnd(), rnd(), rnd()],
  quatToYpr: () => [q()], quatFromAxisAngle: () => [v(), rnd()],
};

/** The documented function's outcome: its result, or its Error's message. */
function outcome(api: MathApi, name: string, args: unknown[]): unknown {
  try {
    const r = call(api, name, args);
    return r instanceof Float64Array ? Array.from(r) : r;
  } catch (e) {
    return `throws: ${(e as Error).message}`;
  }
}

describe('fast single calls', () => {
  test('every wrapped function has arguments here', () => {
    expect(Object.keys(ARGS).sort()).toEqual([...FAST_FUNCTIONS].sort());
  });

  test('the same results as the documented functions, bit for bit, from arrays and typed arrays', () => {
    for (const name of FAST_FUNCTIONS) {
      for (let i = 0; i < 200; i++) {
        const args = ARGS[name]!();
        expect(outcome(fast, name, args), name).toEqual(outcome(m, name, args));
        const typed = args.map((a) => (Array.isArray(a) ? (i % 2 ? Float64Array.from(a) : Float32Array.from(a)) : a));
        expect(outcome(fast, name, typed), name).toEqual(outcome(m, name, typed));
      }
    }
  });

  test('edges take the same way out as the documented functions: zero quaternions, zero axes, antipodes, extremes', () => {
    const cases: [string, unknown[]][] = [
      ['quatInv', [[0, 0, 0, 0]]], ['slerp', [[0, 0, 0, 0], [1, 0, 0, 0], 0.5]], ['slerpShortest', [[1, 0, 0, 0], [-1, 0, 0, 0], 0.5]],
      ['quatRotate', [[0, 0, 0, 0], [1, 2, 3]]], ['quatToMat3', [[1e-300, 0, 0, 0]]], ['quatToYpr', [[0, 0, 0, 0]]],
      ['quatFromAxisAngle', [[0, 0, 0], 1]], ['nlerp', [[1, 0, 0, 0], [-1, 0, 0, 0], 0.5]], ['quatMul', [[1e308, 1e308, 0, 0], [2, 0, 0, 0]]],
      ['quatNorm', [[-0, 0, 0, 0]]], ['yprToQuat', [1e300, -1e300, 0]],
    ];
    for (const [name, args] of cases) expect(outcome(fast, name, args), `${name}(${JSON.stringify(args)})`).toEqual(outcome(m, name, args));
  });

  test('bad arguments throw the documented function’s Error, naming the argument', () => {
    const bad: [string, unknown[]][] = [
      ['quatMul', [[1, 0, 0], [1, 0, 0, 0]]], ['quatMul', [[1, 0, 0, 0], [1, 0, Number.NaN, 0]]],
      ['quatMul', [[1, 0, 0, 0], 'q']], ['quatConj', [null]], ['quatConj', [undefined]], ['quatConj', [Object.assign([1, 0, 0, 0], { 2: undefined })]],
      ['slerp', [[1, 0, 0, 0], [0, 1, 0, 0], Number.POSITIVE_INFINITY]], ['yprToQuat', [0, Number.NaN, 0]],
      ['quatRotate', [[1, 0, 0, 0], [1, 2]]], ['quatFromAxisAngle', [[1, 0, 0], Number.NaN]], ['quatDot', [{ length: 4 }, [1, 0, 0, 0]]],
    ];
    for (const [name, args] of bad) {
      const want = outcome(m, name, args);
      expect(String(want)).toMatch(/^throws: /);
      expect(outcome(fast, name, args), `${name}(${args.map(String).join(', ')})`).toEqual(want);
    }
  });

  test('out: a Float64Array of the right length is filled and returned; any other is ignored', () => {
    const out = new Float64Array(4);
    const r = call(fast, 'quatMul', [[0, 1, 0, 0], [0, 0, 1, 0], out]);
    expect(r).toBe(out);
    expect(Array.from(out)).toEqual([0, 0, 0, 1]);
    const m9 = new Float64Array(9);
    expect(call(fast, 'quatToMat3', [[1, 0, 0, 0], m9])).toBe(m9);
    expect(Array.from(m9)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const wrong = new Float64Array(3);
    const r2 = call(fast, 'quatMul', [[1, 0, 0, 0], [1, 0, 0, 0], wrong]) as Float64Array;
    expect(r2).not.toBe(wrong);
    expect(Array.from(r2)).toEqual([1, 0, 0, 0]);
  });

  test('after wasm memory grows, the scratch area is found again', () => {
    const before = memory.buffer.byteLength;
    const big = new m.QuatBuffer(2_000_000);
    expect(memory.buffer.byteLength).toBeGreaterThan(before);
    expect(Array.from(call(fast, 'quatMul', [[0, 1, 0, 0], [0, 1, 0, 0]]) as Float64Array)).toEqual([-1, 0, 0, 0]);
    big.free();
  });
});
