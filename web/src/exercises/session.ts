// An exercise on a demo page: prepares the demo's state before it mounts (the question's numbers, drawn by the
// seed), then puts the question above it, hides the demo's numbers and locks its controls until the student
// checks an answer, scores it, reveals the demo, and reports the result to an embedding page.

import type { Lang } from '../app/i18n';
import type { PageParams } from '../app/params';
import type { Backend, BodiesApi } from '../app/runtime';
import { View3D } from '../gpu/view3d';
import { DEG } from '../app/units';
import { button, slider } from '../ui/controls';
import { Plot } from '../ui/plot';
import { h, replaceChildren, setText } from '../ui/dom';
import { fmt, fmtList, fmtShort } from '../ui/numbers';
import { ReadError, readValue } from '../ui/values';
import { findExercise } from './catalogue';
import { check } from './check';
import { post, MESSAGE_TYPE, MESSAGE_VERSION, type ResultMessage } from './report';
import { draw, itemSeed, newSeed } from './seed';
import { decodeAnswers, decodeSet, encodeAnswers, type Answered, type ProblemSet } from './sets';
import { orientationPicture, pointPicture } from './pictures';
import { S } from './strings';
import type { AnswerKind, Exercise, Params } from './types';

/** Where a set stands on this page: the set, the item shown, the answers so far, the student's seed. */
export interface SetPlace {
  set: ProblemSet;
  item: number;
  answers: (Answered | null)[];
  studentSeed: number;
}

export interface Prepared {
  exercise: Exercise;
  params: Params;
  /** The variant's seed; null for the slide's own numbers. */
  seed: number | null;
  tolerance: number | null;
  note: string | null;
  place: SetPlace | null;
  /** The URL parameters that keep this page what it is (the demo's own state is the exercise's). */
  link: Record<string, string>;
}

const seedParam = (v: string | null): number | null => (v !== null && /^\d{1,10}$/.test(v) && Number(v) > 0 && Number(v) <= 2147483647 ? Number(v) : null);

/** The set a page's URL carries, with the student's seed (a new one when the link has none). */
export function readSet(page: PageParams): SetPlace | 'bad' | null {
  const text = page.search.get('set');
  if (text === null) return null;
  const set = decodeSet(text);
  if (!set) return 'bad';
  const item = Math.max(0, Math.min(set.items.length, Number.parseInt(page.search.get('item') ?? '0', 10) || 0));
  return { set, item, answers: decodeAnswers(page.search.get('ans')), studentSeed: seedParam(page.search.get('seed')) ?? newSeed() };
}

/** The parameters of a set's link at `item` with `answers`. */
export function setLink(place: SetPlace, item: number, answers: readonly (Answered | null)[], encoded: string): Record<string, string> {
  return { set: encoded, seed: String(place.studentSeed), item: String(item), ...(answers.length ? { ans: encodeAnswers(answers) } : {}) };
}

/** An exercise's numbers for `seed`: drawn from its ranges, with what its prompt computes from them. */
export function paramsOf(m: BodiesApi, exercise: Exercise, seed: number | null, within?: Record<string, [number, number]>): Params {
  const drawn = draw(exercise.ranges, exercise.defaults, seed, within);
  return { ...drawn, ...(exercise.given?.(m, drawn) ?? {}) };
}

/** The exercise the page asks for (its `exercise=`, or the set's item), before its numbers are drawn. */
export function exerciseFor(page: PageParams, place: SetPlace | null): Exercise | null {
  const it = place?.set.items[place.item];
  const demo = it ? it.demo : page.demo;
  const id = it ? it.exercise : page.search.get('exercise');
  return demo && id ? (findExercise(demo, id) ?? null) : null;
}

/**
 * The exercise a page asks for (its `exercise=` on a demo, or the set's item), its numbers and the demo's state
 * for them, written into `page.search` for the demo to read. Null when the page asks for none; an Error names an
 * unknown exercise.
 */
export function prepare(page: PageParams, m: BodiesApi, place: SetPlace | null): Prepared | null {
  let demo = page.demo, id = page.search.get('exercise'), seed: number | null, tolerance: number | null = null, note: string | null = null;
  let within: Record<string, [number, number]> | undefined;
  if (place) {
    const it = place.set.items[place.item]!;
    demo = it.demo; id = it.exercise; tolerance = it.tolerance ?? null; note = it.note ?? null; within = it.ranges;
    seed = it.seed === undefined ? itemSeed(place.studentSeed, place.item) : it.seed === 0 ? null : it.seed;
  } else {
    seed = seedParam(page.search.get('seed'));
  }
  if (id === null || demo === null) return null;
  const exercise = findExercise(demo, id);
  if (!exercise) throw Object.assign(new Error(`unknown exercise ${demo}/${id}`), { code: 'unknown-exercise', id: `${demo}/${id}` });
  const params = paramsOf(m, exercise, seed, within);
  for (const [k, v] of Object.entries(exercise.setup(m, params))) page.search.set(k, v);
  const link = place ? setLink(place, place.item, place.answers, page.search.get('set')!) : { exercise: id, ...(seed === null ? {} : { seed: String(seed) }) };
  return { exercise, params, seed, tolerance, note, place, link };
}

/** The exercise's tolerance as it applies here (a set may replace it). */
const toleranceOf = (p: Prepared): number | null => (p.exercise.answer.kind === 'choice' ? null : (p.tolerance ?? p.exercise.answer.tolerance));

/** The prompt with its parameters filled in, as the page writes numbers. */
export function promptText(p: Pick<Prepared, 'exercise' | 'params'>, lang: Lang): string {
  return p.exercise.prompt[lang].replace(/\{(\w+)\}/g, (_w, k: string) => {
    const v = p.params[k];
    if (v === undefined) return `{${k}}`;
    return p.exercise.show?.[k]?.(v, lang) ?? fmtShort(v, 4);
  });
}

const showAnswer = (a: readonly number[] | string, labels: Map<string, string>) => (typeof a === 'string' ? (labels.get(a) ?? a) : a.length === 1 ? fmt(a[0]!, 6) : fmtList(a, 6));

/**
 * A point answer: a marker dragged on a plot of what the question gives (or moved by the arrow keys once the
 * plot has the focus); after the check the true point appears beside it.
 */
function pointInput(m: BodiesApi, params: Params, kind: Extract<AnswerKind, { kind: 'point' }>, lang: Lang): { element: HTMLElement; read: () => number[]; showTruth: (t: readonly number[] | string) => void } {
  const s = S(lang);
  const guess: [number, number] = [kind.start[0], kind.start[1]];
  let truth: readonly number[] | null = null;
  const canvas = h('canvas', { class: 'plot tall', role: 'img', 'aria-label': s('pointPlot'), tabindex: '0', 'data-value': 'exercise-plot' });
  const plot = new Plot(canvas, (_id, x, y) => { guess[0] = x; guess[1] = y; draw(); }, lang);
  const where = h('p', { class: 'caption', 'data-value': 'exercise-point' });
  function draw(): void {
    plot.draw(pointPicture(m, kind, params, lang, guess, truth, truth === null));
    where.textContent = `${s('yourPoint')}: (${fmtShort(guess[0], 3)}; ${fmtShort(guess[1], 3)})`;
  }
  draw();
  return {
    element: h('div', { class: 'exercise-point' }, canvas, where, h('small', { class: 'caption' }, s('pointHint'))),
    read: () => [guess[0], guess[1]],
    showTruth: (t) => { if (typeof t !== 'string') { truth = t; draw(); } },
  };
}

/**
 * An orientation answer: yaw, pitch and roll sliders (each with its number box, so the keyboard and typed
 * degrees work too) turning a ghost airplane in a small 3D view of its own; after the check the true
 * orientation appears in it, translucent orange, over the guess.
 */
function orientationInput(m: BodiesApi, lang: Lang, backends: readonly Backend[]): { element: HTMLElement; read: () => number[]; showTruth: (t: readonly number[] | string) => void } {
  const s = S(lang);
  const guess = [0, 0, 0];
  const q = () => m.yprToQuat(guess[0]! * DEG, guess[1]! * DEG, guess[2]! * DEG);
  const host = h('div', { class: 'view-host short exercise-view' });
  const view = View3D.mount(host, { backends, lang, label: s('guessView'), grid: true, camera: { azimuth: 0.6, elevation: 0.35, distance: 5 } });
  let truth: readonly number[] | null = null;
  const draw = () => {
    const scene = orientationPicture(Array.from(q()), truth);
    void view.then((v) => v.setScene(scene));
  };
  const names = ['yaw', 'pitch', 'roll'] as const;
  const sliders = names.map((k, i) => slider({
    label: s(k), name: `exercise-${k}`, min: -180, max: 180, step: 1, value: 0, unit: '°',
    onInput: (v) => { guess[i] = v; draw(); },
  }).element);
  draw();
  return {
    element: h('div', { class: 'exercise-orientation' }, h('div', { class: 'triple' }, ...sliders), host),
    read: () => Array.from(q()),
    showTruth: (t) => { if (typeof t !== 'string') { truth = t; draw(); } },
  };
}

/** The question above the demo in `root`; `next` is the link onward in a set. */
export function attach(root: HTMLElement, p: Prepared, m: BodiesApi, lang: Lang, backends: readonly Backend[], next: (answered: Answered) => string | null): void {
  const s = S(lang);
  const ex = p.exercise;
  const opened = performance.now();
  const kind = ex.answer;
  const fill = (t: string, v: Record<string, string | number>) => t.replace(/\{(\w+)\}/g, (_w, k: string) => String(v[k] ?? ''));
  const choices = kind.kind === 'choice' ? kind.options(m, p.params, lang) : [];
  const labels = new Map(choices.map((c) => [c.id, c.label]));
  // Hidden from the start: the demo's numbers never show before the answer, even while it lays itself out.
  root.classList.add('exercise-hiding');
  let controls: Element | null = null;

  const result = h('div', { class: 'exercise-result', role: 'status', 'data-value': 'exercise-result' });
  let input: HTMLElement;
  let read: () => number[] | string;
  /** Shows the truth beside the student's answer where the answer is a picture (the ghost airplane). */
  let showTruth: (truth: readonly number[] | string) => void = () => undefined;
  if (kind.kind === 'choice') {
    input = h('fieldset', { class: 'choices' }, h('legend', {}, s('answer')),
      ...choices.map((c) => h('label', { class: 'row' }, h('input', { type: 'radio', name: 'exercise-choice', value: c.id }), ' ', c.label)));
    read = () => {
      const picked = input.querySelector<HTMLInputElement>('input:checked');
      if (!picked) throw new Error(s('pick'));
      return picked.value;
    };
  } else if (kind.kind === 'point') {
    const guess = pointInput(m, p.params, kind, lang);
    input = guess.element;
    read = guess.read;
    showTruth = guess.showTruth;
  } else if (kind.kind === 'orientation') {
    const guess = orientationInput(m, lang, backends);
    input = guess.element;
    read = guess.read;
    showTruth = guess.showTruth;
  } else {
    const n = kind.kind === 'number' ? 1 : kind.kind === 'quaternion' ? 4 : kind.n;
    const hint = kind.kind === 'angles' ? fill(s('anglesHint'), { n }) : n === 1 ? s('numberHint') : fill(s('numbersHint'), { n });
    const box = h('input', { type: 'text', name: 'exercise-answer', autocomplete: 'off', spellcheck: 'false', inputmode: 'text', 'aria-describedby': 'exercise-hint' });
    input = h('label', { class: 'stack' }, s('answer'), box, h('small', { id: 'exercise-hint', class: 'caption' }, hint));
    read = () => {
      try {
        return readValue(box.value, n).numbers;
      } catch (e) {
        const why = e instanceof ReadError && e.code === 'count' ? fill(s('numbersHint'), { n }) : box.value;
        throw new Error(fill(s('unreadable'), { why }));
      }
    };
  }

  const checkButton = button(s('check'), () => undefined, { type: 'submit', class: 'primary', name: 'exercise-check' });
  const form = h('form', { class: 'exercise-form' }, input, checkButton);
  let done = false;
  form.addEventListener('submit', (ev) => {
    ev.preventDefault();
    if (done) return;
    let answer: number[] | string;
    try {
      answer = read();
    } catch (e) {
      replaceChildren(result, h('p', { class: 'bad' }, (e as Error).message));
      return;
    }
    done = true;
    const truth = ex.truth(m, p.params);
    showTruth(truth);
    const tol = toleranceOf(p);
    const scored = check(m, tol === null || kind.kind === 'choice' ? kind : { ...kind, tolerance: tol }, answer, truth);
    const ms = Math.round(performance.now() - opened);
    root.classList.remove('exercise-hiding');
    controls?.removeAttribute('inert');
    form.querySelectorAll('input, button').forEach((e) => { (e as HTMLInputElement).disabled = true; });
    const onward = next({ a: answer, ms });
    replaceChildren(result,
      h('p', { class: scored.score ? 'good' : 'bad', 'data-score': String(scored.score) }, scored.score ? s('right') : s('wrong')),
      h('dl', { class: 'readout' },
        h('dt', {}, s('yours')), h('dd', { 'data-value': 'exercise-answer' }, showAnswer(answer, labels)),
        h('dt', {}, s('truth')), h('dd', { 'data-value': 'exercise-truth' }, showAnswer(truth, labels)),
        ...(tol === null ? [] : kind.kind === 'orientation'
          ? [h('dt', {}, s('angleError')), h('dd', { 'data-value': 'exercise-error' }, fill(s('error'), { e: `${fmt(scored.error, 1)}°`, t: `${fmt(tol, 0)}°` }))]
          : [h('dt', {}, '±'), h('dd', { 'data-value': 'exercise-error' }, fill(s('error'), { e: fmt(scored.error, 3), t: fmt(tol, 4) }))])),
      h('p', { class: 'caption' }, s('revealed')),
      onward ? h('p', {}, h('a', { href: onward, class: 'button primary', 'data-next': 'true' }, p.place && p.place.item + 1 >= p.place.set.items.length ? s('summaryLink') : s('next'))) : null,
      !p.place ? button(s('another'), () => {
        const u = new URL(location.href);
        u.searchParams.set('seed', String(newSeed()));
        location.href = u.toString();
      }, { class: 'small', name: 'exercise-another' }) : null);
    const msg: ResultMessage = {
      type: MESSAGE_TYPE, version: MESSAGE_VERSION, event: 'result', exercise: `${ex.demo}/${ex.id}`, seed: p.seed, params: p.params,
      answer, truth: typeof truth === 'string' ? truth : [...truth], score: scored.score, error: scored.error, tolerance: tol, time: ms, lang,
      set: p.place ? { title: p.place.set.title ?? null, item: p.place.item, of: p.place.set.items.length } : null,
    };
    post(msg);
    result.focus();
  });

  const place = p.place;
  const panel = h('section', { class: 'exercise', 'aria-labelledby': 'exercise-title', 'data-exercise': `${ex.demo}/${ex.id}` },
    place ? h('div', { class: 'exercise-progress' },
      h('span', {}, fill(s('progress'), { i: place.item + 1, n: place.set.items.length })),
      h('progress', { max: place.set.items.length, value: place.item, 'aria-label': fill(s('progress'), { i: place.item + 1, n: place.set.items.length }) })) : null,
    h('h2', { id: 'exercise-title' }, `${s('exercise')}: ${ex.title[lang]}`),
    h('p', { class: 'caption' }, `${fill(s('slide'), { n: ex.slide })} · ${p.seed === null ? s('slideNumbers') : fill(s('variant'), { seed: p.seed })}`),
    h('p', { class: 'exercise-prompt', 'data-value': 'exercise-prompt' }, promptText(p, lang)),
    p.note ? h('p', { class: 'exercise-note' }, h('strong', {}, `${s('note')}: `), p.note) : null,
    h('p', { class: 'caption' }, s('predict')),
    form, result);
  result.tabIndex = -1;
  setText(checkButton, s('check'));
  // The demo lays itself out (some after loading the bodies module, some again when a mode changes): the
  // question goes in above it each time.
  whenLaidOut(root, () => {
    controls = root.querySelector('.demo-body .controls');
    if (!done) controls?.setAttribute('inert', '');
    if (!panel.isConnected) root.querySelector('.demo-head')?.after(panel);
  });
}

/** Calls `f` whenever `root` holds a demo's layout (its header): now, and after each time the demo lays itself out anew. */
function whenLaidOut(root: HTMLElement, f: () => void): void {
  if (root.querySelector('.demo-head')) f();
  new MutationObserver(() => { if (root.querySelector('.demo-head')) f(); }).observe(root, { childList: true });
}
