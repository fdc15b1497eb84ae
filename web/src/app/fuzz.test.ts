// Every function of the JS math API under generated arguments (fast-check): wrong lengths and types, NaN,
// ±Infinity, ±1e308, subnormals, −0, every typed-array kind, null, undefined, strings, objects, sparse
// arrays. Each call either returns finite numbers that keep the function's contract, or throws an Error
// that names the argument; afterwards the module still answers a known call correctly and no panic was
// recorded. 100,000 calls a run at full count (10,000 in `npm test`), from a seed printed on failure (set FUZZ_SEED to replay one).

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { FAST_FUNCTIONS, withFastCalls } from './fast-math';
import type { MathApi } from './runtime';
import { expectNoCounterexample, runs, SEED } from './fuzz.testkit';

let fast: MathApi;
beforeAll(async () => {
  const wasm = await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
  fast = withFastCalls(m, wasm.memory);
});

/** The full count (the soak tier); `npm test` makes a tenth of it (fuzz.testkit). */
const CALLS = runs(100_000);

const dts = readFileSync(new URL('../wasm/math/anim_math.d.ts', import.meta.url), 'utf8');
/** Exported functions and their parameter counts, from the generated .d.ts (the same list api-docs checks). */
const FUNCTIONS = [...dts.matchAll(/^export function (\w+)\(([^)]*)\)/gm)]
  .map((x) => ({ name: x[1]!, arity: x[2]!.trim() === '' ? 0 : x[2]!.split(',').length }))
  .filter((f) => !['initSync', 'start', '__panicForTests', '__scratch', '__scratchCall', 'lastPanic'].includes(f.name));

// Numbers: every double fast-check makes (NaN, ±∞, ±0, subnormals, ±Number.MAX_VALUE), and ordinary ones.
const number = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: -4, max: 4, noNaN: true }) },
  { weight: 2, arbitrary: fc.double() },
  { weight: 1, arbitrary: fc.constantFrom(1e308, -1e308, 5e-324, -0, 0, 1, -1, Number.NaN, Infinity, -Infinity) },
);
const numbers = fc.oneof(
  fc.array(number, { maxLength: 12 }),
  fc.constantFrom(3, 4, 9).chain((n) => fc.array(number, { minLength: n, maxLength: n })),
);
// Unit quaternions (and unit vectors' cousins), so that the contracts that hold for unit inputs are exercised.
const unit = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter((q) => Math.hypot(...q) > 1e-3)
  .map((q) => q.map((c) => c / Math.hypot(...q)));
const TYPED = [Float64Array, Float32Array, Int32Array, Uint8Array, Int16Array, Uint32Array, Float64Array] as const;
const typed = fc.tuple(fc.constantFrom(...TYPED), numbers).map(([T, a]) => (T as Float64ArrayConstructor).from(a));
const WORDS = ['slerp', 'squad', 'euler', 'linear', 'hermite', 'catmull-rom', 'ease-in-out', 'circle', 'eight', 'stop', 'drawn', 'YXZ', 'ZXZ', 'XYZ', 'xyz', ''];
const sparse = fc.integer({ min: 1, max: 9 }).map((n) => {
  const a: unknown[] = [];
  a[n] = 1;
  return a;
});
const argument = fc.oneof(
  { weight: 4, arbitrary: number },
  { weight: 4, arbitrary: numbers },
  { weight: 2, arbitrary: unit },
  { weight: 2, arbitrary: typed },
  { weight: 1, arbitrary: fc.constantFrom(...WORDS) },
  { weight: 1, arbitrary: fc.string({ maxLength: 6 }) },
  { weight: 1, arbitrary: fc.constantFrom(null, undefined, true, false, {}, { length: 4 }, [[1, 0, 0, 0]], sparse) },
  { weight: 1, arbitrary: sparse },
);

/** Every number a result holds (a number, a typed array, an array, or an object of those). */
function numbersOf(r: unknown): number[] {
  if (typeof r === 'number') return [r];
  if (r instanceof Float64Array || r instanceof Float32Array || Array.isArray(r)) return Array.from(r as ArrayLike<unknown>).flatMap(numbersOf);
  if (r && typeof r === 'object') return Object.values(r).flatMap(numbersOf);
  return [];
}

const UNIT_QUATERNION = ['yprToQuat', 'eulerToQuat', 'quatFromAxisAngle', 'mat3ToQuat', 'followHeading', 'lookRotation', 'quatFromTwoVectors', 'squadControl'];
const ROTATION_MATRIX = ['yprToMat3', 'quatToMat3'];
/** Unit results for unit quaternion arguments (for others, slerp is the same arc scaled, nlerp's chord may be zero). */
const UNIT_FOR_UNIT = ['slerp', 'slerpShortest', 'squad'];
/**
 * Functions whose documented result may be non-finite: the textbook trace formula of slide 17 divides by
 * 4q₀, and the quat-matrix demo shows the NaN and ∞ it gives near 180° (that is its point).
 */
const MAY_BE_NON_FINITE = ['mat3ToQuatNaive'];
const norm = (q: ArrayLike<number>) => Math.hypot(...Array.from(q));

/** The contract of a successful call's result, beyond "finite": unit quaternions, rotations, angle ranges. */
function keepsContract(name: string, r: unknown, args: unknown[]): string | null {
  if (MAY_BE_NON_FINITE.includes(name)) return null;
  const xs = numbersOf(r);
  const bad = xs.find((x) => !Number.isFinite(x));
  if (bad !== undefined) return `a result is ${bad}`;
  const quaternions = args.filter((a) => Array.isArray(a) && a.length === 4) as number[][];
  const allUnit = quaternions.length > 0 && quaternions.length === args.length - 1 && quaternions.every((q) => Math.abs(norm(q) - 1) < 1e-12);
  if (UNIT_FOR_UNIT.includes(name) && allUnit && Math.abs(norm(r as Float64Array) - 1) > 1e-9) return `|q| = ${norm(r as Float64Array)} from unit quaternions`;
  if (UNIT_QUATERNION.includes(name) && Math.abs(norm(r as Float64Array) - 1) > 1e-9) return `|q| = ${norm(r as Float64Array)}`;
  if (ROTATION_MATRIX.includes(name)) {
    const a = r as Float64Array;
    const det = a[0]! * (a[4]! * a[8]! - a[5]! * a[7]!) - a[1]! * (a[3]! * a[8]! - a[5]! * a[6]!) + a[2]! * (a[3]! * a[7]! - a[4]! * a[6]!);
    if (Math.abs(det - 1) > 1e-9) return `det = ${det}`;
  }
  if (['quatToYpr', 'mat3ToYpr'].includes(name)) {
    const [y, p, ro] = Array.from(r as Float64Array) as [number, number, number];
    if (!(y > -Math.PI - 1e-12 && y <= Math.PI + 1e-12 && Math.abs(p) <= Math.PI / 2 + 1e-12 && ro > -Math.PI - 1e-12 && ro <= Math.PI + 1e-12)) return `angles ${y}, ${p}, ${ro} out of range`;
  }
  if (name === 'wrapAngle' && !((r as number) > -Math.PI - 1e-12 && (r as number) <= Math.PI + 1e-12)) return `${r} outside (−π, π]`;
  return null;
}

/** Whether the module still answers a known call rightly (slide 14: i·j = k). */
function healthy(): boolean {
  const k = m.quatMul([0, 1, 0, 0], [0, 0, 1, 0]);
  return k[0] === 0 && k[1] === 0 && k[2] === 0 && k[3] === 1 && m.lastPanic() === undefined;
}

test(`${CALLS.toLocaleString('en')} generated calls over every function: finite results that keep the contract, or an Error naming the argument`, () => {
  expect(FUNCTIONS.length).toBeGreaterThan(60);
  const perFunction = Math.ceil(CALLS / FUNCTIONS.length);
  const failures: string[] = [];
  for (const { name, arity } of FUNCTIONS) {
    const f = (m as unknown as Record<string, (...a: unknown[]) => unknown>)[name]!;
    const property = fc.property(fc.array(argument, { minLength: arity, maxLength: arity }), (args) => {
      let result: unknown;
      try {
        result = f(...args);
      } catch (e) {
        if (e instanceof WebAssembly.RuntimeError) throw new Error(`trapped: ${e.message}`);
        if (!(e instanceof Error)) throw new Error(`threw a non-Error ${String(e)}`);
        const argumentName = (e as Error & { argument?: unknown }).argument;
        if (typeof argumentName !== 'string' || !e.message.startsWith(argumentName.replace(/\[.*$/, '').split('.')[0]!)) {
          throw new Error(`an Error that names no argument: ${e.message}`);
        }
        return true;
      }
      const broken = keepsContract(name, result, args);
      if (broken) throw new Error(`returned, but ${broken}`);
      if (!healthy()) throw new Error('the module answers i·j wrongly afterwards, or recorded a panic');
      return true;
    });
    const out = fc.check(property, { numRuns: perFunction, seed: SEED, endOnFailure: true });
    if (out.failed) {
      const args = (out.counterexample?.[0] ?? []) as unknown[];
      failures.push(`${name}(${args.map((a) => (Array.isArray(a) ? JSON.stringify(a) : ArrayBuffer.isView(a) ? `${a.constructor.name}[${Array.from(a as Float64Array)}]` : typeof a === 'string' ? JSON.stringify(a) : String(a))).join(', ')}): ${(out.errorInstance as Error | undefined)?.message ?? "the property failed"}`);
    }
  }
  expect(failures, `seed ${SEED} (replay with FUZZ_SEED=${SEED})`).toEqual([]);
});

test('QuatBuffer under generated sizes, contents and arguments: a finite result, or an Error naming the argument', () => {
  const size = fc.oneof(fc.integer({ min: 0, max: 6 }), fc.constantFrom(-1, 1.5, Number.NaN, 2 ** 32, '3', null));
  const content = fc.oneof(fc.constant('unit'), fc.constant('garbage'));
  const operand = fc.oneof(fc.constantFrom('out', 'same-size', 'other-size'), argument);
  const call = fc.record({ n: size, fill: content, method: fc.constantFrom('slerpInto', 'nlerpInto', 'mulInto'), a: operand, b: operand, t: fc.oneof(number, typed, argument) });
  const out = fc.check(
    fc.property(call, ({ n, fill, method, a, b, t }) => {
      const made: m.QuatBuffer[] = [];
      try {
        const buffer = (k: unknown) => {
          const q = new m.QuatBuffer(k as number);
          made.push(q);
          const v = q.view;
          for (let i = 0; i < v.length; i++) v[i] = fill === 'unit' ? (i % 4 === 0 ? 1 : 0) : [Number.NaN, 1e38, -0, 3.4e38, 1][i % 5]!;
          return q;
        };
        const target = buffer(n);
        const pick = (o: unknown) => (o === 'out' ? target : o === 'same-size' ? buffer(n) : o === 'other-size' ? buffer(Number(n) + 1) : o);
        const [pa, pb] = [pick(a), pick(b)];
        if (method === 'mulInto') target.mulInto(pa as m.QuatBuffer, pb as m.QuatBuffer);
        else target[method](pa as m.QuatBuffer, pb as m.QuatBuffer, t as number);
        const bad = Array.from(target.view).find((x) => !Number.isFinite(x));
        if (bad !== undefined) throw new Error(`returned, but the result holds ${bad}`);
      } catch (e) {
        if (e instanceof WebAssembly.RuntimeError) throw new Error(`trapped: ${e.message}`);
        if (!(e instanceof Error)) throw new Error(`threw a non-Error ${String(e)}`);
        if (e.message.startsWith('returned')) throw e;
        const name = (e as Error & { argument?: unknown }).argument;
        if (typeof name !== 'string' || !e.message.startsWith(name.replace(/\[.*$/, ''))) throw new Error(`an Error that names no argument: ${e.message}`);
      } finally {
        for (const q of made) q.free();
      }
      if (!healthy()) throw new Error('the module answers i·j wrongly afterwards, or recorded a panic');
      return true;
    }),
    { numRuns: runs(5_000), seed: SEED },
  );
  expectNoCounterexample(out);
});

test('the fast single-call path under generated arguments: the same numbers, bit for bit, or the same Error', () => {
  const outcome = (f: () => unknown) => {
    try {
      const r = f();
      return { ok: numbersOf(r).map((x) => (Object.is(x, -0) ? '-0' : String(x))) };
    } catch (e) {
      return { error: (e as Error).message };
    }
  };
  const failures: string[] = [];
  for (const name of FAST_FUNCTIONS) {
    const slow = (m as unknown as Record<string, (...a: unknown[]) => unknown>)[name]!;
    const quick = (fast as unknown as Record<string, (...a: unknown[]) => unknown>)[name]!;
    const arity = FUNCTIONS.find((f) => f.name === name)!.arity;
    const out = fc.check(
      fc.property(fc.array(argument, { minLength: arity, maxLength: arity }), (args) => {
        expect(outcome(() => quick(...args))).toEqual(outcome(() => slow(...args)));
      }),
      { numRuns: runs(2_000), seed: SEED },
    );
    if (out.failed) failures.push(`${name}: ${JSON.stringify(out.counterexample)} ${(out.errorInstance as Error | undefined)?.message}`);
  }
  expect(failures, `seed ${SEED} (replay with FUZZ_SEED=${SEED})`).toEqual([]);
});
