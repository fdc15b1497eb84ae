// A skeleton's skin in a demo, as the mocap and kinematics demos show it: anim-core's procedural skin posed
// by both methods every frame (their numbers are compared even when one is drawn), drawn as the view asks
// (one skin, or both side by side), a joint twisted about its bone first, and the numbers and formulas the
// page shows. The words are each demo's own (a "staw" in the mocap skeleton, a "przegub" in kinematics).

import type { BodiesApi } from '../app/runtime';
import { DEG } from '../app/units';
import { h } from '../ui/dom';
import { formula, math } from '../ui/mathml';
import { fmt, readout } from './kit';

export type Skin = ReturnType<BodiesApi['Skin']['around']>;
/** What is drawn: the bones, the skin by linear blend or dual quaternions, or both skins side by side. */
export type SkinView = 'bones' | 'linear' | 'dual-quaternion' | 'both';
export const SKIN_VIEWS: readonly SkinView[] = ['bones', 'linear', 'dual-quaternion', 'both'];
type Method = 'linear' | 'dual-quaternion';
const METHODS: readonly Method[] = ['linear', 'dual-quaternion'];

/** The words a demo gives the panel. */
export type SkinWords = (k: 'narrowest' | 'volume' | 'linearShort' | 'dualShort' | 'screw' | 'skinFormula' | 'skinFormulaNote') => string;

/** The skin's detail: a figure's worth at a frame's cost (about 5,000 vertices for a 30-joint clip). */
export const SKIN_OPTIONS = { rings: 10, sides: 12, capRings: 2, thickness: 0.2, maxRadius: 0.035, blend: 0.35 } as const;
/** The skins' colours (linear RGB): the linear blend warm, dual quaternions cool. */
const COLOR: Record<Method, [number, number, number]> = { linear: [0.78, 0.42, 0.3], 'dual-quaternion': [0.3, 0.52, 0.82] };

/** The joints a twist can turn: each with a parent and exactly one child bone (its axis), as `[joint, child]`. */
export function twistable(parents: ArrayLike<number>, rest: ArrayLike<number>): [number, number][] {
  const out: [number, number][] = [];
  const same = (a: number, b: number) => rest[3 * a] === rest[3 * b] && rest[3 * a + 1] === rest[3 * b + 1] && rest[3 * a + 2] === rest[3 * b + 2];
  for (let j = 0; j < parents.length; j++) {
    const children = Array.from({ length: parents.length }, (_, c) => c).filter((c) => parents[c] === j && !same(c, j));
    if (children.length === 1 && parents[j]! >= 0) out.push([j, children[0]!]);
  }
  return out;
}

/** The joint a twist turns by default: the first forearm (elbow) by name, else the first twistable joint, else −1. */
export function defaultTwist(parents: ArrayLike<number>, rest: ArrayLike<number>, names: readonly string[]): number {
  const joints = twistable(parents, rest);
  const arm = joints.find(([j]) => /fore|lowerarm|elbow/i.test(names[j] ?? ''));
  return (arm ?? joints[0])?.[0] ?? -1;
}

/** Where a figure goes in the scene: positions `(p − origin)·scale`, the second of two skins `apart` along +x. */
export interface Placement {
  scale: number;
  origin: readonly number[];
  apart: number;
}

/** One method's numbers at the twisted joint. */
export interface Measured {
  method: Method;
  /** The narrowest cross-section there, a share of its radius at rest (null: no bone there). */
  narrowest: number | null;
  /** The enclosed volume against the rest pose's. */
  volume: number;
  /** The transform from the joint's parent to it, as a screw (null: a root, or no twist joint). */
  screw: { angle: number; pitch: number } | null;
}

/** A skin around a skeleton in its rest pose (`parents`, world `rest` positions: 3 a joint). */
export class SkinFigure {
  readonly skin: Skin;

  constructor(m: BodiesApi, private readonly parents: ArrayLike<number>, rest: ArrayLike<number>) {
    this.skin = m.Skin.around(parents, rest, SKIN_OPTIONS);
  }

  /**
   * Both methods for a world pose (`rotations` 4 and `positions` 3 a joint), `joint` twisted by `twist`
   * degrees about its bone to `child` first: the surfaces the view draws, each method's numbers, and the
   * pose after the twist (where to draw the bones).
   */
  pose(view: SkinView, rotations: ArrayLike<number>, positions: ArrayLike<number>, bone: [number, number] | null, twist: number, place: Placement) {
    const turn = bone && twist !== 0 ? { joint: bone[0], child: bone[1], angle: twist * DEG } : null;
    const surfaces: Float32Array[] = [];
    const s = place.scale;
    const measured: Measured[] = METHODS.map((method) => {
      this.skin.pose(method, rotations, positions, turn);
      if (view === method || view === 'both') {
        const shift = view === 'both' ? (method === 'linear' ? -place.apart : place.apart) : 0;
        surfaces.push(this.skin.surface(COLOR[method], s, [shift - place.origin[0]! * s, -place.origin[1]! * s, -place.origin[2]! * s]));
      }
      const parent = bone ? this.parents[bone[0]]! : -1;
      return {
        method,
        narrowest: bone ? (this.skin.narrowest(bone[0]) ?? null) : null,
        volume: this.skin.volume() / this.skin.restVolume(),
        screw: bone && parent >= 0 ? this.skin.screw(bone[0], parent) : null,
      };
    });
    return { surfaces, measured, positions: this.skin.jointPositions(), rotations: this.skin.jointRotations() };
  }

  free(): void {
    this.skin.free();
  }
}

/** The numbers of both methods at the twisted joint. */
export function skinReadout(measured: readonly Measured[], s: SkinWords): HTMLElement {
  const pct = (v: number | null) => (v === null ? '—' : `${fmt(100 * v, 1)} %`);
  const [lin, dual] = measured as [Measured, Measured];
  const screw = dual.screw;
  return readout([
    [`${s('narrowest')} (${s('linearShort')})`, 'narrowest-linear', pct(lin.narrowest)],
    [`${s('narrowest')} (${s('dualShort')})`, 'narrowest-dual', pct(dual.narrowest)],
    [`${s('volume')} (${s('linearShort')})`, 'volume-linear', pct(lin.volume)],
    [`${s('volume')} (${s('dualShort')})`, 'volume-dual', pct(dual.volume)],
    ...(screw ? [[s('screw'), 'screw', `θ = ${fmt(screw.angle / DEG, 1)}°, d = ${fmt(screw.pitch, 3)}`] as [string, string, string]] : []),
  ]);
}

/** The skinning formulas with their words. */
export function skinFormulas(s: SkinWords): HTMLElement[] {
  return [
    h('p', {}, s('skinFormula')), math(formula('S_j = W_j · B_j^{−1} ,  v′_{LBS} = (Σ_k w_k S_{j_k}) v')),
    math(formula('q̂_j = r_j + ε t_j r_j / 2 ,  b̂ = Σ_k w_k s_k q̂_{j_k} ,  v′_{DQS} = (b̂ / ‖b̂‖)(v)')),
    h('p', { class: 'caption' }, s('skinFormulaNote')),
  ];
}
