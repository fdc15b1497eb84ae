// MassSpring through the JS API, from the bodies module the demos use: a cloth falls and hangs from its
// pins, explicit Euler blows up where the symplectic rules hold (and the blow-up is refused, not drawn), a
// dragged point stays where it is put, the surface has its triangles, errors name their argument; then
// generated sessions (fast-check, seeded): finite positions or an Error naming the argument, never a trap.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import { named, thrown } from './api.testkit';
import init, * as m from '../wasm/bodies/anim_bodies.js';
import { expectNoCounterexample, reachedAtLeast, runs, SEED } from './fuzz.testkit';


beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/bodies/anim_bodies_bg.wasm', import.meta.url)) });
});


const ys = (p: Float32Array) => Array.from({ length: p.length / 3 }, (_, i) => p[3 * i + 1]!);

test('a cloth falls and hangs from its two pinned corners', () => {
  const c = m.MassSpring.cloth(16, 1, 0.5, 1, 'semi-implicit-euler', {});
  const p0 = c.positions();
  expect(c.step(1e-3, 2000)).toBe(2000);
  const p = c.positions();
  for (const k of [0, 15]) expect(Array.from(p.subarray(3 * k, 3 * k + 3))).toEqual(Array.from(p0.subarray(3 * k, 3 * k + 3)));
  expect(Math.min(...ys(p))).toBeLessThan(0.2);
  expect(c.isPinned(0) && c.isPinned(15) && !c.isPinned(1)).toBe(true);
  expect(c.surface([0.8, 0.2, 0.2]).length).toBe(2 * 15 * 15 * 3 * 9);
  c.free();
});

test('MassSpring.surface refuses a colour channel of ±1e308 instead of writing ±Infinity into the vertices', () => {
  const c = m.MassSpring.cloth(4, 1, 0.5, 1, 'verlet', {});
  for (const [color, index] of [[[1e308, 0, 0], 0], [[0, -1e308, 0], 1], [[0, 0, 1.5], 2]] as const) {
    const err = thrown(() => c.surface([...color])) as { argument?: string; code?: string; params?: { value?: number } };
    expect(err.argument).toBe(`color[${index}]`);
    expect(err.code).toBe('out-of-range');
    expect(err.params?.value).toBe(color[index]);
  }
  // In range, every float written is finite.
  expect(c.surface([1, 0, 0.25]).every(Number.isFinite)).toBe(true);
  c.free();
});

test('explicit Euler blows up on a stiff cloth where the symplectic rules hold; the blow-up is refused', () => {
  const taken: number[] = [];
  for (const i of ['explicit-euler', 'semi-implicit-euler', 'verlet'] as const) {
    const c = m.MassSpring.cloth(12, 1, 0.5, 1, i, { stiffness: [2000, 1000, 200] });
    taken.push(c.step(5e-4, 2000));
    expect(c.positions().every(Number.isFinite)).toBe(true);
    c.free();
  }
  expect(taken[0]).toBeLessThan(2000);
  expect(taken.slice(1)).toEqual([2000, 2000]);
});

test('a jelly lands on the ground and stays above it', () => {
  const j = m.MassSpring.jelly(5, 0.5, 1, 0.8, 'verlet', { stiffness: [800, 400, 100], damping: 0.05, ground: 0 });
  expect(j.step(1e-3, 3000)).toBe(3000);
  expect(Math.min(...ys(j.positions()))).toBeGreaterThanOrEqual(0);
  expect(j.surface([1, 1, 1]).length).toBe(0);
  j.free();
});

test('a dragged point stays where it is put', () => {
  const c = m.MassSpring.cloth(8, 1, 0.5, 1, 'verlet', { gravity: 0, ground: null });
  c.pin(63, [0.2, 1.5, 0.9]);
  c.step(1e-3, 200);
  expect(Array.from(c.positions().subarray(189, 192)).map((v) => Number(v.toFixed(5)))).toEqual([0.2, 1.5, 0.9]);
  c.pin(63, null);
  expect(c.isPinned(63)).toBe(false);
  c.free();
});

test('a thrown point leaves at the velocity it was let go with, under each integrator', () => {
  for (const integrator of ['explicit-euler', 'semi-implicit-euler', 'verlet'] as const) {
    // Soft, no gravity or drag: over the first step the springs barely act, the point moves by v·dt.
    const c = m.MassSpring.cloth(8, 1, 0.5, 1, integrator, { stiffness: 1e-6, damping: 0, gravity: 0, ground: null });
    const at = Array.from(c.positions().subarray(189, 192));
    c.pin(63, at);
    c.release(63, [2, -1, 0.5], 1e-3);
    expect(c.isPinned(63)).toBe(false);
    c.step(1e-3, 1);
    const moved = Array.from(c.positions().subarray(189, 192), (v, k) => (v - at[k]!) / 1e-3);
    moved.forEach((v, k) => { expect(v, `${integrator} v[${k}]`).toBeCloseTo([2, -1, 0.5][k]!, 2); });
    c.free();
  }
});

test('bad arguments throw an Error naming them', () => {
  expect(thrown(() => m.MassSpring.cloth(1, 1, 1, 1, 'verlet', {})).argument).toBe('n');
  expect(thrown(() => m.MassSpring.cloth(8.5, 1, 1, 1, 'verlet', {})).argument).toBe('n');
  expect(thrown(() => m.MassSpring.cloth(8, 1, 1, 1, 'rk4' as 'verlet', {})).argument).toBe('integrator');
  expect(thrown(() => m.MassSpring.cloth(8, -1, 1, 1, 'verlet', {})).argument).toBe('size');
  expect(thrown(() => m.MassSpring.cloth(8, 1, 1, 1, 'verlet', { stiffness: -5 })).argument).toBe('options.stiffness');
  expect(thrown(() => m.MassSpring.jelly(4, 1, 1, 1, 'verlet', { damping: Number.NaN })).argument).toBe('options.damping');
  const c = m.MassSpring.cloth(4, 1, 1, 1, 'verlet', {});
  expect(thrown(() => c.step(0.5, 1)).argument).toBe('dt');
  expect(thrown(() => c.step(0.01, 0)).argument).toBe('steps');
  expect(thrown(() => c.pin(16, null)).argument).toBe('i');
  expect(thrown(() => c.pin(3, [0, Number.NaN, 0])).argument).toMatch(/^at/);
  expect(thrown(() => c.release(16, [0, 0, 0], 1e-3)).argument).toBe('i');
  expect(thrown(() => c.release(3, [0, Infinity, 0], 1e-3)).argument).toMatch(/^velocity/);
  expect(thrown(() => c.release(3, [0, 0], 1e-3)).argument).toMatch(/^velocity/);
  expect(thrown(() => c.release(3, [0, 0, 0], 0.5)).argument).toBe('dt');
  expect(thrown(() => c.setMaterial({ gravity: Infinity })).argument).toBe('options.gravity');
  c.free();
});

test('generated sessions: finite positions or an Error naming the argument', () => {
  const number = fc.oneof(
    { weight: 6, arbitrary: fc.double({ min: -3, max: 3, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, 1e308, -1e308, 5e-324, Number.NaN, Infinity, 1e6, 200) },
  );
  const options = fc.oneof(
    { weight: 5, arbitrary: fc.record({ stiffness: fc.double({ min: 0, max: 2000, noNaN: true }), damping: fc.double({ min: 0, max: 0.05, noNaN: true }) }, { requiredKeys: [] }) },
    fc.record({ stiffness: fc.oneof(fc.double({ min: 0, max: 5000, noNaN: true }), fc.array(number, { maxLength: 4 }), number), damping: fc.oneof(fc.double({ min: 0, max: 0.1, noNaN: true }), number), gravity: number, ground: fc.oneof(number, fc.constant(null)) }, { requiredKeys: [] }),
    fc.constantFrom(undefined, null, 3, 'x'),
  );
  const call = fc.oneof(
    fc.record({ op: fc.constant('step' as const), dt: fc.oneof(fc.double({ min: 1e-4, max: 5e-3, noNaN: true }), number), n: fc.oneof(fc.integer({ min: 1, max: 30 }), number) }),
    fc.record({ op: fc.constant('pin' as const), i: fc.oneof(fc.integer({ min: 0, max: 30 }), number), at: fc.oneof(fc.constant(null), fc.array(number, { minLength: 3, maxLength: 3 })) }),
    fc.record({ op: fc.constant('release' as const), i: fc.oneof(fc.integer({ min: 0, max: 30 }), number), v: fc.array(number, { minLength: 2, maxLength: 4 }), dt: fc.oneof(fc.double({ min: 1e-4, max: 5e-3, noNaN: true }), number) }),
    fc.record({ op: fc.constant('material' as const), o: options }),
  );
  let stepped = 0;
  const out = fc.check(
    fc.property(fc.boolean(), fc.oneof(fc.integer({ min: 2, max: 6 }), number), fc.constantFrom('explicit-euler', 'semi-implicit-euler', 'verlet', 'euler'), options, fc.array(call, { maxLength: 5 }), (isCloth, n, integrator, o, calls) => {
      let s: m.MassSpring;
      try {
        s = isCloth ? m.MassSpring.cloth(n, 1, 0.5, 1, integrator as 'verlet', o as never) : m.MassSpring.jelly(n, 0.5, 1, 0.5, integrator as 'verlet', o as never);
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        return true;
      }
      for (const c of calls) {
        try {
          if (c.op === 'step') { s.step(c.dt, c.n); stepped++; }
          else if (c.op === 'pin') s.pin(c.i, c.at);
          else if (c.op === 'release') s.release(c.i, c.v, c.dt);
          else s.setMaterial(c.o as never);
        } catch (e) {
          const why = named(e);
          if (why) throw new Error(why);
        }
        if (!s.positions().every(Number.isFinite)) throw new Error('returned, but a position is not finite');
        if (!s.energy().every(Number.isFinite)) throw new Error('returned, but the energy is not finite');
      }
      s.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    // At least 300: the steps that run are few (about 6 in 100), and the default tier must still reach them.
    { numRuns: runs(1_000, 300), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(stepped, "step calls that ran").toBeGreaterThan(reachedAtLeast(40));
});
