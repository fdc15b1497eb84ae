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

  const title = h('input', { type: 'text', name: 'set-title', maxlength: '200' });
  title.addEventListener('input', () => { set.title = title.value.trim() || undefined as unknown as string; if (!set.title) delete set.title; refresh(); });
  const demoSel = h('select', { name: 'set-demo', 'aria-label': s('demo') }, ...demos.map((d) => h('option', { value: d.id }, t(lang, d.title))));
  const exSel = h('select', { name: 'set-exercise', 'aria-label': s('exercise') });
  const variant = h('select', { name: 'set-variant', 'aria-label': s('variant') },
    h('option', { value: 'student' }, s('perStudent')), h('option', { value: 'slide' }, s('slideNumbers')), h('option', { value: 'fixed' }, s('fixed')));
  const seedBox = h('input', { type: 'number', name: 'set-seed', min: '1', max: '2147483647', value: '1', 'aria-label': s('seed') });
  const tolBox = h('input', { type: 'text', name: 'set-tolerance', inputmode: 'decimal', 'aria-label': s('tolerance') });
  const noteBox = h('input', { type: 'text', name: 'set-note', maxlength: '500', 'aria-label': s('note') });
  const preview = h('p', { class: 'caption', 'data-value': 'set-preview' });
  const list = h('ol', { class: 'set-items', 'data-value': 'set-items' });
  const linkBox = h('input', { type: 'text', readonly: true, name: 'set-link', 'aria-label': s('link') });
  const open = h('a', { href: '#', class: 'button', 'data-value': 'set-open' }, s('open'));
  const message = h('p', { class: 'note', role: 'status' });

  function fillExercises(): void {
    replaceChildren(exSel, ...ofDemo(demoSel.value).map((e) => h('option', { value: e.id }, `${e.title[lang]} (${s('slide')} ${e.slide})`)));
    showPreview();
  }
  function current(): SetItem {
    const item: SetItem = { demo: demoSel.value, exercise: exSel.value };
    if (variant.value === 'slide') item.seed = 0;
    if (variant.value === 'fixed') item.seed = Math.max(1, Math.min(2147483647, Math.round(Number(seedBox.value) || 1)));
    const tol = Number(tolBox.value.replace(',', '.'));
    if (tolBox.value.trim() !== '' && tol > 0) item.tolerance = tol;
    if (noteBox.value.trim()) item.note = noteBox.value.trim();
    return item;
  }
  function showPreview(): void {
    const it = current();
    const ex = EXERCISES.find((e) => e.demo === it.demo && e.id === it.exercise);
    if (!ex) return;
    const params = draw(ex.ranges, ex.defaults, it.seed === undefined ? null : it.seed === 0 ? null : it.seed);
    setText(preview, `${promptText({ exercise: ex, params }, lang)}${it.seed === undefined ? ` ${s('perStudentNote')}` : ''}`);
  }
  function refresh(): void {
    replaceChildren(list, ...set.items.map((it, i) => {
      const ex = EXERCISES.find((e) => e.demo === it.demo && e.id === it.exercise);
      const variantText = it.seed === undefined ? s('perStudent') : it.seed === 0 ? s('slideNumbers') : `${s('fixed')} ${it.seed}`;
      return h('li', {},
        h('span', {}, `${t(lang, DEMOS.find((d) => d.id === it.demo)!.title)}: ${ex?.title[lang] ?? it.exercise} · ${variantText}${it.tolerance ? ` · ±${it.tolerance}` : ''}${it.note ? ` · ${it.note}` : ''}`),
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
  for (const e of [exSel, variant, seedBox, tolBox, noteBox]) e.addEventListener('input', showPreview);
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
      preview, add),
    h('h2', {}, s('items')), list,
    h('fieldset', {}, h('legend', {}, s('link')), linkBox, h('div', { class: 'row' }, copy, open, save, h('label', { class: 'row' }, s('load'), ' ', load)), message));
}
