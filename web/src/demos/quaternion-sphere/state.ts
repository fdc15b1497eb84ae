// The quaternion-sphere demo's state: two quaternions (kept with their sign: q and −q are one rotation but two
// points of S³), α, slerp's way, the pole of the projection, the slices shown, and the multiplier p.

import { choice, flag, num, numbers, readParams, writeParams, type Schema } from '../../app/params';

export type Way = 'short' | 'given';
/** The poles the projection may be seen from. */
export const POLES = ['-1', '-i', '-j', '-k'] as const;
export type Pole = (typeof POLES)[number];
/** Multiplication by p: off, from the left (p·q), from the right (q·p). */
export type Side = 'off' | 'left' | 'right';

export interface SphereState {
  /** q₁ as `[w, x, y, z]` (normalised where used). */
  q1: number[];
  /** q₂ as `[w, x, y, z]`. */
  q2: number[];
  /** α in [0, 1]. */
  t: number;
  /** `short`: slerp to q₂ or −q₂, whichever is nearer; `given`: the slide's formula with q₂ as it is. */
  way: Way;
  pole: Pole;
  /** The slices shown: the great 2-spheres of (1, i, j), (1, i, k), (1, j, k) and (i, j, k). */
  ij: boolean;
  ik: boolean;
  jk: boolean;
  ijk: boolean;
  /** The points of slide 18 at α = 1/3. */
  third: boolean;
  /** The multiplier p, `[w, x, y, z]`. */
  p: number[];
  side: Side;
  /** How far the whole sphere has moved: by p^β (β in [0, 1]). */
  beta: number;
}

/** Slide 18's example: from 1 to i, seen from −k, where the slice of 1, i, j is the unit sphere. */
export const SCHEMA: Schema<SphereState> = {
  q1: numbers([1, 0, 0, 0], -1, 1, 6),
  q2: numbers([0, 1, 0, 0], -1, 1, 6),
  t: num(0.5, 0, 1, 4),
  way: choice<Way>(['short', 'given'], 'short'),
  pole: choice<Pole>(POLES, '-k'),
  ij: flag(true),
  ik: flag(false),
  jk: flag(false),
  ijk: flag(false),
  third: flag(true),
  p: numbers([Math.SQRT1_2, 0, Math.SQRT1_2, 0], -1, 1, 6),
  side: choice<Side>(['off', 'left', 'right'], 'off'),
  beta: num(1, 0, 1, 3),
};

export const DEFAULT_STATE: SphereState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): SphereState => readParams(SCHEMA, p, invalid);
export const writeState = (s: SphereState): Record<string, string> => writeParams(SCHEMA, s);

/** The pole as a quaternion `[w, x, y, z]`. */
export function poleOf(pole: Pole): number[] {
  return { '-1': [-1, 0, 0, 0], '-i': [0, -1, 0, 0], '-j': [0, 0, -1, 0], '-k': [0, 0, 0, -1] }[pole];
}
