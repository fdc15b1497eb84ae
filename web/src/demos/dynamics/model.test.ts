// The dynamics demo's runs on the real math module: the default forward swing keeps E − E₀ equal to the
// torques' work (zero without torques) to RK4's error; with torques the energy changes by exactly their
// work; the inverse run replays its eased motion, ends at rest at its target, and drifts with a model
// error; a pendulum has one joint.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { run, sampleAt, series } from './model';
import { DEFAULT_STATE } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const balance = (r: ReturnType<typeof run>) => Math.max(...Array.from(r.energyChange!, (e, k) => Math.abs(e - r.work![k]!)));

test('forward, no torques: the energy stays (the double pendulum swings chaotically, RK4 keeps E)', () => {
  const r = run(m, DEFAULT_STATE);
  expect(r.times.length).toBe(1001);
  expect(balance(r)).toBeLessThan(1e-7);
  expect(Math.max(...series(r.angles, 2, 1).map(Math.abs))).toBeGreaterThan(0.5);
});

test('forward, with torques: E − E₀ is their work τ·(θ − θ₀), to RK4\'s error', () => {
  const r = run(m, { ...DEFAULT_STATE, torque: [6, -2] });
  const most = Math.max(...Array.from(r.energyChange!, Math.abs));
  expect(most).toBeGreaterThan(1);
  // The torques keep pumping energy in and the arm ends up spinning fast; at 1 ms RK4 then loses about
  // 1e-4 of it (the readout "E − E₀ − work" shows this).
  console.log(`torques 6, −2 N·m over 10 s: |E − E₀| up to ${most.toFixed(1)} J, E − E₀ − work up to ${balance(r).toExponential(2)} J`);
  expect(balance(r) / most).toBeLessThan(1e-3);
  // In the first second, while the arm is still slow, the two agree to 1e-7 J.
  const k = sampleAt(r, 1);
  expect(Math.abs(r.energyChange![k]! - r.work![k]!)).toBeLessThan(1e-7);
});

test('inverse: the eased motion replays from its torques and ends at rest at its target', () => {
  const r = run(m, { ...DEFAULT_STATE, mode: 'inverse' });
  expect(r.maxError!).toBeLessThan(1e-6);
  const last = sampleAt(r, r.duration);
  expect(r.desired![2 * last]! / (Math.PI / 180)).toBeCloseTo(DEFAULT_STATE.to[0], 9);
  expect(r.angles[2 * last + 1]! / (Math.PI / 180)).toBeCloseTo(DEFAULT_STATE.to[1], 3);
  const wrong = run(m, { ...DEFAULT_STATE, mode: 'inverse', modelError: -20 });
  expect(wrong.maxError!).toBeGreaterThan(0.05);
});

test('a pendulum has one joint', () => {
  const r = run(m, { ...DEFAULT_STATE, links: 1, torque: [3, 99] });
  expect(r.links).toBe(1);
  expect(r.angles.length).toBe(r.times.length);
  expect(balance(r)).toBeLessThan(1e-7);
});
