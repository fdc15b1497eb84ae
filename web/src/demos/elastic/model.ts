// The elastic demo's simulations: the same body, material and step for each of the three integrators,
// advanced live. A run that blows up (anim-core refuses the step) starts over from its start, and the page
// says so. Every number comes from anim-core's MassSpring; this file only keeps the three side by side.

import type { BodiesApi } from '../../app/runtime';
import type { ElasticState } from './state';

export type IntegratorName = 'explicit-euler' | 'semi-implicit-euler' | 'verlet';
export const INTEGRATORS: readonly IntegratorName[] = ['explicit-euler', 'semi-implicit-euler', 'verlet'];
/** The cloth: 16 × 16 points, 1 m, 0.5 kg, starting flat 1 m up. The jelly: 5³ points, 0.5 m, 1 kg. */
export const CLOTH_N = 16;
export const JELLY_N = 5;
/** The most steps one frame takes (a slow frame falls behind rather than freezing the page). */
export const MAX_STEPS_PER_FRAME = 400;
/** Seconds of energy kept for the plot. */
export const HISTORY_SECONDS = 10;
/**
 * Metres from the origin past which a run counts as blown up for the page (anim-core refuses a step only at
 * 1e6 m; long before that the body fills the view): the scene is a few metres across.
 */
export const ESCAPE = 20;

type System = ReturnType<BodiesApi['MassSpring']['cloth']>;

export interface Sim {
  integrator: IntegratorName;
  system: System;
  /** Simulated seconds since the last (re)start. */
  time: number;
  /** How many times it blew up and started over, and when it last did (its time then). */
  blowUps: number;
  lastBlowUp: number | null;
  /** Total energy samples (t, E) over the last HISTORY_SECONDS of the page's clock. */
  history: { t: number; e: number }[];
}

/** The material options of the state: one stiffness, which anim-core shares out (shear half, bending a tenth). */
export function options(s: ElasticState): { stiffness: number; damping: number; ground: number } {
  return { stiffness: s.stiffness, damping: s.damping, ground: s.body === 'cloth' ? -1.2 : 0 };
}

export function create(m: BodiesApi, s: ElasticState, integrator: IntegratorName): System {
  return s.body === 'cloth'
    ? m.MassSpring.cloth(CLOTH_N, 1, 0.5, 1, integrator, options(s))
    : m.MassSpring.jelly(JELLY_N, 0.5, 1, 0.8, integrator, options(s));
}

export function start(m: BodiesApi, s: ElasticState): Sim[] {
  return INTEGRATORS.map((integrator) => {
    const sim: Sim = { integrator, system: create(m, s, integrator), time: 0, blowUps: 0, lastBlowUp: null, history: [] };
    sim.history.push({ t: 0, e: total(sim) });
    return sim;
  });
}

export function total(sim: Sim): number {
  const [k, sp, g] = sim.system.energy();
  return k! + sp! + g!;
}

/**
 * Advances every simulation by `seconds` of wall time in steps of the state's `dt` (anim-core's one
 * accumulator, at most MAX_STEPS_PER_FRAME); one that blows up starts over (from the same start) and counts
 * it. `clock` is the page's time for the energy history.
 */
export function advance(m: BodiesApi, s: ElasticState, sims: Sim[], seconds: number, clock: number): void {
  const dt = s.dt / 1000;
  for (const sim of sims) {
    const r = sim.system.advance(seconds, dt, MAX_STEPS_PER_FRAME);
    sim.time += r.steps * dt;
    if (r.diverged || escaped(sim.system.positions())) {
      sim.blowUps++;
      sim.lastBlowUp = sim.time;
      sim.system.free();
      sim.system = create(m, s, sim.integrator);
      sim.time = 0;
    }
    sim.history.push({ t: clock, e: total(sim) });
    while (sim.history.length && sim.history[0]!.t < clock - HISTORY_SECONDS) sim.history.shift();
  }
}

/** Whether any coordinate is beyond ESCAPE (a blow-up on its way). */
export function escaped(positions: Float32Array): boolean {
  for (const c of positions) if (c > ESCAPE || c < -ESCAPE) return true;
  return false;
}

/** The free corners of a cloth (the far edge's), the handles a student drags. */
export function clothHandles(): number[] {
  return [CLOTH_N * (CLOTH_N - 1), CLOTH_N * CLOTH_N - 1];
}
