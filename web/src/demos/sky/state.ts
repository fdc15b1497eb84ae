// The sky demo's state (the outline's "inne: oświetlenie, chmury"): the hour of the day and how the light's
// keys are interpolated, and the clouds' noise, cover and wind. The clouds' own clock runs while the demo
// plays and starts at 0, so it is not in the link.

import { choice, int, num, numberChoice, readParams, writeParams, type Schema } from '../../app/params';

export type Interpolation = 'linear' | 'catmull-rom' | 'ease-in-out';
export const INTERPOLATIONS: readonly Interpolation[] = ['linear', 'catmull-rom', 'ease-in-out'];
/** Hours of the day a second of playing moves on. */
export const DAY_RATES = [0.25, 0.5, 1, 2] as const;

export interface SkyState {
  /** The hour of the day, 0 to 24. */
  hour: number;
  interpolation: Interpolation;
  /** Hours a second while playing. */
  rate: number;
  /** The fBm value below which there is no cloud (−1 overcast to 1 clear; the slider's range is the useful part). */
  threshold: number;
  /** The fBm's octaves, each `lacunarity` times finer and `gain` times weaker than the one before. */
  octaves: number;
  gain: number;
  lacunarity: number;
  /** The first octave's cell, m. */
  scale: number;
  /** The wind's speed (m/s) and the direction it blows towards (degrees from +x towards +z). */
  wind: number;
  windDir: number;
  /** Noise cells a second along the noise's third axis: how fast the clouds change shape. */
  evolution: number;
  seed: number;
}

const SCHEMA: Schema<SkyState> = {
  hour: num(7.5, 0, 24, 2),
  interpolation: choice<Interpolation>(INTERPOLATIONS, 'catmull-rom').at('interp'),
  rate: numberChoice(DAY_RATES, 0.5),
  threshold: num(0.05, -0.6, 0.6, 2),
  octaves: int(5, 1, 8),
  gain: num(0.5, 0.2, 0.8, 2),
  lacunarity: num(2, 1.5, 3, 2),
  scale: num(3, 1, 8, 1),
  wind: num(0.4, 0, 2, 2),
  windDir: num(15, 0, 360, 0).at('dir'),
  evolution: num(0.05, 0, 0.3, 2),
  seed: int(1, 0, 999),
};

export const DEFAULT_STATE: SkyState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): SkyState => readParams(SCHEMA, p, invalid);
export const writeState = (s: SkyState): Record<string, string> => writeParams(SCHEMA, s);
