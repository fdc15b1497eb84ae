// ParticleSystem, Fluid and Flock through the JS API, from the bodies module the demos use: an emitter
// fills at its rate and its instances are a view of wasm memory that follows the live count; a seed
// repeats a run; a view read after the memory grew is a fresh one; the fluid stays in its box; the flock's
// speeds stay within their bounds and its poses' quaternions are unit and face along the velocity; errors
// name their argument; then generated sessions (fast-check, seeded): finite instances or an Error naming
// the argument, never a trap.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import { named, thrown } from './api.testkit';
import init, * as m from '../wasm/bodies/anim_bodies.js';
import { expectNoCounterexample, reachedAtLeast, runs, SEED } from './fuzz.testkit';
import { BODY_LAYOUT } from '../gpu/scene';


beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/bodies/anim_bodies_bg.wasm', import.meta.url)) });
});

test('an emitter fills at its rate; its instances follow the live count', () => {
  const p = new m.ParticleSystem('fountain', 50_000, 3, 1200);
  expect(p.capacity).toBe(50_000);
  expect(p.advance(1 / 60)).toBe(2);
  p.step(118);
  // 1,200 a second for 1 s, none old enough to die (2.5 s at least).
  expect(p.count).toBe(1200);
  expect(p.time).toBeCloseTo(1, 6);
  const inst = p.instances();
  expect(inst.length).toBe(BODY_LAYOUT.particleFloats * p.count);
  for (let i = 0; i < p.count; i++) {
    expect(inst[8 * i + 1]!).toBeGreaterThanOrEqual(0); // above the ground
    expect(inst[8 * i + 3]!).toBeGreaterThan(0); // a diameter
  }
  expect(p.lost).toBe(0);
  p.free();
});

test('the same seed repeats a run; another does not', () => {
  const run = (seed: number) => {
    const p = new m.ParticleSystem('smoke', 10_000, seed);
    p.step(240);
    const out = Array.from(p.instances());
    p.free();
    return out;
  };
  expect(run(5)).toEqual(run(5));
  expect(run(5)).not.toEqual(run(6));
});

test('instances read after the memory grew are a fresh view, not a detached one', () => {
  const p = new m.ParticleSystem('fountain', 1000, 1, 6000);
  p.step(60);
  const before = p.instances();
  const copy = Array.from(before);
  // Growing the module's memory on purpose: a large system's storage.
  const big = new m.ParticleSystem('smoke', 1_000_000, 1);
  expect(before.length).toBe(0); // the old view was detached by the growth
  expect(Array.from(p.instances())).toEqual(copy);
  big.free();
  p.free();
});

test('the fluid stays in its box and comes to rest', () => {
  const f = m.Fluid.damBreak(12, 20, 0.03, 1, {});
  f.step(600);
  const inst = f.instances();
  expect(inst.length).toBe(8 * 240);
  for (let i = 0; i < f.count; i++) {
    expect(Math.abs(inst[8 * i]!)).toBeLessThanOrEqual(1);
    expect(inst[8 * i + 1]!).toBeGreaterThanOrEqual(0);
    expect(inst[8 * i + 2]!).toBe(0);
  }
  expect(f.energy()[0]!).toBeLessThan(5);
  expect(f.densities().length).toBe(240);
  f.free();
});

test('the flock keeps its speeds; its poses are unit quaternions along the velocity', () => {
  const fl = new m.Flock(200, 4, { speed: [0.5, 1.5] });
  fl.step(300);
  const poses = fl.poses();
  // The pose record is anim-core's `layout::Pose`, as the page reads it.
  const P = BODY_LAYOUT.poseFloats;
  expect(poses.length).toBe(P * fl.count);
  for (let i = 0; i < fl.count; i++) {
    const [w, x, y, z] = Array.from(poses.subarray(P * i + 3, P * i + 7));
    expect(Math.hypot(w!, x!, y!, z!)).toBeCloseTo(1, 5);
    const v = fl.velocity(i);
    const speed = Math.hypot(v[0]!, v[1]!, v[2]!);
    expect(speed).toBeLessThanOrEqual(1.5 * (1 + 1e-5));
    // The nose +z rotated: (2(xz + wy), 2(yz − wx), 1 − 2(x² + y²)).
    const nose = [2 * (x! * z! + w! * y!), 2 * (y! * z! - w! * x!), 1 - 2 * (x! * x! + y! * y!)];
    for (let k = 0; k < 3; k++) expect(nose[k]!).toBeCloseTo(v[k]! / speed, 4);
  }
  expect(fl.polarization()).toBeGreaterThanOrEqual(0);
  fl.free();
});

test('bad arguments throw an Error naming them', () => {
  expect(thrown(() => new m.ParticleSystem('rain' as 'smoke', 10, 1)).argument).toBe('preset');
  expect(thrown(() => new m.ParticleSystem('smoke', 0, 1)).argument).toBe('capacity');
  expect(thrown(() => new m.ParticleSystem('smoke', 10, -1)).argument).toBe('seed');
  expect(thrown(() => new m.ParticleSystem('smoke', 10, 1, Number.NaN)).argument).toBe('rate');
  expect(thrown(() => new m.ParticleSystem('smoke', 10, 1, undefined, 1)).argument).toBe('dt');
  const p = new m.ParticleSystem('smoke', 10, 1);
  expect(thrown(() => p.setEmitter({ cone: 9 })).argument).toBe('options.cone');
  expect(thrown(() => p.setEmitter({ lifetime: [2, 1] })).argument).toBe('options.lifetime');
  expect(thrown(() => p.setEmitter({ direction: [0, 0, 0] })).argument).toBe('options.direction');
  expect(thrown(() => p.setEmitter({ color: [1, 1, 1] })).argument).toBe('options.color');
  expect(thrown(() => p.setForces({ drag: -1 })).argument).toBe('options.drag');
  expect(thrown(() => p.setForces({ attractors: [{ position: [0, 0, 0], strength: Number.NaN }] })).argument).toBe('options.attractors[0].strength');
  expect(thrown(() => p.setForces({ attractors: [1, 2, 3] as never })).argument).toBe('options.attractors');
  expect(thrown(() => p.setGround({ restitution: 2 })).argument).toBe('options.restitution');
  expect(thrown(() => p.advance(Number.NaN)).argument).toBe('seconds');
  expect(thrown(() => p.advance(-0.01)).argument).toBe('seconds');
  expect(thrown(() => p.step(0)).argument).toBe('steps');
  p.free();
  expect(thrown(() => m.Fluid.damBreak(500, 500, 0.03, 1, {})).argument).toBe('count');
  expect(thrown(() => m.Fluid.damBreak(10, 10, 0.5, 1, {})).argument).toBe('spacing');
  expect(thrown(() => m.Fluid.damBreak(10, 10, 0.03, 1, { restDensity: -1 })).argument).toBe('options.restDensity');
  expect(thrown(() => new m.Flock(0, 1, {})).argument).toBe('count');
  expect(thrown(() => new m.Flock(10, 1, { speed: [2, 1] })).argument).toBe('options.speed');
  expect(thrown(() => new m.Flock(10, 1, { obstacles: [0, 0, 0] })).argument).toBe('options.obstacles');
  const fl = new m.Flock(10, 1, {});
  expect(thrown(() => fl.setParams({ maxForce: 0 })).argument).toBe('options.maxForce');
  expect(thrown(() => fl.velocity(10)).argument).toBe('i');
  fl.free();
});

test('generated sessions: finite instances or an Error naming the argument', () => {
  const number = fc.oneof(
    { weight: 6, arbitrary: fc.double({ min: -3, max: 3, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, 1e308, -1e308, 5e-324, -0, Number.NaN, Infinity, 1e6) },
  );
  const vec = fc.oneof({ weight: 4, arbitrary: fc.array(number, { minLength: 3, maxLength: 3 }) }, fc.array(number, { maxLength: 5 }), fc.constantFrom(null, 'x', 3));
  const emitter = fc.record({ rate: fc.oneof(fc.double({ min: 0, max: 5000, noNaN: true }), number), lifetime: fc.oneof(fc.constant([0.5, 2]), fc.array(number, { maxLength: 3 })), origin: vec, radius: number, direction: vec, cone: number, speed: fc.array(number, { minLength: 2, maxLength: 2 }), size: fc.array(number, { minLength: 2, maxLength: 2 }) }, { requiredKeys: [] });
  const forces = fc.record({ gravity: vec, buoyancy: number, drag: number, wind: vec, gust: number, turbulence: number, swirl: number, attractors: fc.oneof(fc.constant([]), fc.array(fc.record({ position: vec, strength: number, softening: number }, { requiredKeys: [] }), { maxLength: 3 }), fc.constantFrom(null, 7)) }, { requiredKeys: [] });
  const ground = fc.oneof(fc.constant(null), fc.record({ height: number, restitution: number, friction: number }, { requiredKeys: [] }), fc.constantFrom(5, 'x'));
  const call = fc.oneof(
    fc.record({ op: fc.constant('step' as const), n: fc.oneof(fc.integer({ min: 1, max: 20 }), number) }),
    fc.record({ op: fc.constant('advance' as const), s: fc.oneof(fc.double({ min: 0, max: 0.1, noNaN: true }), number) }),
    fc.record({ op: fc.constant('emitter' as const), o: fc.oneof(emitter, fc.constantFrom(undefined, 3, 'x')) }),
    fc.record({ op: fc.constant('forces' as const), o: fc.oneof(forces, fc.constantFrom(undefined, 3, 'x')) }),
    fc.record({ op: fc.constant('ground' as const), o: ground }),
  );
  let stepped = 0;
  const out = fc.check(
    fc.property(fc.constantFrom('smoke', 'fountain', 'smoke', 'fountain', 'rain'), fc.oneof({ weight: 4, arbitrary: fc.integer({ min: 1, max: 3000 }) }, number), fc.oneof({ weight: 4, arbitrary: fc.integer({ min: 0, max: 1000 }) }, number), fc.array(call, { maxLength: 6 }), (preset, capacity, seed, calls) => {
      let p: m.ParticleSystem;
      try {
        p = new m.ParticleSystem(preset as 'smoke', capacity, seed);
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        return true;
      }
      for (const c of calls) {
        try {
          if (c.op === 'step') { p.step(c.n); stepped++; }
          else if (c.op === 'advance') p.advance(c.s);
          else if (c.op === 'emitter') p.setEmitter(c.o as never);
          else if (c.op === 'forces') p.setForces(c.o as never);
          else p.setGround(c.o as never);
        } catch (e) {
          const why = named(e);
          if (why) throw new Error(why);
        }
        const inst = p.instances();
        if (inst.length !== 8 * p.count) throw new Error('instances do not match the count');
        if (!inst.every(Number.isFinite)) throw new Error('returned, but an instance is not finite');
        if (p.count > p.capacity) throw new Error('more alive than the capacity');
      }
      p.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(1_000), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(stepped, 'step calls that ran').toBeGreaterThan(reachedAtLeast(100));
});

test('generated fluids and flocks: finite instances and poses, or an Error naming the argument', () => {
  const number = fc.oneof(
    { weight: 6, arbitrary: fc.double({ min: -3, max: 3, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, 1e308, -1e308, 5e-324, Number.NaN, Infinity, 1e6) },
  );
  const fluidOptions = fc.oneof(fc.record({ radius: number, restDensity: number, stiffness: number, nearStiffness: number, viscosity: fc.array(number, { maxLength: 3 }), gravity: number, width: number, height: number }, { requiredKeys: [] }), fc.constantFrom(undefined, {}, 3));
  const flockOptions = fc.oneof(fc.record({ perception: number, separationRadius: number, separation: number, alignment: number, cohesion: number, avoidance: number, speed: fc.array(number, { maxLength: 3 }), maxForce: number, half: fc.array(number, { maxLength: 4 }), obstacles: fc.array(number, { maxLength: 20 }) }, { requiredKeys: [] }), fc.constantFrom(undefined, {}, 'x'));
  let ran = 0;
  const out = fc.check(
    fc.property(fc.boolean(), fc.oneof({ weight: 4, arbitrary: fc.integer({ min: 1, max: 12 }) }, number), fc.oneof({ weight: 3, arbitrary: fc.double({ min: 0.01, max: 0.05, noNaN: true }) }, number), fluidOptions, flockOptions, fc.array(fc.oneof(fluidOptions, flockOptions), { maxLength: 3 }), (isFluid, n, spacing, fo, ko, later) => {
      try {
        if (isFluid) {
          const f = m.Fluid.damBreak(n, n, spacing, 1, fo as never);
          for (const o of later) {
            try { f.setParams(o as never); } catch (e) { const why = named(e); if (why) throw new Error(why); }
            f.step(5);
            ran++;
            if (!f.instances().every(Number.isFinite) || !f.energy().every(Number.isFinite)) throw new Error('returned, but not finite');
          }
          f.free();
        } else {
          const k = new m.Flock(n, 1, ko as never);
          for (const o of later) {
            try { k.setParams(o as never); } catch (e) { const why = named(e); if (why) throw new Error(why); }
            k.step(5);
            ran++;
            if (!k.poses().every(Number.isFinite)) throw new Error('returned, but a pose is not finite');
          }
          k.free();
        }
      } catch (e) {
        if (e instanceof Error && e.message.startsWith('returned')) throw e;
        const why = named(e);
        if (why) throw new Error(why);
      }
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(500), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(ran, 'steps that ran').toBeGreaterThan(reachedAtLeast(50));
});
