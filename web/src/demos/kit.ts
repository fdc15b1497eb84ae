// Pieces every demo uses: the page layout, yaw/pitch/roll sliders, readouts, play/pause, formatting.

import { t as tr, type StringKey } from '../app/i18n';
import { loadBodies, withBodies, type Bodies, type BodiesApi } from '../app/runtime';
import { summarizeBodies } from '../gpu/summary';
import { View3D, type CameraPose, type DragHandles } from '../gpu/view3d';
import { button, slider, type Slider } from '../ui/controls';
import { h, replaceChildren, setText } from '../ui/dom';
import type { DemoContext } from './types';

export { DEG } from '../app/units';

/** Numbers as the page's language writes them (decimal comma in Polish): see ui/numbers.ts. */
export { fmt, fmtList } from '../ui/numbers';

/**
 * What every `mount` starts with: the math API, the demo's strings and the page's shared ones (`L`) in the
 * page's language, and its state read from the URL (malformed parameters reported to the page).
 */
export function begin<K extends string, S>(
  ctx: DemoContext,
  strings: (lang: DemoContext['page']['lang']) => (key: K) => string,
  readState: (p: URLSearchParams, invalid: string[]) => S,
): { m: DemoContext['math']; s: (key: K) => string; L: (key: StringKey) => string; state: S } {
  const lang = ctx.page.lang;
  return { m: ctx.math, s: strings(lang), L: (key) => tr(lang, key), state: readState(ctx.page.search, ctx.page.invalid) };
}

/**
 * The bodies module, its download started when a demo of bodies is imported (before `mount`), so that it
 * overlaps the page's own start. A failed download is reported by `beginBodies`, which awaits it; until then
 * it is not an unhandled rejection.
 */
export function preloadBodies(): Promise<Bodies> {
  const p = loadBodies();
  p.catch(() => undefined);
  return p;
}

/** `begin` for the demos of bodies: the page's math with the bodies module's classes (`preloadBodies`'). */
export async function beginBodies<K extends string, S>(
  ctx: DemoContext,
  strings: (lang: DemoContext['page']['lang']) => (key: K) => string,
  readState: (p: URLSearchParams, invalid: string[]) => S,
  bodies: Promise<Bodies>,
): Promise<{ m: BodiesApi; s: (key: K) => string; L: (key: StringKey) => string; state: S }> {
  const b = begin(ctx, strings, readState);
  return { ...b, m: withBodies(b.m, await bodies) };
}

/** Lays out a demo: title and lead, controls on the left, the 3D view and extras on the right. */
export function layout(
  ctx: DemoContext,
  title: string,
  lead: string,
  controls: (HTMLElement | null)[],
  main: (HTMLElement | null)[],
): void {
  replaceChildren(
    ctx.root,
    h('header', { class: 'demo-head' }, h('h1', {}, title), h('p', { class: 'lead' }, lead)),
    h('div', { class: 'demo-body' }, h('section', { class: 'controls' }, ...controls), h('section', { class: 'main' }, ...main)),
  );
}

export function fieldset(legend: string, ...children: (HTMLElement | null)[]): HTMLElement {
  return h('fieldset', {}, h('legend', {}, legend), ...children);
}

/**
 * A 3D view in a host element; resolves when it started (or showed why it could not). Its text alternative
 * names the scene's bodies and their orientations, or is `summarize`'s.
 */
export function view3d(ctx: DemoContext, label: string, opts: { camera?: CameraPose; grid?: boolean; tall?: boolean; handles?: DragHandles; summarize?: (bodies: Float32Array) => string } = {}) {
  const host = h('div', { class: opts.tall === false ? 'view-host short' : 'view-host' });
  const view = View3D.mount(host, {
    backends: ctx.backends,
    lang: ctx.page.lang,
    label,
    // The text alternative: the demo's own where the bodies are not what the picture is about (particles).
    summarize: opts.summarize ?? ((bodies) => summarizeBodies(bodies, ctx.page.lang, (q) => ctx.math.quatToYpr(q))),
    onFirstFrame: () => ctx.markReady(),
    ...(opts.camera ? { camera: opts.camera } : {}),
    ...(opts.grid === undefined ? {} : { grid: opts.grid }),
    ...(opts.handles ? { handles: opts.handles } : {}),
  });
  return { host, view };
}

export type Triple = [number, number, number];

/**
 * Three sliders for yaw, pitch, roll in degrees, starting at `initial`; after each move `onChange` gets
 * a new triple (the caller's arrays are never written to).
 */
export function yprSliders(ctx: DemoContext, name: string, initial: readonly number[], onChange: (v: Triple) => void): { element: HTMLElement; set(v: readonly number[]): void; relabel(labels: readonly string[]): void } {
  const keys: StringKey[] = ['yaw', 'pitch', 'roll'];
  const current: Triple = [initial[0] ?? 0, initial[1] ?? 0, initial[2] ?? 0];
  const sliders: Slider[] = keys.map((k, i) =>
    slider({
      label: tr(ctx.page.lang, k), name: `${name}-${k}`, min: -180, max: 180, step: 1, value: current[i]!, unit: '°',
      onInput: (v) => { current[i] = v; onChange([...current]); },
    }),
  );
  return {
    element: h('div', { class: 'triple' }, ...sliders.map((s) => s.element)),
    set(v) { v.forEach((x, i) => { if (i < 3) { current[i] = x; sliders[i]?.set(x); } }); },
    relabel(labels) { labels.forEach((l, i) => { sliders[i]?.relabel(l); }); },
  };
}

/** A `<dl>` of labelled values; each value element carries `data-value` for tests. */
export function readout(rows: [label: string | Node, key: string, value: string | Node][]): HTMLElement {
  return h('dl', { class: 'readout' }, ...rows.flatMap(([label, key, value]) => [h('dt', {}, label), h('dd', { 'data-value': key }, value)]));
}

/**
 * Play/pause for a parameter in [0, 1] that loops every `seconds` (a number, or read on every frame where
 * the loop's length changes while it plays: a clip loaded, a speed chosen); a length of 0 holds it at 0.
 */
export function player(ctx: DemoContext, seconds: number | (() => number), get: () => number, set: (t: number) => void): HTMLButtonElement {
  return ticker(ctx, (dt) => {
    const length = typeof seconds === 'number' ? seconds : seconds();
    set(length > 0 ? (get() + dt / length) % 1 : 0);
  });
}

/**
 * Play/pause that calls `frame(dt)` on every animation frame while playing, `dt` the seconds since the
 * last one (0 on the first): for a live simulation. Nothing plays until the button is pressed.
 */
export function ticker(ctx: DemoContext, frame: (dt: number) => void): HTMLButtonElement {
  let playing = false;
  let last = 0;
  const L = (k: StringKey) => tr(ctx.page.lang, k);
  const b = button(L('play'), () => {
    playing = !playing;
    setText(b, L(playing ? 'pause' : 'play'));
    b.setAttribute('aria-pressed', String(playing));
    last = 0;
    if (playing) requestAnimationFrame(tick);
  }, { class: 'play', 'aria-pressed': 'false' });
  function tick(now: number): void {
    if (!playing || !b.isConnected) return;
    const dt = last ? (now - last) / 1000 : 0;
    last = now;
    frame(dt);
    requestAnimationFrame(tick);
  }
  return b;
}

/** A note that corrects a slide, visibly marked. */
export function slideNote(text: string): HTMLElement {
  return h('p', { class: 'slide-note' }, text);
}

/** A 2D plot canvas element. */
export function plotCanvas(label: string, tall = false): HTMLCanvasElement {
  return h('canvas', { class: tall ? 'plot tall' : 'plot', role: 'img', 'aria-label': label });
}
