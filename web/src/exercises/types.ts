// What an exercise is: a demo set to a state, a question about it, the kind of answer, and its truth from the
// math API (anim-core). Its numbers are drawn from stated ranges by a seed, so each student has their own and a
// link repeats one set exactly.

import type { BodiesApi, MathApi } from '../app/runtime';
import type { Lang } from '../app/i18n';
import type { PlotSpec } from '../ui/plot';

/** A parameter's range: whole steps from `min` to `max`, or one of `values`. */
export type Range = { min: number; max: number; step: number } | { values: readonly number[] };

export type Params = Record<string, number>;

/** What the student gives, and how it is scored. */
export type AnswerKind =
  | { kind: 'number'; tolerance: number; unit?: string }
  /** n numbers, each within the tolerance. */
  | { kind: 'vector'; n: number; tolerance: number }
  /** n angles in degrees, each within the tolerance after wrapping the difference into (−180°, 180°]. */
  | { kind: 'angles'; n: number; tolerance: number }
  /** A quaternion [w, x, y, z]; `rotation`: q and −q are one answer (the same rotation); `exact`: they are not. */
  | { kind: 'quaternion'; sign: 'rotation' | 'exact'; tolerance: number }
  /** An orientation, turned by the student (yaw, pitch, roll sliders, a ghost airplane); scored by the angle of the
   * rotation between the guess and the truth (q and −q one orientation), in degrees. The truth: a quaternion. */
  | { kind: 'orientation'; tolerance: number }
  /** A point dragged on a plot (or moved by the arrow keys), `[x, y]`; each coordinate within the tolerance.
   * `plot` draws what the question gives (the marker is added by the page); `start` is where the marker starts. */
  | { kind: 'point'; tolerance: number; plot: (m: BodiesApi, p: Params, lang: Lang) => PlotSpec; start: readonly [number, number] }
  /** One of the options' ids. */
  | { kind: 'choice'; options: (m: MathApi, p: Params, lang: Lang) => readonly { id: string; label: string }[] };

export interface Exercise {
  /** Unique within its demo. */
  id: string;
  demo: string;
  /** The slide it comes from. */
  slide: string;
  title: { pl: string; en: string };
  /** The question; `{name}` is filled with the parameter (as the page writes numbers). */
  prompt: { pl: string; en: string };
  ranges: Record<string, Range>;
  /** Parameters of a link without a seed: the slide's own numbers. */
  defaults: Params;
  answer: AnswerKind;
  /** Whether it needs the bodies module's classes (the demos of bodies): then `m` has them. */
  bodies?: boolean;
  /** Numbers the prompt shows that are computed, not drawn (a system's frequency bound). */
  given?(m: BodiesApi, p: Params): Params;
  /** The demo's URL state for these parameters. */
  setup(m: BodiesApi, p: Params): Record<string, string>;
  /** The true answer, from the math API: numbers, or a choice's id. */
  truth(m: BodiesApi, p: Params): readonly number[] | string;
  /** Formats a parameter for the prompt (the default: the number as the page writes it). */
  show?: Record<string, (v: number, lang: Lang) => string>;
}
