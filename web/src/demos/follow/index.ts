// A camera following a moving target (slides 6–7): the simple filter and the speed-regulated one side by
// side, α under the student's hand, the target's path picked or drawn by hand, both trajectories and the
// distance to the target over time, and what changes with the frame rate.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { prepare2d } from '../../ui/canvas2d';
import { Plot } from '../../ui/plot';
import { begin, fieldset, fmt, layout, player, plotCanvas, readout, view3d } from '../kit';
import { formula, math } from '../../ui/mathml';
import type { DemoContext } from '../types';
import { S } from './strings';
import { mean, padDistance, simulateFollow, targetVelocity } from './model';
import { DURATION, FRAME_RATES, MAX_DRAWN_POINTS, readState, writeState, type PathKind } from './state';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the controls and the drawing pad, written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.3, elevation: 0.9, distance: 12, fit: 4 } });
  const top = new Plot(plotCanvas(s('top'), true));
  const dist = new Plot(plotCanvas(s('dist')));
  const values = h('div');
  const rateTable = h('div');
  const pad = h('canvas', { class: 'plot draw-pad', 'aria-label': s('draw') });

  const alphaFor = (rate: number) => (state.tau ? m.alphaFromTimeConstant(0.25, 1 / rate) : state.alpha);
  const simulate = (rate: number) => simulateFollow(m, { path: state.path, drawn: state.drawn, alpha: alphaFor(rate), rate });

  function update(): void {
    const sim = simulate(state.fps);
    const i = Math.min(sim.n - 1, Math.max(0, Math.round(state.time * state.fps) - 1));
    const T = sim.targets.subarray(3 * i, 3 * i + 3);
    const heading = m.followHeading(targetVelocity(sim, i));
    const cam = (c: Float64Array) => c.subarray(3 * (i + 1), 3 * (i + 1) + 3);
    const lift = (c: ArrayLike<number>, y: number) => [c[0]!, c[1]! + y, c[2]!];
    const scene = new SceneBuilder().body({ position: T, rotation: heading, scale: 0.45, axes: 1.3 });
    for (const [c, color, y] of [[sim.simple, Colors.blue, 1.0], [sim.predictive, Colors.purple, 1.6]] as const) {
      const pos = lift(cam(c), y);
      const look = T.map((v, k) => v - pos[k]!);
      scene.body({ kind: 'camera', position: pos, rotation: m.lookRotation(look, [0, 1, 0]), scale: 0.4, tint: color, tintAmount: 0.5 });
      const trail: number[][] = [];
      for (let k = 0; k <= i + 1; k += Math.max(1, Math.round(state.fps / 30))) trail.push(lift(c.subarray(3 * k, 3 * k + 3), y));
      scene.polyline(trail, color);
    }
    const tpath: number[][] = [];
    for (let k = 0; k < sim.n; k += Math.max(1, Math.round(state.fps / 30))) tpath.push(Array.from(sim.targets.subarray(3 * k, 3 * k + 3)));
    scene.polyline(tpath, Colors.orange);
    void view.then((v) => v.setScene(scene.build()));

    const xsOf = (arr: Float64Array, off: number) => Array.from({ length: arr.length / 3 }, (_, k) => arr[3 * k + off]!);
    top.draw({
      x: [-4.5, 4.5], y: [-4.5, 4.5], xLabel: 'x', yLabel: 'z',
      series: [
        { xs: xsOf(sim.targets, 0), ys: xsOf(sim.targets, 2), color: '#f08c1a' },
        { xs: xsOf(sim.simple, 0), ys: xsOf(sim.simple, 2), color: '#4a8cff', width: 1.5 },
        { xs: xsOf(sim.predictive, 0), ys: xsOf(sim.predictive, 2), color: '#a060f0', width: 1.5 },
      ],
      markers: [{ x: T[0]!, y: T[2]!, color: '#f08c1a' }, { x: cam(sim.simple)[0]!, y: cam(sim.simple)[2]!, color: '#4a8cff' }, { x: cam(sim.predictive)[0]!, y: cam(sim.predictive)[2]!, color: '#a060f0' }],
    });
    const ds = Array.from(sim.lagSimple), dp = Array.from(sim.lagPredictive);
    const ts = Array.from({ length: sim.n }, (_, k) => (k + 1) / state.fps);
    dist.draw({
      x: [0, DURATION], y: [0, Math.max(1, ...ds, ...dp) * 1.1], xLabel: 's', yLabel: 'd',
      series: [{ xs: ts, ys: ds, color: '#4a8cff', label: s('simple') }, { xs: ts, ys: dp, color: '#a060f0', label: s('predictive') }],
      cursor: state.time,
    });
    replaceChildren(values, readout([
      ['α', 'alpha', fmt(alphaFor(state.fps), 4)],
      [`${s('lag')}: ${s('simple')}`, 'lag-simple', fmt(mean(ds), 3)],
      [`${s('lag')}: ${s('predictive')}`, 'lag-predictive', fmt(mean(dp), 3)],
    ]));
    replaceChildren(rateTable, frameRateTable());
    drawPad();
    ctx.setUrlState(writeState(state));
  }

  // Mean distance per filter and frame rate, with a fixed α and with α from τ: the table the note refers to.
  // It does not depend on the time shown, so it is computed only when the path or α change.
  let tableKey = '';
  let tableEl: HTMLElement = h('div');
  function frameRateTable(): HTMLElement {
    const key = JSON.stringify([state.path, state.alpha, state.drawn]);
    if (key === tableKey) return tableEl;
    tableKey = key;
    const rows: [string, (r: number) => number, 'lagSimple' | 'lagPredictive'][] = [
      [`${s('simple')}, ${s('fixedShort')}`, () => state.alpha, 'lagSimple'],
      [`${s('simple')}, ${s('tauShort')}`, (r) => m.alphaFromTimeConstant(0.25, 1 / r), 'lagSimple'],
      [`${s('predictive')}, ${s('fixedShort')}`, () => state.alpha, 'lagPredictive'],
      [`${s('predictive')}, ${s('tauShort')}`, (r) => m.alphaFromTimeConstant(0.25, 1 / r), 'lagPredictive'],
    ];
    const rates = [30, 60, 120];
    tableEl = h('div', { class: 'table-box' }, h('table', { class: 'grid-table', 'data-value': 'fps-table' },
      h('caption', {}, s('fpsTable')),
      h('tr', {}, h('th', {}, ''), ...rates.map((r) => h('th', {}, `${r} fps`))),
      ...rows.map(([label, a, which]) => h('tr', {}, h('th', {}, label),
        ...rates.map((r) => h('td', {}, fmt(mean(simulateFollow(m, { path: state.path, drawn: state.drawn, alpha: a(r), rate: r })[which]), 3)))))));
    return tableEl;
  }

  function drawPad(): void {
    const canvas = prepare2d(pad);
    if (!canvas) return;
    const { g, w, h: hh } = canvas;
    g.strokeStyle = '#2a313c'; g.strokeRect(0.5, 0.5, w - 1, hh - 1);
    g.strokeStyle = '#f08c1a'; g.lineWidth = 2; g.beginPath();
    state.drawn.forEach((q, k) => { const X = ((q[0]! + 4.5) / 9) * w, Y = ((q[1]! + 4.5) / 9) * hh; if (k) g.lineTo(X, Y); else g.moveTo(X, Y); });
    g.stroke();
  }
  let drawing = false;
  pad.style.touchAction = 'none';
  const padPoint = (e: PointerEvent): [number, number] => { const r = pad.getBoundingClientRect(); return [((e.clientX - r.left) / r.width) * 9 - 4.5, ((e.clientY - r.top) / r.height) * 9 - 4.5]; };
  pad.addEventListener('pointerdown', (e) => { drawing = true; pad.setPointerCapture(e.pointerId); state.drawn = [padPoint(e)]; });
  pad.addEventListener('pointermove', (e) => {
    if (!drawing) return;
    const q = padPoint(e), last = state.drawn[state.drawn.length - 1]!;
    if (padDistance(q, last) > 0.15 && state.drawn.length < MAX_DRAWN_POINTS) { state.drawn.push(q); drawPad(); }
  });
  pad.addEventListener('pointerup', () => {
    drawing = false;
    if (state.drawn.length >= 2) { state.path = 'drawn'; pathSel.value = 'drawn'; update(); }
  });

  const pathSel = h('select', { name: 'path', 'aria-label': s('path') },
    ...(['circle', 'eight', 'stop', 'drawn'] as PathKind[]).map((k) => h('option', { value: k, selected: state.path === k }, s(k))));
  pathSel.addEventListener('change', () => {
    const v = pathSel.value as PathKind;
    if (v === 'drawn' && state.drawn.length < 2) { pathSel.value = state.path; return; }
    state.path = v; update();
  });
  const fpsSel = h('select', { name: 'fps', 'aria-label': s('fps') }, ...FRAME_RATES.map((r) => h('option', { value: String(r), selected: state.fps === r }, String(r))));
  fpsSel.addEventListener('change', () => { state.fps = Number(fpsSel.value); update(); });
  const tauBox = h('input', { type: 'checkbox', name: 'tau', checked: state.tau });
  tauBox.addEventListener('change', () => { state.tau = tauBox.checked; update(); });
  const timeSlider = slider({ label: s('time'), name: 'time', min: 0, max: DURATION, step: 0.01, value: state.time, unit: 's', onInput: (v) => { state.time = v; update(); } });
  const play = player(ctx, DURATION, () => state.time / DURATION, (t) => { state.time = t * DURATION; timeSlider.set(Number(state.time.toFixed(2))); update(); });

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('path'), pathSel, h('p', { class: 'caption' }, s('draw')), pad),
    fieldset(s('alpha'),
      slider({ label: 'α', name: 'alpha', min: 0.005, max: 0.5, step: 0.005, value: state.alpha, onInput: (v) => { state.alpha = v; update(); } }).element,
      h('label', {}, s('fps'), ' ', fpsSel), h('label', { class: 'check' }, tauBox, ' ', s('tau'))),
    fieldset(s('time'), timeSlider.element, play, values),
  ], [host, h('figure', {}, h('h2', {}, s('formulas')),
    h('p', { class: 'caption' }, s('simple')), math(formula('c_{i+1} = (1 − α) c_i + α T_{i+1},    α ∈ (0, 1)')),
    h('p', { class: 'caption' }, s('predictive')),
    math(formula('v_i = (c_i − c_{i−1})/Δt,    c′_{i+1} = c_i + v_i Δt = 2c_i − c_{i−1}')),
    math(formula('c_{i+1} = (1 − α)(2c_i − c_{i−1}) + α T_{i+1}')),
    h('p', { class: 'caption' }, s('tauFormula')), math(formula('α = 1 − e^{−Δt/τ}'))),
  h('p', { class: 'note' }, s('note')), rateTable, h('div', { class: 'plots' },
    h('figure', {}, top.canvas, h('figcaption', {}, s('top'))),
    h('figure', {}, dist.canvas, h('figcaption', {}, s('dist'))))]);
  update();
  await view;
}
