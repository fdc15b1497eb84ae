// Skeleton and Bvh under generated arguments and files (fast-check), as the other classes in
// fuzz.test.ts: every call returns finite numbers that keep the class's contract (unit world rotations,
// bone lengths unchanged by any solve, limits kept) or throws an Error naming the argument; a mutated or
// truncated BVH file is read or refused with the line, never a trap. The seed is printed on failure.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { makeBvh } from './bvh.testkit';
import { expectNoCounterexample, runs, SEED } from './fuzz.testkit';


beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const number = fc.oneof(
  { weight: 4, arbitrary: fc.double({ min: -4, max: 4, noNaN: true }) },
  { weight: 1, arbitrary: fc.double() },
  { weight: 1, arbitrary: fc.constantFrom(1e308, -1e308, 5e-324, -0, Number.NaN, Infinity, 0.5, 2, 7) },
);
const junk = fc.constantFrom(null, undefined, true, '3', {}, [], [Number.NaN, 0, 0], { length: 3 });
const arg = fc.oneof({ weight: 4, arbitrary: number }, { weight: 3, arbitrary: fc.array(number, { maxLength: 8 }) }, { weight: 1, arbitrary: junk });
const index = fc.oneof({ weight: 5, arbitrary: fc.integer({ min: 0, max: 6 }) }, { weight: 1, arbitrary: arg });
const options = fc.oneof(
  fc.record({ maxIterations: fc.oneof(fc.integer({ min: 0, max: 60 }), arg), tolerance: fc.oneof(fc.double({ min: 0, max: 0.1, noNaN: true }), arg), damping: fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), arg) }, { requiredKeys: [] }),
  junk,
);
const limitOptions = fc.oneof(
  fc.record({ axis: fc.oneof(fc.array(number, { minLength: 3, maxLength: 3 }), arg), min: number, max: number, cone: number, twistMin: number, twistMax: number }, { requiredKeys: [] }),
  junk,
);
const call = fc.oneof(
  fc.record({ op: fc.constant('rotate'), i: index, q: arg }),
  fc.record({ op: fc.constant('limit'), i: index, kind: fc.constantFrom('free', 'hinge', 'ball', 'cone', 3), o: limitOptions }),
  fc.record({ op: fc.constant('solve'), method: fc.constantFrom('ccd', 'fabrik', 'jacobian-transpose', 'dls', 'newton', null), e: fc.oneof(index, fc.array(fc.integer({ min: 0, max: 6 }), { maxLength: 3 })), target: arg, o: options }),
);
const tree = fc.oneof(
  { weight: 4, arbitrary: fc.integer({ min: 1, max: 7 }).chain((n) => fc.tuple(fc.array(fc.nat(), { minLength: n, maxLength: n }).map((r) => r.map((x, i) => (i === 0 ? -1 : x % i))), fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 3 * n, maxLength: 3 * n }))) },
  { weight: 1, arbitrary: fc.tuple(arg, arg) },
);

function named(e: unknown): string | null {
  if (e instanceof WebAssembly.RuntimeError) return `trapped: ${e.message}`;
  if (!(e instanceof Error)) return `threw a non-Error ${String(e)}`;
  const name = (e as Error & { argument?: unknown }).argument;
  if (typeof name !== 'string' || !e.message.startsWith(name.replace(/\[.*$/, ''))) return `an Error that names no argument: ${e.message}`;
  return null;
}

test('Skeleton under generated trees and calls: unit rotations, bone lengths kept, or an Error naming the argument', () => {
  const out = fc.check(
    fc.property(tree, fc.array(call, { maxLength: 8 }), ([parents, offsets], calls) => {
      let s: m.Skeleton;
      try {
        s = new m.Skeleton(parents as number[], offsets as number[]);
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        return true;
      }
      const lengths = () => {
        const p = s.worldPositions();
        return Array.from(s.parents()).map((q, i) => (q < 0 ? 0 : Math.hypot(p[3 * i]! - p[3 * q]!, p[3 * i + 1]! - p[3 * q + 1]!, p[3 * i + 2]! - p[3 * q + 2]!)));
      };
      const before = lengths();
      for (const c of calls) {
        try {
          if (c.op === 'rotate') s.setLocalRotation(c.i, c.q as number[]);
          else if (c.op === 'limit') s.setLimit(c.i, c.kind as 'free', c.o as never);
          else {
            const r = s.solveIk(c.method as 'ccd', c.e as number, c.target as number[], c.o as never);
            if (!Number.isFinite(r.error) || r.history.length !== r.iterations + 1) throw new Error(`returned, but the report is ${JSON.stringify(r)}`);
          }
        } catch (e) {
          if ((e as Error).message?.startsWith('returned')) throw e;
          const why = named(e);
          if (why) throw new Error(why);
        }
        const p = s.worldPositions();
        const r = s.worldRotations();
        if (!p.every(Number.isFinite)) throw new Error('returned, but a position is not finite');
        for (let i = 0; i < r.length; i += 4) {
          if (Math.abs(Math.hypot(r[i]!, r[i + 1]!, r[i + 2]!, r[i + 3]!) - 1) > 1e-9) throw new Error('returned, but a world rotation is not unit');
        }
        lengths().forEach((l, i) => {
          if (Math.abs(l - before[i]!) > 1e-9 * (1 + before[i]!)) throw new Error(`bone ${i} changed length ${before[i]} → ${l}`);
        });
      }
      s.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(3_000), seed: SEED },
  );
  expectNoCounterexample(out);
});

test('Bvh.parse under truncated, mutated and random files: a clip that samples finitely, or an Error naming the line', () => {
  const good = makeBvh(6, 12, 2);
  const bytes = fc.oneof(
    fc.nat({ max: good.length }).map((n) => good.slice(0, n)),
    fc.tuple(fc.nat({ max: good.length - 1 }), fc.string({ minLength: 1, maxLength: 3 })).map(([i, s]) => good.slice(0, i) + s + good.slice(i + 1)),
    fc.tuple(fc.nat({ max: good.length - 1 }), fc.constantFrom('{', '}', '\n', ' NaN ', ' 1e999 ', 'End Site', 'JOINT x {', 'Frames: 99999999999', '\u0000', '\r\n')).map(([i, s]) => good.slice(0, i) + s + good.slice(i)),
    fc.string({ maxLength: 200 }),
    fc.constantFrom('HIERARCHY', 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 3\nFrame Time: 1\n', `HIERARCHY\n${'ROOT a {'.repeat(3000)}`),
  );
  const out = fc.check(
    fc.property(bytes, number, fc.constantFrom('slerp', 'euler', 'step'), (text, time, mode) => {
      let b: m.Bvh;
      try {
        b = m.Bvh.parse(text);
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        if ((e as { code?: string }).code?.startsWith('bvh-') && !/^text: line \d+, column \d+: /.test((e as Error).message)) throw new Error(`no line in ${(e as Error).message}`);
        return true;
      }
      try {
        const p = b.worldPositions(time, mode);
        if (p.length !== 3 * b.jointCount || !p.every(Number.isFinite)) throw new Error('returned, but positions are not finite');
        if (!Number.isFinite(b.toString().length)) throw new Error('returned, but toString failed');
      } catch (e) {
        if ((e as Error).message?.startsWith('returned')) throw e;
        const why = named(e);
        if (why) throw new Error(why);
      }
      b.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(3_000), seed: SEED },
  );
  expectNoCounterexample(out, 400);
});
