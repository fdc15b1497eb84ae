// Two figures a recording can be retargeted onto, made by this project (no third-party file): a tall one with
// long legs and its arms hanging in an A-pose, named as Mixamo names its rigs (`mixamorig:*`, three spine
// joints), and a small, stocky one named as the CMU database does (`hip`, `lShldr`, `rThigh`, …). Offsets in
// centimetres, the parent's frame, the rest pose (the figure faces +z, its left is +x as in the bundled walk).

export interface Rig {
  names: string[];
  parents: number[];
  /** 3 numbers a joint. */
  offsets: number[];
}

/** A rig from `[name, parent name (or null), offset]` rows, parents first. */
function rig(rows: readonly (readonly [string, string | null, readonly [number, number, number]])[]): Rig {
  const names = rows.map((r) => r[0]);
  return { names, parents: rows.map((r) => (r[1] === null ? -1 : names.indexOf(r[1]))), offsets: rows.flatMap((r) => [...r[2]]) };
}

const M = (n: string) => `mixamorig:${n}`;

/** Tall (long legs), arms 45° down at rest, Mixamo's names. */
export const MIXAMO_TALL: Rig = rig([
  [M('Hips'), null, [0, 0, 0]],
  [M('Spine'), M('Hips'), [0, 9, 0]],
  [M('Spine1'), M('Spine'), [0, 10, 0]],
  [M('Spine2'), M('Spine1'), [0, 11, 0]],
  [M('Neck'), M('Spine2'), [0, 16, 0]],
  [M('Head'), M('Neck'), [0, 9, 0]],
  [M('HeadTop_End'), M('Head'), [0, 18, 0]],
  [M('LeftShoulder'), M('Spine2'), [7, 13, 0]],
  [M('LeftArm'), M('LeftShoulder'), [11, 0, 0]],
  [M('LeftForeArm'), M('LeftArm'), [20.5, -20.5, 0]],
  [M('LeftHand'), M('LeftForeArm'), [18, -18, 0]],
  [M('LeftHandEnd'), M('LeftHand'), [6.5, -6.5, 0]],
  [M('RightShoulder'), M('Spine2'), [-7, 13, 0]],
  [M('RightArm'), M('RightShoulder'), [-11, 0, 0]],
  [M('RightForeArm'), M('RightArm'), [-20.5, -20.5, 0]],
  [M('RightHand'), M('RightForeArm'), [-18, -18, 0]],
  [M('RightHandEnd'), M('RightHand'), [-6.5, -6.5, 0]],
  [M('LeftUpLeg'), M('Hips'), [10, -4, 0]],
  [M('LeftLeg'), M('LeftUpLeg'), [0, -55, 0]],
  [M('LeftFoot'), M('LeftLeg'), [0, -53, 0]],
  [M('LeftToeBase'), M('LeftFoot'), [0, -7, 14]],
  [M('LeftToe_End'), M('LeftToeBase'), [0, 0, 8]],
  [M('RightUpLeg'), M('Hips'), [-10, -4, 0]],
  [M('RightLeg'), M('RightUpLeg'), [0, -55, 0]],
  [M('RightFoot'), M('RightLeg'), [0, -53, 0]],
  [M('RightToeBase'), M('RightFoot'), [0, -7, 14]],
  [M('RightToe_End'), M('RightToeBase'), [0, 0, 8]],
]);

/** Small and stocky (a child's proportions: short legs, a large head), CMU's names. */
export const CMU_SMALL: Rig = rig([
  ['hip', null, [0, 0, 0]],
  ['abdomen', 'hip', [0, 7, 0]],
  ['chest', 'abdomen', [0, 14, 0]],
  ['neck', 'chest', [0, 14, 0]],
  ['head', 'neck', [0, 6, 0]],
  ['headEnd', 'head', [0, 19, 0]],
  ['lCollar', 'chest', [5, 11, 0]],
  ['lShldr', 'lCollar', [8, 0, 0]],
  ['lForeArm', 'lShldr', [17, 0, 0]],
  ['lHand', 'lForeArm', [15, 0, 0]],
  ['lHandEnd', 'lHand', [7, 0, 0]],
  ['rCollar', 'chest', [-5, 11, 0]],
  ['rShldr', 'rCollar', [-8, 0, 0]],
  ['rForeArm', 'rShldr', [-17, 0, 0]],
  ['rHand', 'rForeArm', [-15, 0, 0]],
  ['rHandEnd', 'rHand', [-7, 0, 0]],
  ['lThigh', 'hip', [8, -3, 0]],
  ['lShin', 'lThigh', [0, -29, 0]],
  ['lFoot', 'lShin', [0, -28, 0]],
  ['lToe', 'lFoot', [0, -5, 10]],
  ['lToeEnd', 'lToe', [0, 0, 5]],
  ['rThigh', 'hip', [-8, -3, 0]],
  ['rShin', 'rThigh', [0, -29, 0]],
  ['rFoot', 'rShin', [0, -28, 0]],
  ['rToe', 'rFoot', [0, -5, 10]],
  ['rToeEnd', 'rToe', [0, 0, 5]],
]);
