// The slerp demo's state: two yaw/pitch/roll triples in degrees, t, and which way slerp goes.

import { formatParam, readNumber, readNumbers } from '../../app/params';

export type Way = 'short' | 'slide';

export interface SlerpState {
  /** Start orientation: yaw, pitch, roll in degrees. */
  a: [number, number, number];
  /** End orientation: yaw, pitch, roll in degrees. */
  b: [number, number, number];
  /** Interpolation parameter in [0, 1]. */
  t: number;
  /** `short`: slerp by the shortest arc; `slide`: the slide's formula as printed (long way when q0·q1 < 0). */
  way: Way;
}

/** The defaults; the renderer's reference image (crates/anim-render/tests/slerp_scene.rs) uses the same. */
export const DEFAULT_STATE: SlerpState = { a: [-30, 0, 0], b: [120, -35, 60], t: 0.5, way: 'short' };

const triple = (v: number[]): [number, number, number] => [v[0] ?? 0, v[1] ?? 0, v[2] ?? 0];

export function readState(p: URLSearchParams, invalid: string[]): SlerpState {
  const way = p.get('way');
  if (way !== null && way !== 'short' && way !== 'slide') invalid.push('way');
  return {
    a: triple(readNumbers(p, 'q0', DEFAULT_STATE.a, -180, 180, invalid)),
    b: triple(readNumbers(p, 'q1', DEFAULT_STATE.b, -180, 180, invalid)),
    t: readNumber(p, 't', DEFAULT_STATE.t, 0, 1, invalid),
    way: way === 'slide' ? 'slide' : 'short',
  };
}

export function writeState(s: SlerpState): Record<string, string> {
  const list = (v: readonly number[]) => v.map((x) => formatParam(x, 2)).join(',');
  return { q0: list(s.a), q1: list(s.b), t: formatParam(s.t, 4), way: s.way };
}
