// The dynamics demo's state (slide 3): forward (torques in, motion out) or inverse (a motion in, the
// torques out, then fed forward again), a pendulum or a two-link arm, the start angles and torques of the
// forward run, the eased motion of the inverse one and its model error, and the moment shown.

import { choice, int, num, pair, readParams, writeParams, type Schema } from '../../app/params';

export type Mode = 'forward' | 'inverse';
/** How the inverse run's torques reach the arm: open loop, PD on top, or computed torque (anim-core's `Feedback`). */
export type FeedbackKind = 'none' | 'pd' | 'computed-torque';
/** Seconds a forward run lasts. */
export const FORWARD_SECONDS = 10;

export interface DynamicsState {
  mode: Mode;
  /** 1: a pendulum, 2: an arm. */
  links: number;
  /** Forward: start angles (degrees; joint 1 from +x, joint 2 relative to link 1). */
  start: [number, number];
  /** Forward: constant joint torques, N·m. */
  torque: [number, number];
  /** Inverse: the eased motion's start and end angles (degrees) and its length (s). */
  from: [number, number];
  to: [number, number];
  duration: number;
  /** Inverse: the model's masses are off by this many percent. */
  modelError: number;
  /** Inverse: the feedback that closes the loop (`fb=`). */
  feedback: FeedbackKind;
  /** The moment shown, s. */
  time: number;
}

const SCHEMA: Schema<DynamicsState> = {
  mode: choice<Mode>(['forward', 'inverse'], 'forward'),
  links: int(2, 1, 2),
  start: pair([0, 30], -180, 180).at('s'),
  torque: pair([0, 0], -20, 20).at('tau'),
  from: pair([-90, 0], -180, 180).at('f'),
  to: pair([30, 75], -180, 180).at('g'),
  duration: num(2, 0.5, 5, 2),
  modelError: num(0, -30, 30, 1).at('err'),
  feedback: choice<FeedbackKind>(['none', 'pd', 'computed-torque'], 'none').at('fb'),
  time: num(0, 0, FORWARD_SECONDS, 2).at('t'),
};

export const DEFAULT_STATE: DynamicsState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): DynamicsState => readParams(SCHEMA, p, invalid);
export const writeState = (s: DynamicsState): Record<string, string> => writeParams(SCHEMA, s);
