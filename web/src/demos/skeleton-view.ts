// A skeleton in the 3D scene, as the kinematics and mocap demos draw it: an octahedral bone from each
// joint's parent to the joint (anim-render's bone kind, scaled by the bone's length and turned from +y
// onto it), and at each joint a small sphere with the joint's world axes. Numbers from the math API.

import type { MathApi } from '../app/runtime';
import { Colors, type Rgb, type SceneBuilder } from '../gpu/scene';

export interface SkeletonLook {
  /** World units per unit of the positions (a mocap file's centimetres are scaled down). */
  scale?: number;
  /** Subtracted from the positions before scaling (the clip's centre). */
  origin?: readonly number[];
  /** The joint spheres' radius and the axes' length, world units. */
  joint?: number;
  axes?: number;
  bone?: Rgb;
  /** Joints drawn without a sphere (end sites). */
  tips?: (j: number) => boolean;
}

/** World point of joint `j` after origin and scale. */
export function placed(pos: ArrayLike<number>, j: number, look: SkeletonLook = {}): [number, number, number] {
  const s = look.scale ?? 1;
  const o = look.origin ?? [0, 0, 0];
  return [(pos[3 * j]! - o[0]!) * s, (pos[3 * j + 1]! - o[1]!) * s, (pos[3 * j + 2]! - o[2]!) * s];
}

/** Adds the bones and joints of one pose (`pos` 3 and `rot` 4 numbers per joint) to `scene`. */
export function drawSkeleton(scene: SceneBuilder, m: MathApi, parents: ArrayLike<number>, pos: ArrayLike<number>, rot: ArrayLike<number>, look: SkeletonLook = {}): void {
  const r = look.joint ?? 0.07;
  for (let j = 0; j < parents.length; j++) {
    const at = placed(pos, j, look);
    if (!look.tips?.(j)) scene.body({ kind: 'sphere', position: at, scale: r, rotation: Array.from({ length: 4 }, (_, k) => rot[4 * j + k]!), tint: Colors.yellow, axes: (look.axes ?? 0.28) / r });
    const p = parents[j]!;
    if (p < 0) continue;
    const from = placed(pos, p, look);
    const d = [at[0] - from[0], at[1] - from[1], at[2] - from[2]];
    const length = m.quatNorm([0, d[0]!, d[1]!, d[2]!]);
    // A zero-length bone has no direction to draw.
    if (length > 1e-9) scene.body({ kind: 'bone', position: from, scale: length, rotation: m.quatFromTwoVectors([0, 1, 0], d), tint: look.bone ?? [0.62, 0.66, 0.74] });
  }
}

/** A pose as thin lines (one segment per bone), for a second pose beside the main one. */
export function drawStick(scene: SceneBuilder, parents: ArrayLike<number>, pos: ArrayLike<number>, color: Rgb, look: SkeletonLook = {}): void {
  for (let j = 0; j < parents.length; j++) {
    const p = parents[j]!;
    if (p >= 0) scene.segment(placed(pos, p, look), placed(pos, j, look), color);
  }
}
