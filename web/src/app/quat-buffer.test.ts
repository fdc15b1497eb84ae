// QuatBuffer, the zero-copy batch path: same results as the copying slerpBatch, in place, views that are
// read again after wasm memory grows, and errors that name the argument and change nothing.

import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';

let memory: WebAssembly.Memory;
beforeAll(async () => {
  const wasm = await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
  memory = wasm.memory;
});

/** `n` unit quaternions from a fixed sequence (no Math.random: a failure reproduces). */
function quats(n: number, seed: number): Float32Array {
  const q = new Float32Array(4 * n);
  let s = seed;
  const next = () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return (s / 2147483648) * 2 - 1;
  };
  for (let i = 0; i < n; i++) {
    const v = [next(), next(), next(), next()];
    const len = Math.hypot(...v);
    q.set(v.map((x) => x / len), 4 * i);
  }
  return q;
}

function filled(data: Float32Array): m.QuatBuffer {
  const b = new m.QuatBuffer(data.length / 4);
  b.view.set(data);
  return b;
}

describe('QuatBuffer', () => {
  test('starts as identities, n quaternions of 4 floats', () => {
    const b = new m.QuatBuffer(3);
    expect(b.length).toBe(3);
    expect(Array.from(b.view)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]);
    b.free();
  });

  test('slerpInto, nlerpInto and mulInto equal the copying batch functions, for counts that leave a tail', () => {
    for (const n of [1, 3, 4, 7, 1001]) {
      const qa = quats(n, n), qb = quats(n, n + 99), out = new Float32Array(4 * n);
      const [A, B, O] = [filled(qa), filled(qb), new m.QuatBuffer(n)];
      const ts = new Float32Array(n).map((_, i) => i / n);
      O.slerpInto(A, B, 0.3);
      m.slerpBatch(qa, qb, 0.3, out);
      expect(O.view).toEqual(out);
      O.slerpInto(A, B, ts);
      m.slerpBatch(qa, qb, ts, out);
      expect(O.view).toEqual(out);
      O.nlerpInto(A, B, 0.7);
      m.nlerpBatch(qa, qb, 0.7, out);
      expect(O.view).toEqual(out);
      O.mulInto(A, B);
      m.quatMulBatch(qa, qb, out);
      expect(O.view).toEqual(out);
      for (const x of [A, B, O]) x.free();
    }
  });

  test('in place: q.slerpInto(q, target, t) reads q before writing it', () => {
    const qa = quats(9, 1), qb = quats(9, 2), out = new Float32Array(36);
    const [Q, T] = [filled(qa), filled(qb)];
    Q.slerpInto(Q, T, 0.25);
    m.slerpBatch(qa, qb, 0.25, out);
    expect(Q.view).toEqual(out);
    T.mulInto(T, T);
    m.quatMulBatch(qb, qb, out);
    expect(T.view).toEqual(out);
  });

  test('memory growth: a kept view is detached, a view read again has the data', () => {
    const b = filled(quats(16, 3));
    const before = Array.from(b.view);
    const kept = b.view;
    const pages = memory.buffer.byteLength;
    const big = new m.QuatBuffer(4_000_000); // 64 MB: memory must grow
    expect(memory.buffer.byteLength).toBeGreaterThan(pages);
    expect(kept.length).toBe(0); // why the doc says to read `view` again
    expect(Array.from(b.view)).toEqual(before);
    expect(big.view.length).toBe(16_000_000);
    big.free();
    b.free();
  });

  test('bad input throws an Error naming the argument and leaves the result as it was', () => {
    const [A, B, O] = [filled(quats(4, 5)), filled(quats(4, 6)), new m.QuatBuffer(4)];
    const before = Array.from(O.view);
    const short = new m.QuatBuffer(3);
    expect(() => O.slerpInto(A, short, 0.5)).toThrow(/^b must hold 4 quaternions like this buffer, got 3$/);
    A.view[5] = Number.NaN;
    expect(() => O.slerpInto(A, B, 0.5)).toThrow(/^a\.view\[5\] must be a finite number, got NaN$/);
    A.view[5] = 0;
    B.view[15] = Number.POSITIVE_INFINITY;
    expect(() => O.mulInto(A, B)).toThrow(/^b\.view\[15\] must be a finite number/);
    B.view[15] = 0;
    expect(() => O.slerpInto(A, B, Number.NaN)).toThrow(/^t must be a finite number/);
    expect(() => O.slerpInto(A, B, new Float32Array(3))).toThrow(/^t must have 4 floats/);
    expect(() => O.slerpInto(A, B, [0.5, 0.5, 0.5, 0.5] as unknown as Float32Array)).toThrow(/^t must be a Float32Array/);
    expect(Array.from(O.view)).toEqual(before);
    for (const n of [0, -1, 1.5, Number.NaN, 2 ** 24 + 1]) {
      expect(() => new m.QuatBuffer(n)).toThrow(/^n must be a whole number from 1 to 16777216/);
    }
    expect(() => O.slerpInto(A, B, 1.25)).toThrow(/^t must lie in \[0, 1\], got 1\.25$/);
    expect(() => O.slerpInto(A, B, new Float32Array([0, 1, -0.5, 0]))).toThrow(/^t\[2\] must lie in \[0, 1\], got -0\.5$/);
    A.view[2] = 3e18;
    expect(() => O.mulInto(A, B)).toThrow(/^a\.view\[2\] must lie in \[-115\d{16}, 115\d{16}\] \(products of larger components overflow 32-bit floats\), got 29\d{17}$/);
    A.view[2] = 0;
    expect(Array.from(O.view)).toEqual(before);
    for (const [bad, what] of [[new Float32Array(16), 'a Float32Array'], [null, 'null'], [undefined, 'undefined'], [{ id: 1e9 }, 'a Object'], [3, 'number']] as const) {
      const e = (() => {
        try {
          O.slerpInto(bad as unknown as m.QuatBuffer, B, 0.5);
        } catch (x) {
          return x as Error & { argument?: string; code?: string };
        }
        throw new Error('no error');
      })();
      expect(e.message).toBe(`a must be a QuatBuffer (not freed), got ${what}`);
      expect([e.argument, e.code]).toEqual(['a', 'not-a-quat-buffer']);
    }
    short.free();
    expect(() => short.length).toThrow(Error);
    // A freed buffer is no longer one: its id names nothing.
    expect(() => O.slerpInto(A, short, 0.5)).toThrow(/^b must be a QuatBuffer \(not freed\)/);
  });
});
