// The elastic demo's simulations on the real math module: at the default stiffness and step explicit
// Euler blows up and starts over while the symplectic two hang the cloth; their energy falls (damping);
// the jelly lands; a run that blows up is counted and restarted, not drawn.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { CLOTH_N, advance, escaped, start, total } from './model';
import { DEFAULT_STATE } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('the default cloth: explicit Euler blows up and restarts, the symplectic two hang and lose energy', () => {
  const sims = start(m, DEFAULT_STATE);
  const e0 = sims.map(total);
  for (let f = 1; f <= 120; f++) advance(m, DEFAULT_STATE, sims, 1 / 60, f / 60);
  const [explicit, semi, verlet] = sims;
  expect(explicit!.blowUps).toBeGreaterThan(0);
  expect(escaped(explicit!.system.positions())).toBe(false);
  for (const [i, sim] of [semi!, verlet!].entries()) {
    expect(sim.blowUps).toBe(0);
    // 2 s of wall time in steps of 1 ms, the fractions carried from frame to frame: 2,000 steps (one may
    // still be owed to the rounding of 1/60).
    expect(Math.abs(sim.time - 2)).toBeLessThanOrEqual(0.001 + 1e-12);
    expect(total(sim)).toBeLessThan(e0[i + 1]!);
    const ys = Array.from({ length: CLOTH_N * CLOTH_N }, (_, k) => sim.system.positions()[3 * k + 1]!);
    expect(Math.min(...ys)).toBeLessThan(0.2);
  }
  for (const sim of sims) sim.system.free();
});

test('a soft cloth at a small step: explicit Euler lasts longer before it goes', () => {
  /** Simulated seconds until explicit Euler first blows up (at most 10 s of 60 Hz frames; Infinity if never). */
  const firstBlowUp = (state: typeof DEFAULT_STATE) => {
    const sims = start(m, state);
    let at = Number.POSITIVE_INFINITY;
    for (let f = 1; f <= 600 && at === Number.POSITIVE_INFINITY; f++) {
      advance(m, state, sims, 1 / 60, f / 60);
      if (sims[0]!.blowUps > 0) at = sims[0]!.lastBlowUp!;
    }
    for (const sim of sims) sim.system.free();
    return at;
  };
  const stiff = firstBlowUp(DEFAULT_STATE);
  const soft = firstBlowUp({ ...DEFAULT_STATE, stiffness: 50, dt: 0.25 });
  expect(stiff).toBeLessThan(1);
  expect(soft).toBeGreaterThan(stiff);
});

test('the jelly falls onto the ground and stays above it', () => {
  const s = { ...DEFAULT_STATE, body: 'jelly' as const };
  const sims = start(m, s);
  for (let f = 1; f <= 90; f++) advance(m, s, sims, 1 / 60, f / 60);
  for (const sim of sims.slice(1)) {
    const ys = Array.from({ length: sim.system.pointCount }, (_, k) => sim.system.positions()[3 * k + 1]!);
    expect(Math.min(...ys)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...ys)).toBeLessThan(0.8);
  }
  for (const sim of sims) sim.system.free();
});

test('the point nearest a place is the one a pointer picks', () => {
  const [sim] = start(m, DEFAULT_STATE);
  const p = sim!.system.positions();
  const k = 37;
  expect(sim!.system.nearest([p[3 * k]! + 1e-4, p[3 * k + 1]!, p[3 * k + 2]!])).toBe(k);
  sim!.system.free();
});

test("the page's ω bound is Gershgorin's √(2 · max Σk / m), the factor 2 included", () => {
  const [sim] = start(m, DEFAULT_STATE);
  const sys = sim!.system;
  const k = [DEFAULT_STATE.stiffness, 0.5 * DEFAULT_STATE.stiffness, 0.1 * DEFAULT_STATE.stiffness];
  const pairs = sys.springs();
  const kinds = sys.springKinds();
  const total = new Float64Array(sys.pointCount);
  for (let i = 0; i < kinds.length; i++) {
    const ki = k[kinds[i]!]!;
    for (const end of [pairs[2 * i]!, pairs[2 * i + 1]!]) total[end] = total[end]! + ki;
  }
  const bound = Math.sqrt((2 * Math.max(...total)) / sys.pointMass());
  expect(sys.frequencyBound()).toBeCloseTo(bound, 9);
  // Without the 2 a student's estimate would be √2 too small.
  expect(sys.frequencyBound() / Math.sqrt(Math.max(...total) / sys.pointMass())).toBeCloseTo(Math.SQRT2, 12);
  sys.free();
});
