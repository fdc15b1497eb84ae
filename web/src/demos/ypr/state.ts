// The yaw/pitch/roll demo's state (slides 10–11): the angles, how many of the three turns are applied,
// about moving or fixed axes, and whether the sliders use the aviation convention.

import { choice, flag, int, readParams, triple, writeParams, type Schema } from '../../app/params';

export type Order = 'moving' | 'fixed';

export interface YprState {
  /** Yaw, pitch, roll in degrees (the lecture's convention). */
  ypr: [number, number, number];
  /** How many of the three rotations are applied, 0–3. */
  step: number;
  /** Composed about the moving (body) axes or the fixed (world) axes. */
  order: Order;
  /** Sliders in the aviation convention of slide 10's caption. */
  aviation: boolean;
}

export const SCHEMA: Schema<YprState> = {
  ypr: triple([40, -25, 30], -180, 180),
  step: int(3, 0, 3),
  order: choice<Order>(['moving', 'fixed'], 'moving'),
  aviation: flag(false),
};

export const DEFAULT_STATE: YprState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): YprState => readParams(SCHEMA, p, invalid);
export const writeState = (s: YprState): Record<string, string> => writeParams(SCHEMA, s);
