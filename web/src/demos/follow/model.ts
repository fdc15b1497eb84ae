// What the follow demo computes from its state, every formula through the math API: the target's samples
// along its path, both cameras, and their lag behind the target after each frame.

import type { MathApi } from '../../app/runtime';
import { DURATION, type PathKind } from './state';

type FollowMath = Pick<MathApi, 'followTarget' | 'followSimulate' | 'followLagDistances'>;

export interface FollowRun {
  /** Frames simulated (`DURATION · rate`). */
  n: number;
  /** The target at each frame, `T_1 … T_n`, flat, 3 numbers each. */
  targets: Float64Array;
  /** The target at time 0, where both cameras start at rest. */
  start: Float64Array;
  /** Camera positions `c_0 … c_n` of slide 6's filter and of slide 7's, flat. */
  simple: Float64Array;
  predictive: Float64Array;
  /** `‖c_{i+1} − T_{i+1}‖` for each filter, `n` values. */
  lagSimple: Float64Array;
  lagPredictive: Float64Array;
}

/** Both filters on `path` (with the drawn points, `[x, z]` each) at `rate` frames per second. */
export function simulateFollow(m: FollowMath, o: { path: PathKind; drawn: readonly (readonly number[])[]; alpha: number; rate: number }): FollowRun {
  const n = Math.round(DURATION * o.rate);
  const drawn = o.path === 'drawn' ? o.drawn.flatMap((q) => [q[0] ?? 0, q[1] ?? 0]) : undefined;
  const targets = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) targets.set(m.followTarget(o.path, (i + 1) / o.rate, DURATION, drawn), 3 * i);
  const start = m.followTarget(o.path, 0, DURATION, drawn);
  const simple = m.followSimulate(start, targets, o.alpha, false);
  const predictive = m.followSimulate(start, targets, o.alpha, true);
  return {
    n, targets, start, simple, predictive,
    lagSimple: m.followLagDistances(simple, targets),
    lagPredictive: m.followLagDistances(predictive, targets),
  };
}

/** The target's displacement over frame `i` (towards frame `i + 1`; at the last frame, none). */
export function targetVelocity(run: FollowRun, i: number): number[] {
  const j = Math.min(run.n - 1, i + 1);
  return [0, 1, 2].map((k) => run.targets[3 * j + k]! - run.targets[3 * i + k]!);
}

/** The arithmetic mean (0 for no values). */
export function mean(v: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < v.length; i++) s += v[i]!;
  return s / Math.max(1, v.length);
}

/** The largest coordinate difference of two points on the drawing pad (a cheap "far enough apart" test). */
export function padDistance(a: readonly number[], b: readonly number[]): number {
  return Math.max(Math.abs((a[0] ?? 0) - (b[0] ?? 0)), Math.abs((a[1] ?? 0) - (b[1] ?? 0)));
}
