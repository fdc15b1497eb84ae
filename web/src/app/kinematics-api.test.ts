// Skeleton and Bvh through the JS API under Node, against three.js as the independent reference:
// its BVHLoader reading the same text and its AnimationMixer sampling it, and its Object3D hierarchy
// multiplying out the same joints.

import { readFileSync } from 'node:fs';
import { AnimationMixer, Bone, Object3D, Quaternion, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { beforeAll, describe, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { makeBvh, rng } from './bvh.testkit';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function thrown(f: () => unknown): { message: string; argument?: string; code?: string; params?: Record<string, unknown> } {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(Error);
    return e as never;
  }
  throw new Error('expected an Error');
}

describe('Bvh against three.js BVHLoader', () => {
  const text = makeBvh(30, 120, 7);
  const theirs = new BVHLoader().parse(text);
  const bones = theirs.skeleton.bones;
  const root = bones[0]!;
  const mixer = new AnimationMixer(root);
  mixer.clipAction(theirs.clip).play();
  let ours: m.Bvh;
  beforeAll(() => {
    ours = m.Bvh.parse(text);
  });

  test('same joints, parents and frames', () => {
    expect(ours.jointCount).toBe(bones.length);
    expect(ours.frameCount).toBe(120);
    const parents = Array.from(ours.parents());
    bones.forEach((b, i) => {
      expect(parents[i]).toBe(b.parent instanceof Bone ? bones.indexOf(b.parent) : -1);
    });
    expect(ours.jointNames()[0]).toBe('j0');
  });

  test('world positions of every joint at 50 times, on and between frames, equal three.js by slerp', () => {
    const r = rng(3);
    const v = new Vector3();
    let worst = 0;
    for (let k = 0; k < 50; k++) {
      const t = k < 10 ? k * ours.frameTime : r() * ours.duration;
      mixer.setTime(t);
      root.updateMatrixWorld(true);
      const p = ours.worldPositions(t, 'slerp');
      bones.forEach((b, i) => {
        b.getWorldPosition(v);
        worst = Math.max(worst, Math.hypot(v.x - p[3 * i]!, v.y - p[3 * i + 1]!, v.z - p[3 * i + 2]!));
      });
    }
    // three.js keeps keyframe values in Float32Array: agreement to float precision of ~100-unit numbers.
    expect(worst).toBeLessThan(2e-4);
    // And differently from the Euler-channel interpolation between frames (the demo's point).
    const mid = 10.5 * ours.frameTime;
    const a = ours.worldPositions(mid, 'slerp');
    const e = ours.worldPositions(mid, 'euler');
    expect(a.some((x, i) => Math.abs(x - e[i]!) > 1e-6)).toBe(true);
  });

  test('samplePositions is worldPositions at many times', () => {
    const times = [0, 0.1, 0.77, 99];
    const all = ours.samplePositions(times, 'step');
    times.forEach((t, k) => {
      const one = ours.worldPositions(t, 'step');
      one.forEach((x, i) => {
        expect(Math.abs(all[k * one.length + i]! - x)).toBeLessThan(1e-4);
      });
    });
  });

  test('toString reads back to the same clip', () => {
    const again = m.Bvh.parse(ours.toString());
    expect(again.toString()).toBe(ours.toString());
    expect(Array.from(again.worldPositions(1.234, 'euler'))).toEqual(Array.from(ours.worldPositions(1.234, 'euler')));
  });

  test('a refused file names the line and column', () => {
    const bad = text.replace('CHANNELS 3 Xrotation', 'CHANNELS 3 Qrotation');
    const e = thrown(() => m.Bvh.parse(bad));
    expect(e.argument).toBe('text');
    expect(e.code).toBe('bvh-unknown-channel');
    expect(e.message).toMatch(/^text: line \d+, column \d+: unknown channel "Qrotation"/);
    expect(e.params?.found).toBe('Qrotation');
    expect(thrown(() => m.Bvh.parse(5 as never)).code).toBe('not-a-string');
    expect(thrown(() => ours.worldPositions(0, 'lerp' as never)).argument).toBe('interpolation');
    expect(thrown(() => ours.worldPositions(Number.NaN, 'slerp')).argument).toBe('time');
  });
});

describe('Skeleton against three.js Object3D', () => {
  test('forward kinematics of a random tree equals three.js matrixWorld', () => {
    const r = rng(5);
    const n = 25;
    const parents = Array.from({ length: n }, (_, i) => (i === 0 ? -1 : Math.floor(r() * i)));
    const offsets = Array.from({ length: 3 * n }, () => r() * 4 - 2);
    const s = new m.Skeleton(parents, offsets);
    const objs = parents.map(() => new Object3D());
    parents.forEach((p, i) => {
      const o = objs[i]!;
      o.position.set(offsets[3 * i]!, offsets[3 * i + 1]!, offsets[3 * i + 2]!);
      const q = new Quaternion(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5).normalize();
      o.quaternion.copy(q);
      s.setLocalRotation(i, [q.w, q.x, q.y, q.z]);
      if (p >= 0) objs[p]!.add(o);
    });
    objs[0]!.updateMatrixWorld(true);
    const pos = s.worldPositions();
    const rot = s.worldRotations();
    const v = new Vector3();
    const q = new Quaternion();
    objs.forEach((o, i) => {
      o.getWorldPosition(v);
      expect(Math.hypot(v.x - pos[3 * i]!, v.y - pos[3 * i + 1]!, v.z - pos[3 * i + 2]!)).toBeLessThan(1e-12);
      o.getWorldQuaternion(q);
      const dot = Math.abs(q.w * rot[4 * i]! + q.x * rot[4 * i + 1]! + q.y * rot[4 * i + 2]! + q.z * rot[4 * i + 3]!);
      expect(1 - dot).toBeLessThan(1e-12);
    });
  });

  test('new Skeleton takes the Int32Array of parents a clip hands out (and integer typed arrays of any kind)', () => {
    const clip = m.Bvh.parse(makeBvh(6, 3, 2));
    const parents = clip.parents();
    expect(parents).toBeInstanceOf(Int32Array);
    const offsets = new Float64Array(3 * parents.length).map((_, i) => (i % 3 === 1 ? 1 : 0));
    const s = new m.Skeleton(parents, offsets);
    expect(s.jointCount).toBe(parents.length);
    expect(Array.from(new m.Skeleton(Int16Array.from([-1, 0, 1]), [0, 0, 0, 0, 1, 0, 0, 1, 0]).worldPositions())).toEqual([0, 0, 0, 0, 1, 0, 0, 2, 0]);
    // Still refused: what is not numbers, and a bad parent in a typed array.
    expect(thrown(() => new m.Skeleton(BigInt64Array.from([-1n]) as never, [0, 0, 0])).argument).toBe('parents');
    expect(thrown(() => new m.Skeleton(Int32Array.from([-1, 5]), [0, 0, 0, 0, 1, 0])).argument).toBe('parents[1]');
  });

  const arm = () => new m.Skeleton([-1, 0, 1, 2, 3], [0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]);

  test('each solver reaches a reachable target and says so', () => {
    for (const method of ['ccd', 'fabrik', 'jacobian-transpose', 'dls'] as const) {
      const s = arm();
      s.setLocalRotation(1, [Math.cos(0.2), 0, 0, Math.sin(0.2)]);
      const report = s.solveIk(method, 4, [1.5, 2, 1], { maxIterations: 2000, tolerance: 1e-6 });
      expect(report.reached).toBe(true);
      expect(report.reachable).toBe(true);
      expect(report.history.length).toBe(report.iterations + 1);
      const p = s.worldPositions();
      expect(Math.hypot(p[12]! - 1.5, p[13]! - 2, p[14]! - 1)).toBeLessThanOrEqual(1e-6);
    }
  });

  test('an unreachable target is reported and stretches the arm', () => {
    const s = arm();
    const report = s.solveIk('fabrik', 4, [0, 10, 0.5], {});
    expect(report.reachable).toBe(false);
    expect(report.reached).toBe(false);
    expect(report.error).toBeCloseTo(Math.hypot(10, 0.5) - 4, 9);
  });

  test('limits are kept and bad arguments are named', () => {
    const s = arm();
    s.setLimit(1, 'hinge', { axis: [0, 0, 1], min: -0.5, max: 0.5 });
    s.solveIk('ccd', 4, [3, 1, 0], { maxIterations: 50 });
    const q = s.localRotations().slice(4, 8);
    expect(Math.abs(2 * Math.atan2(q[3]!, q[0]!))).toBeLessThanOrEqual(0.5 + 1e-12);
    expect(Math.hypot(q[1]!, q[2]!)).toBeLessThan(1e-12);
    expect(thrown(() => s.solveIk('newton' as never, 4, [0, 1, 0], {})).argument).toBe('method');
    expect(thrown(() => s.solveIk('ccd', 9, [0, 1, 0], {})).argument).toBe('effector');
    expect(thrown(() => s.solveIk('ccd', 0, [0, 1, 0], {})).argument).toBe('effector');
    // Every method takes up to four effectors (CCD and FABRIK each chain in turn); a fifth is refused.
    expect(s.solveIk('ccd', [4, 3], [0, 1, 0, 1, 0, 0], { maxIterations: 5 }).iterations).toBeGreaterThan(0);
    expect(thrown(() => s.solveIk('fabrik', [4, 3, 2, 1, 4], Array(15).fill(0.5), {})).argument).toBe('effector');
    expect(thrown(() => s.solveIk('ccd', 4, [0, 1], {})).argument).toBe('target');
    expect(thrown(() => s.solveIk('dls', 4, [0, 1, 0], { damping: -1 })).argument).toBe('options.damping');
    expect(thrown(() => s.solveIk('dls', 4, [0, 1, 0], { tolerance: 'x' as never })).argument).toBe('options.tolerance');
    expect(thrown(() => s.setLimit(1, 'hinge', { axis: [0, 0, 0] })).argument).toBe('options');
    expect(thrown(() => s.setLimit(1, 'hinge', {})).argument).toBe('options.axis');
    expect(thrown(() => s.setLocalRotation(5, [1, 0, 0, 0])).argument).toBe('i');
    expect(thrown(() => new m.Skeleton([-1, 1], [0, 0, 0, 0, 1, 0])).argument).toBe('parents[1]');
    expect(thrown(() => new m.Skeleton([-1, 0], [0, 0, 0])).argument).toBe('offsets');
    // Nothing was lost: the last good pose is still there.
    expect(s.worldPositions().every(Number.isFinite)).toBe(true);
    expect(m.lastPanic()).toBe(undefined);
  });
});
