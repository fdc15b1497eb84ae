// The page: reads the URL, builds the shell (header, language switch, copy link; none of it in embed
// mode), then mounts the index or one demo.

import { t, type Lang, type StringKey } from './app/i18n';
import { loadRuntime } from './app/runtime';
import { readPageParams, writePageParams, type PageParams } from './app/params';
import { DEMOS, findDemo } from './demos/registry';
import { button } from './ui/controls';
import { demoPicture } from './ui/pictures';
import { h, replaceChildren } from './ui/dom';

const app = document.getElementById('app') as HTMLElement;
const page: PageParams = readPageParams(location.search, navigator.languages ?? [navigator.language]);
const L = (k: StringKey) => t(page.lang, k);
let demoState: Record<string, string> = {};

document.documentElement.lang = page.lang;
document.body.classList.toggle('embed', page.embed);

function href(changes: Partial<Pick<PageParams, 'demo' | 'lang'>>, state: Record<string, string> = {}): string {
  return writePageParams({ ...page, ...changes }, state);
}

function setUrlState(state: Record<string, string>): void {
  demoState = state;
  history.replaceState(null, '', href({}, state));
}

function langSwitch(): HTMLElement {
  const other: Lang = page.lang === 'pl' ? 'en' : 'pl';
  const link = h('a', { href: href({ lang: other }, demoState), hreflang: other, lang: other, class: 'lang' }, other === 'pl' ? 'Polski' : 'English');
  // Keep the demo's current state when switching language.
  link.addEventListener('click', () => link.setAttribute('href', href({ lang: other }, demoState)));
  return h('nav', { 'aria-label': L('language') }, link);
}

function copyLinkButton(): HTMLElement {
  const b = button(L('copyLink'), () => {
    void navigator.clipboard?.writeText(location.href).then(
      () => (b.textContent = L('linkCopied')),
      () => window.prompt(L('copyLink'), location.href),
    );
  }, { class: 'small' });
  return b;
}

const notices = h('p', { class: 'notice', role: 'status', hidden: true });

/** Shows which URL parameters were invalid (the page's own, and the demo's once it has read its state). */
function showNotices(): void {
  notices.hidden = page.invalid.length === 0;
  notices.textContent = `${L('badUrl')} ${[...new Set(page.invalid)].join(', ')}`;
}

function shell(content: HTMLElement): void {
  showNotices();
  if (page.embed) {
    replaceChildren(app, notices, content);
    return;
  }
  replaceChildren(
    app,
    h('header', { class: 'site' },
      h('a', { href: href({ demo: null }), class: 'home' }, L('siteTitle')),
      h('div', { class: 'site-tools' }, page.demo ? copyLinkButton() : null, langSwitch()),
    ),
    notices,
    content,
  );
}

function index(): HTMLElement {
  return h('main', { class: 'index', 'data-ready': 'true' },
    h('h1', {}, L('siteTitle')),
    h('p', { class: 'lead' }, L('siteSubtitle')),
    h('ul', { class: 'cards' }, ...DEMOS.map((d) =>
      h('li', {}, h('a', { href: href({ demo: d.id }), 'data-demo': d.id },
        demoPicture(d.id), h('strong', {}, L(d.title)), h('span', {}, L(d.card)), h('small', {}, `${L(/^\d+$/.test(d.slides) ? 'slide' : 'slides')} ${d.slides}`))))),
  );
}

async function start(): Promise<void> {
  if (!page.demo) {
    shell(index());
    return;
  }
  const info = findDemo(page.demo);
  if (!info) {
    page.invalid.push('demo');
    shell(h('main', { class: 'index' }, h('p', { class: 'notice' }, `${L('unknownDemo')} ${page.demo}`), index()));
    return;
  }
  const root = h('main', { class: `demo demo-${info.id}`, 'data-demo': info.id });
  shell(root);
  replaceChildren(root, h('p', { class: 'view-status' }, L('loading')));
  const [{ math, order }, module] = await Promise.all([loadRuntime(page.backend), info.load()]);
  await module.mount({ root, page, math, backends: order, setUrlState, markReady: () => (root.dataset.ready = 'true') });
  showNotices();
}

function showFatal(e: unknown): void {
  const msg = e instanceof Error ? e.message : String(e);
  app.append(h('div', { class: 'gpu-message', role: 'alert' }, h('strong', {}, L('gpuErrorTitle')), h('pre', {}, msg)));
}

start().catch(showFatal);
