// The slerp demo: slide 18's figure live, and lerp, nlerp and slerp of two orientations side by side in 3D
// with their angular speed. State in `state`; numbers from anim-core; drawing by View3D and Plot.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { frac, math, mi, mn, mo, mspace, paren, quaternion, row, sub } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { DEG, begin, fieldset, fmt, fmtList, layout, player, plotCanvas, readout, view3d, yprSliders } from '../kit';
import type { DemoContext } from '../types';
import { readState, writeState } from './state';
import { S } from './strings';

const SAMPLES = 64;

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('threeLabel'), { camera: { azimuth: 0.45, elevation: 0.35, distance: 11, fit: 5.4 } });
  const values = h('div', { 'data-testid': 'slerp-readout' });
  const formulaBox = h('div', { 'data-value': 'slerp-formula' });
  const figure = new Plot(plotCanvas(s('figureLabel'), true));
  const speed = new Plot(plotCanvas(s('speed')));
  const q = (ypr: readonly number[]) => m.yprToQuat((ypr[0] ?? 0) * DEG, (ypr[1] ?? 0) * DEG, (ypr[2] ?? 0) * DEG);
  const interp = (q0: Float64Array, q1: Float64Array, t: number) => (state.way === 'short' ? m.slerpShortest(q0, q1, t) : m.slerp(q0, q1, t));

  function update(): void {
    const q0 = q(state.a);
    const q1 = q(state.b);
    // lerp and nlerp take the same q1 as slerp does, so all three run between the same two quaternions.
    const dot = m.quatDot(q0, q1);
    const q1used = state.way === 'short' ? m.shortestEnd(q0, q1) : q1;
    const ql = m.lerp(q0, q1used, state.t);
    const qn = m.nlerp(q0, q1used, state.t);
    const qs = interp(q0, q1, state.t);
    const ts = Array.from({ length: SAMPLES + 1 }, (_, i) => i / SAMPLES);
    const pathS = ts.map((t) => interp(q0, q1, t));
    const pathN = ts.map((t) => m.nlerp(q0, q1used, t));
    const flat = (p: Float64Array[]) => { const f = new Float64Array(4 * p.length); p.forEach((v, i) => { f.set(v, 4 * i); }); return f; };
    const wS = m.angularSpeed(flat(pathS), 1 / SAMPLES);
    const wN = m.angularSpeed(flat(pathN), 1 / SAMPLES);

    const nose = [0, 0, 1.3];
    const scene = new SceneBuilder();
    const xs = [-3.6, 0, 3.6];
    [[ql, Colors.grey], [qn, Colors.blue], [qs, Colors.orange]].forEach(([qq, color], i) => {
      const qv = qq as Float64Array;
      scene.body({ position: [xs[i]!, 0, 0], rotation: qv, scale: i === 0 ? m.quatNorm(qv) : 1, axes: 1.6 });
      const trail = (i === 2 ? pathS : pathN).map((p) => { const r = m.quatRotate(p, nose); return [r[0]! + xs[i]!, r[1]!, r[2]!]; });
      scene.polyline(trail, color as readonly [number, number, number]);
    });
    void view.then((v) => v.setScene(scene.build()));

    // Slide 18's figure: the (1, i) plane, where slerp from 1 to i is (cos 90°t, sin 90°t).
    const one = [1, 0, 0, 0], i4 = [0, 1, 0, 0];
    const circle = Array.from({ length: 91 }, (_, k) => m.slerp(one, i4, k / 90));
    const third = m.slerp(one, i4, 1 / 3), thirdL = m.lerp(one, i4, 1 / 3);
    const nowS = m.slerp(one, i4, state.t), nowL = m.lerp(one, i4, state.t);
    figure.draw({
      x: [-0.15, 1.15], y: [-0.15, 1.15], xLabel: '1', yLabel: 'i',
      series: [
        { xs: circle.map((c) => c[0]!), ys: circle.map((c) => c[1]!), color: '#f08c1a', label: 'slerp' },
        { xs: [1, 0], ys: [0, 1], color: '#4a8cff', label: 'lerp' },
        { xs: [0, nowS[0]!], ys: [0, nowS[1]!], color: '#5b6472', width: 1, dash: [4, 4] },
      ],
      markers: [
        { x: third[0]!, y: third[1]!, color: '#f08c1a', label: 'α=1/3' },
        { x: thirdL[0]!, y: thirdL[1]!, color: '#4a8cff', label: 'α=1/3' },
        { x: nowS[0]!, y: nowS[1]!, color: '#ffd27a' },
        { x: nowL[0]!, y: nowL[1]!, color: '#9cc0ff' },
      ],
    });
    speed.draw({
      x: [0, 1], y: [0, Math.max(60, ...wN.map((w) => w / DEG)) * 1.1], xLabel: 'α', yLabel: '°/α',
      series: [
        { xs: ts.slice(0, -1).map((t) => t + 0.5 / SAMPLES), ys: Array.from(wS, (w) => w / DEG), color: '#f08c1a', label: 'slerp' },
        { xs: ts.slice(0, -1).map((t) => t + 0.5 / SAMPLES), ys: Array.from(wN, (w) => w / DEG), color: '#4a8cff', label: 'lerp, nlerp' },
      ],
      cursor: state.t,
    });
    const phi = m.quatAngle4d(q0, q1);
    replaceChildren(
      values,
      readout([
        ['q₁', 'q0', fmtList(q0)],
        ['q₂', 'q1', fmtList(q1)],
        [s('dot'), 'dot', fmt(dot)],
        [`φ`, 'phi', `${fmt(phi / DEG, 2)}°`],
        [`lerp(α = ${fmt(state.t, 3)})`, 'lerp', fmtList(ql)],
        [`nlerp(α = ${fmt(state.t, 3)})`, 'nlerp', fmtList(qn)],
        [`slerp(α = ${fmt(state.t, 3)})`, 'qt', fmtList(qs)],
        [s('angle'), 'angle', `${fmt(m.rotationAngleBetween(q0, q1) / DEG, 2)}°`],
      ]),
      h('p', { class: 'note' }, `${s('lerpNote')}${fmt(m.quatNorm(ql))}`),
      dot < 0 && state.way === 'short' ? h('p', { class: 'note' }, s('flip')) : null,
    );
    showFormula(q0, q1used, m.quatAngle4d(q0, q1used), m.quatDot(q0, q1used), qs);
    ctx.setUrlState(writeState(state));
  }

  /** Slide 18's formula, then the same with the current numbers (with −q₂ where the short way flipped it). */
  function showFormula(q1: Float64Array, q2: Float64Array, phi: number, dot: number, result: Float64Array): void {
    const q = (k: string) => sub('q', k);
    const sinOf = (...x: Parameters<typeof row>) => row(mi('sin'), paren(...x));
    const symbolic = math(mi('slerp'), paren(q('1'), mo(','), q('2'), mo(','), mi('α')), mo('='),
      frac(sinOf(paren(mn('1'), mo('−'), mi('α')), mi('φ')), row(mi('sin'), mi('φ'))), mo('·'), q('1'), mo('+'),
      frac(sinOf(mi('α'), mi('φ')), row(mi('sin'), mi('φ'))), mo('·'), q('2'), mo(','),
      mspace(), mi('cos'), mi('φ'), mo('='), q('1'), mo('·'), q('2'));
    let numeric: Element;
    try {
      const [w1, w2] = m.slerpWeights(q1, q2, state.t);
      numeric = math(mi('φ'), mo('='), mn(`${fmt(phi / DEG, 2)}°`), mo(','), mspace(), mi('cos'), mi('φ'), mo('='), mn(fmt(dot)), mo(';'), mspace(),
        mi('slerp'), mo('='), mn(fmt(w1!)), mo('·'), q('1'), mo('+'), mn(fmt(w2!)), mo('·'), q('2'), mo('='), quaternion(result));
    } catch {
      numeric = h('p', { class: 'note' }, s('antipodal'));
    }
    replaceChildren(formulaBox, symbolic, numeric);
  }

  const tSlider = slider({ label: s('t'), name: 't', min: 0, max: 1, step: 0.001, value: state.t, onInput: (v) => { state.t = v; update(); } });
  const play = player(ctx, 3, () => state.t, (t) => { state.t = t; tSlider.set(Number(t.toFixed(3))); update(); });
  const way = h('select', { name: 'way', 'aria-label': s('way') },
    h('option', { value: 'short', selected: state.way === 'short' }, s('wayShort')),
    h('option', { value: 'slide', selected: state.way === 'slide' }, s('waySlide')));
  way.addEventListener('change', () => { state.way = way.value === 'slide' ? 'slide' : 'short'; update(); });

  layout(ctx, L('demoSlerp'), s('lead'), [
    fieldset(s('start'), yprSliders(ctx, 'a', state.a, (v) => { state.a = v; update(); }).element),
    fieldset(s('end'), yprSliders(ctx, 'b', state.b, (v) => { state.b = v; update(); }).element),
    fieldset(s('current'), tSlider.element, h('div', { class: 'row' }, play, h('label', {}, s('way'), ' ', way)), values),
  ], [
    host,
    h('p', { class: 'caption' }, s('labels')),
    h('figure', {}, h('h2', {}, s('formula')), formulaBox),
    h('div', { class: 'plots' },
      h('figure', {}, figure.canvas, h('figcaption', {}, s('figure'), ' ', s('third'))),
      h('figure', {}, speed.canvas, h('figcaption', {}, s('speed')))),
  ]);
  update();
  await view;
}
