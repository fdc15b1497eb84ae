// The kinematics demo's model: the rigs (an arm of 3–8 joints, a torso with two arms), their limits,
// the forward pose from joint angles, and every solver's answer from the same start pose. Pure: math
// calls in, numbers out; no DOM.

import type { BodiesApi } from '../../app/runtime';
import type { KinematicsState, Limits, Method } from './state';
import { METHODS } from './state';
import { DEG } from '../../app/units';
import { freeOnThrow } from '../../app/owned';

type V3 = [number, number, number];

export interface Rig {
  /** Each joint's parent, −1 for the root. */
  parents: number[];
  /** 3 numbers per joint: its offset from the parent, in the parent's frame. */
  offsets: number[];
  /** The joints that turn (a slider each in forward mode), in order. */
  rotating: number[];
  /** Each rotating joint's hinge axis (parent frame): the axis of forward mode and of hinge limits. */
  axes: Map<number, V3>;
  /** Each rotating joint's rest bone direction (toward its child): the axis of ball limits. */
  rest: Map<number, V3>;
  /** The end effectors: one for the arm, two (the hands) for the tree. */
  effectors: number[];
  /** The planar two-link arm's bone lengths (its targets lie in the plane z = 0); absent for the others. */
  planar?: [number, number];
}

const Y: V3 = [0, 1, 0];

/** An arm of `joints` rotating joints along +y (bones 1.2, 1.05, 0.9, … long) and its tip; the base turns about y, the others alternately about z and x. */
export function armRig(joints: number): Rig {
  const n = joints + 1;
  const parents = Array.from({ length: n }, (_, i) => i - 1);
  const lengths = Array.from({ length: joints }, (_, i) => Math.max(0.45, 1.2 - 0.15 * i));
  const offsets = [0, 0, 0, ...lengths.flatMap((l) => [0, l, 0])];
  const rotating = Array.from({ length: joints }, (_, i) => i);
  const axes = new Map<number, V3>(rotating.map((j) => [j, j === 0 ? Y : j % 2 === 1 ? [0, 0, 1] : [1, 0, 0]]));
  return { parents, offsets, rotating, axes, rest: new Map(rotating.map((j) => [j, Y])), effectors: [n - 1] };
}

/** A torso (pelvis 0 → chest 1) with two arms of three bones from the chest's shoulders. */
export function treeRig(): Rig {
  const parents = [-1, 0, 1, 2, 3, 1, 5, 6];
  const offsets = [0, 0, 0, 0, 1.3, 0, 0.55, 0.35, 0, 1.0, 0, 0, 0.85, 0, 0, -0.55, 0.35, 0, -1.0, 0, 0, -0.85, 0, 0];
  const rotating = [0, 1, 2, 3, 5, 6];
  const axes = new Map<number, V3>([[0, Y], [1, [0, 0, 1]], [2, [0, 0, 1]], [3, [0, 1, 0]], [5, [0, 0, 1]], [6, [0, 1, 0]]]);
  const rest = new Map<number, V3>([[0, Y], [1, Y], [2, [1, 0, 0]], [3, [1, 0, 0]], [5, [-1, 0, 0]], [6, [-1, 0, 0]]]);
  return { parents, offsets, rotating, axes, rest, effectors: [4, 7] };
}

/** The lengths of the planar arm's two bones: the default target (2.2, 2.4) is within their reach. */
export const PLANAR_LENGTHS: [number, number] = [2, 1.6];

/** Two bones along +y, both joints turning about z: the arm of the two-link closed form, in the plane z = 0. */
export function planarRig(): Rig {
  const [l1, l2] = PLANAR_LENGTHS;
  const Z: V3 = [0, 0, 1];
  return { parents: [-1, 0, 1], offsets: [0, 0, 0, 0, l1, 0, 0, l2, 0], rotating: [0, 1], axes: new Map([[0, Z], [1, Z]]), rest: new Map([[0, Y], [1, Y]]), effectors: [2], planar: PLANAR_LENGTHS };
}

export function rigOf(s: Pick<KinematicsState, 'rig' | 'joints'>): Rig {
  return s.rig === 'tree' ? treeRig() : s.rig === 'planar' ? planarRig() : armRig(s.joints);
}

/** Hinge limits of the demo: ±120° (the base ±180°). */
export const HINGE_RANGE = 120 * DEG;
/** Ball limits of the demo: a 60° cone and ±45° of twist. */
export const BALL_CONE = 60 * DEG;
export const BALL_TWIST = 45 * DEG;

/** The rig as a skeleton with `limits` on its rotating joints, in the rest pose. */
export function skeleton(m: BodiesApi, rig: Rig, limits: Limits): InstanceType<BodiesApi['Skeleton']> {
  return freeOnThrow(new m.Skeleton(rig.parents, rig.offsets), (s) => {
    for (const j of rig.rotating) {
      if (limits === 'hinge') {
        const range = j === 0 ? Math.PI : HINGE_RANGE;
        s.setLimit(j, 'hinge', { axis: rig.axes.get(j)!, min: -range, max: range });
      } else if (limits === 'ball') {
        s.setLimit(j, 'ball', { axis: rig.rest.get(j)!, cone: BALL_CONE, twistMin: -BALL_TWIST, twistMax: BALL_TWIST });
      }
    }
    return s;
  });
}

/** Forward kinematics: each rotating joint turned by its angle (degrees) about its hinge axis. */
export function forwardPose(m: BodiesApi, rig: Rig, anglesDeg: readonly number[]) {
  return freeOnThrow(skeleton(m, rig, 'none'), (s) => {
    rig.rotating.forEach((j, k) => {
      s.setLocalRotation(j, m.quatFromAxisAngle(rig.axes.get(j)!, (anglesDeg[k] ?? 0) * DEG));
    });
    return s;
  });
}

/** The start pose of every solve: each rotating joint bent 12° about its hinge axis, or all straight (the singular pose). */
export function startPose(m: BodiesApi, rig: Rig, s: Pick<KinematicsState, 'start' | 'limits'>) {
  const sk = skeleton(m, rig, s.limits);
  if (s.start === 'bent') for (const j of rig.rotating) sk.setLocalRotation(j, m.quatFromAxisAngle(rig.axes.get(j)!, (j === 0 ? 0 : 12) * DEG));
  return sk;
}

export interface Solved {
  method: Method;
  /** 3 numbers per joint. */
  positions: Float64Array;
  rotations: Float64Array;
  iterations: number;
  error: number;
  reached: boolean;
  reachable: boolean;
  /** The error before and after each iteration. */
  history: Float64Array;
  /** The turn the pole target made after the solve, radians (0 without a pole). */
  poleTurn: number;
}

/** The targets of the state's rig: one for the arm, two for the tree. */
export function targets(rig: Rig, s: Pick<KinematicsState, 'target' | 'target2'>): V3[] {
  if (rig.planar) return [[s.target[0], s.target[1], 0]];
  return rig.effectors.length === 2 ? [s.target, s.target2] : [s.target];
}

/** The planar arm's closed form (anim-core's `ik::two_link`) for the state's target, and for each solver which
 * of its two elbows the solver's elbow (joint 1) is nearer and how far from it; null for the other rigs. */
export interface ClosedForm {
  reachable: boolean;
  up: { angles: Float64Array; elbow: Float64Array };
  down: { angles: Float64Array; elbow: Float64Array };
  /** Per solver, in `solved`'s order. */
  nearest: { branch: 'up' | 'down'; distance: number }[];
}

export function closedForm(m: BodiesApi, rig: Rig, s: Pick<KinematicsState, 'target' | 'target2'>, solved: readonly Solved[]): ClosedForm | null {
  if (!rig.planar) return null;
  const [t] = targets(rig, s);
  // Each solver's elbow is joint 1 (x, y of its world position; the arm stays in its plane).
  const elbows = solved.flatMap((x) => [x.positions[3]!, x.positions[4]!]);
  const r = m.Skeleton.twoLinkIk(rig.planar[0], rig.planar[1], [t![0], t![1]], elbows);
  return { reachable: r.reachable, up: r.elbowUp, down: r.elbowDown, nearest: r.nearest };
}

/**
 * One solver from the start pose, for every effector of the rig at once: the Jacobian methods solve the
 * tree's two hands as one system; CCD and FABRIK take each chain in turn within every iteration (anim-core's
 * `ik::solve`), so the second hand's chain undoes some of the first's work on the shared torso and the two
 * settle between them, which the demo shows. The skeleton is freed even when the solve throws.
 */
export function solveWith(m: BodiesApi, rig: Rig, s: KinematicsState, method: Method): Solved {
  const sk = startPose(m, rig, s);
  try {
    const options = { maxIterations: s.iterations, tolerance: 1e-4, damping: s.damping };
    const result = sk.solveIk(method, rig.effectors.length === 1 ? rig.effectors[0]! : rig.effectors, targets(rig, s).flat(), options);
    // A pole target turns the solved chain about its root–effector line so that it bends towards the pole.
    const turned = hasPole(rig, s) ? sk.applyPole(0, rig.effectors[0]!, s.pole) : 0;
    return { method, positions: sk.worldPositions(), rotations: sk.worldRotations(), ...result, poleTurn: turned };
  } finally {
    sk.free();
  }
}

/** Whether the pole target applies: it is on, and the rig is one chain (the arm, the planar arm). */
export function hasPole(rig: Rig, s: Pick<KinematicsState, 'poleOn'>): boolean {
  return s.poleOn && rig.effectors.length === 1;
}

/** Every solver's answer, in METHODS's order. */
export function solveAll(m: BodiesApi, rig: Rig, s: KinematicsState): Solved[] {
  return METHODS.map((method) => solveWith(m, rig, s, method));
}
