// The dynamics demo (slide 3): a pendulum or a two-link arm in the vertical plane. Forward: constant
// torques from a start at rest, the motion out, its energy change against the torques' work. Inverse:
// slide 4's eased motion in, the torques out (Newton–Euler), and those torques fed forward again, with an
// optional error in the model's masses. State in `state`; the runs in `model` (numbers from anim-core's
// PlanarArm); drawing by View3D (rods as bones, the desired pose, the tip's trail) and Plots.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { button, select, slider, type Slider } from '../../ui/controls';
import { h } from '../../ui/dom';
import { fill } from '../../app/i18n';
import { formula, math } from '../../ui/mathml';
import { fmtExp, fmtList } from '../../ui/numbers';
import { Plot } from '../../ui/plot';
import { DEG, beginBodies, preloadBodies, fieldset, fmt, layout, player, plotCanvas, readout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { LENGTHS, arm, run, sampleAt, series, type Run } from './model';
import { readState, writeState, type FeedbackKind, type Mode } from './state';
import { S } from './strings';

/** `PlanarArm` comes in a module of its own, its download started with this demo's code. */
const bodies = preloadBodies();

/** Where the arm hangs from: above the grid by more than the arm's reach. */
const BASE = [0, 0.4, 0] as const;
const JOINT_COLORS = ['#4a90d9', '#e39a2d'] as const;

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let result: Run = run(m, state);
  let drawer = arm(m, state.links);

  const { host, view } = view3d(ctx, s('threeLabel'), { camera: { target: [0, -0.3, 0], azimuth: 0, elevation: 0.12, distance: 6, fit: 2.2 } });
  const anglePlot = new Plot(plotCanvas(s('plotAnglesLabel')), undefined, ctx.page.lang);
  const torquePlot = new Plot(plotCanvas(s('plotTorquesLabel')), undefined, ctx.page.lang);
  const energyPlot = new Plot(plotCanvas(s('plotEnergyLabel')), undefined, ctx.page.lang);
  const energyFigure = h('figure', {}, energyPlot.canvas, h('figcaption', {}, s('plotEnergy')));
  const values = h('div', {});

  /** `x, y` of the joints and the tip for angles `q`, placed at the base in the plane z = 0. */
  function points(q: ArrayLike<number>): [number, number, number][] {
    const p = drawer.jointPositions(Array.from(q));
    const out: [number, number, number][] = [];
    for (let i = 0; i < p.length; i += 2) out.push([BASE[0] + p[i]!, BASE[1] + p[i + 1]!, BASE[2]]);
    return out;
  }

  function drawScene(k: number): void {
    const n = result.links;
    const scene = new SceneBuilder();
    const q = result.angles.subarray(n * k, n * k + n);
    const pts = points(q);
    const phi = drawer.linkAngles(Array.from(q));
    for (let i = 0; i < n; i++) {
      // A bone points along its +y: turned about z from +y to the rod's direction φ (a quarter turn less).
      scene.body({ kind: 'bone', position: pts[i]!, scale: LENGTHS[i]!, rotation: m.quatFromAxisAngle([0, 0, 1], phi[i]! - 90 * DEG), tint: [0.62, 0.66, 0.74] });
      scene.point(pts[i]!, Colors.yellow, 0.06);
    }
    scene.point(pts[n]!, Colors.orange, 0.05);
    if (result.desired) scene.polyline(points(result.desired.subarray(n * k, n * k + n)), Colors.purple);
    // The tip's trail over the last 1.5 s.
    const every = result.times[1]! - result.times[0]!;
    const from = Math.max(0, k - Math.round(1.5 / every));
    const trail: [number, number, number][] = [];
    for (let j = from; j <= k; j += 2) trail.push(points(result.angles.subarray(n * j, n * j + n))[n]!);
    scene.polyline(trail, Colors.orange);
    void view.then((v) => v.setScene(scene.build()));
  }

  function drawReadouts(k: number): void {
    const n = result.links;
    const q = Array.from(result.angles.subarray(n * k, n * k + n), (v) => v / DEG);
    const tau = result.torques.subarray(n * k, n * k + n);
    const rows: [string, string, string][] = [
      [s('time'), 'time', `${fmt(result.times[k]!, 2)} s`],
      [s('angles'), 'angles', fmtList(q, 2)],
      [s('torques'), 'torques', fmtList(tau, 3)],
    ];
    if (result.energyChange && result.work) {
      rows.push([s('energy'), 'energy', `${fmt(result.energyChange[k]!, 4)} J`]);
      rows.push([s('work'), 'work', `${fmt(result.work[k]!, 4)} J`]);
      rows.push([s('balance'), 'balance', `${fmtExp(result.energyChange[k]! - result.work[k]!, 2)} J`]);
    }
    if (result.periods) {
      const p = result.periods;
      rows.push([s('amplitude'), 'amplitude', `${fmt(p.amplitude / DEG, 1)}°`]);
      rows.push([s('periodSmall'), 'period-small', `${fmt(p.small, 4)} s`]);
      rows.push([s('periodExact'), 'period-exact', `${fmt(p.exact, 4)} s`]);
      rows.push([s('periodSimulated'), 'period-simulated', p.simulated === null ? '—' : `${fmt(p.simulated, 4)} s`]);
    }
    if (result.maxError !== null) {
      const deg = result.maxError / DEG;
      rows.push([s('maxError'), 'max-error', `${deg >= 0.01 ? fmt(deg, 2) : fmtExp(deg, 2)}°`]);
    }
    values.replaceChildren(readout(rows));
  }

  function drawPlots(): void {
    const n = result.links;
    const xs = Array.from(result.times);
    const cursor = state.time;
    const angleSeries = [];
    for (let j = 0; j < n; j++) {
      angleSeries.push({ xs, ys: series(result.angles, n, j, true), color: JOINT_COLORS[j]!, label: s(j ? 'joint2' : 'joint1'), width: 2 });
      if (result.desired) angleSeries.push({ xs, ys: series(result.desired, n, j, true), color: JOINT_COLORS[j]!, label: s(j ? 'desired2' : 'desired1'), width: 1.5, dash: [5, 4] });
    }
    const allAngles = angleSeries.flatMap((a) => a.ys);
    const [lo, hi] = [Math.min(...allAngles), Math.max(...allAngles)];
    const pad = Math.max(5, 0.1 * (hi - lo));
    anglePlot.draw({ x: [0, result.duration], y: [lo - pad, hi + pad], xLabel: 's', yLabel: '°', cursor, series: angleSeries });
    const torqueSeries = Array.from({ length: n }, (_, j) => ({ xs, ys: series(result.torques, n, j), color: JOINT_COLORS[j]!, label: `τ${j ? '₂' : '₁'}`, width: 2 }));
    const allTorques = torqueSeries.flatMap((t) => t.ys);
    const tTop = Math.max(1, ...allTorques.map(Math.abs)) * 1.15;
    torquePlot.draw({ x: [0, result.duration], y: [-tTop, tTop], xLabel: 's', yLabel: 'N·m', cursor, series: torqueSeries });
    energyFigure.hidden = !result.energyChange;
    if (result.energyChange && result.work) {
      const e = Array.from(result.energyChange);
      const w = Array.from(result.work);
      const top = Math.max(0.5, ...e.map(Math.abs), ...w.map(Math.abs)) * 1.15;
      energyPlot.draw({
        x: [0, result.duration], y: [-top, top], xLabel: 's', yLabel: 'J', cursor,
        series: [{ xs, ys: e, color: '#4a90d9', label: s('energy'), width: 2 }, { xs, ys: w, color: '#e39a2d', label: s('work'), width: 1.5, dash: [5, 4] }],
      });
    }
  }

  function show(): void {
    state.time = Math.min(state.time, result.duration);
    const k = sampleAt(result, state.time);
    drawScene(k);
    drawReadouts(k);
    drawPlots();
    ctx.setUrlState(writeState(state));
  }

  function rerun(): void {
    result = run(m, state);
    for (const el of timeSlider.element.querySelectorAll('input')) el.max = String(result.duration);
    for (const el of forwardOnly) el.hidden = state.mode !== 'forward';
    for (const el of inverseOnly) el.hidden = state.mode !== 'inverse';
    for (const sl of secondJoint) sl.element.hidden = state.links < 2;
    show();
  }

  const modeSel = select<Mode>({
    name: 'mode', label: s('mode'), value: state.mode, options: [['forward', s('forward')], ['inverse', s('inverse')]],
    onChange: (v) => { state.mode = v; state.time = 0; timeSlider.set(0); rerun(); },
  }).element;
  const linksSel = select<'pendulum' | 'arm'>({
    name: 'links', label: s('links'), value: state.links === 1 ? 'pendulum' : 'arm', options: [['pendulum', s('pendulum')], ['arm', s('arm')]],
    onChange: (v) => {
      state.links = v === 'pendulum' ? 1 : 2;
      drawer.free();
      drawer = arm(m, state.links);
      rerun();
    },
  }).element;
  const angle = (name: string, label: string, get: () => number, set: (v: number) => void) =>
    slider({ label, name, min: -180, max: 180, step: 1, value: get(), unit: '°', onInput: (v) => { set(v); rerun(); } });
  const start1 = angle('s-1', s('start1'), () => state.start[0], (v) => { state.start[0] = v; });
  const start2 = angle('s-2', s('start2'), () => state.start[1], (v) => { state.start[1] = v; });
  const torque = (name: string, label: string, i: 0 | 1) => slider({ label, name, min: -20, max: 20, step: 0.1, value: state.torque[i], unit: 'N·m', onInput: (v) => { state.torque[i] = v; rerun(); } });
  const torque1 = torque('tau-1', s('torque1'), 0);
  const torque2 = torque('tau-2', s('torque2'), 1);
  const from1 = angle('f-1', s('from1'), () => state.from[0], (v) => { state.from[0] = v; });
  const from2 = angle('f-2', s('from2'), () => state.from[1], (v) => { state.from[1] = v; });
  const to1 = angle('g-1', s('to1'), () => state.to[0], (v) => { state.to[0] = v; });
  const to2 = angle('g-2', s('to2'), () => state.to[1], (v) => { state.to[1] = v; });
  const duration = slider({ label: s('duration'), name: 'duration', min: 0.5, max: 5, step: 0.1, value: state.duration, unit: 's', onInput: (v) => { state.duration = v; rerun(); } });
  const modelError = slider({ label: s('modelError'), name: 'err', min: -30, max: 30, step: 1, value: state.modelError, unit: '%', onInput: (v) => { state.modelError = v; rerun(); } });
  const feedbackSel = select<FeedbackKind>({
    name: 'fb', label: s('feedback'), value: state.feedback,
    options: [['none', s('feedbackNone')], ['pd', s('feedbackPd')], ['computed-torque', s('feedbackCt')]],
    onChange: (v) => { state.feedback = v; rerun(); },
  }).element;
  const secondJoint: Slider[] = [start2, torque2, from2, to2];
  /** The default gains anim-core's feedback uses, for the formulas' text. */
  function gainTexts(): Record<string, string> {
    const [pdKp, pdKd] = m.PlanarArm.feedbackGains('pd');
    const [ctKp, ctKd] = m.PlanarArm.feedbackGains('computed-torque');
    return { pdKp: fmt(pdKp!, 0), pdKd: fmt(pdKd!, 0), ctKp: fmt(ctKp!, 0), ctKd: fmt(ctKd!, 0) };
  }

  const forwardOnly = [fieldset(s('startGroup'), start1.element, start2.element), fieldset(s('torqueGroup'), torque1.element, torque2.element), energyFigure];
  const inverseOnly = [fieldset(s('motionGroup'), from1.element, from2.element, to1.element, to2.element, duration.element, modelError.element, h('p', { class: 'caption' }, s('modelNote')), feedbackSel, h('p', { class: 'caption' }, s('feedbackNote')))];

  const timeSlider = slider({ label: s('time'), name: 't', min: 0, max: 10, step: 0.01, value: state.time, unit: 's', onInput: (v) => { state.time = v; show(); } });
  const play = player(ctx, () => result.duration, () => state.time / result.duration, (u) => {
    state.time = u * result.duration;
    timeSlider.set(Number(state.time.toFixed(2)));
    show();
  });
  const toStart = button(s('toStart'), () => { state.time = 0; timeSlider.set(0); show(); }, { class: 'small', 'data-action': 'to-start' });

  layout(ctx, L('demoDynamics'), s('lead'), [
    fieldset(s('setup'), modeSel, linksSel, h('p', { class: 'caption' }, s('rods'))),
    forwardOnly[0]!, forwardOnly[1]!, inverseOnly[0]!,
    fieldset(s('playback'), timeSlider.element, h('div', { class: 'row' }, play, toStart), values),
  ], [
    host,
    h('p', { class: 'caption' }, s('caption')),
    h('figure', {}, anglePlot.canvas, h('figcaption', {}, s('plotAngles'))),
    h('figure', {}, torquePlot.canvas, h('figcaption', {}, s('plotTorques'))),
    energyFigure,
    h('figure', {}, h('h2', {}, s('formulas')),
      h('p', {}, s('eom')),
      math(formula('M(θ) θ̈ + b(θ, θ̇) = τ ,  θ̈ = M(θ)^{−1} (τ − b(θ, θ̇))')),
      h('p', {}, s('pendulumPeriod')),
      math(formula('T_0 = 2π √(I_O / (m g c)) ,  I_O = I + m c^2 ,  T = T_0 / AGM(1, cos(θ_0 / 2)) ≈ T_0 (1 + θ_0^2 / 16)')),
      h('p', {}, s('twoLink')),
      math(formula('M_{11} = m_1 c_1^2 + m_2 (l_1^2 + c_2^2 + 2 l_1 c_2 cos θ_2) + I_1 + I_2')),
      math(formula('M_{12} = M_{21} = m_2 (c_2^2 + l_1 c_2 cos θ_2) + I_2 ,  M_{22} = m_2 c_2^2 + I_2')),
      math(formula('b_1 = −m_2 l_1 c_2 sin θ_2 (2 θ̇_1 θ̇_2 + (θ̇_2)^2) + (m_1 c_1 + m_2 l_1) g cos θ_1 + m_2 c_2 g cos(θ_1 + θ_2)')),
      math(formula('b_2 = m_2 l_1 c_2 sin θ_2 (θ̇_1)^2 + m_2 c_2 g cos(θ_1 + θ_2)')),
      h('p', {}, fill(s('feedbackFormula'), gainTexts())),
      math(formula('e = θ_d − θ ,  τ_{PD} = τ̂(θ_d , θ̇_d , θ̈_d) + K_p e + K_d ė')),
      math(formula('τ_{CT} = M̂(θ) (θ̈_d + K_d ė + K_p e) + b̂(θ, θ̇)')),
      h('p', {}, s('ease')),
      math(formula('θ_d(t) = θ_A H_0(s) + θ_B H_3(s) ,  H_0 = (1 + 2s)(1 − s)^2 ,  H_3 = s^2 (3 − 2s)')),
      h('p', { class: 'caption' }, s('numerics'))),
  ]);
  rerun();
  await view;
}
