// The Euler-troubles demo's state (slide 12): which trouble, t, and each part's angles in degrees.

import { choice, num, numbers, readParams, triple, writeParams, type Schema } from '../../app/params';

export type Part = 'wrap' | 'twins' | 'lock';

export interface EulerTroublesState {
  part: Part;
  /** Interpolation parameter in [0, 1]. */
  t: number;
  /** The two yaw angles of the wrap-around example (170° → −170°). */
  wrap: number[];
  /** The triple whose twin (the other triple of the same rotation) is shown. */
  twin: [number, number, number];
  /** The end of the gimbal-lock interpolation from (0, 0, 0) (`end=`). */
  lockEnd: [number, number, number];
}

export const SCHEMA: Schema<EulerTroublesState> = {
  part: choice<Part>(['wrap', 'twins', 'lock'], 'wrap'),
  t: num(0.5, 0, 1, 4),
  wrap: numbers([170, -170], -180, 180),
  twin: triple([30, 40, -20], -180, 180),
  lockEnd: triple([90, -90, -90], -180, 180).at('end'),
};

export const DEFAULT_STATE: EulerTroublesState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): EulerTroublesState => readParams(SCHEMA, p, invalid);
export const writeState = (s: EulerTroublesState): Record<string, string> => writeParams(SCHEMA, s);
