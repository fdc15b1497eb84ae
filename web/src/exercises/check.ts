// Scoring an answer against the truth: within the stated tolerance, or not. The distances are the math API's
// where they are rotations (q and −q as the exercise says) or angles (wrapped); the rest is plain subtraction.

import type { MathApi } from '../app/runtime';
import { DEG } from '../app/units';
import type { AnswerKind } from './types';

export interface Checked {
  /** 1 within the tolerance, 0 outside it. */
  score: 0 | 1;
  /** How far the answer is from the truth, in the answer's own measure (the largest component's error). */
  error: number;
}

/** The score of `answer` (numbers, or a choice's id) against `truth`. */
export function check(m: MathApi, kind: AnswerKind, answer: readonly number[] | string, truth: readonly number[] | string): Checked {
  if (kind.kind === 'choice') {
    const right = answer === truth;
    return { score: right ? 1 : 0, error: right ? 0 : 1 };
  }
  const a = answer as readonly number[], t = truth as readonly number[];
  if (a.length !== t.length || a.some((v) => !Number.isFinite(v))) return { score: 0, error: Number.POSITIVE_INFINITY };
  const largest = (d: number[]) => d.reduce((x, y) => Math.max(x, y), 0);
  let error: number;
  switch (kind.kind) {
    case 'angles':
      error = largest(a.map((v, i) => Math.abs(m.wrapAngle((v - t[i]!) * DEG)) / DEG));
      break;
    case 'orientation':
      // The angle of the rotation from the guess to the truth: q and −q are one orientation.
      error = m.rotationAngleBetween(a, t) / DEG;
      break;
    case 'quaternion': {
      const same = largest(a.map((v, i) => Math.abs(v - t[i]!)));
      // q and −q: one rotation, so the nearer sign counts where the exercise asks for a rotation.
      error = kind.sign === 'rotation' ? Math.min(same, largest(a.map((v, i) => Math.abs(v + t[i]!)))) : same;
      break;
    }
    default:
      error = largest(a.map((v, i) => Math.abs(v - t[i]!)));
  }
  return { score: error <= kind.tolerance ? 1 : 0, error };
}
