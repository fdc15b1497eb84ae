// The rigid-body demo's state (slides 2, 13–18): the box's start (about which principal axis it spins, how
// fast, tilted how far off it), the time step every integrator takes, and the moment shown. The run itself
// is not state: it is recomputed from these, the same every time (no randomness).

import { choice, flag, num, numberChoice, numbers, readParams, writeParams, type Schema } from '../../app/params';

/** The principal axis the spin starts about: x has the largest moment, y the intermediate, z the smallest. */
export type SpinAxis = 'largest' | 'intermediate' | 'smallest';
/** Time steps on offer, milliseconds (each a divisor or a multiple of the 10 ms between samples). */
export const STEPS_MS = [1, 2, 5, 10, 20, 50] as const;
/** Seconds simulated. */
export const DURATION = 20;

export interface RigidState {
  axis: SpinAxis;
  /** |ω| at the start, rad/s. */
  spin: number;
  /** How far ω starts off the axis, degrees (split between the other two axes). */
  tilt: number;
  /** The time step, milliseconds. */
  dt: number;
  /** The moment shown, seconds. */
  time: number;
  /** Gravity and a floor: the boxes fall, bounce and come to rest (no longer torque-free). */
  ground: boolean;
  /** Where the run starts and how fast the box moves then: `[x, y, z, vx, vy, vz]` (m, m/s), set by a throw (`throw=`). */
  launch: number[];
}

const SCHEMA: Schema<RigidState> = {
  axis: choice<SpinAxis>(['largest', 'intermediate', 'smallest'], 'intermediate'),
  spin: num(4, 0.5, 10, 2),
  tilt: num(5, 0, 30, 2),
  dt: numberChoice(STEPS_MS, 10),
  time: num(0, 0, DURATION, 2).at('t'),
  ground: flag(false),
  launch: numbers([0, 0, 0, 0, 0, 0], -100, 100, 3).at('throw'),
};

export const DEFAULT_STATE: RigidState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): RigidState => readParams(SCHEMA, p, invalid);
export const writeState = (s: RigidState): Record<string, string> => writeParams(SCHEMA, s);
