// The Hermite demo's state: slide 4's ease-in `p0, v0, p1, u0, u1` and the current `u`.

import { numbers, readParams, writeParams, type Schema } from '../../app/params';

export interface HermiteState {
  /** `[p0, v0, p1, u0, u1, u]` (`ease=` in the URL); `u1 > u0`. */
  ease: [number, number, number, number, number, number];
}

const DEFAULT_EASE: HermiteState['ease'] = [-2, 3, 2, 0.5, 3, 1.5];
const SCHEMA: Schema<{ ease: number[] }> = { ease: numbers(DEFAULT_EASE, -10, 10, 3) };

export const DEFAULT_STATE: HermiteState = { ease: [...DEFAULT_EASE] };

/** The state in the URL; an empty interval (`u1 <= u0`) is refused as a whole, with `ease` reported. */
export function readState(p: URLSearchParams, invalid: string[]): HermiteState {
  const e = readParams(SCHEMA, p, invalid).ease;
  if (!((e[4] ?? 0) > (e[3] ?? 0))) {
    invalid.push('ease');
    return { ease: [...DEFAULT_EASE] };
  }
  return { ease: [e[0]!, e[1]!, e[2]!, e[3]!, e[4]!, e[5]!] };
}

export const writeState = (s: HermiteState): Record<string, string> => writeParams(SCHEMA, s);
