// The rigid-body demo's runs on the real math module: the default start flips at the closed-form period,
// each integrator does what the page says it does (the matrix leaves SO(3), the raw quaternion grows and
// then diverges, the renormalised one and the exponential map stay unit), the stable axes do not flip,
// and the start's ω has the asked speed and tilt.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { AXIS_INDEX, GRAVITY, flipInterval, sampleAt, simulate, startOmega } from './model';
import { throwVelocity } from '../../gpu/grip';
import { DEFAULT_STATE } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const byName = (runs: ReturnType<typeof simulate>, name: string) => runs.runs.find((r) => r.integrator === name)!;

test('the default start: the exponential map flips at the closed-form period, the others do not keep it', () => {
  const runs = simulate(m, { ...DEFAULT_STATE, dt: 2 });
  const exp = byName(runs, 'exponential-map');
  expect(runs.period).not.toBeNull();
  expect(exp.flips.length).toBeGreaterThanOrEqual(2);
  // A full period is two flips; the flips are found to the 10 ms between samples.
  expect(Math.abs(2 * flipInterval(m, exp)! - runs.period!)).toBeLessThan(0.05);
  expect(Math.max(...Array.from(exp.qNorm, (n) => Math.abs(n - 1)))).toBeLessThan(1e-12);
  expect(Math.max(...Array.from(exp.energy, Math.abs))).toBeLessThan(1e-4);
});

test('each integrator strays as the page says', () => {
  const runs = simulate(m, DEFAULT_STATE);
  const last = runs.times.length - 1;
  const matrix = byName(runs, 'matrix-euler');
  expect(matrix.det[last]!).toBeGreaterThan(1.01);
  expect(Number.isNaN(matrix.qNorm[0]!)).toBe(true);
  const raw = byName(runs, 'quaternion-euler-unnormalized');
  // Its ‖q‖ grows until the state passes 1e12 and the run stops there (the page says when).
  expect(raw.divergedAt).not.toBeNull();
  expect(raw.qNorm[sampleAt(runs, raw.divergedAt!)]!).toBeGreaterThan(10);
  for (const name of ['quaternion-euler', 'exponential-map']) {
    const r = byName(runs, name);
    expect(r.divergedAt).toBeNull();
    expect(Math.abs(r.det[last]! - 1)).toBeLessThan(1e-12);
  }
  for (const r of runs.runs) expect(r.orientation.every(Number.isFinite)).toBe(true);
});

test('about the largest and the smallest axes the box wobbles but never flips', () => {
  for (const axis of ['largest', 'smallest'] as const) {
    const runs = simulate(m, { ...DEFAULT_STATE, axis, tilt: 5, dt: 5 });
    expect(byName(runs, 'exponential-map').flips).toEqual([]);
  }
});

test('the start has the asked speed, tilted by the asked angle off its axis', () => {
  for (const axis of ['largest', 'intermediate', 'smallest'] as const) {
    const w = startOmega(m, { axis, spin: 3, tilt: 10 });
    expect(Math.hypot(...w)).toBeCloseTo(3, 12);
    expect(Math.acos(w[AXIS_INDEX[axis]]! / 3) * (180 / Math.PI)).toBeCloseTo(10, 10);
  }
});

test('with gravity and the floor the boxes fall, bounce and come to rest on it, with no closed-form period', () => {
  const runs = simulate(m, { ...DEFAULT_STATE, ground: true, dt: 5 });
  expect(runs.period).toBeNull();
  const exp = byName(runs, 'exponential-map');
  expect(exp.flips).toEqual([]);
  const last = runs.times.length - 1;
  const y = exp.position[3 * last + 1]!;
  // Resting on a face: the centre one half-edge (0.25, 0.5 or 0.75 m) above the floor at −1.6 m.
  expect([0.25, 0.5, 0.75].some((h) => Math.abs(y - (-1.6 + h)) < 0.02)).toBe(true);
  expect(Math.min(...Array.from({ length: runs.times.length }, (_, k) => exp.position[3 * k + 1]!))).toBeGreaterThan(-1.6);
  // Kinetic and potential energy: lost in the bounces, never gained.
  expect(exp.energy[last]!).toBeLessThan(-0.1);
  expect(Math.max(...Array.from(exp.energy))).toBeLessThan(1e-3);
});

test('with the floor on, the energy (kinetic + m g y) falls at the impacts: the caption that says so is true', () => {
  const runs = simulate(m, { ...DEFAULT_STATE, ground: true });
  const exp = byName(runs, 'exponential-map');
  // Dropped onto the floor, the box bounces with restitution below 1 and slides with friction.
  expect(exp.energy[exp.energy.length - 1]!).toBeLessThan(-0.05);
  // Without the floor the same integrator keeps E to 1e-4 (the first test): the drop is the contacts'.
});

test('det R = 1 does not make a rotation: a shear has det 1 and is far from SO(3), which ‖RᵀR − I‖ shows', () => {
  const shear = [1, 0.5, 0, 0, 1, 0, 0, 0, 1];
  const d = m.mat3Defect(shear);
  expect(d.determinant).toBeCloseTo(1, 15);
  expect(d.orthogonality).toBeGreaterThan(0.4);
  // A run's plot shows both: the matrix integrator's orthogonality defect grows with its determinant's.
  const me = byName(simulate(m, DEFAULT_STATE), 'matrix-euler');
  expect(me.orthogonality[me.orthogonality.length - 1]!).toBeGreaterThan(1e-6);
});

test('a throw: the velocity is the drag’s displacement over its last 80 ms, and the run starts from it', () => {
  // A drag at 2 m/s along x and −1 m/s along y, sampled every 16 ms for 200 ms (only the last 80 ms count).
  const samples = Array.from({ length: 13 }, (_, i) => ({ t: 1000 + 16 * i, p: [i < 6 ? 0 : 2 * 0.016 * (i - 6), -0.016 * i, 0.5] }));
  const v = throwVelocity(samples);
  expect(v[0]).toBeCloseTo(2, 10);
  expect(v[1]).toBeCloseTo(-1, 10);
  expect(v[2]).toBe(0);
  expect(throwVelocity([])).toEqual([0, 0, 0]);
  expect(throwVelocity([{ t: 5, p: [1, 1, 1] }])).toEqual([0, 0, 0]);
  // Samples 100 ms apart (a slow frame per move): the last two give the velocity.
  expect(throwVelocity([{ t: 0, p: [0, 0, 0] }, { t: 100, p: [0.1, 0, 0] }, { t: 200, p: [0.3, 0, 0] }])[0]).toBeCloseTo(2, 12);
  // Thrown from (0, 2, 0) at 3 m/s along x with the floor on: 0.1 s later it is 0.3 m along and has fallen g t²/2.
  const runs = simulate(m, { ...DEFAULT_STATE, ground: true, dt: 1, launch: [0, 2, 0, 3, 0, 0] });
  const k = sampleAt(runs, 0.1);
  const p = runs.runs[3]!.position.subarray(3 * k, 3 * k + 3);
  expect(p[0]).toBeCloseTo(0.3, 6);
  expect(p[1]).toBeCloseTo(2 - (GRAVITY * 0.01) / 2, 2);
  expect(Array.from(runs.runs[3]!.position.subarray(0, 3))).toEqual([0, 2, 0]);
});
