// The troubles of Euler-angle interpolation (slide 12): the 360° period, two triples for one pose, and
// the gimbal lock of (0°, 0°, 0°) → (90°, −90°, −90°), Euler interpolation against slerp, with gimbal rings.

import { fill } from '../../app/i18n';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { Plot } from '../../ui/plot';
import { DEG, begin, fieldset, fmt, fmtList, layout, player, plotCanvas, readout, view3d, yprSliders } from '../kit';
import { listSeparator } from '../../ui/numbers';
import { formula, math } from '../../ui/mathml';
import type { DemoContext } from '../types';
import { S } from './strings';

/** `text` with each `{name}` replaced by `values[name]`. */
import { readState, writeState, type Part } from './state';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the controls, written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.6, elevation: 0.35, distance: 9, fit: 4.4 } });
  const plot = new Plot(plotCanvas(s('plot')));
  const values = h('div');
  const note = h('p', { class: 'note' });
  const q = (a: readonly number[]) => m.yprToQuat((a[0] ?? 0) * DEG, (a[1] ?? 0) * DEG, (a[2] ?? 0) * DEG);
  const lerp3 = (a: readonly number[], b: readonly number[], u: number) => Array.from(m.lerpYpr(a, b, u));
  const plotFigure = h('figure', {}, plot.canvas, h('figcaption', {}, s('plot')));
  const partBoxes: Record<Part, HTMLElement> = { wrap: h('div'), twins: h('div'), lock: h('div') };

  /** The three gimbal rings of a yaw/pitch/roll triple (degrees) around a body at `x`. */
  function rings(scene: SceneBuilder, a: readonly number[], x: number): void {
    const r = m.gimbalRings((a[0] ?? 0) * DEG, (a[1] ?? 0) * DEG, (a[2] ?? 0) * DEG);
    ([[Colors.y, 1.9], [Colors.x, 1.65], [Colors.z, 1.4]] as const).forEach(([tint, scale], k) => {
      scene.body({ kind: 'ring', position: [x, 0, 0], rotation: r.subarray(4 * k, 4 * k + 4), scale, tint });
    });
  }

  function trail(scene: SceneBuilder, f: (u: number) => ArrayLike<number>, x: number, color: readonly [number, number, number]): void {
    const pts = Array.from({ length: 49 }, (_, i) => { const r = m.quatRotate(f(i / 48), [0, 0, 1.3]); return [r[0]! + x, r[1]!, r[2]!]; });
    scene.polyline(pts, color);
  }

  function update(): void {
    for (const k of Object.keys(partBoxes) as Part[]) partBoxes[k].hidden = k !== state.part;
    plotFigure.hidden = state.part !== 'wrap';
    const scene = new SceneBuilder();
    if (state.part === 'wrap') {
      const [a, b] = [state.wrap[0]! * DEG, state.wrap[1]! * DEG];
      const yn = m.lerpAngleNaive(a, b, state.t), ys = m.lerpAngleShortest(a, b, state.t);
      scene.body({ position: [-2.2, 0, 0], rotation: m.yprToQuat(yn, 0, 0), axes: 1.5 });
      scene.body({ position: [2.2, 0, 0], rotation: m.yprToQuat(ys, 0, 0), axes: 1.5 });
      trail(scene, (u) => m.yprToQuat(m.lerpAngleNaive(a, b, u), 0, 0), -2.2, Colors.blue);
      trail(scene, (u) => m.yprToQuat(m.lerpAngleShortest(a, b, u), 0, 0), 2.2, Colors.orange);
      const us = Array.from({ length: 101 }, (_, i) => i / 100);
      plot.draw({
        x: [0, 1], y: [-200, 200], xLabel: 't', yLabel: 'yaw (°)', cursor: state.t,
        series: [
          { xs: us, ys: us.map((u) => m.lerpAngleNaive(a, b, u) / DEG), color: '#4a8cff', label: s('naive') },
          { xs: us, ys: us.map((u) => m.lerpAngleShortest(a, b, u) / DEG), color: '#f08c1a', label: s('short') },
        ],
      });
      setText(note, fill(s('wrapNote'), {
        a: `${fmt(state.wrap[0]!, 0)}°`, b: `${fmt(state.wrap[1]!, 0)}°`,
        naive: `${fmt(Math.abs(m.lerpAngleNaive(a, b, 1) - a) / DEG, 0)}°`,
        short: `${fmt(Math.abs(m.wrapAngle(m.lerpAngleShortest(a, b, 1) - a)) / DEG, 0)}°`,
      }));
      replaceChildren(values, readout([
        [s('naive'), 'naive', `${fmt(yn / DEG, 2)}°`],
        [s('short'), 'short', `${fmt(ys / DEG, 2)}° = ${fmt(m.wrapAngle(ys) / DEG, 2)}°`],
      ]));
    } else if (state.part === 'twins') {
      const e = Array.from(m.equivalentYpr(state.twin[0]! * DEG, state.twin[1]! * DEG, state.twin[2]! * DEG), (v) => v / DEG);
      const qa = q(state.twin), qb = q(e);
      scene.body({ position: [-2.2, 0, 0], rotation: qa, axes: 1.5 });
      scene.body({ position: [2.2, 0, 0], rotation: qb, axes: 1.5 });
      rings(scene, state.twin, -2.2);
      rings(scene, e, 2.2);
      // Interpolating from the identity towards each triple: different paths to one pose.
      trail(scene, (u) => q(lerp3([0, 0, 0], state.twin, u)), -2.2, Colors.blue);
      trail(scene, (u) => q(lerp3([0, 0, 0], e, u)), 2.2, Colors.orange);
      setText(note, s('twinsNote'));
      replaceChildren(values, readout([
        ['(θy, θp, θr)', 'triple-a', state.twin.map((v) => `${fmt(v, 2)}°`).join(listSeparator())],
        ["(θy', θp', θr')", 'triple-b', e.map((v) => `${fmt(v, 2)}°`).join(listSeparator())],
        ['q', 'q-a', fmtList(qa)],
        ["q'", 'q-b', fmtList(qb)],
        [s('same'), 'same', `${fmt(m.rotationAngleBetween(qa, qb) / DEG, 6)}°`],
      ]));
    } else {
      const start = [0, 0, 0];
      const eul = lerp3(start, state.lockEnd, state.t);
      const qe = q(eul);
      const qs = m.slerpShortest(q(start), q(state.lockEnd), state.t);
      scene.body({ position: [-2.4, 0, 0], rotation: qe, axes: 1.4, scale: 0.8 });
      rings(scene, eul, -2.4);
      scene.body({ position: [2.4, 0, 0], rotation: qs, axes: 1.4, scale: 0.8 });
      trail(scene, (u) => q(lerp3(start, state.lockEnd, u)), -2.4, Colors.blue);
      trail(scene, (u) => m.slerpShortest(q(start), q(state.lockEnd), u), 2.4, Colors.orange);
      const midE = q(lerp3(start, state.lockEnd, 0.5)), midS = m.slerpShortest(q(start), q(state.lockEnd), 0.5);
      const midSypr = Array.from(m.quatToYpr(midS), (v) => v / DEG);
      const deg = (v: readonly number[]) => `(${v.map((x) => `${fmt(x, 0)}°`).join(listSeparator())})`;
      setText(note, fill(s('lockNote'), { end: deg(state.lockEnd), mid: deg(lerp3(start, state.lockEnd, 0.5)), between: `${fmt(m.rotationAngleBetween(midE, midS) / DEG, 2)}°` })
        + fill(s(m.isGimbalLocked(state.lockEnd[1]! * DEG, 1e-6) ? 'lockNow' : 'noLockNow'), { pitch: `${fmt(state.lockEnd[1]!, 0)}°` }));
      replaceChildren(values, readout([
        [`${s('euler')} (t)`, 'euler-now', eul.map((v) => `${fmt(v, 2)}°`).join(listSeparator())],
        [`${s('euler')}, ${s('mid')}`, 'euler-mid', lerp3(start, state.lockEnd, 0.5).map((v) => `${fmt(v, 2)}°`).join(listSeparator())],
        [`${s('slerp')}, ${s('mid')}`, 'slerp-mid', midSypr.map((v) => `${fmt(v, 2)}°`).join(listSeparator())],
        [s('between'), 'between', `${fmt(m.rotationAngleBetween(midE, midS) / DEG, 4)}°`],
        ['q(1)', 'q-end', fmtList(q(state.lockEnd))],
      ]));
    }
    void view.then((v) => v.setScene(scene.build()));
    ctx.setUrlState(writeState(state));
  }

  const partSel = h('select', { name: 'part', 'aria-label': s('part') },
    ...(['wrap', 'twins', 'lock'] as Part[]).map((k) => h('option', { value: k, selected: state.part === k }, s(k))));
  partSel.addEventListener('change', () => { state.part = partSel.value as Part; update(); });
  const tSlider = slider({ label: s('t'), name: 't', min: 0, max: 1, step: 0.001, value: state.t, onInput: (v) => { state.t = v; update(); } });
  const play = player(ctx, 4, () => state.t, (v) => { state.t = v; tSlider.set(Number(v.toFixed(3))); update(); });
  const wrapSliders = [0, 1].map((i) => slider({
    label: s(i === 0 ? 'from' : 'to'), name: `wrap-${i}`, min: -180, max: 180, step: 1, value: state.wrap[i]!, unit: '°',
    onInput: (v) => { state.wrap[i] = v; update(); },
  }).element);
  partBoxes.wrap.append(...wrapSliders);
  partBoxes.twins.append(yprSliders(ctx, 'twin', state.twin, (v) => { state.twin = v; update(); }).element);
  partBoxes.lock.append(h('p', {}, s('end')), yprSliders(ctx, 'end', state.lockEnd, (v) => { state.lockEnd = v; update(); }).element);

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('part'), partSel, partBoxes.wrap, partBoxes.twins, partBoxes.lock),
    fieldset(s('t'), tSlider.element, play, values),
  ], [host, note, h('figure', {}, h('h2', {}, s('formulas')),
    h('p', { class: 'caption' }, s('periodFormula')), math(formula('θ ≡ θ + 360°')),
    h('p', { class: 'caption' }, s('twinFormula')), math(formula('(θ_y, θ_p, θ_r) ~ (θ_y ± 180°, −θ_p ± 180°, θ_r ± 180°)')),
    h('p', { class: 'caption' }, s('lockFormula')), math(formula('(0°, 0°, 0°) → (90°, −90°, −90°):    t = 1/2 ↦ (45°, −45°, −45°)'))), plotFigure]);
  update();
  await view;
}
