// PlanarArm through the JS API, from the bodies module the demos use: holding torques against the lever
// law, forward as the inverse of inverse, the unforced energy kept by RK4, slide 4's ease-in replayed from
// its torques (and not, with a 10% model error), errors naming their argument; then generated sessions
// (fast-check, seeded): finite answers or an Error naming the argument, never a trap.

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, expect, test } from 'vitest';
import { named, thrown } from './api.testkit';
import init, * as m from '../wasm/bodies/anim_bodies.js';
import { expectNoCounterexample, reachedAtLeast, runs, SEED } from './fuzz.testkit';

const G = 9.81;

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/bodies/anim_bodies_bg.wasm', import.meta.url)) });
});


test('a horizontal arm is held by the weights times their lever arms; hanging, by nothing', () => {
  const a = new m.PlanarArm([2, 1], [1, 0.8]);
  const tau = a.inverseDynamics([0, 0], [0, 0], [0, 0]);
  expect(tau[0]).toBeCloseTo(G * (2 * 0.5 + 1 * (1 + 0.4)), 12);
  expect(tau[1]).toBeCloseTo(G * 1 * 0.4, 12);
  const hang = a.inverseDynamics([-Math.PI / 2, 0], [0, 0], [0, 0]);
  expect(Math.max(...Array.from(hang, Math.abs))).toBeLessThan(1e-12);
  a.free();
});

test('forward dynamics undoes inverse dynamics', () => {
  const a = new m.PlanarArm([1.5, 0.7, 0.4], [1, 0.8, 0.5]);
  const [q, qd, qdd] = [[0.3, -1.1, 2], [0.5, -2, 1], [3, -4, 7]];
  const back = a.forwardDynamics(q, qd, a.inverseDynamics(q, qd, qdd));
  back.forEach((v, i) => {
    expect(v).toBeCloseTo(qdd[i]!, 9);
  });
  const mm = a.massMatrix(q);
  expect(mm[1]).toBe(mm[3]);
  a.free();
});

test('an unforced double pendulum keeps its energy', () => {
  const a = new m.PlanarArm([1, 1], [1, 1]);
  const run = a.simulate([0, 0], [0, 0], [0, 0], 1e-3, 5000);
  expect(run.angles.length).toBe(2 * 5001);
  const e0 = run.energy[0]!;
  const drift = Math.max(...Array.from(run.energy, (e) => Math.abs(e - e0))) / (3 * G);
  expect(drift).toBeLessThan(1e-7);
  a.free();
});

test('an eased motion replays from its torques, and a wrong model does not', () => {
  const a = new m.PlanarArm([2, 1], [1, 0.8]);
  const exact = a.easedMotion([-Math.PI / 2, 0], [0.4, 1.3], 2, 200);
  expect(exact.times.length).toBe(201);
  expect(exact.maxError).toBeLessThan(1e-6);
  const wrong = a.easedMotion([-Math.PI / 2, 0], [0.4, 1.3], 2, 200, { modelScale: 1.1 });
  expect(wrong.maxError).toBeGreaterThan(0.05);
  // The torques differ by the model's error, not by chance.
  expect(Math.abs(wrong.torques[0]! / exact.torques[0]! - 1.1)).toBeLessThan(1e-9);
  a.free();
});

test('feedback closes the drift of a wrong model; the default gains are anim-core\'s', () => {
  const a = new m.PlanarArm([2, 1], [1, 0.8]);
  const run = (options: Parameters<typeof a.easedMotion>[4]) => a.easedMotion([-Math.PI / 2, 0], [0.4, 1.3], 2, 1000, options).maxError;
  const open = run({ modelScale: 1.1 });
  expect(run({ modelScale: 1.1, feedback: 'pd' })).toBeLessThan(open / 10);
  expect(run({ modelScale: 1.1, feedback: 'computed-torque' })).toBeLessThan(open / 10);
  // The defaults are the gains given explicitly.
  expect(run({ modelScale: 1.1, feedback: 'pd', gains: m.PlanarArm.feedbackGains('pd') })).toBe(run({ modelScale: 1.1, feedback: 'pd' }));
  expect(Array.from(m.PlanarArm.feedbackGains('none'))).toEqual([0, 0]);
  a.free();
});

test('a pendulum let go horizontally swings 1.18034 times slower than its small-oscillation period says', () => {
  // A uniform rod about its end: T₀ = 2π √(2L / 3g); T/T₀ = 2K(1/√2)/π (K(sin 45°) = 1.8540746773, A&S 17.3).
  const a = new m.PlanarArm([2], [1]);
  const p = a.pendulumPeriods(0)!;
  expect(p.small).toBeCloseTo(2 * Math.PI * Math.sqrt(2 / (3 * G)), 12);
  expect(p.exact / p.small).toBeCloseTo((2 * 1.8540746773013719) / Math.PI, 12);
  const swing = a.simulate([0], [0], [0], 1e-3, 10000).swingPeriod!;
  expect(Math.abs(swing / p.exact - 1)).toBeLessThan(1e-6);
  expect(a.pendulumPeriods(Math.PI / 2)).toBeUndefined();
  a.free();
  const arm2 = new m.PlanarArm([1, 1], [1, 1]);
  expect(thrown(() => arm2.pendulumPeriods(0)).code).toBe('out-of-range');
  arm2.free();
});

test('bad arguments throw an Error naming them', () => {
  expect(thrown(() => new m.PlanarArm([], [])).argument).toBe('masses');
  expect(thrown(() => new m.PlanarArm([1, -1], [1, 1])).argument).toBe('masses');
  expect(thrown(() => new m.PlanarArm([1, 1], [1])).argument).toBe('lengths');
  expect(thrown(() => new m.PlanarArm([1, 1], [1, 0])).argument).toBe('lengths');
  expect(thrown(() => new m.PlanarArm([1], [1], Number.NaN)).argument).toBe('gravity');
  const a = new m.PlanarArm([1, 1], [1, 1]);
  expect(thrown(() => a.inverseDynamics([0], [0, 0], [0, 0])).argument).toBe('q');
  expect(thrown(() => a.simulate([0, 0], [0, 0], [0, 0], 0, 10)).argument).toBe('dt');
  expect(thrown(() => a.simulate([0, 0], [0, 0], [0, 0], 0.01, 2.5)).argument).toBe('steps');
  expect(thrown(() => a.easedMotion([0, 0], [1, 1], 0, 10)).argument).toBe('duration');
  expect(thrown(() => a.easedMotion([0, 0], [1, 1], 1, 10, { modelScale: 0 })).argument).toBe('options.modelScale');
  expect(thrown(() => a.easedMotion([0, 0], [1, 1], 1, 10, { feedback: 'pid' as never })).argument).toBe('options.feedback');
  expect(thrown(() => a.easedMotion([0, 0], [1, 1], 1, 10, { feedback: 'pd', gains: [-1, 0] })).argument).toBe('options.gains');
  expect(thrown(() => a.easedMotion([0, 0], [1, 1], 1, 10, { feedback: 'pd', gains: [1] })).argument).toBe('options.gains');
  a.free();
});

test('generated arms and calls: finite answers or an Error naming the argument', () => {
  const number = fc.oneof(
    { weight: 6, arbitrary: fc.double({ min: -5, max: 5, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(0, -0, 1e308, -1e308, 5e-324, Number.NaN, Infinity, 1e6) },
  );
  const arr = (n: number) => fc.oneof({ weight: 6, arbitrary: fc.array(number, { minLength: n, maxLength: n }) }, { weight: 1, arbitrary: fc.array(number, { maxLength: 4 }) });
  const arm = fc.integer({ min: 1, max: 4 }).chain((n) => fc.tuple(fc.constant(n), fc.oneof({ weight: 5, arbitrary: fc.array(fc.double({ min: 0.1, max: 5, noNaN: true }), { minLength: n, maxLength: n }) }, { weight: 1, arbitrary: arr(n) }), fc.oneof({ weight: 5, arbitrary: fc.array(fc.double({ min: 0.1, max: 2, noNaN: true }), { minLength: n, maxLength: n }) }, { weight: 1, arbitrary: arr(n) })));
  let answered = 0;
  const out = fc.check(
    fc.property(arm, fc.nat(4), (arms, op) => {
      const [n, masses, lengths] = arms;
      let a: m.PlanarArm;
      try {
        a = new m.PlanarArm(masses, lengths);
      } catch (e) {
        const why = named(e);
        if (why) throw new Error(why);
        return true;
      }
      const v = () => Array.from({ length: n }, (_, i) => ((i * 7919) % 13) / 3 - 2);
      try {
        const results: ArrayLike<number>[] = [];
        if (op === 0) results.push(a.inverseDynamics(v(), v(), v()));
        else if (op === 1) results.push(a.forwardDynamics(v(), v(), v()));
        else if (op === 2) results.push(a.energy(v(), v()), a.jointPositions(v()), a.massMatrix(v()));
        else if (op === 3) results.push(a.simulate(v(), v(), v(), 1e-3, 50).angles);
        else results.push(a.easedMotion(v(), v().map((x) => -x), 1, 20).replayed);
        for (const r of results) if (!Array.from(r).every(Number.isFinite)) throw new Error('returned, but not finite');
        answered++;
      } catch (e) {
        if ((e as Error).message?.startsWith('returned')) throw e;
        const why = named(e);
        if (why) throw new Error(why);
      }
      a.free();
      if (m.lastPanic() !== undefined) throw new Error('a panic was recorded');
      return true;
    }),
    { numRuns: runs(1_000), seed: SEED },
  );
  expectNoCounterexample(out);
  expect(answered).toBeGreaterThan(reachedAtLeast(300));
});
