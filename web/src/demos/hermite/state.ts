// The Hermite demo's state: slide 4's ease-in `p0, v0, p1, u0, u1` and the current `u`; slide 5's general
// Hermite curve `x0, v0, v1, x1` (the same curve as a Bézier curve) and the `u` its formula is read at.

import { num, numbers, readParams, writeParams, type Schema } from '../../app/params';

export interface HermiteState {
  /** `[p0, v0, p1, u0, u1, u]` (`ease=` in the URL); `u1 > u0`. */
  ease: [number, number, number, number, number, number];
  /** Slide 5's general curve on [0, 1]: `[x0, v0, v1, x1]` (`gen=`). */
  gen: [number, number, number, number];
  /** Where on [0, 1] the general curve's formula is evaluated (`gu=`). */
  gu: number;
}

const DEFAULT_EASE: HermiteState['ease'] = [-2, 3, 2, 0.5, 3, 1.5];
const DEFAULT_GEN: HermiteState['gen'] = [0, 4, -2, 1];
const SCHEMA: Schema<{ ease: number[]; gen: number[]; gu: number }> = {
  ease: numbers(DEFAULT_EASE, -10, 10, 3),
  gen: numbers(DEFAULT_GEN, -20, 20, 3),
  gu: num(0.5, 0, 1, 3),
};

/** The state in the URL; an empty interval (`u1 <= u0`) is refused as a whole, with `ease` reported. */
export function readState(p: URLSearchParams, invalid: string[]): HermiteState {
  const all = readParams(SCHEMA, p, invalid);
  const e = all.ease, g = all.gen;
  const gen: HermiteState['gen'] = [g[0]!, g[1]!, g[2]!, g[3]!];
  if (!((e[4] ?? 0) > (e[3] ?? 0))) {
    invalid.push('ease');
    return { ease: [...DEFAULT_EASE], gen, gu: all.gu };
  }
  return { ease: [e[0]!, e[1]!, e[2]!, e[3]!, e[4]!, e[5]!], gen, gu: all.gu };
}

export const writeState = (s: HermiteState): Record<string, string> => writeParams(SCHEMA, s);

export const DEFAULT_STATE: HermiteState = readState(new URLSearchParams(), []);
