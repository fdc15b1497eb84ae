// The sky demo's numbers, all from anim-core's `Sky` (the bodies module): the options it is made with from
// the state, the layout of what `light()` and `keys()` return, the day's curves for the plot, and the
// village the light falls on (where the houses and trees stand: layout, not mathematics).

import type { BodiesApi } from '../../app/runtime';
import { DEG } from '../../app/units';
import type { SkyState } from './state';

export type SkyObject = InstanceType<BodiesApi['Sky']>;

/** The ground's half-width (m) and the grid of the clouds and the ground, cells a side. */
export const EXTENT = 6;
export const GRID = 40;
/** Offsets in one light of `light()` / `lightAt()` (anim-wasm's `Sky.light`). */
export const LIGHT = { floats: 15, position: 0, direction: 3, color: 6, intensity: 9, raw: 10, sky: 11, elevation: 14 } as const;
/** Offsets in one key of `keys()`. */
export const KEY = { floats: 10, hour: 0, azimuth: 1, elevation: 2, color: 3, intensity: 6, sky: 7 } as const;
/** Samples of the day's curves: every 6 minutes. */
export const CURVE_SAMPLES = 241;
/** Samples of the octave profile along the line z = 0. */
export const PROFILE_SAMPLES = 241;

/** The cloud options of `state` (the wind as a speed and the direction it blows towards). */
export function cloudOptions(s: SkyState): Parameters<SkyObject['setClouds']>[0] {
  return {
    seed: s.seed, octaves: s.octaves, gain: s.gain, lacunarity: s.lacunarity, scale: s.scale, threshold: s.threshold,
    evolution: s.evolution, windSpeed: s.wind, windDirection: s.windDir * DEG,
  };
}

export function createSky(m: BodiesApi, s: SkyState): SkyObject {
  return new m.Sky({ interpolation: s.interpolation, extent: EXTENT, grid: GRID, ...cloudOptions(s) });
}

export interface DayCurves {
  hours: number[];
  intensity: number[];
  raw: number[];
  r: number[];
  g: number[];
  b: number[];
}

/** The light over the whole day, for the plot: one `lightAt` call. */
export function dayCurves(sky: SkyObject): DayCurves {
  const hours = Array.from({ length: CURVE_SAMPLES }, (_, i) => (24 * i) / (CURVE_SAMPLES - 1));
  const all = sky.lightAt(hours);
  const pick = (k: number) => hours.map((_, i) => all[i * LIGHT.floats + k]!);
  return {
    hours, intensity: pick(LIGHT.intensity), raw: pick(LIGHT.raw),
    r: pick(LIGHT.color), g: pick(LIGHT.color + 1), b: pick(LIGHT.color + 2),
  };
}

export interface Key {
  hour: number;
  intensity: number;
  color: [number, number, number];
}

export function keysOf(sky: SkyObject): Key[] {
  const k = sky.keys();
  return Array.from({ length: k.length / KEY.floats }, (_, i) => {
    const at = i * KEY.floats;
    return { hour: k[at + KEY.hour]!, intensity: k[at + KEY.intensity]!, color: [k[at + KEY.color]!, k[at + KEY.color + 1]!, k[at + KEY.color + 2]!] };
  });
}

/** The keys either side of `hour`: the same twice at a key. */
export function segment(keys: readonly Key[], hour: number): [Key, Key] {
  const i = keys.findIndex((k) => k.hour > hour);
  if (i <= 0) return [keys[keys.length - 1]!, keys[keys.length - 1]!];
  const before = keys[i - 1]!;
  return before.hour === hour ? [before, before] : [before, keys[i]!];
}

/** The village: houses (x, z, yaw in degrees) and trees (x, z, radius), metres. */
export const HOUSES: readonly [number, number, number][] = [[-1.6, 0.6, 20], [0.4, -1.2, -35], [1.9, 1.1, 80], [-0.3, 2.4, 5], [-3.2, -1.8, 60]];
export const TREES: readonly [number, number, number][] = [[-2.4, 2.9, 0.45], [2.9, -2.3, 0.55], [0.9, 3.3, 0.4], [-4.1, 1.0, 0.5], [3.6, 3.4, 0.45], [-1.0, -3.6, 0.5]];
