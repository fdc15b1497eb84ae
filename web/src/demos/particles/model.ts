// The particle-systems demo's simulations: one of anim-core's three kinds — an emitter (smoke, a fountain),
// a fluid, a flock — made from the state, its live parameters applied without a restart, advanced in fixed
// steps by wall time, and its watched number sampled for the plot. Every number comes from the bodies
// module's ParticleSystem, Fluid and Flock; this file only chooses their parameters.

import type { BodiesApi } from '../../app/runtime';
import type { ParticlesState } from './state';
import { freeOnThrow } from '../../app/owned';

type Api = Pick<BodiesApi, 'ParticleSystem' | 'Fluid' | 'Flock'>;
type Emitter = InstanceType<Api['ParticleSystem']>;
type FluidSim = ReturnType<Api['Fluid']['damBreak']>;
type FlockSim = InstanceType<Api['Flock']>;

export type Sim =
  | { kind: 'emitter'; preset: 'smoke' | 'fountain'; system: Emitter }
  | { kind: 'fluid'; preset: 'fluid'; fluid: FluidSim }
  | { kind: 'crowd'; preset: 'crowd'; flock: FlockSim };

/** The fluid: a block of 20 × 30 particles 3 cm apart in a 2 × 1.2 m box, stepped at 120 Hz. */
export const FLUID = { columns: 20, rows: 30, spacing: 0.03, dt: 1 / 120, width: 2, height: 1.2, restDensity: 3 } as const;
/** The crowd's box (half sizes, m) and its two obstacles (x, y, z, radius), stepped at 60 Hz. */
export const CROWD = { half: [3, 1.5, 3], obstacles: [0, 0, 0, 0.7, 1.8, -0.3, -1.2, 0.5], dt: 1 / 60 } as const;
/** The fountain's attractor: 1.6 m above the nozzle, softened over 0.15 m. */
export const ATTRACTOR = [0, 1.6, 0] as const;
/** Seconds of the watched number kept for the plot. */
export const HISTORY_SECONDS = 10;

export function create(m: Api, s: ParticlesState): Sim {
  if (s.preset === 'fluid') {
    return { kind: 'fluid', preset: 'fluid', fluid: m.Fluid.damBreak(FLUID.columns, FLUID.rows, FLUID.spacing, s.seed, fluidOptions(s), FLUID.dt) };
  }
  if (s.preset === 'crowd') {
    return { kind: 'crowd', preset: 'crowd', flock: new m.Flock(s.agents, s.seed, { ...crowdOptions(s), half: [...CROWD.half] }, CROWD.dt) };
  }
  const preset = s.preset;
  return freeOnThrow(new m.ParticleSystem(preset, s.count, s.seed), (system) => {
    const sim: Sim = { kind: 'emitter', preset, system };
    apply(m, sim, s);
    return sim;
  });
}

function fluidOptions(s: ParticlesState) {
  return { viscosity: [s.viscosity, s.viscosity], stiffness: s.stiffness, nearStiffness: 2.5 * s.stiffness };
}

function crowdOptions(s: ParticlesState) {
  return { separation: s.separation, alignment: s.alignment, cohesion: s.cohesion, obstacles: [...CROWD.obstacles] };
}

/** Applies the state's live parameters (those that need no restart) to `sim`. */
export function apply(m: Api, sim: Sim, s: ParticlesState): void {
  if (sim.kind === 'fluid') sim.fluid.setParams(fluidOptions(s));
  else if (sim.kind === 'crowd') sim.flock.setParams(crowdOptions(s));
  else if (sim.preset === 'smoke') {
    const a = m.ParticleSystem.smokeOpacity(s.count);
    sim.system.setForces({ wind: [s.wind, 0, 0], turbulence: s.turbulence });
    sim.system.setEmitter({ color: [0.55, 0.55, 0.6, a, 0.8, 0.8, 0.86, 0] });
  } else {
    sim.system.setGround({ restitution: s.restitution });
    sim.system.setForces({ attractors: s.attractor === 0 ? [] : [{ position: [...ATTRACTOR], strength: s.attractor, softening: 0.15 }] });
  }
}

/** Whether changing from `a` to `b` needs a new simulation (another system, seed or size). */
export function needsRestart(a: ParticlesState, b: ParticlesState): boolean {
  return a.preset !== b.preset || a.seed !== b.seed || a.count !== b.count || a.agents !== b.agents;
}

/**
 * Advances `sim` by `seconds` of wall time in its fixed steps (anim-core's one accumulator, at most 4 steps
 * a call: a slow frame falls behind rather than freezing the page); returns how many.
 */
export function advance(sim: Sim, seconds: number): number {
  if (sim.kind === 'emitter') return sim.system.advance(seconds);
  return sim.kind === 'fluid' ? sim.fluid.advance(seconds) : sim.flock.advance(seconds);
}

/** Exactly `steps` fixed steps. */
export function step(sim: Sim, steps = 1): void {
  if (sim.kind === 'emitter') sim.system.step(steps);
  else if (sim.kind === 'fluid') sim.fluid.step(steps);
  else sim.flock.step(steps);
}

export function time(sim: Sim): number {
  return sim.kind === 'emitter' ? sim.system.time : sim.kind === 'fluid' ? sim.fluid.time : sim.flock.time;
}

export function count(sim: Sim): number {
  return sim.kind === 'emitter' ? sim.system.count : sim.kind === 'fluid' ? sim.fluid.count : sim.flock.count;
}

/** The one number the plot follows: particles alive, the fluid's kinetic energy (J/kg), the crowd's polarization. */
export function watched(sim: Sim): number {
  if (sim.kind === 'emitter') return sim.system.count;
  if (sim.kind === 'fluid') return sim.fluid.energy()[0]!;
  return sim.flock.polarization();
}

/** Mean density of the fluid's particles in the last step (its target is FLUID.restDensity). */
export function meanDensity(sim: Extract<Sim, { kind: 'fluid' }>): number {
  return sim.fluid.meanDensity();
}

export function free(sim: Sim): void {
  if (sim.kind === 'emitter') sim.system.free();
  else if (sim.kind === 'fluid') sim.fluid.free();
  else sim.flock.free();
}
