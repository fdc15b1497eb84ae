// The Hermite demo's state: slide 4's ease-in `p0, v0, p1, u0, u1` and the current `u`; slide 5's general
// Hermite curve `x0, v0, v1, x1` (the same curve as a Bézier curve) and the `u` its formula is read at.

import { num, numbers, readParams, writeParams, type Schema } from '../../app/params';

export interface HermiteState {
  /** Slide 4's ease-in: from `p0` with velocity `v0` at `u0` to rest at `p1` at `u1` (`u1 > u0`). */
  p0: number;
  v0: number;
  p1: number;
  u0: number;
  u1: number;
  /** The parameter shown. `ease=p0,v0,p1,u0,u1,u` in the URL. */
  u: number;
  /** Slide 5's general curve on [0, 1]: from `x0` with velocity `gv0` to `x1` with velocity `gv1` (`gen=x0,gv0,gv1,x1`). */
  x0: number;
  gv0: number;
  gv1: number;
  x1: number;
  /** Where on [0, 1] the general curve's formula is evaluated (`gu=`). */
  gu: number;
}

const DEFAULT_EASE = [-2, 3, 2, 0.5, 3, 1.5] as const;
const DEFAULT_GEN = [0, 4, -2, 1] as const;
const SCHEMA: Schema<{ ease: number[]; gen: number[]; gu: number }> = {
  ease: numbers([...DEFAULT_EASE], -10, 10, 3),
  gen: numbers([...DEFAULT_GEN], -20, 20, 3),
  gu: num(0.5, 0, 1, 3),
};

function named(e: readonly number[], g: readonly number[], gu: number): HermiteState {
  return { p0: e[0]!, v0: e[1]!, p1: e[2]!, u0: e[3]!, u1: e[4]!, u: e[5]!, x0: g[0]!, gv0: g[1]!, gv1: g[2]!, x1: g[3]!, gu };
}

/** The state in the URL; an empty interval (`u1 <= u0`) is refused as a whole, with `ease` reported. */
export function readState(p: URLSearchParams, invalid: string[]): HermiteState {
  const all = readParams(SCHEMA, p, invalid);
  const e = all.ease;
  if (!((e[4] ?? 0) > (e[3] ?? 0))) {
    invalid.push('ease');
    return named(DEFAULT_EASE, all.gen, all.gu);
  }
  return named(e, all.gen, all.gu);
}

export const writeState = (s: HermiteState): Record<string, string> =>
  writeParams(SCHEMA, { ease: [s.p0, s.v0, s.p1, s.u0, s.u1, s.u], gen: [s.x0, s.gv0, s.gv1, s.x1], gu: s.gu });

export const DEFAULT_STATE: HermiteState = readState(new URLSearchParams(), []);
