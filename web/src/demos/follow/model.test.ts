// The follow demo's runs on the real math module, against slide 6's recurrence written out here
// (c_{i+1} = c_i + α (T_{i+1} − c_i), from rest at the target's start) and the lag's definition
// (‖c_{i+1} − T_{i+1}‖); the frame count is the duration times the rate; the target's displacement and the
// mean are what they say.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { mean, padDistance, simulateFollow, targetVelocity } from './model';
import { DURATION } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test("slide 6's filter is the recurrence c ← c + α (T − c) from the target's start", () => {
  const alpha = 0.2;
  const run = simulateFollow(m, { path: 'circle', drawn: [], alpha, rate: 30 });
  expect(run.n).toBe(Math.round(DURATION * 30));
  expect(run.simple.length).toBe(3 * (run.n + 1));
  const c = Array.from(run.start);
  expect(Array.from(run.simple.subarray(0, 3))).toEqual(c);
  for (let i = 0; i < run.n; i++) {
    for (let k = 0; k < 3; k++) c[k] = c[k]! + alpha * (run.targets[3 * i + k]! - c[k]!);
    for (let k = 0; k < 3; k++) expect(run.simple[3 * (i + 1) + k]!).toBeCloseTo(c[k]!, 12);
    const lag = Math.hypot(...[0, 1, 2].map((k) => run.simple[3 * (i + 1) + k]! - run.targets[3 * i + k]!));
    expect(run.lagSimple[i]!).toBeCloseTo(lag, 12);
  }
});

test("slide 7's regulated filter lags less behind a target moving at constant speed", () => {
  const run = simulateFollow(m, { path: 'circle', drawn: [], alpha: 0.1, rate: 60 });
  const tail = (v: Float64Array) => mean(v.subarray(v.length / 2));
  expect(tail(run.lagPredictive)).toBeLessThan(tail(run.lagSimple));
});

test('a drawn path starts at its first point and is walked round once a period; the target moves by its displacement', () => {
  const drawn = [[-2, -1], [0, 2], [2, -1]];
  const run = simulateFollow(m, { path: 'drawn', drawn, alpha: 0.3, rate: 30 });
  expect(Array.from(run.start)).toEqual([-2, 0, -1]);
  const last = run.targets.subarray(3 * (run.n - 1), 3 * run.n);
  expect(last[0]!).toBeCloseTo(-2, 6);
  expect(last[2]!).toBeCloseTo(-1, 6);
  const v = targetVelocity(run, 10);
  for (let k = 0; k < 3; k++) expect(v[k]!).toBe(run.targets[33 + k]! - run.targets[30 + k]!);
  expect(targetVelocity(run, run.n - 1)).toEqual([0, 0, 0]);
});

test('the mean of no values is 0; the pad distance is the larger coordinate difference', () => {
  expect(mean([])).toBe(0);
  expect(mean([1, 2, 6])).toBe(3);
  expect(padDistance([0, 0], [3, -4])).toBe(4);
});
