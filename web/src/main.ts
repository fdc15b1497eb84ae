// The page: reads the URL, builds the shell (header, language switch, copy link; none of it in embed
// mode), then mounts the index or one demo.

import { t, type Lang, type StringKey } from './app/i18n';
import { describeError } from './app/errors';
import { lastPanic, loadBodies, loadRuntime, wasmBytes, withBodies, type BodiesApi, type MathApi } from './app/runtime';
import { readPageParams, writePageParams, type PageParams } from './app/params';
import { findDemo } from './demos/registry';
import { VIEWS } from './gpu/views';
import { button } from './ui/controls';
import { h, replaceChildren } from './ui/dom';
import { setNumberLanguage } from './ui/numbers';
import { keepScrollBoxesFocusable } from './ui/scroll-boxes';

const app = document.getElementById('app') as HTMLElement;
const page: PageParams = readPageParams(location.search, navigator.languages ?? [navigator.language]);
const L = (k: StringKey) => t(page.lang, k);
let demoState: Record<string, string> = {};
/** On an exercise's page, the parameters that keep it one (the exercise, its seed, the set): the demo's own state is the exercise's. */
let sessionLink: Record<string, string> | null = null;

document.documentElement.lang = page.lang;
setNumberLanguage(page.lang);
document.body.classList.toggle('embed', page.embed);
keepScrollBoxesFocusable(app);

function href(changes: Partial<Pick<PageParams, 'demo' | 'lang'>>, state: Record<string, string> = {}): string {
  return writePageParams({ ...page, ...changes }, state);
}

function setUrlState(state: Record<string, string>): void {
  demoState = sessionLink ?? state;
  history.replaceState(null, '', href({}, demoState));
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

/** The index page (its own chunk: a demo page never downloads the outline or the cards' pictures). */
async function index(): Promise<HTMLElement> {
  const { indexPage } = await import('./app/index-page');
  return indexPage(page.lang, (demo) => href({ demo }));
}

/** Whether the page is an exercise, a problem set or the set builder (their code loads only then). */
const wantsExercises = page.search.has('exercise') || page.search.has('set');

async function start(): Promise<void> {
  if (page.search.get('page') === 'sets') {
    const { builderPage } = await import('./exercises/builder');
    shell(builderPage(page));
    return;
  }
  const exercises = wantsExercises ? await import('./exercises/session') : null;
  const place = exercises ? exercises.readSet(page) : null;
  if (place === 'bad') page.invalid.push('set');
  else if (place) {
    const it = place.set.items[place.item];
    if (!it) {
      // Past the last item: the summary, from the link alone.
      const [{ summaryPage }, { math, order }, bodies] = await Promise.all([import('./exercises/summary'), loadRuntime(page.backend), loadBodies()]);
      sessionLink = exercises!.setLink(place, place.item, place.answers, page.search.get('set')!);
      shell(summaryPage(withBodies(math, bodies), page, place, order));
      setUrlState({});
      return;
    }
    page.demo = it.demo;
  }
  if (!page.demo) {
    shell(await index());
    return;
  }
  const info = findDemo(page.demo);
  if (!info) {
    page.invalid.push('demo');
    shell(h('main', { class: 'index' }, h('p', { class: 'notice' }, `${L('unknownDemo')} ${page.demo}`), await index()));
    return;
  }
  const root = h('main', { class: `demo demo-${info.id}`, 'data-demo': info.id });
  shell(root);
  replaceChildren(root, h('p', { class: 'view-status' }, L('loading')));
  const [{ math, order }, module] = await Promise.all([loadRuntime(page.backend), info.load()]);
  exposeForConsole(math);
  let prepared = null;
  let api = math as BodiesApi;
  if (exercises) {
    const at = place && place !== 'bad' ? place : null;
    // The demos of bodies' exercises compute with the bodies module's classes (the demo loads it too).
    if (exercises.exerciseFor(page, at)?.bodies) api = withBodies(math, await loadBodies());
    try {
      prepared = exercises.prepare(page, api, at);
    } catch {
      page.invalid.push('exercise');
    }
  }
  if (prepared) sessionLink = prepared.link;
  const mounted = module.mount({ root, page, math, backends: order, setUrlState, markReady: () => (root.dataset.ready = 'true') });
  if (prepared && exercises) {
    const p = prepared;
    // The question goes in as soon as the demo has laid itself out (before its first 3D frame).
    exercises.attach(root, p, api, page.lang, order, (answered) => {
      if (!p.place) return null;
      const answers = [...p.place.answers];
      answers[p.place.item] = answered;
      return href({}, exercises.setLink(p.place, p.place.item + 1, answers, page.search.get('set')!));
    });
  }
  await mounted;
  showNotices();
}

/**
 * The math API in the browser's console, for students who want to try a formula by hand:
 * `playground.math.slerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3)`.
 */
function exposeForConsole(math: MathApi): void {
  // For course authors (math); for the fault-injection and long-session tests, every 3D view on the page
  // and the bytes of every wasm memory.
  (globalThis as { playground?: object }).playground = { math, views: VIEWS, wasmBytes };
}

let fatalShown = false;

/** Shows an error that stopped the page (once), with a Rust panic's own message where there was one. */
function showFatal(e: unknown): void {
  if (fatalShown) return;
  fatalShown = true;
  const msg = describeError(e, page.lang, lastPanic());
  app.prepend(h('div', { class: 'gpu-message fatal', role: 'alert' },
    h('strong', {}, L('errorTitle')), h('pre', {}, msg), button(L('reload'), () => location.reload())));
}

// What the demos' own event handlers throw from inside wasm lands here: a trap (a Rust panic) is shown
// in the page, as is anything thrown while the page was starting.
window.addEventListener('error', (ev) => {
  if (ev.error instanceof WebAssembly.RuntimeError || lastPanic()) showFatal(ev.error);
});
window.addEventListener('unhandledrejection', (ev) => {
  if (ev.reason instanceof WebAssembly.RuntimeError || lastPanic()) showFatal(ev.reason);
});

start().catch(showFatal);
