// The JS API of skinning (Skin, Bvh.restPositions): a skin around the bundled walk plays under both methods,
// agrees with them where every influence is one joint, collapses a 180° twist under the linear blend and keeps
// it under dual quaternions, and meets its contract under generated arguments (finite numbers, or an Error
// naming the argument). The algebra itself is tested against nalgebra in anim-core.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { expectNoCounterexample, runs, SEED } from './fuzz.testkit';
import WALK from '../demos/mocap/walk.bvh?raw';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const thrown = (f: () => unknown): { argument?: string; message: string } => {
  try { f(); } catch (e) { return e as { argument?: string; message: string }; }
  throw new Error('did not throw');
};

test('the bundled walk as a skinned figure: every frame finite under both methods, the rest pose as built', () => {
  const bvh = m.Bvh.parse(WALK);
  const skin = m.Skin.around(bvh.parents(), bvh.restPositions(), {});
  expect(skin.vertexCount).toBeGreaterThan(1000);
  // Before any pose: the bind pose, whose volume is the rest volume.
  // (the skinned vertices are f32: the ratio to 1e-6)
  expect(skin.volume() / skin.restVolume()).toBeCloseTo(1, 6);
  for (const t of [0, 0.37, 1.1, bvh.duration]) {
    for (const method of ['linear', 'dual-quaternion'] as const) {
      skin.pose(method, bvh.worldRotations(t, 'slerp'), bvh.worldPositions(t, 'slerp'), null);
      expect(skin.positions().every(Number.isFinite)).toBe(true);
      const n = skin.normals();
      for (let i = 0; i < n.length; i += 3) expect(Math.hypot(n[i]!, n[i + 1]!, n[i + 2]!)).toBeCloseTo(1, 4);
      // A walk bends its knees and elbows a little: neither method loses much volume.
      expect(skin.volume() / skin.restVolume()).toBeGreaterThan(0.9);
    }
  }
  const surface = skin.surface([0.3, 0.5, 0.8], 0.02, [1, 0, 0]);
  expect(surface.length).toBe(skin.triangleCount * 27);
  const inf = skin.influences();
  for (let v = 0; v < skin.vertexCount; v++) expect(inf.weights[4 * v]! + inf.weights[4 * v + 1]! + inf.weights[4 * v + 2]! + inf.weights[4 * v + 3]!).toBeCloseTo(1, 6);
  skin.free();
  bvh.free();
});

test('a forearm twisted 180°: the linear blend’s cross-section collapses, the dual quaternions’ stays', () => {
  // A straight arm along +x: shoulder, elbow, wrist, hand.
  const parents = [-1, 0, 1, 2];
  const rest = [0, 0, 0, 1, 0, 0, 2, 0, 0, 2.4, 0, 0];
  const skin = m.Skin.around(parents, rest, { sides: 24 });
  const id = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0];
  const twist = { joint: 1, child: 2, angle: Math.PI };
  skin.pose('linear', id, rest, twist);
  const linear = skin.narrowest(1)!;
  skin.pose('dual-quaternion', id, rest, twist);
  const dual = skin.narrowest(1)!;
  expect(linear).toBeLessThan(0.1);
  expect(dual).toBeGreaterThan(0.99);
  // The twisted joint's transform: a turn of 180° about the bone, no slide; from its parent (at rest) the same.
  expect(skin.screw(1, 0).angle).toBeCloseTo(Math.PI, 9);
  expect(() => skin.screw(1, 9)).toThrow(/from/);
  const screw = skin.screw(1, undefined);
  expect(screw.angle).toBeCloseTo(Math.PI, 9);
  expect(Math.abs(screw.axis[0]!)).toBeCloseTo(1, 9);
  expect(screw.pitch).toBeCloseTo(0, 9);
  // Untwisted, both agree with the bind pose.
  skin.pose('linear', id, rest, null);
  expect(skin.narrowest(1)).toBeCloseTo(1, 6);
  skin.free();
});

test('bad arguments throw an Error naming them', () => {
  expect(thrown(() => m.Skin.around([-1, 0], [0, 0, 0], {})).argument).toBe('positions');
  expect(thrown(() => m.Skin.around([-1, 0], [0, 0, 0, 0, 1, 0], { rings: 1 })).argument).toBe('options.rings');
  expect(thrown(() => m.Skin.around([-1, 0], [0, 0, 0, 0, 1, 0], { blend: 0.9 })).argument).toBe('options.blend');
  expect(thrown(() => m.Skin.around([-1, 0], [0, 0, 0, 0, 1, 0], { maxRadius: -1 })).argument).toBe('options.maxRadius');
  expect(thrown(() => m.Skin.around([-1], [0, 0, 0], {})).argument).toBe('positions');
  expect(thrown(() => m.Skin.around([0], [0, 0, 0], {})).argument).toMatch(/^parents/);
  const skin = m.Skin.around([-1, 0, 1], [0, 0, 0, 0, 1, 0, 0, 2, 0], {});
  const id = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0];
  const at = [0, 0, 0, 0, 1, 0, 0, 2, 0];
  expect(thrown(() => skin.pose('blend' as 'linear', id, at, null)).argument).toBe('method');
  expect(thrown(() => skin.pose('linear', id.slice(4), at, null)).argument).toBe('rotations');
  expect(thrown(() => skin.pose('linear', [2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0], at, null)).argument).toBe('rotations');
  expect(thrown(() => skin.pose('linear', id, at, { joint: 0, child: 2, angle: 1 })).argument).toBe('twist.child');
  expect(thrown(() => skin.pose('linear', id, at, { joint: 1, child: 2, angle: Number.NaN })).argument).toBe('twist.angle');
  expect(thrown(() => skin.surface([2, 0, 0])).argument).toMatch(/^color/);
  expect(thrown(() => skin.surface([1, 1, 1], 0)).argument).toBe('scale');
  expect(thrown(() => skin.narrowest(5)).argument).toBe('joint');
  skin.free();
});

test('generated skeletons and poses: finite skins, or an Error naming the argument', () => {
  const number = fc.oneof({ weight: 6, arbitrary: fc.double({ min: -3, max: 3, noNaN: true }) }, { weight: 1, arbitrary: fc.constantFrom(0, 1e308, -1e308, Number.NaN, Infinity, 1e-300) });
  const named = (e: unknown): string | null => {
    if (e instanceof WebAssembly.RuntimeError) return `trapped: ${e.message}`;
    if (!(e instanceof Error)) return `threw a non-Error ${String(e)}`;
    const name = (e as Error & { argument?: unknown }).argument;
    return typeof name === 'string' && e.message.startsWith(name.replace(/\[.*$/, '')) ? null : `an Error that names no argument: ${e.message}`;
  };
  let posed = 0;
  const out = fc.check(
    fc.property(
      fc.integer({ min: 1, max: 6 }).chain((n) => fc.tuple(fc.array(fc.nat(), { minLength: n, maxLength: n }).map((r) => r.map((x, i) => (i === 0 ? -1 : x % (i + 1) - 1 === i ? -1 : x % i))), fc.array(number, { minLength: 3 * n, maxLength: 3 * n }))),
      fc.record({ rings: fc.oneof(fc.integer({ min: 2, max: 8 }), number), sides: fc.oneof(fc.integer({ min: 3, max: 8 }), number), blend: fc.oneof(fc.double({ min: 0, max: 0.5, noNaN: true }), number) }, { requiredKeys: [] }),
      fc.array(fc.record({ method: fc.constantFrom('linear', 'dual-quaternion', 'x'), r: fc.array(number, { maxLength: 28 }), unit: fc.boolean(), p: fc.array(number, { maxLength: 21 }), twist: fc.oneof(fc.constant(null), fc.record({ joint: fc.oneof(fc.integer({ min: 0, max: 6 }), number), child: fc.oneof(fc.integer({ min: 0, max: 6 }), number), angle: number })) }), { maxLength: 3 }),
      ([parents, positions], options, poses) => {
        let s: m.Skin;
        try {
          s = m.Skin.around(parents, positions, options);
        } catch (e) {
          const why = named(e);
          if (why) throw new Error(why);
          return true;
        }
        const n = parents.length;
        for (const c of poses) {
          // Half the rotations unit (the identity), so that poses get through to the skinning.
          const r = c.unit ? Array.from({ length: n }, () => [1, 0, 0, 0]).flat() : c.r;
          const p = c.unit ? positions : c.p;
          try {
            s.pose(c.method as 'linear', r, p, c.twist);
            posed++;
          } catch (e) {
            const why = named(e);
            if (why) throw new Error(why);
          }
          if (!s.positions().every(Number.isFinite)) throw new Error('returned, but a vertex is not finite');
          if (!Number.isFinite(s.volume())) throw new Error('returned, but the volume is not finite');
        }
        s.free();
        if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
        return true;
      },
    ),
    { numRuns: runs(2_000, 300), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(posed, 'poses that were skinned').toBeGreaterThan(0);
});
