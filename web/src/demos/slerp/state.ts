// The slerp demo's state: two yaw/pitch/roll triples in degrees and t; read from and written to the URL.

import { formatParam, readNumber, readNumbers } from '../../app/params';

export interface SlerpState {
  /** Start orientation: yaw, pitch, roll in degrees. */
  a: [number, number, number];
  /** End orientation: yaw, pitch, roll in degrees. */
  b: [number, number, number];
  /** Interpolation parameter in [0, 1]. */
  t: number;
}

/** The defaults; the renderer's reference image (crates/anim-render/tests/slerp_scene.rs) uses the same. */
export const DEFAULT_STATE: SlerpState = { a: [-30, 0, 0], b: [120, -35, 60], t: 0.5 };

const triple = (v: number[]): [number, number, number] => [v[0] ?? 0, v[1] ?? 0, v[2] ?? 0];

export function readState(p: URLSearchParams, invalid: string[]): SlerpState {
  return {
    a: triple(readNumbers(p, 'q0', DEFAULT_STATE.a, -180, 180, invalid)),
    b: triple(readNumbers(p, 'q1', DEFAULT_STATE.b, -180, 180, invalid)),
    t: readNumber(p, 't', DEFAULT_STATE.t, 0, 1, invalid),
  };
}

export function writeState(s: SlerpState): Record<string, string> {
  const list = (v: readonly number[]) => v.map((x) => formatParam(x, 2)).join(',');
  return { q0: list(s.a), q1: list(s.b), t: formatParam(s.t, 4) };
}
