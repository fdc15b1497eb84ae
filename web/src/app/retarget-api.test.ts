// The JS API of retargeting (Retarget, Bvh.offsets): the bundled walk onto itself is the identity, onto the
// mocap demo's two figures every matched bone points where the recording's does and the feet stay on the
// ground, in place the root stays over its rest; a hand-made map names what it cannot find; generated
// arguments give finite poses or an Error naming the argument.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { expectNoCounterexample, runs, SEED } from './fuzz.testkit';
import WALK from '../demos/mocap/walk.bvh?raw';
import { CMU_SMALL, MIXAMO_TALL } from '../demos/mocap/rigs';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const thrown = (f: () => unknown): { argument?: string; code?: string; message: string } => {
  try { f(); } catch (e) { return e as { argument?: string; code?: string; message: string }; }
  throw new Error('did not throw');
};
const dir = (p: ArrayLike<number>, a: number, b: number) => {
  const d = [p[3 * b]! - p[3 * a]!, p[3 * b + 1]! - p[3 * a + 1]!, p[3 * b + 2]! - p[3 * a + 2]!];
  const l = Math.hypot(...d);
  return d.map((v) => v / l);
};

test('onto itself the walk is unchanged; in place its root stays over its rest', () => {
  const bvh = m.Bvh.parse(WALK);
  const names = bvh.jointNames();
  const same = new m.Retarget(bvh, bvh.parents(), bvh.offsets(), names, {});
  expect(same.scale).toBe(1);
  const still = new m.Retarget(bvh, bvh.parents(), bvh.offsets(), names, { inPlace: true });
  for (const t of [0.2, 1.3, 2.9]) {
    const p = same.pose(bvh, t, 'slerp');
    const want = bvh.worldPositions(t, 'slerp');
    p.positions.forEach((v, i) => { expect(v).toBeCloseTo(want[i]!, 9); });
    const q = still.pose(bvh, t, 'slerp');
    expect(q.positions[0]).toBeCloseTo(bvh.restPositions()[0]!, 12);
    expect(q.positions[2]).toBeCloseTo(bvh.restPositions()[2]!, 12);
    expect(q.positions[1]).toBeCloseTo(want[1]!, 9);
  }
  same.free(); still.free(); bvh.free();
});

for (const [label, rig] of [['Mixamo, tall, arms down', MIXAMO_TALL], ['CMU, small', CMU_SMALL]] as const) {
  test(`onto the ${label} figure: its forearms point where the walk's do, its feet stay on the ground`, () => {
    const bvh = m.Bvh.parse(WALK);
    const r = new m.Retarget(bvh, rig.parents, rig.offsets, rig.names, {});
    const map = r.mapping();
    const names = bvh.jointNames();
    const at = (n: RegExp) => rig.names.findIndex((x) => n.test(x));
    // Every part of the walk found its joint (the ends follow their parents).
    for (const part of [/Hips|^hip$/, /LeftForeArm|lForeArm/, /RightUpLeg|rThigh/, /Head$|^head$/]) expect(map[at(part)], String(part)).toBeGreaterThanOrEqual(0);
    const fore = at(/LeftForeArm|lForeArm/), hand = at(/LeftHand$|lHand$/);
    const src = [names.indexOf('LeftForeArm'), names.indexOf('LeftHand')] as const;
    const restLow = Math.min(...Array.from({ length: rig.names.length }, (_, j) => withRest(rig)[3 * j + 1]!));
    const clipLow = Math.min(...Array.from({ length: bvh.jointCount }, (_, j) => bvh.restPositions()[3 * j + 1]!));
    let worst = 0, unscaled = 0;
    const hip = withRest(rig)[1]! - restLow;
    for (let k = 0; k < 40; k++) {
      const t = ((k + 0.5) / 40) * bvh.duration;
      const p = r.pose(bvh, t, 'slerp');
      const w = bvh.worldPositions(t, 'slerp');
      const a = dir(p.positions, fore, hand), b = dir(w, src[0], src[1]);
      expect(a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!).toBeCloseTo(1, 9);
      // The lowest joint over the ground as the walk's is over its own, scaled by the hip heights.
      const low = Math.min(...Array.from({ length: rig.names.length }, (_, j) => p.positions[3 * j + 1]!));
      const walkLow = Math.min(...Array.from({ length: bvh.jointCount }, (_, j) => w[3 * j + 1]!));
      worst = Math.max(worst, Math.abs(low - restLow - (walkLow - clipLow) * r.scale));
      unscaled = Math.max(unscaled, Math.abs((walkLow - clipLow) * (1 - r.scale)));
    }
    // Exactly so for proportions scaled alike; these figures' legs differ in proportion (a bent knee lifts a
    // shin of another length by another amount), so within 5 % of the hip height — and the root unscaled would
    // float or sink the figure by far more.
    expect(worst).toBeLessThan(0.05 * hip);
    expect(worst).toBeLessThan(unscaled / 5);
    r.free(); bvh.free();
  });
}

function withRest(rig: { parents: number[]; offsets: number[] }): Float64Array {
  const s = new m.Skeleton(rig.parents, rig.offsets);
  try { return s.worldPositions(); } finally { s.free(); }
}

test('a hand-made map is used, and what it names must exist; bad arguments name themselves', () => {
  const bvh = m.Bvh.parse(WALK);
  const parents = [-1, 0, 1];
  const offsets = [0, 0, 0, 0, 10, 0, 0, 10, 0];
  const r = new m.Retarget(bvh, parents, offsets, ['root', 'a', 'b'], { map: { a: 'Spine', b: 'Chest' } });
  expect(Array.from(r.mapping())).toEqual([0, 1, 2]);
  r.free();
  const none = thrown(() => new m.Retarget(bvh, parents, offsets, ['x', 'y', 'z'], {}));
  expect([none.argument, none.code]).toEqual(['names', 'no-joint-matched']);
  const e = thrown(() => new m.Retarget(bvh, parents, offsets, ['root', 'a', 'b'], { map: { a: 'Tail' } }));
  expect([e.argument, e.code]).toEqual(['options.map.a', 'unknown-joint']);
  expect(thrown(() => new m.Retarget(bvh, parents, offsets, ['root', 'a', 'b'], { map: { c: 'Spine' } })).argument).toBe('options.map.c');
  expect(thrown(() => new m.Retarget(bvh, parents, offsets, ['root', 'a'], {})).code).toBe('wrong-name-count');
  expect(thrown(() => new m.Retarget(bvh, parents, offsets.slice(3), ['root', 'a', 'b'], {})).argument).toBe('offsets');
  expect(thrown(() => new m.Retarget(bvh, parents, offsets, ['root', 'a', 'b'], { inPlace: 'yes' as unknown as boolean })).argument).toBe('options.inPlace');
  const ok = new m.Retarget(bvh, parents, offsets, ['Hips', 'Spine', 'Chest'], {});
  expect(thrown(() => ok.pose(bvh, Number.NaN, 'slerp')).argument).toBe('time');
  // Another clip than the one it was made from (two joints, not the walk's 26).
  const other = m.Bvh.parse('HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0\n');
  expect(thrown(() => ok.pose(other, 0, 'slerp')).code).toBe('wrong-clip');
  other.free(); ok.free(); bvh.free();
});

test('generated targets and calls: finite poses, or an Error naming the argument', () => {
  const bvh = m.Bvh.parse(WALK);
  const names = bvh.jointNames();
  const number = fc.oneof({ weight: 6, arbitrary: fc.double({ min: -50, max: 50, noNaN: true }) }, { weight: 1, arbitrary: fc.constantFrom(0, 1e308, -1e308, Number.NaN, Infinity) });
  const name = fc.oneof(fc.constantFrom(...names, 'mixamorig:LeftArm', 'lShldr', 'rThigh', 'hip', 'nothing'), fc.string({ maxLength: 6 }));
  const named = (e: unknown): string | null => {
    if (e instanceof WebAssembly.RuntimeError) return `trapped: ${e.message}`;
    if (!(e instanceof Error)) return `threw a non-Error ${String(e)}`;
    const a = (e as Error & { argument?: unknown }).argument;
    return typeof a === 'string' && e.message.startsWith(a.replace(/\[.*$/, '')) ? null : `an Error that names no argument: ${e.message}`;
  };
  let posed = 0;
  const out = fc.check(
    fc.property(
      fc.integer({ min: 1, max: 8 }).chain((n) => fc.tuple(fc.array(fc.nat(), { minLength: n, maxLength: n }).map((r) => r.map((x, i) => (i === 0 ? -1 : x % i))), fc.array(number, { minLength: 3 * n, maxLength: 3 * n }), fc.array(name, { minLength: n, maxLength: n }))),
      fc.record({ map: fc.option(fc.dictionary(name, name, { maxKeys: 3 }), { nil: undefined }), inPlace: fc.option(fc.boolean(), { nil: undefined }) }, { requiredKeys: [] }),
      fc.array(fc.record({ t: number, interp: fc.constantFrom('slerp', 'euler', 'step', 'cubic') }), { maxLength: 3 }),
      ([parents, offsets, targetNames], options, calls) => {
        let r: m.Retarget;
        try {
          r = new m.Retarget(bvh, parents, offsets, targetNames, options as never);
        } catch (e) {
          const why = named(e);
          if (why) throw new Error(why);
          return true;
        }
        for (const c of calls) {
          try {
            const p = r.pose(bvh, c.t, c.interp as 'slerp');
            posed++;
            if (!p.positions.every(Number.isFinite) || !p.rotations.every(Number.isFinite)) throw new Error('returned, but a pose is not finite');
          } catch (e) {
            if ((e as Error).message.startsWith('returned')) throw e;
            const why = named(e);
            if (why) throw new Error(why);
          }
        }
        r.free();
        if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
        return true;
      },
    ),
    { numRuns: runs(2_000, 300), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(posed).toBeGreaterThan(0);
  bvh.free();
});

test('Bvh.sampleLocal under generated times: finite local poses (unit rotations), or an Error naming the argument', () => {
  const bvh = m.Bvh.parse(WALK);
  const n = bvh.jointCount;
  // At a frame the local pose composes to the world pose the clip reports: the root's translation is its position.
  const at = bvh.sampleLocal([1], 'slerp');
  expect(at.translations[0]).toBeCloseTo(bvh.worldPositions(1, 'slerp')[0]!, 9);
  expect(at.rotations.length).toBe(4 * n);
  const number = fc.oneof(fc.double({ min: -1, max: 10, noNaN: true }), fc.constantFrom(Number.NaN, Infinity, -1e308, 1e308));
  const out = fc.check(
    fc.property(fc.oneof(fc.array(number, { maxLength: 6 }), fc.constantFrom(null, 'x', 3)), fc.constantFrom('slerp', 'euler', 'step', 'cubic'), (times, interp) => {
      try {
        const p = bvh.sampleLocal(times as number[], interp as 'slerp');
        if (!p.rotations.every(Number.isFinite) || !p.translations.every(Number.isFinite)) throw new Error('returned, but not finite');
        for (let i = 0; i < p.rotations.length; i += 4) if (Math.abs(Math.hypot(p.rotations[i]!, p.rotations[i + 1]!, p.rotations[i + 2]!, p.rotations[i + 3]!) - 1) > 1e-9) throw new Error('not a unit rotation');
      } catch (e) {
        if ((e as Error).message.startsWith('returned') || (e as Error).message.startsWith('not a unit')) throw e;
        const a = (e as { argument?: unknown }).argument;
        if (typeof a !== 'string' || !(e as Error).message.startsWith(a)) throw new Error(`an Error that names no argument: ${(e as Error).message}`);
      }
      return true;
    }),
    { numRuns: runs(1_000, 200), seed: SEED },
  );
  expectNoCounterexample(out);
  bvh.free();
});
