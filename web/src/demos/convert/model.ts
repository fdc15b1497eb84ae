// The converter's model: reading a typed or pasted value (any tool's notation) into numbers, turning those
// into a rotation in the named format, and writing the rotation out in every other format and as the
// snippets other tools take. Every conversion is the math API's (anim-core); only text is handled here.

import type { MathApi } from '../../app/runtime';
import { DEG } from '../../app/units';
import { ReadError, readValue } from '../../ui/values';
import { COUNT, type ConvertState, type Format, type Kind, type Order, type Unit } from './state';

const TAIT_BRYAN = new Set(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX']);
/** three.js's default Euler order, when a pasted `Euler(…)` names none; gl-matrix's `fromEuler`'s. */
const THREE_DEFAULT_ORDER = 'XYZ';
const GL_MATRIX_DEFAULT_ORDER = 'ZYX';

/** The angles of an `(x, y, z)`-by-axis triple in `order`'s sequence (three.js and gl-matrix give them by axis). */
export const bySequence = (order: string, xyz: readonly number[]): [number, number, number] =>
  [...order].map((a) => xyz['XYZ'.indexOf(a)]!) as [number, number, number];
/** The inverse: angles in `order`'s sequence put back by axis. */
export const byAxis = (order: string, abc: ArrayLike<number>): [number, number, number] =>
  [0, 1, 2].map((k) => abc[order.indexOf('XYZ'[k]!)]!) as [number, number, number];

export interface Read {
  /** The rotation as a quaternion [w, x, y, z], of the sign the input gives (unit). */
  q: Float64Array;
  /** What had to be done to the input: normalised (its norm), or the nearest rotation of a matrix. */
  note: { kind: 'normalised'; norm: number } | { kind: 'nearest'; orthogonality: number; determinant: number } | null;
  /** The order a pasted three.js or gl-matrix Euler named (or that library's default). */
  threeOrder?: string;
}

/** The rotation a value of `from` stands for. Throws `ReadError`, or the math API's Error (naming the argument). */
export function readRotation(m: MathApi, s: Pick<ConvertState, 'from' | 'text' | 'unit' | 'order' | 'kind'>): Read {
  const { numbers: v, quoted } = readValue(s.text, COUNT[s.from]);
  const k = s.unit === 'deg' ? DEG : 1;
  const unitQ = (q: ArrayLike<number>): Read => {
    const norm = m.quatNorm(q);
    // The zero quaternion is no rotation (and nlerp would keep it zero).
    if (!(norm > 1e-150)) throw new ReadError('zero');
    const unit = m.nlerp(q, q, 1);
    return { q: unit, note: Math.abs(norm - 1) > 1e-9 ? { kind: 'normalised', norm } : null };
  };
  const a = v[0]!, b = v[1]!, c = v[2]!, d = v[3]!;
  switch (s.from) {
    case 'wxyz': return unitQ([a, b, c, d]);
    case 'xyzw': return unitQ([d, a, b, c]);
    case 'axis-angle': return { q: m.quatFromAxisAngle([a, b, c], d * k), note: null };
    case 'rotvec': return { q: m.quatFromRotationVector([a * k, b * k, c * k]), note: null };
    case 'matrix': {
      if (m.isRotation(v, 1e-6)) return { q: m.mat3ToQuat(v), note: null };
      const defect = m.mat3Defect(v);
      return { q: m.nearestRotation(v).q, note: { kind: 'nearest', orthogonality: defect.orthogonality, determinant: defect.determinant } };
    }
    case 'euler': return { q: m.eulerToQuat(s.order, s.kind === 'intrinsic', a * k, b * k, c * k), note: null };
    case 'ypr': return { q: m.yprToQuat(a * k, b * k, c * k), note: null };
    case 'aviation': {
      const y = m.yprFromAviation(a * k, b * k, c * k);
      return { q: m.yprToQuat(y[0]!, y[1]!, y[2]!), note: null };
    }
    case 'three-euler': {
      // three.js: Euler(x, y, z, order), radians by axis, the order intrinsic (its default XYZ).
      const order = quoted.map((w) => w.toUpperCase()).find((w) => TAIT_BRYAN.has(w)) ?? THREE_DEFAULT_ORDER;
      return { q: m.eulerToQuat(order, true, ...bySequence(order, [a, b, c])), note: null, threeOrder: order };
    }
    case 'gl-matrix-euler': {
      // gl-matrix: fromEuler(out, x, y, z, order), degrees by axis, the order intrinsic (its default zyx).
      const order = quoted.map((w) => w.toUpperCase()).find((w) => TAIT_BRYAN.has(w)) ?? GL_MATRIX_DEFAULT_ORDER;
      return { q: m.eulerToQuat(order, true, ...bySequence(order, [a * DEG, b * DEG, c * DEG])), note: null, threeOrder: order };
    }
    case 'unity-quat': {
      const r = unitQ([d, a, b, c]);
      return { ...r, q: m.quatMirror(r.q, 'x') };
    }
    case 'unity-euler': {
      // Unity: Quaternion.Euler(x, y, z) turns z about z, then x about x, then y about y (fixed axes), in
      // degrees: extrinsic ZXY, which is intrinsic YXZ, in its left-handed frame.
      const unity = m.eulerToQuat('YXZ', true, b * DEG, a * DEG, c * DEG);
      return { q: m.quatMirror(unity, 'x'), note: null };
    }
  }
}

/** The Euler order three.js and gl-matrix take for the chosen one: theirs are intrinsic Tait–Bryan only. */
export function libraryOrder(order: Order, kind: Kind): string {
  if (!TAIT_BRYAN.has(order)) return 'YXZ';
  return kind === 'intrinsic' ? order : [...order].reverse().join('');
}

export interface Conversions {
  /** q with w ≥ 0, and its antipode (the same rotation). */
  q: Float64Array;
  minus: Float64Array;
  axis: Float64Array;
  /** Radians, in [0, π]. */
  angle: number;
  rotvec: Float64Array;
  /** Row-major, acting on column vectors (v′ = R v). */
  matrix: Float64Array;
  euler: { angles: Float64Array; other: Float64Array; lock: number };
  ypr: { angles: Float64Array; other: Float64Array; lock: number };
  aviation: Float64Array;
  /** Unity's (x, y, z, w) and its Euler (x°, y°, z°) by axis, in its left-handed frame. */
  unity: { q: Float64Array; euler: [number, number, number] };
  /** The library order and three.js's / gl-matrix's angles by axis (radians). */
  library: { order: string; xyz: [number, number, number] };
}

/** Below this |cos b| (or |sin b|) the triple is flagged as near its gimbal lock: within about 0.6° of it. */
export const NEAR_LOCK = 0.01;

/** Every format's numbers for the rotation `q`. */
export function convert(m: MathApi, q: ArrayLike<number>, s: Pick<ConvertState, 'order' | 'kind'>): Conversions {
  const canon = m.shortestEnd([1, 0, 0, 0], q);
  const aa = m.quatToAxisAngle(canon);
  const intrinsic = s.kind === 'intrinsic';
  const e = m.quatToEuler(s.order, intrinsic, canon);
  const y = m.quatToYpr(canon);
  const unity = m.quatMirror(canon, 'x');
  const unityEuler = m.quatToEuler('YXZ', true, unity);
  const order = libraryOrder(s.order, s.kind);
  return {
    q: canon,
    minus: Float64Array.from(canon, (c) => -c),
    axis: aa.axis,
    angle: aa.angle,
    rotvec: m.quatToRotationVector(canon),
    matrix: m.quatToMat3(canon),
    euler: { angles: e, other: m.equivalentEuler(s.order, intrinsic, e[0]!, e[1]!, e[2]!), lock: m.eulerLockDistance(s.order, e[1]!) },
    ypr: { angles: y, other: m.equivalentYpr(y[0]!, y[1]!, y[2]!), lock: m.eulerLockDistance('YXZ', y[1]!) },
    aviation: m.yprToAviation(y[0]!, y[1]!, y[2]!),
    unity: { q: Float64Array.of(unity[1]!, unity[2]!, unity[3]!, unity[0]!), euler: byAxis('YXZ', Array.from(unityEuler, (a) => a / DEG)) },
    library: { order, xyz: byAxis(order, m.quatToEuler(order, true, canon)) },
  };
}

/** A number as code takes it: the shortest text that reads back to the same double. */
const code = (v: number) => String(Object.is(v, -0) ? 0 : v);
const list = (vs: ArrayLike<number>) => Array.from(vs, code).join(', ');

/** The snippets the copy buttons give: each as that tool's code or file would hold it. */
export function snippets(c: Conversions): { id: string; text: string }[] {
  const [w, x, y, z] = Array.from(c.q);
  const xyzw = [x!, y!, z!, w!];
  const { order, xyz } = c.library;
  const deg = xyz.map((a) => a / DEG);
  const u = Array.from(c.unity.q);
  // C#'s float holds about 7 digits: 9 significant ones read back to the same float.
  const f = (v: number) => `${code(Number(v.toPrecision(9)))}f`;
  return [
    { id: 'gltf', text: `"rotation": [${list(xyzw)}]` },
    { id: 'three-quat', text: `new THREE.Quaternion(${list(xyzw)})` },
    { id: 'three-euler', text: `new THREE.Euler(${list(xyz)}, '${order}')` },
    { id: 'gl-matrix', text: `quat.fromValues(${list(xyzw)})` },
    { id: 'gl-matrix-euler', text: `quat.fromEuler(quat.create(), ${list(deg)}, '${order.toLowerCase()}')` },
    { id: 'unity-quat', text: `new Quaternion(${u.map(f).join(', ')})` },
    { id: 'unity-euler', text: `Quaternion.Euler(${c.unity.euler.map(f).join(', ')})` },
  ];
}

/** The unit's factor: angles typed or shown in `unit` are radians times this. */
export const perRadian = (unit: Unit) => (unit === 'deg' ? 1 / DEG : 1);
export type { Format };
export { ReadError, readValue };
