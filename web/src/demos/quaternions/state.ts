// The quaternion demo's state (slides 13–16): the calculator's a and b, the rotated vector's axis and
// angle, whether −q is used, and which exercise of slide 15 is shown.

import { flag, int, num, numbers, readParams, writeParams, type Schema } from '../../app/params';
import { EXERCISES, PRESETS } from './model';

export interface QuaternionsState {
  /** `[q0, q1, q2, q3]` of a (the slide's q_α by default). */
  a: number[];
  /** `[q0, q1, q2, q3]` of b (q_β by default). */
  b: number[];
  /** The rotation axis u, any non-zero length. */
  axis: number[];
  /** The rotation angle θ, degrees. */
  angle: number;
  /** Rotate with −q instead of q (`neg=`). */
  negate: boolean;
  /** Index of the exercise shown (`ex=`). */
  exercise: number;
}

export const SCHEMA: Schema<QuaternionsState> = {
  a: numbers(PRESETS.q_α!, -1e6, 1e6, 6),
  b: numbers(PRESETS.q_β!, -1e6, 1e6, 6),
  axis: numbers([0, 1, 0], -1e3, 1e3, 4),
  angle: num(90, -360, 360, 2),
  negate: flag(false).at('neg'),
  exercise: int(4, 0, EXERCISES.length - 1).at('ex'),
};

export const DEFAULT_STATE: QuaternionsState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): QuaternionsState => readParams(SCHEMA, p, invalid);
export const writeState = (s: QuaternionsState): Record<string, string> => writeParams(SCHEMA, s);
