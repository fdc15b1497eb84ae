// The rotation conventions the converter will name, proved against the libraries themselves (not their docs):
// three.js's Euler orders and gl-matrix's fromEuler orders are intrinsic, angles given per axis (x, y, z) whatever
// the order, and both libraries' quaternions are (x, y, z, w) where ours are [w, x, y, z]. On 1,000 random
// rotations in every order each supports, our eulerToQuat (intrinsic, the angles in the order's sequence) is
// the same rotation to 1e-12, and quatToEuler reads three.js's own angles back (away from gimbal lock).

import { readFileSync } from 'node:fs';
import { quat as glQuat } from 'gl-matrix';
import { Euler, Quaternion } from 'three';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;

/** A seeded angle in (−π, π) (xorshift), independent of the module. */
function angles(seed: number): () => [number, number, number] {
  let s = seed >>> 0 || 1;
  const next = () => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return (s / 2 ** 32 - 0.5) * 2 * Math.PI; };
  return () => [next(), next(), next()];
}

/** The same rotation: |⟨p, q⟩| = 1 (q and −q are one rotation). */
function sameRotation(ours: ArrayLike<number>, wxyz: number[]): number {
  return 1 - Math.abs(ours[0]! * wxyz[0]! + ours[1]! * wxyz[1]! + ours[2]! * wxyz[2]! + ours[3]! * wxyz[3]!);
}

/** The angles of an (x, y, z)-by-axis triple in `order`'s sequence, as eulerToQuat takes them. */
const inOrder = (order: string, xyz: [number, number, number]) => [...order].map((a) => xyz['XYZ'.indexOf(a)]!) as [number, number, number];

test('three.js: Euler(x, y, z, order) is our intrinsic order with the angles in its sequence, to 1e-12', () => {
  const next = angles(3);
  for (const order of ORDERS) {
    for (let i = 0; i < 1000; i++) {
      const xyz = next();
      const t = new Quaternion().setFromEuler(new Euler(xyz[0], xyz[1], xyz[2], order));
      const ours = m.eulerToQuat(order, true, ...inOrder(order, xyz));
      expect(sameRotation(ours, [t.w, t.x, t.y, t.z])).toBeLessThan(1e-12);
    }
  }
});

test('three.js: our extrinsic order is its intrinsic one reversed (XYZ extrinsic = ZYX intrinsic)', () => {
  const next = angles(5);
  for (const order of ORDERS) {
    const reversed = [...order].reverse().join('') as (typeof ORDERS)[number];
    for (let i = 0; i < 200; i++) {
      const xyz = next();
      const t = new Quaternion().setFromEuler(new Euler(xyz[0], xyz[1], xyz[2], reversed));
      const ours = m.eulerToQuat(order, false, ...inOrder(order, xyz));
      expect(sameRotation(ours, [t.w, t.x, t.y, t.z])).toBeLessThan(1e-12);
    }
  }
});

test('three.js: quatToEuler reads back the angles three.js set, away from gimbal lock', () => {
  const next = angles(7);
  for (const order of ORDERS) {
    for (let i = 0; i < 1000; i++) {
      const xyz = next();
      const mid = xyz['XYZ'.indexOf(order[1]!)]!;
      // The middle angle within (−π/2, π/2) and away from ±π/2, where the triple is unique.
      xyz['XYZ'.indexOf(order[1]!)] = (mid / Math.PI) * 1.4;
      const t = new Quaternion().setFromEuler(new Euler(xyz[0], xyz[1], xyz[2], order));
      const back = m.quatToEuler(order, true, [t.w, t.x, t.y, t.z]);
      const want = inOrder(order, xyz);
      for (let k = 0; k < 3; k++) expect(Math.abs(back[k]! - want[k]!)).toBeLessThan(1e-9);
    }
  }
});

test('gl-matrix: fromEuler(x°, y°, z°, order) is our intrinsic order too, its (x, y, z, w) to 1e-12', () => {
  const next = angles(11);
  for (const order of ORDERS) {
    for (let i = 0; i < 1000; i++) {
      const xyz = next();
      const deg = xyz.map((a) => (a * 180) / Math.PI) as [number, number, number];
      // A plain array out: gl-matrix's own create() is a Float32Array, which would round its answer to 1e-7.
      const g = glQuat.fromEuler([0, 0, 0, 0] as unknown as ReturnType<typeof glQuat.create>, deg[0], deg[1], deg[2], order.toLowerCase() as 'xyz');
      const ours = m.eulerToQuat(order, true, ...inOrder(order, xyz));
      expect(sameRotation(ours, [g[3]!, g[0]!, g[1]!, g[2]!])).toBeLessThan(1e-12);
    }
  }
});
