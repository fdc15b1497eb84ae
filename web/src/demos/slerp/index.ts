// The slerp demo: two orientations set by yaw/pitch/roll sliders, t and a play button; the airplane
// drawn at slerp(q0, q1, t). State lives in `state`; the numbers come from anim-core; drawing from View3D.

import { t as tr } from '../../app/i18n';
import { View3D } from '../../gpu/view3d';
import { button, slider, type Slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import type { DemoContext } from '../types';
import { readState, writeState, type SlerpState } from './state';

const DEG = Math.PI / 180;
const fmt = (v: number) => (Math.abs(v) < 5e-5 ? 0 : v).toFixed(4);
const fmtQ = (q: ArrayLike<number>) => `[${Array.from(q, fmt).join(', ')}]`;

export async function mount(ctx: DemoContext): Promise<void> {
  const { lang } = ctx.page;
  const L = (k: Parameters<typeof tr>[1]) => tr(lang, k);
  const state: SlerpState = readState(ctx.page.search, ctx.page.invalid);
  let playing = false;

  const readout = h('div', { class: 'readout', 'data-testid': 'slerp-readout' });
  const viewHost = h('div', { class: 'view-host' });
  const view = View3D.mount(viewHost, { backend: ctx.page.backend, lang, label: L('slerpTitle'), onFirstFrame: () => ctx.markReady() });

  const q = (ypr: readonly number[]) => ctx.math.yprToQuat((ypr[0] ?? 0) * DEG, (ypr[1] ?? 0) * DEG, (ypr[2] ?? 0) * DEG);

  function update(): void {
    const q0 = q(state.a);
    const q1 = q(state.b);
    const qt = ctx.math.slerpShortest(q0, q1, state.t);
    const dot = q0.reduce((s, v, i) => s + v * (q1[i] ?? 0), 0);
    const angle = ctx.math.rotationAngleBetween(q0, q1) / DEG;
    replaceChildren(
      readout,
      h('dl', {},
        h('dt', {}, 'q₀'), h('dd', { 'data-value': 'q0' }, fmtQ(q0)),
        h('dt', {}, 'q₁'), h('dd', { 'data-value': 'q1' }, fmtQ(q1)),
        h('dt', {}, `q(${state.t.toFixed(3)})`), h('dd', { 'data-value': 'qt' }, fmtQ(qt)),
        h('dt', {}, L('slerpAngle')), h('dd', { 'data-value': 'angle' }, `${angle.toFixed(2)}°`),
      ),
      dot < 0 ? h('p', { class: 'note' }, L('slerpFlip')) : null,
    );
    void view.then((v) => v.setBodies(new Float32Array([0, 0, 0, 1, ...qt])));
    ctx.setUrlState(writeState(state));
  }

  const triple = (key: 'a' | 'b'): HTMLElement => {
    const names = ['yaw', 'pitch', 'roll'] as const;
    return h('div', { class: 'triple' }, ...names.map((n, i) =>
      slider({
        label: L(n), name: `${key}-${n}`, min: i === 1 ? -90 : -180, max: i === 1 ? 90 : 180, step: 1,
        value: state[key][i] ?? 0, unit: '°',
        onInput: (v) => { state[key][i] = v; update(); },
      }).element));
  };

  const tSlider: Slider = slider({ label: L('slerpT'), name: 't', min: 0, max: 1, step: 0.001, value: state.t, onInput: (v) => { state.t = v; update(); } });
  const playButton = button(L('play'), () => togglePlay(), { class: 'play', 'aria-pressed': 'false' });
  let last = 0;
  function tick(now: number): void {
    if (!playing) return;
    const dt = last ? (now - last) / 1000 : 0;
    last = now;
    state.t = (state.t + dt / 3) % 1;
    tSlider.set(Number(state.t.toFixed(3)));
    update();
    requestAnimationFrame(tick);
  }
  function togglePlay(): void {
    playing = !playing;
    playButton.textContent = L(playing ? 'pause' : 'play');
    playButton.setAttribute('aria-pressed', String(playing));
    last = 0;
    if (playing) requestAnimationFrame(tick);
  }

  replaceChildren(
    ctx.root,
    h('header', { class: 'demo-head' }, h('h1', {}, L('slerpTitle')), h('p', { class: 'lead' }, L('slerpLead'))),
    h('div', { class: 'demo-body' },
      h('section', { class: 'controls' },
        h('fieldset', {}, h('legend', {}, L('slerpStart')), triple('a')),
        h('fieldset', {}, h('legend', {}, L('slerpEnd')), triple('b')),
        h('fieldset', {}, h('legend', {}, L('slerpCurrent')), h('div', { class: 'row' }, tSlider.element, playButton), readout),
      ),
      viewHost,
    ),
  );
  update();
  await view;
}
