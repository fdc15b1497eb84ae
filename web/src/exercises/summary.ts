// The end of a problem set: every item's answer against its truth (recomputed from the set and the student's
// seed, so the link alone holds the whole result), the score, the results as JSON to copy or download, a link
// to each item's picture, and the summary message to an embedding page.

import type { Lang } from '../app/i18n';
import { writePageParams, type PageParams } from '../app/params';
import type { BodiesApi } from '../app/runtime';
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

/** The summary page for a finished set. */
export function summaryPage(m: BodiesApi, page: PageParams, place: SetPlace): HTMLElement {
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
  const rows = rs.map((r, i) => {
    const it = place.set.items[i]!;
    const ex = findExercise(it.demo, it.exercise);
    const picture = ex ? writePageParams({ ...page, demo: it.demo }, ex.setup(m, r.params)) : null;
    return h('tr', { 'data-score': String(r.score) },
      h('td', {}, String(i + 1)),
      h('td', {}, ex ? ex.title[lang] : r.exercise),
      h('td', { 'data-value': `answer-${i}` }, show(r.answer)),
      h('td', { 'data-value': `truth-${i}` }, show(r.truth)),
      h('td', {}, r.score ? '✓' : '✗'),
      h('td', {}, picture ? h('a', { href: picture }, s('open')) : ''));
  });
  return h('main', { class: 'summary', 'data-ready': 'true' },
    h('h1', {}, place.set.title ? `${s('summary')}: ${place.set.title}` : s('summary')),
    h('p', { class: 'score', 'data-value': 'set-score' }, s('score').replace('{s}', String(total)).replace('{n}', String(rs.length))),
    h('table', { class: 'readout-table' },
      h('thead', {}, h('tr', {}, ...['#', s('item'), s('yours'), s('truth'), '', ''].map((t) => h('th', { scope: 'col' }, t)))),
      h('tbody', {}, ...rows)),
    h('div', { class: 'row' }, copy, download));
}
