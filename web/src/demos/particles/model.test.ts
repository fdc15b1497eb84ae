// The particle demo's simulations on the real math module: the emitter fills to its rate × lifetime and
// loses nothing; a seed repeats a run and another does not; live parameters keep the run going while a new
// size starts over; the fluid settles; alignment orders the crowd.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { advance, apply, count, create, free, meanDensity, needsRestart, time, watched, type Sim } from './model';
import { DEFAULT_STATE, type ParticlesState } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function run(state: ParticlesState, seconds: number): Sim {
  const sim = create(m, state);
  for (let f = 0; f < Math.round(seconds * 60); f++) advance(sim, 1 / 60);
  return sim;
}

test('the smoke fills at its rate (capacity over the mean lifetime) in steps of 1/120 s, and loses nothing', () => {
  const sim = run(DEFAULT_STATE, 2);
  // 240 steps of the f32 step 1/120 s (which rounds up by 4e-10 s).
  expect(time(sim)).toBeCloseTo(2, 6);
  // 10,000 particles over a mean life of 4 s: 2,500 a second, none old enough to die within 2 s (3 s at least).
  expect(count(sim)).toBeGreaterThan(4950);
  expect(count(sim)).toBeLessThan(5050);
  if (sim.kind !== 'emitter') throw new Error('not an emitter');
  expect(sim.system.lost).toBe(0);
  const inst = sim.system.instances();
  expect(inst.length).toBe(8 * count(sim));
  for (const v of inst) expect(Number.isFinite(v)).toBe(true);
  free(sim);
});

test('the same seed repeats a run, another seed does not', () => {
  const a = run({ ...DEFAULT_STATE, preset: 'fountain' }, 1);
  const b = run({ ...DEFAULT_STATE, preset: 'fountain' }, 1);
  const c = run({ ...DEFAULT_STATE, preset: 'fountain', seed: 2 }, 1);
  if (a.kind !== 'emitter' || b.kind !== 'emitter' || c.kind !== 'emitter') throw new Error('not emitters');
  const [ia, ib, ic] = [Array.from(a.system.instances()), Array.from(b.system.instances()), Array.from(c.system.instances())];
  expect(ia).toEqual(ib);
  expect(ia).not.toEqual(ic);
  for (const s of [a, b, c]) free(s);
});

test('a live parameter keeps the run going; another size or seed starts over', () => {
  const sim = run(DEFAULT_STATE, 0.5);
  const t = time(sim);
  const windier = { ...DEFAULT_STATE, wind: 2 };
  expect(needsRestart(DEFAULT_STATE, windier)).toBe(false);
  apply(m, sim, windier);
  advance(sim, 1 / 60);
  expect(time(sim)).toBeGreaterThan(t);
  expect(needsRestart(DEFAULT_STATE, { ...DEFAULT_STATE, count: 1000 })).toBe(true);
  expect(needsRestart(DEFAULT_STATE, { ...DEFAULT_STATE, seed: 9 })).toBe(true);
  expect(needsRestart(DEFAULT_STATE, { ...DEFAULT_STATE, preset: 'crowd' })).toBe(true);
  free(sim);
});

test('denser smoke is thinner per particle', () => {
  const o = (n: number) => m.ParticleSystem.smokeOpacity(n);
  expect(o(1000)).toBeGreaterThan(o(10_000));
  expect(o(10_000)).toBeCloseTo(0.05, 7);
  expect(o(100_000)).toBeGreaterThan(0);
});

test('the fluid and the crowd advance by wall time through the one accumulator, at most four steps', () => {
  for (const preset of ['fluid', 'crowd'] as const) {
    const sim = create(m, { ...DEFAULT_STATE, preset });
    const dt = preset === 'fluid' ? 1 / 120 : 1 / 60;
    expect(advance(sim, dt / 2)).toBe(0);
    expect(advance(sim, dt / 2)).toBe(1);
    expect(advance(sim, 10)).toBe(4);
    free(sim);
  }
});

test('the dam break settles: its kinetic energy falls far below its peak, its density holds still below ρ₀', () => {
  const sim = create(m, { ...DEFAULT_STATE, preset: 'fluid' });
  let peak = 0;
  for (let f = 0; f < 600; f++) {
    advance(sim, 1 / 60);
    peak = Math.max(peak, watched(sim));
  }
  expect(watched(sim)).toBeLessThan(0.05 * peak);
  if (sim.kind !== 'fluid') throw new Error('not a fluid');
  // At rest the mean density holds still, below ρ₀ = 3: the near pressure always pushes apart, so the
  // rest state balances it with a negative P (k (ρ − ρ₀) < 0), the fluid's surface tension.
  const rho = meanDensity(sim);
  for (let f = 0; f < 60; f++) advance(sim, 1 / 60);
  expect(Math.abs(meanDensity(sim) / rho - 1)).toBeLessThan(0.01);
  expect(rho).toBeGreaterThan(1.5);
  expect(rho).toBeLessThan(3);
  free(sim);
});

test('alignment orders the crowd; without it the crowd stays disordered', () => {
  const calm = { ...DEFAULT_STATE, preset: 'crowd' as const, separation: 2, alignment: 6, cohesion: 0.5 };
  const ordered = run(calm, 15);
  const none = run({ ...calm, alignment: 0 }, 15);
  expect(watched(ordered)).toBeGreaterThan(watched(none) + 0.2);
  free(ordered);
  free(none);
});

test("the dam break's kinetic energy first rises from rest, then falls; the total only falls", () => {
  const sim = create(m, { ...DEFAULT_STATE, preset: 'fluid' });
  if (sim.kind !== 'fluid') throw new Error('not a fluid');
  const [k0, , e0] = Array.from(sim.fluid.energy());
  expect(k0).toBe(0);
  const kinetic: number[] = [];
  for (let f = 0; f < 600; f++) {
    advance(sim, 1 / 60);
    const [k, v, e] = Array.from(sim.fluid.energy());
    expect(e!).toBeCloseTo(k! + v!, 6);
    kinetic.push(k!);
  }
  const peak = Math.max(...kinetic);
  expect(kinetic.indexOf(peak)).toBeGreaterThan(5);
  expect(kinetic[kinetic.length - 1]!).toBeLessThan(0.2 * peak);
  expect(sim.fluid.energy()[2]!).toBeLessThan(e0!);
  free(sim);
});
