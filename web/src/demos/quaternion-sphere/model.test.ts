// The quaternion-sphere demo's model on the real math module, against an independent projection written
// here (turn by −P̄, then v / (1 + w)): slide 18's points, q and −q, the short and the given way, the slices,
// and left and right multiplication moving the cloud.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import type { MathApi } from '../../app/runtime';
import { CLOUD, RADIUS, sphereModel } from './model';
import { DEFAULT_STATE, poleOf, type SphereState } from './state';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const api = m as unknown as MathApi;
const mul = (a: number[], b: number[]) => [
  a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]! - a[3]! * b[3]!,
  a[0]! * b[1]! + a[1]! * b[0]! + a[2]! * b[3]! - a[3]! * b[2]!,
  a[0]! * b[2]! - a[1]! * b[3]! + a[2]! * b[0]! + a[3]! * b[1]!,
  a[0]! * b[3]! + a[1]! * b[2]! - a[2]! * b[1]! + a[3]! * b[0]!,
];
/** The projection from `pole`, written out: t = −P̄·x, then [t₁, t₂, t₃] / (1 + t₀). */
function project(x: number[], pole: number[]): number[] {
  const t = mul([-pole[0]!, pole[1]!, pole[2]!, pole[3]!], x);
  return [t[1]! / (1 + t[0]!), t[2]! / (1 + t[0]!), t[3]! / (1 + t[0]!)];
}
const near = (a: ArrayLike<number> | undefined | null, b: number[], tol = 1e-12) => {
  expect(a).toBeDefined();
  b.forEach((v, i) => { expect(Math.abs(a![i]! - v)).toBeLessThan(tol); });
};
const state = (over: Partial<SphereState>): SphereState => ({ ...DEFAULT_STATE, ...over });

test('slide 18 from −k: 1, i and the α = 1/3 points of slerp, lerp and nlerp land where the projection says', () => {
  const s = state({ t: 0.25 });
  const model = sphereModel(api, s);
  const pole = poleOf(s.pole);
  near(model.images.q1, [0, 0, -1]);
  near(model.images.q2, [0, -1, 0]);
  const c30 = Math.cos(Math.PI / 6), s30 = Math.sin(Math.PI / 6);
  near(model.images.third!.slerp, project([c30, s30, 0, 0], pole));
  near(model.images.third!.lerp, project([2 / 3, 1 / 3, 0, 0], pole));
  near(model.images.third!.nlerp, project([2 / Math.sqrt(5), 1 / Math.sqrt(5), 0, 0], pole));
  // At α: slerp on the circle, lerp inside (‖lerp‖ < 1), nlerp its normalisation.
  near(model.slerp, [Math.cos(Math.PI / 8), Math.sin(Math.PI / 8), 0, 0]);
  near(model.lerp, [0.75, 0.25, 0, 0]);
  expect(model.lerpNorm).toBeCloseTo(Math.hypot(0.75, 0.25), 14);
  near(model.images.lerp, project([0.75, 0.25, 0, 0], pole));
  // The paths end where their points are: slerp's arc from σ(1) to σ(i), all within the picture's ball.
  const taken = model.paths.taken;
  near(taken.subarray(0, 3), [0, 0, -1]);
  near(taken.subarray(taken.length - 3), [0, -1, 0]);
  for (let k = 0; k < taken.length; k += 3) expect(Math.hypot(taken[k]!, taken[k + 1]!, taken[k + 2]!)).toBeLessThanOrEqual(RADIUS);
});

test('q₁ → −q₁ moves its point to the antipode and leaves the rotation of every airplane where it was', () => {
  const a = sphereModel(api, state({ q1: [0.9, 0.1, 0.3, 0.2], q2: [0.3, 0.5, 0.1, 0.8], t: 0.4 }));
  const b = sphereModel(api, state({ q1: [-0.9, -0.1, -0.3, -0.2], q2: [0.3, 0.5, 0.1, 0.8], t: 0.4 }));
  near(b.images.q1, Array.from(a.images.minusQ1!), 1e-12);
  near(b.images.minusQ1, Array.from(a.images.q1!), 1e-12);
  // The same rotations: the slerp point by the short way turns to within round-off of the other's.
  expect(api.rotationAngleBetween(a.q1, b.q1)).toBeLessThan(1e-7);
  expect(api.rotationAngleBetween(a.slerp!, b.slerp!)).toBeLessThan(1e-7);
});

test('the short way goes to −q₂ when q₁·q₂ < 0, the slide’s formula to q₂ itself', () => {
  const q2 = [-0.5, 0.5, 0.5, 0.5];
  const short = sphereModel(api, state({ q2, way: 'short' }));
  const given = sphereModel(api, state({ q2, way: 'given' }));
  expect(short.dot).toBeCloseTo(-0.5, 14);
  near(short.end, [0.5, -0.5, -0.5, -0.5]);
  near(given.end, [-0.5, 0.5, 0.5, 0.5]);
  expect(short.phi).toBeCloseTo(Math.PI / 3, 12);
  expect(given.phi).toBeCloseTo((2 * Math.PI) / 3, 12);
  // Both arcs are drawn: the taken one ends at the end's image, the other at its antipode's.
  const pole = poleOf(DEFAULT_STATE.pole);
  near(short.paths.taken.subarray(short.paths.taken.length - 3), project([0.5, -0.5, -0.5, -0.5], pole), 1e-9);
  near(short.paths.other.subarray(short.paths.other.length - 3), project(q2, pole), 1e-9);
});

test('from −1 the slice of i, j, k is the unit sphere, the others planes; its wireframe lies on its image', () => {
  const model = sphereModel(api, state({ pole: '-1', ij: true, ik: true, jk: true, ijk: true }));
  const byKey = Object.fromEntries(model.slices.map((c) => [c.key, c]));
  expect(byKey.ijk!.image).toMatchObject({ kind: 'sphere', radius: 1 });
  for (const k of ['ij', 'ik', 'jk']) expect(byKey[k]!.image.kind).toBe('plane');
  const wire = byKey.ijk!.segments;
  expect(wire.length).toBeGreaterThan(6 * 100);
  for (let k = 0; k < wire.length; k += 3) expect(Math.abs(Math.hypot(wire[k]!, wire[k + 1]!, wire[k + 2]!) - 1)).toBeLessThan(1e-12);
  // The slice of 1, i, j is the plane z = 0: its wireframe has no z.
  const ij = byKey.ij!.segments;
  for (let k = 2; k < ij.length; k += 3) expect(Math.abs(ij[k]!)).toBeLessThan(1e-12);
});

test('p·q and q·p differ for p = (1 + j)/√2 and slerp(1, i, ½), and the cloud moves by p from the chosen side', () => {
  for (const side of ['left', 'right'] as const) {
    const s = state({ side, beta: 1 });
    const model = sphereModel(api, s);
    const mm = model.mul!;
    const q = Array.from(model.slerp!), p = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
    near(mm.pq, mul(p, q), 1e-6);
    near(mm.qp, mul(q, p), 1e-6);
    expect(mm.apart).toBeGreaterThan(0.5);
    const pole = poleOf(s.pole);
    CLOUD.forEach((v, i) => {
      const moved = side === 'left' ? mul(p, v) : mul(v, p);
      // −k is in the cloud, and sits at the pole: no image.
      if (Math.hypot(...moved.map((x, c) => x - pole[c]!)) < 1e-6) expect(mm.moved[i]).toBeUndefined();
      else near(mm.moved[i], project(moved, pole), 1e-5);
    });
    expect(mm.orbits.length).toBeGreaterThan(6 * 24 * 10);
  }
  // p = q's own axis: they commute.
  const same = sphereModel(api, state({ side: 'left', p: [0, 1, 0, 0] })).mul!;
  expect(same.apart).toBeLessThan(1e-12);
});
