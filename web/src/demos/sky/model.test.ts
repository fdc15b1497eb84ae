// The sky demo's model against the bodies module itself (Node, no GPU): the curves are the light at each
// hour, the keys are met, the segment search, and the options reach the clouds.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { CURVE_SAMPLES, LIGHT, cloudOptions, createSky, dayCurves, keysOf, segment } from './model';
import { DEFAULT_STATE } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('the day\'s curves are the light at each hour, and pass through every key', () => {
  const sky = createSky(m, DEFAULT_STATE);
  const c = dayCurves(sky);
  expect(c.hours.length).toBe(CURVE_SAMPLES);
  const at = sky.light(c.hours[75]!);
  expect(c.intensity[75]).toBe(at[LIGHT.intensity]);
  expect(c.r[75]).toBe(at[LIGHT.color]);
  for (const k of keysOf(sky)) {
    const l = sky.light(k.hour);
    expect(l[LIGHT.intensity]).toBeCloseTo(k.intensity, 12);
    expect(l[LIGHT.color + 1]).toBeCloseTo(k.color[1], 12);
  }
  // Catmull-Rom dips below the dark keys before dawn; the light itself is kept at 0.
  expect(Math.min(...c.raw)).toBeLessThan(-0.01);
  expect(Math.min(...c.intensity)).toBe(0);
  sky.setInterpolation('ease-in-out');
  expect(Math.min(...dayCurves(sky).raw)).toBeGreaterThanOrEqual(0);
  sky.free();
});

test('the segment is the two keys around the hour, one key at a key', () => {
  const sky = createSky(m, DEFAULT_STATE);
  const keys = keysOf(sky);
  const [a, b] = segment(keys, 7.5);
  expect([a.hour, b.hour]).toEqual([6.5, 9]);
  expect(segment(keys, 13).map((k) => k.hour)).toEqual([13, 13]);
  expect(segment(keys, 24).map((k) => k.hour)).toEqual([24, 24]);
  sky.free();
});

test('the state\'s options reach the clouds: a higher threshold, less cover', () => {
  const sky = createSky(m, DEFAULT_STATE);
  const cover = (threshold: number) => {
    sky.setClouds(cloudOptions({ ...DEFAULT_STATE, threshold }));
    return sky.frame(12, 0).cover;
  };
  expect(cover(-0.3)).toBeGreaterThan(cover(0.05));
  expect(cover(0.05)).toBeGreaterThan(cover(0.4));
  sky.setClouds(cloudOptions({ ...DEFAULT_STATE, octaves: 3 }));
  expect(sky.octaves()[0]).toBe(3);
  expect(sky.octaveProfile(-6, 6, 0, 0, 11).length).toBe(33);
  sky.free();
});

test('the constants the formulas print are the ones the clouds use: d = clamp((f − θ)/softness, 0, 1)', () => {
  const { softness, shadowDarkness } = m.Sky.constants();
  const threshold = 0.05;
  const sky = new m.Sky({ seed: 3, threshold });
  let ramp = 0;
  for (let i = 0; i < 400; i++) {
    const [x, z, t] = [(i % 20) * 0.37 - 3, Math.floor(i / 20) * 0.41 - 4, i * 0.01];
    const want = Math.min(1, Math.max(0, (sky.field(x, z, t) - threshold) / softness));
    expect(sky.density(x, z, t)).toBeCloseTo(want, 12);
    if (want > 0 && want < 1) ramp++;
  }
  // Some points on the ramp itself, not only clear sky and full cloud.
  expect(ramp).toBeGreaterThan(5);
  expect(shadowDarkness).toBeGreaterThan(0);
  expect(shadowDarkness).toBeLessThanOrEqual(1);
  sky.free();
});
