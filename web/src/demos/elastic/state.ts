// The elastic demo's state (slide 2): a cloth or a jelly cube, its springs' stiffness and damping, and the
// time step all three integrators take. The simulation runs live from its start (the same every time), so
// the moment is not in the link.

import { choice, num, numberChoice, readParams, writeParams, type Schema } from '../../app/params';

export type BodyKind = 'cloth' | 'jelly';
/** Time steps on offer, milliseconds. */
export const STEPS_MS = [0.25, 0.5, 1, 2, 4] as const;

export interface ElasticState {
  body: BodyKind;
  /** Structural stiffness (N/m); shear is half of it, bending a tenth. */
  stiffness: number;
  /** Damping along each spring, N·s/m. */
  damping: number;
  /** The time step, milliseconds. */
  dt: number;
}

const SCHEMA: Schema<ElasticState> = {
  body: choice<BodyKind>(['cloth', 'jelly'], 'cloth'),
  stiffness: num(400, 20, 5000, 0).at('k'),
  damping: num(0.01, 0, 0.05, 3),
  dt: numberChoice(STEPS_MS, 1),
};

export const DEFAULT_STATE: ElasticState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): ElasticState => readParams(SCHEMA, p, invalid);
export const writeState = (s: ElasticState): Record<string, string> => writeParams(SCHEMA, s);
