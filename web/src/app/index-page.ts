// The index page: the lecture's outline (slides 1–3) as a map to the demos, then a card per demo. A chunk
// of its own, loaded only where there is no demo to show.

import { t, type Lang, type StringKey } from './i18n';
import { OUTLINE } from './outline';
import { DEMOS, findDemo } from '../demos/registry';
import { demoPicture } from '../ui/pictures';
import { h } from '../ui/dom';

/** The index in `lang`; `link(id)` is the URL of demo `id` (null: the index itself). */
export function indexPage(lang: Lang, link: (demo: string | null) => string): HTMLElement {
  const L = (k: StringKey) => t(lang, k);
  return h('main', { class: 'index', 'data-ready': 'true' },
    h('h1', {}, L('siteTitle')),
    h('p', { class: 'lead' }, L('siteSubtitle')),
    h('p', { class: 'for-lecturers' }, L('forLecturers'), ' ', h('a', { href: `?page=sets&lang=${lang}`, 'data-builder': 'true' }, L('setsLink'))),
    outline(lang, link),
    h('h2', {}, L('allDemos')),
    h('ul', { class: 'cards' }, ...DEMOS.map((d) =>
      h('li', {}, h('a', { href: link(d.id), 'data-demo': d.id },
        demoPicture(d.id), h('strong', {}, L(d.title)), h('span', {}, L(d.card)), h('small', {}, `${L(/^\d+$/.test(d.slides) ? 'slide' : 'slides')} ${d.slides}`))))),
  );
}

/** Slides 1–3 as a map: each technique links to the demos that show it, or says there is none yet. */
function outline(lang: Lang, link: (demo: string | null) => string): HTMLElement {
  const L = (k: StringKey) => t(lang, k);
  const title = (id: string) => L(findDemo(id)?.title ?? 'unknownDemo');
  return h('section', { class: 'outline', 'aria-labelledby': 'outline-title' },
    h('h2', { id: 'outline-title' }, L('outlineTitle')),
    h('div', { class: 'outline-slides' }, ...OUTLINE.map((s) => h('div', { class: 'outline-slide' },
      h('h3', {}, `${L('slide').replace(/^./, (c) => c.toUpperCase())} ${s.slide}: ${s[lang]}`),
      h('ul', {}, ...s.techniques.map((tech) => h('li', { 'data-technique': tech.en },
        h('span', {}, tech[lang]), ' — ',
        ...(tech.demos.length
          ? tech.demos.flatMap((id, i) => [i ? ', ' : '', h('a', { href: link(id) }, title(id))])
          : [h('em', { class: 'none-yet' }, L('noDemoYet'))]))))))));
}
