// What the quaternion-sphere demo draws, computed by anim-core through the math API: the points of S³ in
// play, their images in ℝ³ from the chosen pole, and the paths (great circles, slerp's two arcs, lerp's chord,
// the slices' wireframes, the orbits of left or right multiplication) as segments ready to draw. No drawing here.

import { concat } from '../../app/arrays';
import type { MathApi } from '../../app/runtime';
import { poleOf, type SphereState } from './state';

/** The ball the picture is cut to: a path going out towards the pole (to infinity) ends there. */
export const RADIUS = 2.4;
/** Samples per arc, and around a whole circle. */
const ARC = 96;
const CIRCLE = 192;

export type Image = Float64Array | undefined;

/** The slices, each named by the three units spanning it and by its normal in ℝ⁴. */
export const SLICES = [
  { key: 'ij', units: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], normal: [0, 0, 0, 1] },
  { key: 'ik', units: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]], normal: [0, 0, 1, 0] },
  { key: 'jk', units: [[1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], normal: [0, 1, 0, 0] },
  { key: 'ijk', units: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], normal: [1, 0, 0, 0] },
] as const;
export type SliceKey = (typeof SLICES)[number]['key'];

/** The 24 unit quaternions of the binary tetrahedral group (±1, ±i, ±j, ±k, (±1 ± i ± j ± k)/2): points spread over S³. */
export const CLOUD: readonly number[][] = [
  ...[0, 1, 2, 3].flatMap((k) => [1, -1].map((s) => [0, 1, 2, 3].map((c) => (c === k ? s : 0)))),
  ...Array.from({ length: 16 }, (_, n) => [0, 1, 2, 3].map((c) => ((n >> c) & 1 ? -0.5 : 0.5))),
];

export interface Multiplied {
  p: Float64Array;
  /** p·q(α) and q(α)·p, and how far apart they are in ℝ⁴ (0 when p and q commute). */
  pq: Float64Array;
  qp: Float64Array;
  apart: number;
  images: { pq: Image; qp: Image };
  /** p^β (slerp from 1 to p), and the cloud's points moved by it from the chosen side, with their orbits. */
  pBeta: Float64Array | null;
  moved: Image[];
  orbits: Float64Array;
}

export interface SphereModel {
  pole: number[];
  q1: Float64Array;
  q2: Float64Array;
  /** The end slerp goes to: q₂, or −q₂ on the short way when q₁·q₂ < 0. */
  end: Float64Array;
  dot: number;
  /** The 4D angle φ between q₁ and the end (cos φ = q₁·end). */
  phi: number;
  /** slerp's weights at α (slide 18), null where q₁ and the end are antipodal (0/0). */
  weights: Float64Array | null;
  slerp: Float64Array | null;
  lerp: Float64Array;
  lerpNorm: number;
  nlerp: Float64Array;
  images: {
    q1: Image; q2: Image; minusQ1: Image; minusQ2: Image;
    slerp: Image; lerp: Image; nlerp: Image;
    third: { slerp: Image; lerp: Image; nlerp: Image } | null;
  };
  /** Segments (6 numbers each) of: the whole great circle, slerp's arc, the arc to the other sign, lerp's chord, and the ray from lerp to nlerp. */
  paths: { circle: Float64Array; taken: Float64Array; other: Float64Array; chord: Float64Array; ray: Float64Array; thirdRay: Float64Array };
  slices: { key: SliceKey; image: ReturnType<MathApi['sphereSlice']>; segments: Float64Array }[];
  mul: Multiplied | null;
}

const EMPTY = new Float64Array(0);

/** The point's unit quaternion: nlerp of a quaternion with itself is it divided by its norm. */
export const unit = (m: MathApi, q: ArrayLike<number>): Float64Array => m.nlerp(q, q, 1);
const negate = (q: ArrayLike<number>): Float64Array => Float64Array.from(q, (v) => -v);
const flat = (qs: readonly ArrayLike<number>[]): Float64Array => {
  const f = new Float64Array(4 * qs.length);
  qs.forEach((q, i) => { f.set(q, 4 * i); });
  return f;
};
const steps = (n: number, to = 1) => Array.from({ length: n + 1 }, (_, k) => (to * k) / n);

/** The whole great circle through `a` and `b` as segments, or none where b = ±a. */
function circleSegments(m: MathApi, a: ArrayLike<number>, b: ArrayLike<number>, pole: number[]): Float64Array {
  let c: Float64Array;
  try { c = m.greatCircle(a, b, CIRCLE); } catch { return EMPTY; }
  const closed = new Float64Array(c.length + 4);
  closed.set(c);
  closed.set(c.subarray(0, 4), c.length);
  return m.stereographicSegments(closed, pole, RADIUS);
}

/** A slice's wireframe: the great circles through each two of its units, and through each unit and the middles of the other two. */
function sliceSegments(m: MathApi, units: readonly (readonly number[])[], pole: number[]): Float64Array {
  const parts: Float64Array[] = [];
  for (let k = 0; k < 3; k++) {
    const u = units[k]!, v = units[(k + 1) % 3]!, w = units[(k + 2) % 3]!;
    parts.push(circleSegments(m, v, w, pole));
    // The points of the v–w circle at 45° and 135°.
    const eight = m.greatCircle(v, w, 8);
    for (const at of [1, 3]) parts.push(circleSegments(m, u, eight.subarray(4 * at, 4 * at + 4), pole));
  }
  return concat(Float64Array, parts);
}

/**
 * The last few paths computed, by what they depend on: α moves only the points, so a frame of play
 * recomputes those alone and not the hundreds of samples of the slices, arcs and orbits.
 */
const memo = new Map<string, unknown>();
function cached<T>(key: string, f: () => T): T {
  if (memo.has(key)) return memo.get(key) as T;
  const v = f();
  memo.set(key, v);
  if (memo.size > 32) memo.delete(memo.keys().next().value!);
  return v;
}

/** Everything the demo shows for `s`. */
export function sphereModel(m: MathApi, s: SphereState): SphereModel {
  const pole = poleOf(s.pole);
  const image = (q: ArrayLike<number> | null): Image => (q ? m.stereographic(q, pole) : undefined);
  const segments = (qs: readonly ArrayLike<number>[]) => m.stereographicSegments(flat(qs), pole, RADIUS);
  const q1 = unit(m, s.q1), q2 = unit(m, s.q2);
  const end = s.way === 'short' ? m.shortestEnd(q1, q2) : q2;
  const other = negate(end);
  const dot = m.quatDot(q1, q2);
  const slerpAt = (to: ArrayLike<number>, t: number): Float64Array | null => {
    try { return m.slerp(q1, to, t); } catch { return null; }
  };
  let weights: Float64Array | null = null;
  try { weights = m.slerpWeights(q1, end, s.t); } catch { weights = null; }
  const sl = slerpAt(end, s.t);
  const lerp = m.lerp(q1, end, s.t);
  const nlerp = m.nlerp(q1, end, s.t);
  const arc = (to: ArrayLike<number>) => {
    const pts = steps(ARC).map((t) => slerpAt(to, t));
    return pts.every((p) => p) ? segments(pts as Float64Array[]) : EMPTY;
  };
  const chord = () => segments(steps(ARC).map((t) => m.lerp(q1, end, t)));
  const ray = (l: Float64Array, n: Float64Array) => segments([l, n]);
  const thirdPoints = s.third ? { slerp: slerpAt(end, 1 / 3), lerp: m.lerp(q1, end, 1 / 3), nlerp: m.nlerp(q1, end, 1 / 3) } : null;

  return {
    pole, q1, q2, end, dot,
    phi: m.quatAngle4d(q1, end),
    weights, slerp: sl, lerp, lerpNorm: m.quatNorm(lerp), nlerp,
    images: {
      q1: image(q1), q2: image(q2), minusQ1: image(negate(q1)), minusQ2: image(negate(q2)),
      slerp: image(sl), lerp: m.centralProjection(lerp, pole), nlerp: m.quatNorm(nlerp) > 0 ? image(nlerp) : undefined,
      third: thirdPoints && {
        slerp: image(thirdPoints.slerp), lerp: m.centralProjection(thirdPoints.lerp, pole),
        nlerp: m.quatNorm(thirdPoints.nlerp) > 0 ? image(thirdPoints.nlerp) : undefined,
      },
    },
    paths: {
      ...cached(`paths ${s.q1} ${s.q2} ${s.way} ${s.pole}`, () => ({ circle: circleSegments(m, q1, end, pole), taken: arc(end), other: arc(other), chord: chord() })),
      ray: m.quatNorm(nlerp) > 0 ? ray(lerp, nlerp) : EMPTY,
      thirdRay: thirdPoints && m.quatNorm(thirdPoints.nlerp) > 0 ? ray(thirdPoints.lerp, thirdPoints.nlerp) : EMPTY,
    },
    slices: SLICES.filter((c) => s[c.key]).map((c) => cached(`slice ${c.key} ${s.pole}`, () => ({ key: c.key, image: m.sphereSlice(c.normal, pole), segments: sliceSegments(m, c.units, pole) }))),
    mul: s.side === 'off' || !sl ? null : multiplied(m, s, sl, pole),
  };
}

/** p·q and q·p for q = q(α), and the whole cloud moved by p^β from the chosen side along its orbits. */
function multiplied(m: MathApi, s: SphereState, q: Float64Array, pole: number[]): Multiplied {
  const p = unit(m, s.p);
  const pq = m.quatMul(p, q), qp = m.quatMul(q, p);
  return {
    p, pq, qp, apart: m.quatNorm(m.quatSub(pq, qp)),
    images: { pq: m.stereographic(pq, pole), qp: m.stereographic(qp, pole) },
    ...cached(`cloud ${s.p} ${s.side} ${s.beta} ${s.pole}`, () => cloudMoved(m, s, p, pole)),
  };
}

/** The cloud's points moved by p^β from the chosen side, with their orbits (independent of α). */
function cloudMoved(m: MathApi, s: SphereState, p: Float64Array, pole: number[]): Pick<Multiplied, 'pBeta' | 'moved' | 'orbits'> {
  const by = (r: ArrayLike<number>, v: ArrayLike<number>) => (s.side === 'left' ? m.quatMul(r, v) : m.quatMul(v, r));
  // p^t = slerp(1, p, t): its angle grows evenly from 0 to p's; p = −1 has no single such path.
  let powers: Float64Array[] | null;
  try { powers = steps(24, s.beta).map((t) => m.slerp([1, 0, 0, 0], p, t)); } catch { powers = null; }
  const orbits: Float64Array[] = [];
  const moved: Image[] = [];
  for (const v of CLOUD) {
    if (!powers) { moved.push(m.stereographic(v, pole)); continue; }
    orbits.push(m.stereographicSegments(flat(powers.map((r) => by(r, v))), pole, RADIUS));
    moved.push(m.stereographic(by(powers[powers.length - 1]!, v), pole));
  }
  return { pBeta: powers ? powers[powers.length - 1]! : null, moved, orbits: concat(Float64Array, orbits) };
}
