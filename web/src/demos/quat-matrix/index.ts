// Quaternion → matrix → quaternion (slide 17): the slide's formulas with the current numbers, which
// branch the robust conversion took and why, and how the naive trace formula fails near 180°.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { formula, math, matrix, matrix3, mn, mo, quaternion } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { DEG, begin, fieldset, fmt, fmtList, layout, plotCanvas, readout, slideNote, view3d } from '../kit';
import { fmtExp, listSeparator } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { diagonalRelations, offDiagonalRelations, type Relation } from './model';
import { S } from './strings';
import { readState, writeState } from './state';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the sliders, written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.7, elevation: 0.35, distance: 6.5 } });
  const formulas = h('div', { class: 'formula' });
  const values = h('div');
  const plot = new Plot(plotCanvas(s('plot')));

  // The axis from its azimuth and elevation: +z turned by yaw = azimuth, then pitched up by the elevation
  // (the lecture's pitch turns the nose down, hence −elevation).
  const axisOf = () => Array.from(m.quatRotate(m.yprToQuat(state.dir[0]! * DEG, -state.dir[1]! * DEG, 0), [0, 0, 1]));

  function update(): void {
    const axis = axisOf();
    const q = m.quatFromAxisAngle(axis, state.angle * DEG);
    const M = m.quatToMat3(q);
    const { q: robust, branch, trace: tr, candidates: cand } = m.mat3ToQuatDetailed(M);
    const naive = m.mat3ToQuatNaive(M);
    const naiveOk = naive.every((c) => Number.isFinite(c)) && m.quatNorm(naive) > 0;
    const scene = new SceneBuilder().body({ rotation: robust, axes: 1.6 });
    if (naiveOk) scene.body({ rotation: naive, opacity: 0.3, tint: Colors.x, tintAmount: 0.6 });
    scene.segment(axis.map((c) => -2.5 * c), axis.map((c) => 2.5 * c), Colors.yellow);
    void view.then((v) => v.setScene(scene.build()));
    const f = (t: string) => formula(t);
    const sep = listSeparator().trim();
    const images = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map((e) => m.quatRotate(q, e));
    const relation = (r: Relation) => math(formula(`${r.left} = {0} = {1} = ${r.right}`, mn(r.leftValue), mn(r.rightValue)));
    replaceChildren(formulas,
      math(mo('q'), mo('='), quaternion(q, 6)),
      h('p', { class: 'caption' }, s('symbolic')),
      math(f('M_R ='), matrix([
        [f('q_0^2 + q_1^2 − q_2^2 − q_3^2'), f('2q_1 q_2 − 2q_3 q_0'), f('2q_1 q_3 + 2q_2 q_0')],
        [f('2q_1 q_2 + 2q_3 q_0'), f('q_0^2 − q_1^2 + q_2^2 − q_3^2'), f('2q_2 q_3 − 2q_1 q_0')],
        [f('2q_1 q_3 − 2q_2 q_0'), f('2q_2 q_3 + 2q_1 q_0'), f('q_0^2 − q_1^2 − q_2^2 + q_3^2')],
      ]), mo('='), matrix3(M, 6)),
      h('p', { class: 'caption' }, s('columns')),
      ...['i', 'j', 'k'].map((u, c) => math(formula(`${u} ↦ q${u}q^{−1} = ({0}${sep} {1}${sep} {2})`, ...Array.from(images[c]!, (v) => mn(v))))),
      h('p', { class: 'caption' }, s('relations')),
      ...offDiagonalRelations(M, q).map(relation),
      h('p', { class: 'caption' }, s('diagonal')),
      ...diagonalRelations(M, q).map(relation));
    replaceChildren(values, readout([
      ['Tr M', 'trace', fmt(tr, 8)],
      [s('candidates'), 'candidates', Array.from(cand, (c) => fmt(c, 6)).join(listSeparator())],
      // The branch is named by the component computed first, in the slide's notation q₀ … q₃.
      [s('branch'), 'branch', `q${'₀₁₂₃'['wxyz'.indexOf(branch)] ?? ''}`],
      [s('robust'), 'robust', fmtList(robust, 8)],
      [s('err'), 'robust-error', `${fmtExp(m.rotationAngleBetween(robust, q) / DEG)}°`],
      [s('naive'), 'naive', fmtList(naive, 8)],
      [s('err'), 'naive-error', naiveOk ? `${fmtExp(m.rotationAngleBetween(naive, q) / DEG)}°` : 'NaN'],
    ]));
    // The naive error near 180°, sampled on a log scale of the distance.
    const xs: number[] = [], ys: number[] = [], yr: number[] = [];
    for (let e = -9; e <= 1; e += 0.125) {
      const qa = m.quatFromAxisAngle(axis, (180 - 10 ** e) * DEG); // pixels only: a log axis
      const Ma = m.quatToMat3(qa);
      const n = m.mat3ToQuatNaive(Ma);
      const good = n.every((c) => Number.isFinite(c)) && m.quatNorm(n) > 0;
      xs.push(e);
      ys.push(good ? Math.log10(Math.max(1e-16, m.rotationAngleBetween(n, qa) / DEG)) : 3); // pixels only: a log axis
      yr.push(Math.log10(Math.max(1e-16, m.rotationAngleBetween(m.mat3ToQuat(Ma), qa) / DEG))); // pixels only: a log axis
    }
    plot.draw({
      x: [-9, 1], y: [-16, 3], xLabel: 'log₁₀(180° − θ)', yLabel: 'log₁₀ err (°)',
      series: [{ xs, ys, color: '#e5534b', label: 'naive' }, { xs, ys: yr, color: '#46b45a', label: 'robust' }],
      ...(state.angle < 180 ? { cursor: Math.log10(Math.max(1e-9, 180 - state.angle)) } : {}), // pixels only: a log axis
    });
    ctx.setUrlState(writeState(state));
  }

  const sliders = [
    slider({ label: s('azimuth'), name: 'azimuth', min: -180, max: 180, step: 1, value: state.dir[0]!, unit: '°', onInput: (v) => { state.dir[0] = v; update(); } }),
    slider({ label: s('elevation'), name: 'elevation', min: -90, max: 90, step: 1, value: state.dir[1]!, unit: '°', onInput: (v) => { state.dir[1] = v; update(); } }),
    slider({ label: s('angle'), name: 'angle', min: 0, max: 360, step: 0.0001, value: state.angle, unit: '°', onInput: (v) => { state.angle = v; update(); } }),
  ];
  layout(ctx, s('title'), s('lead'), [
    fieldset(s('input'), ...sliders.map((x) => x.element)),
    fieldset(s('branch'), values),
  ], [host, h('figure', {}, formulas, slideNote(s('note'))), h('figure', {}, plot.canvas, h('figcaption', {}, s('plot')))]);
  update();
  await view;
}
