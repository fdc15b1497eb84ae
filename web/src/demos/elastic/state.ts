// The elastic demo's state (slide 2): a cloth or a jelly cube, its springs' stiffness and damping, and the
// time step all three integrators take. The simulation runs live from its start (the same every time), so
// the moment is not in the link.

import { choice, flag, num, numberChoice, readParams, triple, writeParams, type Schema } from '../../app/params';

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
  /** A dragged cloth corner stays held where the pointer lets it go (`hold=1`); else it is thrown, at the
   * pointer's velocity then. */
  hold: boolean;
  /** The keyboard's throw: the velocity (m/s) the free corners are let go with (`fling=`). */
  fling: [number, number, number];
}

const SCHEMA: Schema<ElasticState> = {
  body: choice<BodyKind>(['cloth', 'jelly'], 'cloth'),
  stiffness: num(400, 20, 5000, 0).at('k'),
  damping: num(0.01, 0, 0.05, 3),
  dt: numberChoice(STEPS_MS, 1),
  hold: flag(false),
  fling: triple([0, 2, 3], -10, 10, 2),
};

export const DEFAULT_STATE: ElasticState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): ElasticState => readParams(SCHEMA, p, invalid);
export const writeState = (s: ElasticState): Record<string, string> => writeParams(SCHEMA, s);
