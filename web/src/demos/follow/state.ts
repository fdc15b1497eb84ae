// The follow demo's state (slides 6–7): the target's path (or one drawn by hand), α, the frame rate,
// whether α comes from a time constant, and the time shown.

import { choice, flag, num, numberChoice, readParams, writeParams, formatParam, type Schema } from '../../app/params';

export type PathKind = 'circle' | 'eight' | 'stop' | 'drawn';

/** Seconds per lap of the target paths. */
export const DURATION = 8;
/** The frame rates offered (the URL accepts only these, so the select always shows the rate used). */
export const FRAME_RATES = [15, 30, 60, 120] as const;
/** At most this many points in a drawn path; each coordinate in [−POINT_LIMIT, POINT_LIMIT]. */
export const MAX_DRAWN_POINTS = 200;
export const POINT_LIMIT = 10;

export interface FollowState {
  path: PathKind;
  /** α of both filters, per frame. */
  alpha: number;
  /** Frames per second of the simulation. */
  fps: number;
  /** α from the time constant τ (`alphaFromTimeConstant`) instead of `alpha`. */
  tau: boolean;
  /** The time shown, seconds in [0, DURATION]. */
  time: number;
  /** The drawn path's points `[x, z]` (`pts=` in the URL, only with `path=drawn`). */
  drawn: [number, number][];
}

const SCHEMA: Schema<Omit<FollowState, 'drawn'>> = {
  path: choice<PathKind>(['circle', 'eight', 'stop', 'drawn'], 'stop'),
  alpha: num(0.08, 0.005, 0.95, 4),
  fps: numberChoice(FRAME_RATES, 60),
  tau: flag(false),
  time: num(3, 0, DURATION, 3),
};

function readDrawn(p: URLSearchParams, invalid: string[]): [number, number][] {
  const raw = p.get('pts');
  if (!raw) return [];
  const nums = raw.split(',').map(Number);
  const ok = nums.length % 2 === 0 && nums.length <= 2 * MAX_DRAWN_POINTS && nums.every((v) => Number.isFinite(v) && Math.abs(v) <= POINT_LIMIT);
  if (!ok) {
    invalid.push('pts');
    return [];
  }
  return Array.from({ length: nums.length / 2 }, (_, i) => [nums[2 * i]!, nums[2 * i + 1]!]);
}

/** The state in the URL; `path=drawn` without at least two points falls back to the circle. */
export function readState(p: URLSearchParams, invalid: string[]): FollowState {
  const s = { ...readParams(SCHEMA, p, invalid), drawn: readDrawn(p, invalid) };
  if (s.path === 'drawn' && s.drawn.length < 2) s.path = 'circle';
  return s;
}

export function writeState(s: FollowState): Record<string, string> {
  const { drawn, ...rest } = s;
  const out = writeParams(SCHEMA, rest);
  if (s.path === 'drawn') out.pts = drawn.map(([x, z]) => `${formatParam(x, 2)},${formatParam(z, 2)}`).join(',');
  return out;
}

export const DEFAULT_STATE: FollowState = readState(new URLSearchParams(), []);
