// The kinematics demo's state (slides 2–3): forward or inverse, the rig, the joint angles of forward
// kinematics, and the solver, limits, start pose and targets of inverse kinematics.

import { choice, flag, int, num, numbers, readParams, triple, writeParams, type Schema } from '../../app/params';
import { SKIN_VIEWS, type SkinView } from '../skin-view';

export type Mode = 'fk' | 'ik';
/** An arm of 3–8 joints, a torso with two arms, or the two-link planar arm whose closed form is the reference. */
export type RigKind = 'arm' | 'tree' | 'planar';
export type Method = 'ccd' | 'fabrik' | 'jacobian-transpose' | 'dls';
export type Limits = 'none' | 'hinge' | 'ball';
export type Start = 'bent' | 'straight';

export const METHODS: readonly Method[] = ['ccd', 'fabrik', 'jacobian-transpose', 'dls'];
/** Joints with a slider at most (an arm of 3 to 8 joints). */
export const MAX_JOINTS = 8;

export interface KinematicsState {
  mode: Mode;
  rig: RigKind;
  /** Rotating joints of the arm, 3–8 (the tree has its own). */
  joints: number;
  /** Forward kinematics: each rotating joint's angle about its hinge axis, degrees (`a=`, 8 numbers). */
  angles: number[];
  method: Method;
  limits: Limits;
  /** Inverse kinematics starts every solve from this pose: slightly bent, or straight (singular). */
  start: Start;
  /** The (first) end effector's target (`t1=`). */
  target: [number, number, number];
  /** The tree's second effector's target (`t2=`). */
  target2: [number, number, number];
  /** λ of damped least squares. */
  damping: number;
  /** Iterations at most per solve. */
  iterations: number;
  /** A pole target for the single chain (arm, planar arm): the chain bends towards it (`bend=1`). */
  poleOn: boolean;
  /** The pole, world coordinates (`pole=`). */
  pole: [number, number, number];
  /** The bones, or a skin around them by linear blend or dual quaternions, or both side by side. */
  skin: SkinView;
  /** A twist of one joint about its bone (degrees), before skinning. */
  twist: number;
  /** The twisted joint (an index; −1: the rig's first joint with one bone). */
  twistJoint: number;
}

const SCHEMA: Schema<KinematicsState> = {
  mode: choice<Mode>(['fk', 'ik'], 'ik'),
  rig: choice<RigKind>(['arm', 'tree', 'planar'], 'arm'),
  joints: int(5, 3, MAX_JOINTS),
  angles: numbers([30, 25, -40, 35, 20, -15, 10, 5], -180, 180, 1).at('a'),
  method: choice<Method>(METHODS, 'fabrik'),
  limits: choice<Limits>(['none', 'hinge', 'ball'], 'none'),
  start: choice<Start>(['bent', 'straight'], 'bent'),
  target: triple([2.2, 2.4, 1.0], -10, 10, 3).at('t1'),
  target2: triple([-1.6, 2.2, 1.2], -10, 10, 3).at('t2'),
  poleOn: flag(false).at('bend'),
  pole: triple([3, 0.5, 0], -10, 10, 3),
  damping: num(0.1, 0, 2, 3),
  iterations: int(100, 1, 1000),
  skin: choice<SkinView>(SKIN_VIEWS, 'bones'),
  twist: num(0, -180, 180, 1),
  twistJoint: int(-1, -1, 63).at('tj'),
};

export const DEFAULT_STATE: KinematicsState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): KinematicsState => readParams(SCHEMA, p, invalid);
export const writeState = (s: KinematicsState): Record<string, string> => writeParams(SCHEMA, s);
