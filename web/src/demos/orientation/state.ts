// The orientation demo's state (slides 8–9): which part, and the camera's place and roll for "up".

import { choice, num, readParams, writeParams, type Schema } from '../../app/params';

export type Part = 'up' | 'avg';

export interface OrientationState {
  /** `up`: a camera's and a spaceship's "up" (slide 8); `avg`: slide 9's average of two rotations. */
  part: Part;
  /** The camera's azimuth around the target, degrees (`az=`). */
  azimuth: number;
  /** The camera's height (`h=`). */
  height: number;
  /** The tilt of the "up" vector, degrees (`roll=`). */
  upRoll: number;
  /** Where the spaceship is on its vertical loop, degrees from the bottom (`loop=`). */
  loop: number;
}

export const SCHEMA: Schema<OrientationState> = {
  part: choice<Part>(['up', 'avg'], 'avg'),
  azimuth: num(40, -180, 180, 2).at('az'),
  height: num(1.5, -3, 3, 2).at('h'),
  upRoll: num(0, -180, 180, 2).at('roll'),
  loop: num(150, -180, 180, 1),
};

export const DEFAULT_STATE: OrientationState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): OrientationState => readParams(SCHEMA, p, invalid);
export const writeState = (s: OrientationState): Record<string, string> => writeParams(SCHEMA, s);
