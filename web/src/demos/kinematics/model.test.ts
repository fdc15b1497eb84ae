// The kinematics demo's model on the real math module: the default targets are reached, an unreachable
// one is reported as such, the straight start gives finite answers, and forward mode puts the tip where
// the two-link closed form says.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { PLANAR_LENGTHS, armRig, closedForm, forwardPose, rigOf, solveAll, treeRig } from './model';
import { DEFAULT_STATE } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('the default target is reached by every method but the slow transpose, which gets close', () => {
  const solved = solveAll(m, rigOf(DEFAULT_STATE), DEFAULT_STATE);
  for (const r of solved) {
    expect(r.reachable).toBe(true);
    expect(r.error).toBeLessThan(r.method === 'jacobian-transpose' ? 1e-2 : 1e-4);
    expect(r.positions.every(Number.isFinite)).toBe(true);
  }
});

test('the tree: the Jacobian methods bring both hands to their default targets', () => {
  const state = { ...DEFAULT_STATE, rig: 'tree' as const, iterations: 400 };
  const solved = solveAll(m, treeRig(), state);
  expect(solved.find((r) => r.method === 'dls')!.reached).toBe(true);
  for (const r of solved) expect(r.reachable).toBe(true);
});

test('a target beyond reach is reported, and the error is the missing distance', () => {
  const state = { ...DEFAULT_STATE, target: [9, 0, 0] as [number, number, number] };
  const rig = armRig(state.joints);
  const reachLength = 1.2 + 1.05 + 0.9 + 0.75 + 0.6;
  for (const r of solveAll(m, rig, state)) {
    expect(r.reachable).toBe(false);
    expect(r.reached).toBe(false);
    expect(r.error).toBeGreaterThanOrEqual(9 - reachLength - 1e-9);
  }
});

test('the straight (singular) start pulled along the chain gives finite answers', () => {
  const state = { ...DEFAULT_STATE, start: 'straight' as const, target: [0, 2, 0] as [number, number, number] };
  for (const r of solveAll(m, armRig(5), state)) {
    expect(Number.isFinite(r.error)).toBe(true);
    expect(r.positions.every(Number.isFinite)).toBe(true);
  }
});

test('forward mode: two joints of an arm turned about z put the tip where the closed form says', () => {
  // joints = 3: base about y (0°), joint 1 about z, joint 2 about x (0°): a planar two-link arm in xy.
  const sk = forwardPose(m, armRig(3), [0, 30, 0]);
  const p = sk.worldPositions();
  const a = (30 * Math.PI) / 180;
  // Bones 1.2 (base to joint 1), 1.05 and 0.9 above joint 1, turned by 30° about z.
  expect(p[9]!).toBeCloseTo(-Math.sin(a) * (1.05 + 0.9), 12);
  expect(p[10]!).toBeCloseTo(1.2 + Math.cos(a) * (1.05 + 0.9), 12);
  sk.free();
});

test('the planar arm: every solver ends at one of the two exact elbows the law of cosines gives', () => {
  const state = { ...DEFAULT_STATE, rig: 'planar' as const, iterations: 500 };
  const rig = rigOf(state);
  const solved = solveAll(m, rig, state);
  const exact = closedForm(m, rig, state, solved)!;
  expect(exact.reachable).toBe(true);
  // Independently: cos θ₂ = (d² − l₁² − l₂²) / (2 l₁ l₂) for (2.2, 2.4) and bones 2, 1.6.
  const [l1, l2] = PLANAR_LENGTHS;
  const cos2 = (2.2 ** 2 + 2.4 ** 2 - l1 ** 2 - l2 ** 2) / (2 * l1 * l2);
  expect(exact.down.angles[1]).toBeCloseTo(Math.acos(cos2), 12);
  expect(exact.up.angles[1]).toBeCloseTo(-Math.acos(cos2), 12);
  for (const [i, r] of solved.entries()) {
    expect(r.reached).toBe(true);
    expect(exact.nearest[i]!.distance).toBeLessThan(1e-3);
  }
  // The other rigs have no closed form.
  expect(closedForm(m, armRig(3), DEFAULT_STATE, solved)).toBeNull();
});
