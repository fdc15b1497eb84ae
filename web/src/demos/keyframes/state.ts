// The keyframe demo's state in the URL: the whole animation (its JSON, `anim=`) and the time shown.
// The animation itself, its JSON form and its checks are in model.ts.

import { num, readParams, writeParams, type Schema } from '../../app/params';
import { DEFAULT_ANIMATION, exportable, fromJson, type Animation } from './model';

export interface KeyframesState {
  anim: Animation;
  /** The time shown, seconds in [0, anim.duration]. */
  time: number;
}

const timeParam = (duration: number): Schema<{ time: number }> => ({ time: num(1, 0, duration, 3) });

/** The state in the URL; an `anim` that does not parse gives the default animation, reported. */
export function readState(p: URLSearchParams, invalid: string[]): KeyframesState {
  let anim: Animation = structuredClone(DEFAULT_ANIMATION);
  const raw = p.get('anim');
  if (raw) {
    try {
      anim = fromJson(raw);
    } catch {
      invalid.push('anim');
    }
  }
  return { anim, time: readParams(timeParam(anim.duration), p, invalid).time };
}

/** The URL parameters, the animation as compact JSON (the same fields as the export). */
export function writeState(s: KeyframesState): Record<string, string> {
  return {
    ...writeParams(timeParam(s.anim.duration), { time: s.time }),
    anim: JSON.stringify(exportable(s.anim)),
  };
}
