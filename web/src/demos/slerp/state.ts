// The slerp demo's state: two yaw/pitch/roll triples in degrees, t, and which way slerp goes.

import { choice, num, readParams, triple, writeParams, type Schema } from '../../app/params';

export type Way = 'short' | 'slide';

export interface SlerpState {
  /** Start orientation: yaw, pitch, roll in degrees (`q0=` in the URL). */
  a: [number, number, number];
  /** End orientation: yaw, pitch, roll in degrees (`q1=`). */
  b: [number, number, number];
  /** Interpolation parameter in [0, 1]. */
  t: number;
  /** `short`: slerp by the shortest arc; `slide`: the slide's formula as printed (long way when q0·q1 < 0). */
  way: Way;
}

/** The URL parameters; the defaults are the renderer's reference image's (crates/anim-render/tests/slerp_scene.rs). */
export const SCHEMA: Schema<SlerpState> = {
  a: triple([-30, 0, 0], -180, 180).at('q0'),
  b: triple([120, -35, 60], -180, 180).at('q1'),
  t: num(0.5, 0, 1, 4),
  way: choice<Way>(['short', 'slide'], 'short'),
};

export const DEFAULT_STATE: SlerpState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): SlerpState => readParams(SCHEMA, p, invalid);
export const writeState = (s: SlerpState): Record<string, string> => writeParams(SCHEMA, s);
