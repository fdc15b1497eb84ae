// The lecturer's page for problem sets (`?page=sets`): pick exercises from any demo, choose each one's variant
// (every student their own, the slide's numbers, or one fixed seed), a tolerance and a note; get one link and a
// JSON file for the whole set, or load a JSON file to edit it.

import { t } from '../app/i18n';
import { writePageParams, type PageParams } from '../app/params';
import { DEMOS } from '../demos/registry';
import { button } from '../ui/controls';
import { h, replaceChildren, setText } from '../ui/dom';
import { EXERCISES, ofDemo } from './catalogue';
import { draw } from './seed';
import { promptText } from './session';
import { encodeSet, validSet, type ProblemSet, type SetItem } from './sets';
import { BUILDER } from './strings';

export function builderPage(page: PageParams): HTMLElement {
  const lang = page.lang;
  const s = BUILDER(lang);
  const set: ProblemSet = { v: 1, items: [] };
  const demos = DEMOS.filter((d) => ofDemo(d.id).length > 0);

  const title = h('input', { type: 'text', name: 'set-title', maxlength: '200', 'aria-label': s('setTitle') });
  title.addEventListener('input', () => { set.title = title.value.trim() || undefined as unknown as string; if (!set.title) delete set.title; refresh(); });
  const demoSel = h('select', { name: 'set-demo', 'aria-label': s('demo') }, ...demos.map((d) => h('option', { value: d.id }, t(lang, d.title))));
  const exSel = h('select', { name: 'set-exercise', 'aria-label': s('exercise') });
  const variant = h('select', { name: 'set-variant', 'aria-label': s('variant') },
    h('option', { value: 'student' }, s('perStudent')), h('option', { value: 'slide' }, s('slideNumbers')), h('option', { value: 'fixed' }, s('fixed')));
  const seedBox = h('input', { type: 'number', name: 'set-seed', min: '1', max: '2147483647', value: '1', 'aria-label': s('seed') });
  const tolBox = h('input', { type: 'text', name: 'set-tolerance', inputmode: 'decimal', 'aria-label': s('tolerance') });
  const noteBox = h('input', { type: 'text', name: 'set-note', maxlength: '500', 'aria-label': s('note') });
  const preview = h('p', { class: 'caption', 'data-value': 'set-preview' });
  /** The chosen exercise's parameters, each with its range's ends to narrow. */
  const rangesBox = h('div', { class: 'set-ranges', 'data-value': 'set-ranges' });
  let rangeInputs: { key: string; lo: HTMLInputElement; hi: HTMLInputElement; own: [number, number] }[] = [];
  const list = h('ol', { class: 'set-items', 'data-value': 'set-items' });
  const linkBox = h('input', { type: 'text', readonly: true, name: 'set-link', 'aria-label': s('link') });
  const open = h('a', { href: '#', class: 'button', 'data-value': 'set-open' }, s('open'));
  const message = h('p', { class: 'note', role: 'status' });

  function fillExercises(): void {
    replaceChildren(exSel, ...ofDemo(demoSel.value).map((e) => h('option', { value: e.id }, `${e.title[lang]} (${s('slide')} ${e.slide})`)));
    fillRanges();
  }
  function fillRanges(): void {
    const ex = EXERCISES.find((e) => e.demo === demoSel.value && e.id === exSel.value);
    rangeInputs = Object.entries(ex?.ranges ?? {}).map(([key, r]) => {
      const own: [number, number] = 'values' in r ? [Math.min(...r.values), Math.max(...r.values)] : [r.min, r.max];
      const box = (v: number, end: string) => {
        const i = h('input', { type: 'number', name: `set-range-${key}-${end}`, value: String(v), step: 'any', 'aria-label': `${key}: ${s(end === 'lo' ? 'from' : 'to')}` });
        i.addEventListener('input', showPreview);
        return i;
      };
      return { key, lo: box(own[0], 'lo'), hi: box(own[1], 'hi'), own };
    });
    replaceChildren(rangesBox, ...(rangeInputs.length ? [h('span', {}, s('ranges'))] : []),
      ...rangeInputs.map((r) => h('label', { class: 'row' }, r.key, ' ', s('from'), ' ', r.lo, ' ', s('to'), ' ', r.hi)));
    showPreview();
  }
  function current(): SetItem {
    const item: SetItem = { demo: demoSel.value, exercise: exSel.value };
    if (variant.value === 'slide') item.seed = 0;
    if (variant.value === 'fixed') item.seed = Math.max(1, Math.min(2147483647, Math.round(Number(seedBox.value) || 1)));
    const tol = Number(tolBox.value.replace(',', '.'));
    if (tolBox.value.trim() !== '' && tol > 0) item.tolerance = tol;
    if (noteBox.value.trim()) item.note = noteBox.value.trim();
    // Only the ranges the lecturer narrowed (within the exercise's own).
    const narrowed = rangeInputs.flatMap((r) => {
      const lo = Math.max(r.own[0], Number(r.lo.value)), hi = Math.min(r.own[1], Number(r.hi.value));
      return Number.isFinite(lo) && Number.isFinite(hi) && lo <= hi && (lo !== r.own[0] || hi !== r.own[1]) ? [[r.key, [lo, hi]] as const] : [];
    });
    if (narrowed.length) item.ranges = Object.fromEntries(narrowed) as Record<string, [number, number]>;
    return item;
  }
  function showPreview(): void {
    const it = current();
    const ex = EXERCISES.find((e) => e.demo === it.demo && e.id === it.exercise);
    if (!ex) return;
    // A variant per student: show the first student's, seed 1, as an example.
    const params = draw(ex.ranges, ex.defaults, it.seed === undefined ? 1 : it.seed === 0 ? null : it.seed, it.ranges);
    setText(preview, `${promptText({ exercise: ex, params }, lang)}${it.seed === undefined ? ` ${s('perStudentNote')}` : ''}`);
  }
  function refresh(): void {
    replaceChildren(list, ...set.items.map((it, i) => {
      const ex = EXERCISES.find((e) => e.demo === it.demo && e.id === it.exercise);
      const variantText = it.seed === undefined ? s('perStudent') : it.seed === 0 ? s('slideNumbers') : `${s('fixed')} ${it.seed}`;
      const rangeText = it.ranges ? ` · ${Object.entries(it.ranges).map(([k, [lo, hi]]) => `${k} ∈ [${lo}, ${hi}]`).join(', ')}` : '';
      return h('li', {},
        h('span', {}, `${t(lang, DEMOS.find((d) => d.id === it.demo)!.title)}: ${ex?.title[lang] ?? it.exercise} · ${variantText}${it.tolerance ? ` · ±${it.tolerance}` : ''}${rangeText}${it.note ? ` · ${it.note}` : ''}`),
        button('↑', () => { if (i > 0) { [set.items[i - 1], set.items[i]] = [set.items[i]!, set.items[i - 1]!]; refresh(); } }, { class: 'small', 'aria-label': `${s('up')} ${i + 1}` }),
        button('↓', () => { if (i + 1 < set.items.length) { [set.items[i + 1], set.items[i]] = [set.items[i]!, set.items[i + 1]!]; refresh(); } }, { class: 'small', 'aria-label': `${s('down')} ${i + 1}` }),
        button('✕', () => { set.items.splice(i, 1); refresh(); }, { class: 'small', 'aria-label': `${s('remove')} ${i + 1}` }));
    }));
    const ready = set.items.length > 0;
    const link = ready ? `${location.origin}${location.pathname}${writePageParams({ ...page, demo: null }, { set: encodeSet(set) })}` : '';
    linkBox.value = link;
    open.setAttribute('href', ready ? link : '#');
    open.toggleAttribute('aria-disabled', !ready);
  }

  demoSel.addEventListener('change', fillExercises);
  exSel.addEventListener('change', fillRanges);
  for (const e of [variant, seedBox, tolBox, noteBox]) e.addEventListener('input', showPreview);
  const add = button(s('add'), () => { set.items.push(current()); refresh(); }, { name: 'set-add', class: 'primary' });
  const copy = button(s('copy'), () => { void navigator.clipboard?.writeText(linkBox.value).then(() => setText(copy, s('copied'))); }, { class: 'small', name: 'set-copy' });
  const save = button(s('save'), () => {
    const a = h('a', { href: URL.createObjectURL(new Blob([JSON.stringify(set, null, 2)], { type: 'application/json' })), download: 'problem-set.json' });
    a.click();
    URL.revokeObjectURL(a.href);
  }, { class: 'small', name: 'set-save' });
  const load = h('input', { type: 'file', accept: '.json,application/json', name: 'set-load', 'aria-label': s('load') });
  load.addEventListener('change', () => {
    const f = load.files?.[0];
    if (!f) return;
    void f.text().then((text) => {
      let parsed: ProblemSet | null = null;
      try { parsed = validSet(JSON.parse(text)); } catch { parsed = null; }
      if (!parsed) { setText(message, s('badFile')); return; }
      set.items = parsed.items;
      if (parsed.title) { set.title = parsed.title; title.value = parsed.title; }
      setText(message, '');
      refresh();
    });
  });

  fillExercises();
  refresh();
  return h('main', { class: 'builder', 'data-ready': 'true' },
    h('h1', {}, s('heading')),
    h('p', { class: 'lead' }, s('lead')),
    h('fieldset', {}, h('legend', {}, s('setTitle')), title),
    h('fieldset', {}, h('legend', {}, s('addItem')),
      h('label', { class: 'row' }, s('demo'), ' ', demoSel), h('label', { class: 'row' }, s('exercise'), ' ', exSel),
      h('label', { class: 'row' }, s('variant'), ' ', variant, ' ', seedBox),
      h('label', { class: 'row' }, s('tolerance'), ' ', tolBox), h('label', { class: 'row' }, s('note'), ' ', noteBox),
      rangesBox, preview, add),
    h('h2', {}, s('items')), list,
    h('fieldset', {}, h('legend', {}, s('link')), linkBox, h('div', { class: 'row' }, copy, open, save, h('label', { class: 'row' }, s('load'), ' ', load)), message));
}
