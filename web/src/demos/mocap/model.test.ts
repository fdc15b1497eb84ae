// The mocap demo's model on the real math module and the bundled clip: its size in the scene, the
// slerp-versus-Euler difference peaking where the hips' yaw channel wraps, trails and frames.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { checkFileSize, differences, frameAt, openClip, sampleTimes, trail } from './model';

const WALK = readFileSync(new URL('./walk.bvh', import.meta.url), 'utf8');

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('the bundled walk opens: 26 joints, 120 frames, a figure about 3.4 units tall', () => {
  const clip = openClip(m, WALK);
  expect(clip.bvh.jointCount).toBe(26);
  expect(clip.bvh.frameCount).toBe(120);
  expect(clip.scale).toBeGreaterThan(0.015);
  expect(clip.scale).toBeLessThan(0.03);
  expect(clip.extent).toBeGreaterThan(1);
});

test('Euler channels and slerp agree on the frames and part most where the hips\u2019 yaw wraps', () => {
  const clip = openClip(m, WALK);
  const d = differences(m, clip, 0);
  const k = d.euler.indexOf(Math.max(...d.euler));
  // The yaw channel goes from about +178° to −178° between two frames: Euler interpolation turns the long way.
  expect(d.euler[k]).toBeGreaterThan(90);
  const yaw = (f: number) => Number(WALK.split('\n')[WALK.split('\n').indexOf('Frame Time: 0.0333333') + 1 + f]!.split(' ')[5]);
  const f = Math.floor(d.times[k]! / clip.bvh.frameTime);
  expect(Math.abs(yaw(f + 1) - yaw(f))).toBeGreaterThan(180);
  // Away from the wrap they agree to a few degrees (neighbouring frames are close).
  expect(d.euler.filter((x) => x > 5).length).toBeLessThan(d.euler.length / 40);
  // On a frame, every interpolation is the frame.
  const on = clip.bvh.worldRotations(10 * clip.bvh.frameTime, 'euler');
  const slerp = clip.bvh.worldRotations(10 * clip.bvh.frameTime, 'slerp');
  on.forEach((v, i) => {
    expect(Math.abs(v - slerp[i]!)).toBeLessThan(1e-12);
  });
});

test('a trail ends at the joint, frames and sample times are where they should be', () => {
  const clip = openClip(m, WALK);
  const pts = trail(clip, 0, 2, 'slerp');
  const now = clip.bvh.worldPositions(2, 'slerp');
  for (let k = 0; k < 3; k++) expect(pts[pts.length - 3 + k]!).toBeCloseTo(now[k]!, 3);
  const at = frameAt(clip, 1.01);
  expect(at.frame).toBe(30);
  expect(at.fraction).toBeCloseTo(0.3, 3);
  expect(sampleTimes(1, 1, 10)).toEqual([0]);
  expect(sampleTimes(3, 4, 100).length).toBe(12);
});

test('a file over 64 MB is refused by its size, a bad file names its line', () => {
  expect(() => checkFileSize(64 * 1024 * 1024 + 1)).toThrow(/more than/);
  expect(() => checkFileSize(1000)).not.toThrow();
  expect(() => openClip(m, WALK.replace('CHANNELS 3 Zrotation', 'CHANNELS 3 Wrotation'))).toThrow(/^text: line 9, column \d+: unknown channel/);
});
