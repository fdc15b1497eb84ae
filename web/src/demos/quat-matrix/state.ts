// The quaternion ↔ matrix demo's state (slide 17): the rotation's axis (two angles) and angle, degrees.

import { num, numbers, readParams, writeParams, type Schema } from '../../app/params';

export interface QuatMatrixState {
  /** The axis as azimuth and elevation in degrees (`axis=`). */
  dir: number[];
  /** The rotation angle in degrees, in [0, 360]; near 180° the naive formula fails. */
  angle: number;
}

export const SCHEMA: Schema<QuatMatrixState> = {
  dir: numbers([35, 20], -180, 180).at('axis'),
  angle: num(179.9999, 0, 360, 6),
};

export const DEFAULT_STATE: QuatMatrixState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): QuatMatrixState => readParams(SCHEMA, p, invalid);
export const writeState = (s: QuatMatrixState): Record<string, string> => writeParams(SCHEMA, s);
