// Hermite curves and ease-in (slides 4–5): the four basis functions with the slide's table; the ease-in
// motion with p0, v0, p1, u0, u1 under the student's hands (drag the points and the velocity arrow, or type
// numbers); a body moving along it and its speed stopping at u1; the same curve as a Bézier curve.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider, type Slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { factor, formula, math } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { DEG, begin, fieldset, fmt, layout, player, plotCanvas, readout, view3d } from '../kit';
import { fmtExp, listSeparator } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { S } from './strings';
import { readState, writeState } from './state';

const COLORS = ['#e5534b', '#46b45a', '#4a7bff', '#f0c419'];
const U_RANGE: [number, number] = [0, 4];

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the sliders and by dragging, written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.2, elevation: 0.5, distance: 9 }, tall: false });
  const basisPlot = new Plot(plotCanvas(s('basis')));
  const curvePlot = new Plot(plotCanvas(s('curve')), (id, x, y) => {
    if (id === 'p0') { state.p0 = clamp(y, -8, 8); state.u0 = clamp(x, U_RANGE[0], state.u1 - 0.1); }
    if (id === 'p1') { state.p1 = clamp(y, -8, 8); state.u1 = clamp(x, state.u0 + 0.1, U_RANGE[1]); }
    // The arrow's tip is (u0 + Δu, p0 + v0 Δu) in the plot: its slope is v0 (pixels to a value, no formula).
    if (id === 'v0') { const dx = x - state.u0; if (dx > 0.05) state.v0 = clamp((y - state.p0) / dx, -20, 20); }
    syncSliders();
    update();
  }, ctx.page.lang);
  const speedPlot = new Plot(plotCanvas(s('speed')));
  // Drag x0, x1 (the ends), the arrows v0, v1 (the tangents) or the Bézier points p1, p2: one curve.
  const genPlot = new Plot(plotCanvas(s('genPlot')), (id, x, y) => {
    const c = (v: number) => clamp(v, -20, 20);
    if (id === 'x0') state.x0 = clamp(y, -3, 4);
    if (id === 'x1') state.x1 = clamp(y, -3, 4);
    // The arrows' tips, as on the ease-in plot: their slopes are the velocities.
    if (id === 'v0' && x > 0.02) state.gv0 = c((y - state.x0) / x);
    if (id === 'v1' && x > 1.02) state.gv1 = c((y - state.x1) / (x - 1));
    // A dragged Bézier point: the Hermite velocities of the control polygon (anim-core's bezierToHermite).
    if (id === 'p1' || id === 'p2') {
      const ctrl = m.hermiteToBezier(state.x0, state.gv0, state.gv1, state.x1) as number[];
      ctrl[id === 'p1' ? 1 : 2] = y;
      const [, v0, v1] = m.bezierToHermite(ctrl[0]!, ctrl[1]!, ctrl[2]!, ctrl[3]!) as number[];
      if (id === 'p1') state.gv0 = c(v0!);
      else state.gv1 = c(v1!);
    }
    update();
  }, ctx.page.lang);
  const genBox = h('div', { 'data-value': 'general-formulas' });
  const tableBox = h('div', { class: 'table-box' });
  const values = h('div');
  const formulaBox = h('div', { 'data-value': 'hermite-formulas' });
  const clamp = (v: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, v));

  function update(): void {
    const { p0, v0, p1, u0, u1, u } = state;
    const us = Array.from({ length: 161 }, (_, i) => U_RANGE[0] + (i / 160) * (U_RANGE[1] - U_RANGE[0]));
    const qs = us.map((x) => m.easeIn(p0, v0, p1, u0, u1, x) as number);
    const vs = us.map((x) => m.easeInVelocity(p0, v0, p1, u0, u1, x) as number);
    // As a Bézier curve in the (u, q) plane: u is linear, so its control points are evenly spaced in u.
    const d = u1 - u0;
    const ctrl = m.hermiteToBezier(p0, d * v0, 0, p1) as number[];
    const bezU = Array.from({ length: 41 }, (_, i) => i / 40);
    const bez = bezU.map((w) => m.bezierPoint(ctrl[0]!, ctrl[1]!, ctrl[2]!, ctrl[3]!, w) as number);
    const herm = bezU.map((w) => m.easeIn(p0, v0, p1, u0, u1, u0 + w * d) as number);
    const maxDiff = Math.max(...bez.map((b, i) => Math.abs(b - herm[i]!)));
    const arrowLen = Math.min(0.8, d / 2);
    curvePlot.draw({
      x: U_RANGE, y: [-8, 8], xLabel: 'u', yLabel: 'q',
      series: [
        { xs: us, ys: qs, color: '#f08c1a', label: 'Hermite' },
        { xs: bezU.map((w) => u0 + w * d), ys: bez, color: '#9cc0ff', dash: [5, 4], label: 'Bézier', width: 1.5 },
        { xs: [u0, u0 + d / 3, u0 + (2 * d) / 3, u1], ys: ctrl, color: '#5b6472', width: 1, dash: [2, 3] },
      ],
      markers: [
        { x: u0, y: p0, color: '#e6e9ee', label: 'p₀', handle: 'p0' },
        { x: u1, y: p1, color: '#e6e9ee', label: 'p₁', handle: 'p1' },
        { x: u0 + d / 3, y: ctrl[1]!, color: '#9cc0ff' },
        { x: u0 + (2 * d) / 3, y: ctrl[2]!, color: '#9cc0ff' },
        { x: u, y: m.easeIn(p0, v0, p1, u0, u1, u) as number, color: '#ffd27a' },
      ],
      arrows: [{ x: u0, y: p0, dx: arrowLen, dy: v0 * arrowLen, color: '#46b45a', handle: 'v0', label: 'v₀' }],
      cursor: u,
    });
    speedPlot.draw({ x: U_RANGE, y: [Math.min(-1, ...vs) * 1.1, Math.max(1, ...vs) * 1.1], xLabel: 'u', yLabel: "q'", series: [{ xs: us, ys: vs, color: '#46b45a' }], cursor: u });

    const scene = new SceneBuilder();
    const yaw90 = m.yprToQuat(90 * DEG, 0, 0); // nose along +x: the direction of motion
    for (let g = u0; g <= u1 + 1e-9; g += 0.1 * d) {
      scene.body({ position: [m.easeIn(p0, v0, p1, u0, u1, g) as number, 0, 0], rotation: yaw90, scale: 0.35, opacity: 0.2 });
    }
    scene.body({ position: [m.easeIn(p0, v0, p1, u0, u1, u) as number, 0, 0], rotation: yaw90, scale: 0.5, axes: 1.4 })
      .segment([p0, -0.4, 0], [p1, -0.4, 0], Colors.grey).point([p0, -0.4, 0], Colors.white).point([p1, -0.4, 0], Colors.orange);
    void view.then((v) => v.setScene(scene.build()));
    replaceChildren(values, readout([
      [s('position'), 'q', fmt(m.easeIn(p0, v0, p1, u0, u1, u) as number)],
      [s('velocity'), 'v', fmt(m.easeInVelocity(p0, v0, p1, u0, u1, u) as number)],
      ["q'(u₀)", 'v-start', fmt(m.easeInVelocity(p0, v0, p1, u0, u1, u0) as number)],
      ["q'(u₁)", 'v-end', fmt(m.easeInVelocity(p0, v0, p1, u0, u1, u1) as number)],
      [s('diff'), 'bezier-diff', fmtExp(maxDiff)],
    ]));
    showFormulas(p0, v0, p1, u0, u1, u, ctrl);
    showGeneral();
    ctx.setUrlState(writeState(state));
  }

  /** Slide 5's general Hermite curve and the same curve as a Bézier curve, drawn and written out at gu. */
  function showGeneral(): void {
    const { x0, gv0: v0, gv1: v1, x1, gu } = state;
    const ctrl = m.hermiteToBezier(x0, v0, v1, x1) as number[];
    const us = Array.from({ length: 101 }, (_, i) => i / 100);
    const L = 0.18; // arrow length along u, in the plot's units (drawing only)
    genPlot.draw({
      x: [-0.1, 1.3], y: [-3, 4], xLabel: 'u', yLabel: 'q',
      series: [
        { xs: us, ys: us.map((w) => m.hermite(x0, v0, v1, x1, w) as number), color: '#f08c1a', label: 'Hermite' },
        { xs: us, ys: us.map((w) => m.bezierPoint(ctrl[0]!, ctrl[1]!, ctrl[2]!, ctrl[3]!, w) as number), color: '#9cc0ff', dash: [5, 4], label: 'Bézier', width: 1.5 },
        { xs: [0, 1 / 3, 2 / 3, 1], ys: ctrl, color: '#5b6472', width: 1, dash: [2, 3] },
      ],
      markers: [
        { x: 0, y: x0, color: '#e6e9ee', label: 'x₀ = p₀', handle: 'x0' },
        { x: 1, y: x1, color: '#e6e9ee', label: 'x₁ = p₃', handle: 'x1' },
        { x: 1 / 3, y: ctrl[1]!, color: '#9cc0ff', label: 'p₁', handle: 'p1' },
        { x: 2 / 3, y: ctrl[2]!, color: '#9cc0ff', label: 'p₂', handle: 'p2' },
        { x: gu, y: m.hermite(x0, v0, v1, x1, gu) as number, color: '#ffd27a' },
      ],
      arrows: [
        { x: 0, y: x0, dx: L, dy: v0 * L, color: '#46b45a', handle: 'v0', label: 'v₀' },
        { x: 1, y: x1, dx: L, dy: v1 * L, color: '#46b45a', handle: 'v1', label: 'v₁' },
      ],
      cursor: gu,
    });
    const [h0, h1, h2, h3] = Array.from(m.hermiteBasis(gu));
    const q = m.hermite(x0, v0, v1, x1, gu) as number;
    const N = (v: number) => factor(v, 3);
    replaceChildren(genBox,
      math(formula('q(u) = x_0 H_0(u) + v_0 H_1(u) + v_1 H_2(u) + x_1 H_3(u)')),
      math(formula('q({0}) = {1}·{2} + {3}·{4} + {5}·{6} + {7}·{8} = {9}', N(gu), N(x0), N(h0!), N(v0), N(h1!), N(v1), N(h2!), N(x1), N(h3!), N(q))),
      math(formula('q(u) = p_0 H_0 + 3(p_1 − p_0) H_1 + 3(p_3 − p_2) H_2 + p_3 H_3')),
      math(formula('= {0}·{1} + 3({2} − {3})·{4} + 3({5} − {6})·{7} + {8}·{9} = {10}',
        N(ctrl[0]!), N(h0!), N(ctrl[1]!), N(ctrl[0]!), N(h1!), N(ctrl[3]!), N(ctrl[2]!), N(h2!), N(ctrl[3]!), N(h3!),
        N(m.bezierPoint(ctrl[0]!, ctrl[1]!, ctrl[2]!, ctrl[3]!, gu) as number))));
  }

  /** Slides 4–5's formulas, then slide 4's ease-in with the current numbers at u, term by term. */
  function showFormulas(p0: number, v0: number, p1: number, u0: number, u1: number, u: number, ctrl: number[]): void {
    const d = u1 - u0;
    const su = Math.min(1, Math.max(0, (u - u0) / d)); // where u is within [u0, u1], as the ease-in clamps it
    const [h0, h1, , h3] = Array.from(m.hermiteBasis(su));
    const q = m.easeIn(p0, v0, p1, u0, u1, u) as number;
    const N = (v: number) => factor(v, 3);
    const sep = listSeparator().trim();
    replaceChildren(formulaBox,
      h('p', { class: 'caption' }, s('general')),
      math(formula('q(u) = x_0 H_0(u) + v_0 H_1(u) + v_1 H_2(u) + x_1 H_3(u)')),
      h('p', { class: 'caption' }, s('bezierForm')),
      math(formula('q(u) = p_0 H_0 + 3(p_1 − p_0) H_1 + 3(p_3 − p_2) H_2 + p_3 H_3')),
      h('p', { class: 'caption' }, s('easeForm')),
      math(formula('q(u) = p_0 J_0(u) + (u_1 − u_0) v_0 J_1(u) + p_1 J_3(u),   J_i(u) = H_i((u − u_0)/(u_1 − u_0))')),
      math(formula('s = (u − u_0)/(u_1 − u_0) = {0},   q = {1}·{2} + {3}·{4} + {5}·{6} = {7}',
        N(su), N(p0), N(h0!), N(d * v0), N(h1!), N(p1), N(h3!), N(q))),
      math(formula(`p_0, p_1, p_2, p_3 = {0}${sep} {1}${sep} {2}${sep} {3}`, ...ctrl.map((c) => N(c)))));
  }

  // The basis and its table do not depend on the state: draw once.
  const xs = Array.from({ length: 101 }, (_, i) => i / 100);
  const hs = xs.map((x) => m.hermiteBasis(x));
  basisPlot.draw({ x: [0, 1], y: [-0.25, 1.05], xLabel: 'u', series: [0, 1, 2, 3].map((k) => ({ xs, ys: hs.map((v) => v[k]!), color: COLORS[k]!, label: `H${'₀₁₂₃'[k]}` })) });
  const ends = [m.hermiteBasis(0), m.hermiteBasisDerivative(0), m.hermiteBasisDerivative(1), m.hermiteBasis(1)];
  const rowsLabel = ['Hᵢ(0)', "Hᵢ'(0)", "Hᵢ'(1)", 'Hᵢ(1)'];
  replaceChildren(tableBox, h('table', { class: 'grid-table', 'data-value': 'hermite-table' },
    h('tr', {}, h('th', {}, ''), ...['H₀', 'H₁', 'H₂', 'H₃'].map((x) => h('th', {}, x))),
    ...ends.map((r, i) => h('tr', {}, h('th', {}, rowsLabel[i]!), ...Array.from(r, (v) => h('td', {}, fmt(v, 0)))))),
    // Two per line: on one line the four do not fit the column and would scroll.
    math(formula('H_0 = (1 + 2u)(1 − u)^2,   H_1 = u(1 − u)^2,')), math(formula('H_2 = −u^2(1 − u),   H_3 = u^2(3 − 2u)')));

  type EaseKey = 'p0' | 'v0' | 'p1' | 'u0' | 'u1';
  const defs: [string, EaseKey, number, number, number][] = [['p₀', 'p0', -8, 8, 0.1], ['v₀', 'v0', -20, 20, 0.1], ['p₁', 'p1', -8, 8, 0.1], ['u₀', 'u0', 0, 4, 0.05], ['u₁', 'u1', 0, 4, 0.05]];
  const sliders: Slider[] = defs.map(([label, key, lo, hi, step]) => slider({
    label, name: key, min: lo, max: hi, step, value: state[key],
    onInput: (v) => {
      // The interval stays non-empty: u0 below u1.
      if (key === 'u0' && v >= state.u1 - 0.05) return;
      if (key === 'u1' && v <= state.u0 + 0.05) return;
      state[key] = v;
      update();
    },
  }));
  const uSlider = slider({ label: s('u'), name: 'u', min: 0, max: 4, step: 0.01, value: state.u, onInput: (v) => { state.u = v; update(); } });
  function syncSliders(): void { sliders.forEach((sl, i) => { sl.set(Number(state[defs[i]![1]].toFixed(2))); }); }
  const play = player(ctx, 4, () => (state.u - U_RANGE[0]) / (U_RANGE[1] - U_RANGE[0]), (t) => { state.u = U_RANGE[0] + t * (U_RANGE[1] - U_RANGE[0]); uSlider.set(Number(state.u.toFixed(2))); update(); });

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('motion'), ...sliders.map((x) => x.element), uSlider.element, play, values),
    fieldset(s('table'), tableBox),
  ], [
    h('div', { class: 'plots' },
      h('figure', {}, curvePlot.canvas, h('figcaption', {}, s('curve'), ' — ', s('bezier'))),
      h('figure', {}, speedPlot.canvas, h('figcaption', {}, s('speed')))),
    h('figure', {}, h('h2', {}, s('formulas')), formulaBox),
    h('figure', {}, h('h2', {}, s('genTitle')), genPlot.canvas, h('figcaption', {}, s('genCaption')),
      slider({ label: s('gu'), name: 'gu', min: 0, max: 1, step: 0.01, value: state.gu, onInput: (v) => { state.gu = v; update(); } }).element, genBox),
    host,
    h('figure', {}, basisPlot.canvas, h('figcaption', {}, s('basis'))),
  ]);
  update();
  await view;
}
