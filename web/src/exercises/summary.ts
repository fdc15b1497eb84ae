// The end of a problem set: every item's answer against its truth (recomputed from the set and the student's
// seed, so the link alone holds the whole result), the score, the results as JSON to copy or download, each
// item's picture (a point on its plot, an orientation's airplanes, or the demo in the item's state) and a link
// to it, and the summary message to an embedding page.

import type { Lang } from '../app/i18n';
import { writePageParams, type PageParams } from '../app/params';
import type { Backend, BodiesApi } from '../app/runtime';
import { View3D } from '../gpu/view3d';
import { Plot } from '../ui/plot';
import { orientationPicture, pointPicture } from './pictures';
import { button } from '../ui/controls';
import { h, setText } from '../ui/dom';
import { fmt, fmtList } from '../ui/numbers';
import { findExercise } from './catalogue';
import { check } from './check';
import { post, MESSAGE_TYPE, MESSAGE_VERSION, type ResultMessage, type SummaryMessage } from './report';
import { itemSeed } from './seed';
import { paramsOf, type SetPlace } from './session';
import { S } from './strings';

/** Each item's result: the exercise, its numbers, the answer (or none), the truth and the score. */
export function results(m: BodiesApi, place: SetPlace, lang: Lang): Omit<ResultMessage, 'type' | 'version' | 'event'>[] {
  return place.set.items.map((it, i) => {
    const ex = findExercise(it.demo, it.exercise);
    const seed = it.seed === undefined ? itemSeed(place.studentSeed, i) : it.seed === 0 ? null : it.seed;
    const params = ex ? paramsOf(m, ex, seed, it.ranges) : {};
    const truth = ex ? ex.truth(m, params) : [];
    const answered = place.answers[i] ?? null;
    const tolerance = !ex || ex.answer.kind === 'choice' ? null : (it.tolerance ?? ex.answer.tolerance);
    const kind = ex && tolerance !== null && ex.answer.kind !== 'choice' ? { ...ex.answer, tolerance } : ex?.answer;
    const scored = answered && kind ? check(m, kind, answered.a, truth) : { score: 0 as const, error: Number.POSITIVE_INFINITY };
    return {
      exercise: `${it.demo}/${it.exercise}`, seed, params, answer: answered?.a ?? [], truth: typeof truth === 'string' ? truth : [...truth],
      score: scored.score, error: scored.error, tolerance, time: answered?.ms ?? 0, lang,
      set: { title: place.set.title ?? null, item: i, of: place.set.items.length },
    };
  });
}

/**
 * The figure that shows one item's picture at a time: a point answer on its question's plot beside the true
 * point, an orientation answer's airplane under the true one, any other item as its demo in the item's state
 * (embedded, loaded only when asked for).
 */
function pictures(m: BodiesApi, page: PageParams, place: SetPlace, rs: ReturnType<typeof results>, backends: readonly Backend[]) {
  const lang = page.lang;
  const s = S(lang);
  const caption = h('figcaption', { 'data-value': 'picture-caption' });
  const frame = h('div', { class: 'summary-picture-frame' });
  const figure = h('figure', { class: 'summary-picture', 'data-value': 'summary-picture' }, frame, caption);
  let view: Promise<View3D> | null = null;
  let viewHost: HTMLElement | null = null;
  const buttons: HTMLButtonElement[] = [];
  function show(i: number): void {
    const it = place.set.items[i]!;
    const ex = findExercise(it.demo, it.exercise);
    const r = rs[i]!;
    buttons.forEach((b, k) => { b.setAttribute('aria-pressed', String(k === i)); });
    figure.dataset.item = String(i);
    const what = ex?.answer.kind === 'point' ? s('pictureBoth') : ex?.answer.kind === 'orientation' ? s('pictureAirplanes') : s('pictureDemo');
    setText(caption, `${i + 1}. ${ex ? ex.title[lang] : r.exercise} — ${what}`);
    if (!ex) { frame.replaceChildren(); return; }
    const answer = typeof r.answer === 'string' || r.answer.length === 0 ? null : r.answer;
    const truth = typeof r.truth === 'string' ? null : r.truth;
    if (ex.answer.kind === 'point') {
      const canvas = h('canvas', { class: 'plot tall', role: 'img', 'aria-label': s('picturePlot') });
      frame.replaceChildren(canvas);
      new Plot(canvas, undefined, lang).draw(pointPicture(m, ex.answer, r.params, lang, answer, truth, false));
    } else if (ex.answer.kind === 'orientation') {
      viewHost ??= h('div', { class: 'view-host short' });
      frame.replaceChildren(viewHost);
      view ??= View3D.mount(viewHost, { backends, lang, label: s('pictureView'), grid: true, camera: { azimuth: 0.6, elevation: 0.35, distance: 5 } });
      const scene = orientationPicture(answer, truth);
      void view.then((v) => v.setScene(scene));
    } else {
      const src = writePageParams({ ...page, demo: it.demo, embed: true }, ex.setup(m, r.params));
      frame.replaceChildren(h('iframe', { class: 'summary-demo', src, title: `${s('pictureDemo')}: ${ex.title[lang]}`, loading: 'lazy' }));
    }
  }
  const button = (i: number) => {
    const b = h('button', { type: 'button', class: 'small', 'aria-pressed': 'false', 'data-picture': String(i), 'aria-label': `${s('picture')} ${i + 1}` }, s('picture'));
    b.addEventListener('click', () => show(i));
    buttons[i] = b;
    return b;
  };
  return { figure, button, show };
}

/** The summary page for a finished set; `backends` draw an orientation item's picture. */
export function summaryPage(m: BodiesApi, page: PageParams, place: SetPlace, backends: readonly Backend[]): HTMLElement {
  const lang = page.lang;
  const s = S(lang);
  const rs = results(m, place, lang);
  const total = rs.reduce((n, r) => n + r.score, 0);
  const msg: SummaryMessage = { type: MESSAGE_TYPE, version: MESSAGE_VERSION, event: 'summary', title: place.set.title ?? null, score: total, of: rs.length, results: rs };
  post(msg);
  const json = JSON.stringify(msg, null, 2);
  const show = (v: number[] | string) => (typeof v === 'string' ? v : v.length === 0 ? s('notAnswered') : v.length === 1 ? fmt(v[0]!, 6) : fmtList(v, 6));
  const copy = button(s('copyJson'), () => { void navigator.clipboard?.writeText(json).then(() => setText(copy, s('copied'))); }, { class: 'small' });
  const download = button(s('downloadJson'), () => {
    const a = h('a', { href: URL.createObjectURL(new Blob([json], { type: 'application/json' })), download: 'results.json' });
    a.click();
    URL.revokeObjectURL(a.href);
  }, { class: 'small' });
  const picture = pictures(m, page, place, rs, backends);
  const rows = rs.map((r, i) => {
    const it = place.set.items[i]!;
    const ex = findExercise(it.demo, it.exercise);
    const link = ex ? writePageParams({ ...page, demo: it.demo }, ex.setup(m, r.params)) : null;
    return h('tr', { 'data-score': String(r.score) },
      h('td', {}, String(i + 1)),
      h('td', {}, ex ? ex.title[lang] : r.exercise),
      h('td', { 'data-value': `answer-${i}` }, show(r.answer)),
      h('td', { 'data-value': `truth-${i}` }, show(r.truth)),
      h('td', {}, r.score ? '✓' : '✗'),
      h('td', {}, picture.button(i)),
      h('td', {}, link ? h('a', { href: link }, s('open')) : ''));
  });
  // The first item's picture once the page holds the summary (a 3D view sizes itself from its place).
  if (rs.length) queueMicrotask(() => picture.show(0));
  return h('main', { class: 'summary', 'data-ready': 'true' },
    h('h1', {}, place.set.title ? `${s('summary')}: ${place.set.title}` : s('summary')),
    h('p', { class: 'score', 'data-value': 'set-score' }, s('score').replace('{s}', String(total)).replace('{n}', String(rs.length))),
    h('div', { class: 'table-scroll' }, h('table', { class: 'readout-table' },
      h('thead', {}, h('tr', {}, ...['#', s('item'), s('yours'), s('truth'), '', '', ''].map((t) => h('th', { scope: 'col' }, t)))),
      h('tbody', {}, ...rows))),
    picture.figure,
    h('div', { class: 'row' }, copy, download));
}
