// The particle-systems demo's state (slide 2): which system — smoke, a fountain of sparks, a fluid, a crowd —
// its seed (the same seed, the same run), how many particles or agents, and each system's live parameters.
// The moment is not in the link: a run starts from its seed.

import { choice, int, num, numberChoice, readParams, writeParams, type Schema } from '../../app/params';

export type Preset = 'smoke' | 'fountain' | 'fluid' | 'crowd';
export const PRESETS: readonly Preset[] = ['smoke', 'fountain', 'fluid', 'crowd'];
/** How many particles an emitter keeps alive (its capacity; the rate fills it over a mean lifetime). */
export const COUNTS = [1000, 10_000, 30_000, 100_000] as const;
/** How many agents a crowd has. */
export const AGENTS = [100, 300, 1000, 3000] as const;

export interface ParticlesState {
  preset: Preset;
  /** The random generator's seed (PCG32): births, the fluid's jitter, the agents' start. */
  seed: number;
  count: number;
  /** Smoke: the wind's mean speed along +x (m/s) and the swirls' speed (m/s). */
  wind: number;
  turbulence: number;
  /** Fountain: the ground's restitution, and the attractor's strength above it (m³/s²; negative repels). */
  restitution: number;
  attractor: number;
  /** Fluid: linear viscosity σ (1/s) and the stiffness k (m/s²). */
  viscosity: number;
  stiffness: number;
  /** Crowd: how many agents and the three rules' weights. */
  agents: number;
  separation: number;
  alignment: number;
  cohesion: number;
}

const SCHEMA: Schema<ParticlesState> = {
  preset: choice<Preset>(PRESETS, 'smoke'),
  seed: int(1, 0, 999_999),
  count: numberChoice(COUNTS, 10_000),
  wind: num(0.5, 0, 3, 2),
  turbulence: num(0.55, 0, 1.5, 2),
  restitution: num(0.5, 0, 1, 2),
  attractor: num(0, -5, 5, 1),
  viscosity: num(0.5, 0, 3, 2),
  stiffness: num(60, 10, 200, 0),
  agents: numberChoice(AGENTS, 300),
  separation: num(6, 0, 15, 1),
  alignment: num(2, 0, 6, 1),
  cohesion: num(1, 0, 4, 1),
};

export const DEFAULT_STATE: ParticlesState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): ParticlesState => readParams(SCHEMA, p, invalid);
export const writeState = (s: ParticlesState): Record<string, string> => writeParams(SCHEMA, s);
