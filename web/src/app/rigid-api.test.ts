// RigidBody through the JS API, loaded from the bodies module the demos use: the torque-free period of the
// tennis-racket flip against its closed form (Landau & Lifshitz §37), the matrix integrator's det R against
// the product of 1 + (|ω|Δt)², errors naming their argument, divergence reported without losing the state;
// then generated sessions (fast-check, seeded) keep the contract: finite state, L unchanged without torque,
// the exponential map's ‖q‖ = 1, or an Error naming the argument.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import { named, thrown } from './api.testkit';
import init, * as m from '../wasm/bodies/anim_bodies.js';
import { expectNoCounterexample, reachedAtLeast, runs, SEED } from './fuzz.testkit';


beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/bodies/anim_bodies_bg.wasm', import.meta.url)) });
});

const ZERO = [0, 0, 0];
const ONE = [1, 0, 0, 0];

function racket(integrator: 'matrix-euler' | 'quaternion-euler' | 'quaternion-euler-unnormalized' | 'exponential-map', w = [0.01, 4, 0.01]): m.RigidBody {
  const b = new m.RigidBody([1, 2, 3], 6, integrator);
  b.setState(ZERO, ONE, ZERO, w);
  return b;
}


test('the tennis racket flips at the closed-form period', () => {
  const b = racket('exponential-map');
  const period = b.torqueFreePeriod()!;
  const dt = 1e-4;
  let [t, last] = [0, b.bodyAngularVelocity()[1]!];
  const flips: number[] = [];
  while (flips.length < 3 && t < 100) {
    b.step(dt, 100);
    t += 100 * dt;
    const y = b.bodyAngularVelocity()[1]!;
    if (Math.sign(y) !== Math.sign(last)) flips.push(t);
    last = y;
  }
  // Two flips a period, each found to within the 10 ms between looks.
  expect(Math.abs(flips[2]! - flips[0]! - period)).toBeLessThan(0.02);
  expect(period).toBeCloseTo(15.662, 2); // the same motion integrated by RK4 in double precision
  b.free();
});

test('explicit Euler on the matrix multiplies det R by 1 + (|ω|Δt)² each step', () => {
  const b = racket('matrix-euler');
  let det = 1;
  for (let i = 0; i < 200; i++) {
    const w = b.angularVelocity();
    det *= 1 + (w[0]! ** 2 + w[1]! ** 2 + w[2]! ** 2) * 0.01 ** 2;
    expect(b.step(0.01, 1)).toBe(1);
  }
  expect(b.rotationDefect()[1]! / det - 1).toBeLessThan(1e-9);
  expect(b.quaternionNorm()).toBeUndefined();
  b.free();
});

test('the unit integrators keep ‖q‖ = 1 and L exactly; energy drifts by their order', () => {
  const drift: Record<string, number> = {};
  for (const i of ['quaternion-euler', 'exponential-map'] as const) {
    const b = racket(i);
    const [e0, l0] = [b.energy(), Array.from(b.angularMomentum())];
    expect(b.step(0.001, 10_000)).toBe(10_000);
    expect(Math.abs(b.quaternionNorm()! - 1)).toBeLessThan(1e-12);
    expect(Array.from(b.angularMomentum())).toEqual(l0);
    drift[i] = Math.abs(b.energy() / e0 - 1);
    b.free();
  }
  expect(drift['exponential-map']!).toBeLessThan(1e-3 * drift['quaternion-euler']!);
});

test('a step that would diverge is not taken, and the count says so', () => {
  const b = racket('matrix-euler', [3, 20, 1]);
  const taken = b.step(0.1, 10_000);
  expect(taken).toBeLessThan(10_000);
  expect(Number.isFinite(b.energy())).toBe(true);
  const before = Array.from(b.matrix());
  expect(b.step(0.1, 1)).toBe(0);
  expect(Array.from(b.matrix())).toEqual(before);
  b.free();
});

test('with a floor the box lands and rests on it; the floor\'s arguments are named', () => {
  const b = racket('exponential-map', [1, 2, 0.5]);
  b.setGround(-3, 0.2, 0.8);
  expect(b.step(1e-3, 5000, [0, -9.81 * 6, 0])).toBe(5000);
  const y = b.position()[1]!;
  expect([0.5, 1, 1.5].some((h) => Math.abs(y - (-3 + h)) < 0.01)).toBe(true);
  expect(b.energy()).toBeLessThan(1e-3);
  expect(thrown(() => b.setGround(0, 2)).argument).toBe('restitution');
  expect(thrown(() => b.setGround(0, 0.5, -1)).argument).toBe('friction');
  expect(thrown(() => b.setGround(Number.NaN)).argument).toBe('height');
  b.setGround(null);
  expect(b.step(1e-3, 100, [0, -9.81 * 6, 0])).toBe(100);
  expect(b.position()[1]!).toBeLessThan(y);
  b.free();
});

test('bad arguments throw an Error naming them, and change nothing', () => {
  expect(thrown(() => new m.RigidBody([1, 0, 1], 1, 'exponential-map')).argument).toBe('size');
  expect(thrown(() => new m.RigidBody([1, 1, 1], 0, 'exponential-map')).argument).toBe('mass');
  expect(thrown(() => new m.RigidBody([1, 1, 1], 1, 'rk4' as 'exponential-map')).argument).toBe('integrator');
  const b = racket('quaternion-euler');
  const before = [Array.from(b.orientation()), b.energy()];
  expect(thrown(() => b.step(0, 1)).argument).toBe('dt');
  expect(thrown(() => b.step(0.01, 1.5)).argument).toBe('steps');
  expect(thrown(() => b.step(0.01, 0)).argument).toBe('steps');
  expect(thrown(() => b.step(0.01, 1, [Number.NaN, 0, 0])).argument).toBe('force[0]');
  expect(thrown(() => b.step(0.01, 1, undefined, [0, 0])).argument).toBe('torque');
  expect(thrown(() => b.setState(ZERO, [0, 0, 0, 0], ZERO, ZERO)).argument).toBe('orientation');
  expect(thrown(() => b.setState(ZERO, ONE, ZERO, [1e300, 0, 0])).argument).toBe('angularVelocity');
  expect([Array.from(b.orientation()), b.energy()]).toEqual(before);
  b.free();
});

test('generated sessions: finite state, L kept without torque, the exponential map unit, or an Error naming the argument', () => {
  const number = fc.oneof(
    { weight: 6, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, -0, 1e308, -1e308, 5e-324, Number.NaN, Infinity, 1e6) },
  );
  const vec = fc.oneof({ weight: 6, arbitrary: fc.array(number, { minLength: 3, maxLength: 3 }) }, { weight: 1, arbitrary: fc.constantFrom(undefined, null, [1, 2], '1,2,3', {}) });
  const integrator = fc.constantFrom('matrix-euler', 'quaternion-euler', 'quaternion-euler-unnormalized', 'exponential-map', 'rk4');
  const call = fc.oneof(
    fc.record({ op: fc.constant('state' as const), x: vec, q: fc.oneof(fc.array(number, { minLength: 4, maxLength: 4 }), vec), v: vec, w: vec }),
    fc.record({ op: fc.constant('step' as const), dt: fc.oneof(fc.double({ min: 1e-4, max: 0.2, noNaN: true }), number), n: fc.oneof(fc.integer({ min: 1, max: 200 }), number), f: fc.oneof(fc.constant(undefined), vec), tau: fc.oneof(fc.constant(undefined), vec) }),
  );
  // Mostly bodies that can be built (positive edges and mass), so the sessions get to step.
  const size = fc.oneof({ weight: 5, arbitrary: fc.array(fc.double({ min: 0.05, max: 5, noNaN: true }), { minLength: 3, maxLength: 3 }) }, { weight: 1, arbitrary: vec });
  const mass = fc.oneof({ weight: 5, arbitrary: fc.double({ min: 0.01, max: 100, noNaN: true }) }, { weight: 1, arbitrary: number });
  let stepped = 0;
  const out = fc.check(
    fc.property(size, mass, integrator, fc.array(call, { maxLength: 6 }), (size, mass, name, calls) => {
      let b: m.RigidBody;
      try {
        b = new m.RigidBody(size as number[], mass, name as 'exponential-map');
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        return true;
      }
      for (const c of calls) {
        const l0 = Array.from(b.angularMomentum());
        try {
          if (c.op === 'state') b.setState(c.x as number[], c.q as number[], c.v as number[], c.w as number[]);
          else {
            b.step(c.dt, c.n, c.f as number[] | undefined, c.tau as number[] | undefined);
            stepped++;
            const noTorque = c.tau == null || (Array.isArray(c.tau) && c.tau.every((x) => x === 0));
            if (noTorque && !Array.from(b.angularMomentum()).every((x, i) => x === l0[i])) throw new Error('returned, but L changed without a torque');
          }
        } catch (e) {
          if ((e as Error).message?.startsWith('returned')) throw e;
          const why = named(e);
          if (why) throw new Error(why);
        }
        const all = [...b.position(), ...b.orientation(), ...b.matrix(), ...b.angularVelocity(), b.energy()];
        if (!all.every(Number.isFinite)) throw new Error(`returned, but the state is not finite: ${all}`);
        const q = b.orientation();
        if (Math.abs(Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!) - 1) > 1e-12) throw new Error('returned, but orientation() is not unit');
        if (name === 'exponential-map' && Math.abs(b.quaternionNorm()! - 1) > 1e-9) throw new Error(`returned, but ‖q‖ = ${b.quaternionNorm()}`);
      }
      b.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(2_000), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(stepped, 'step calls that ran').toBeGreaterThan(reachedAtLeast(300));
});
