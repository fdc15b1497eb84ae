// The converter's state: what the typed text is (its format), the text itself, degrees or radians, and the
// Euler order (and kind) the Euler row is read and written in.

import { choice, readParams, text, writeParams, type Schema } from '../../app/params';

/** The formats a rotation can be typed or pasted in. */
export const FORMATS = ['wxyz', 'xyzw', 'axis-angle', 'rotvec', 'matrix', 'euler', 'ypr', 'aviation', 'three-euler', 'gl-matrix-euler', 'unity-quat', 'unity-euler'] as const;
export type Format = (typeof FORMATS)[number];
/** The 12 axis sequences: 6 Tait–Bryan, 6 proper Euler. */
export const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'] as const;
export type Order = (typeof ORDERS)[number];
export type Kind = 'intrinsic' | 'extrinsic';
export type Unit = 'deg' | 'rad';

export interface ConvertState {
  from: Format;
  /** The typed value, as typed. */
  text: string;
  unit: Unit;
  order: Order;
  kind: Kind;
}

/** The default: the lecture's yaw 30°, pitch 20°, roll 10° (slides 10–11). */
export const SCHEMA: Schema<ConvertState> = {
  from: choice<Format>(FORMATS, 'ypr'),
  text: text('30, 20, 10').at('in'),
  unit: choice<Unit>(['deg', 'rad'], 'deg'),
  order: choice<Order>(ORDERS, 'ZYX'),
  kind: choice<Kind>(['intrinsic', 'extrinsic'], 'intrinsic'),
};

export const DEFAULT_STATE: ConvertState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): ConvertState => readParams(SCHEMA, p, invalid);
export const writeState = (s: ConvertState): Record<string, string> => writeParams(SCHEMA, s);

/** How many numbers each format takes. */
export const COUNT: Record<Format, number> = {
  wxyz: 4, xyzw: 4, 'axis-angle': 4, rotvec: 3, matrix: 9, euler: 3, ypr: 3, aviation: 3, 'three-euler': 3, 'gl-matrix-euler': 3, 'unity-quat': 4, 'unity-euler': 3,
};
