// What an answer looks like beside its truth, drawn the same way on the exercise's page and in a set's
// summary: a point answer's plot with both markers, an orientation answer's airplanes (the guess solid, the
// truth translucent orange over it).

import type { Lang } from '../app/i18n';
import type { BodiesApi } from '../app/runtime';
import { Colors, SceneBuilder } from '../gpu/scene';
import type { PlotSpec } from '../ui/plot';
import { S } from './strings';
import type { AnswerKind, Params } from './types';

type PointKind = Extract<AnswerKind, { kind: 'point' }>;

/** The point question's plot with the student's point (a handle while it can still move) and, once checked, the truth. */
export function pointPicture(m: BodiesApi, kind: PointKind, params: Params, lang: Lang, guess: readonly number[] | null, truth: readonly number[] | null, movable: boolean): PlotSpec {
  const s = S(lang);
  const spec = kind.plot(m, params, lang);
  return {
    ...spec,
    markers: [
      ...(spec.markers ?? []),
      ...(guess && guess.length >= 2 ? [{ x: guess[0]!, y: guess[1]!, color: '#ffd27a', label: s('yourPoint'), ...(movable ? { handle: 'guess' } : {}) }] : []),
      ...(truth && truth.length >= 2 ? [{ x: truth[0]!, y: truth[1]!, color: '#f08c1a', label: s('truePoint') }] : []),
    ],
  };
}

/** The orientation question's airplanes: the guess (a quaternion, or none) and, once checked, the truth. */
export function orientationPicture(guess: readonly number[] | null, truth: readonly number[] | null): ReturnType<SceneBuilder['build']> {
  const scene = new SceneBuilder();
  if (guess && guess.length === 4) scene.body({ rotation: guess, scale: 1.2, axes: 1.3, up: 1 });
  if (truth && truth.length === 4) scene.body({ rotation: truth, scale: 1.2, tint: Colors.orange, tintAmount: 0.7, opacity: 0.45 });
  return scene.build();
}
