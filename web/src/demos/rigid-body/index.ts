// The rigid-body demo (slides 2, 13–18): a box spinning freely, its orientation integrated four ways side
// by side — explicit Euler on the matrix, Euler on the quaternion with and without renormalisation, the
// exponential map — with what each does to the energy, det R and ‖q‖, and the tennis-racket flip against
// its closed-form period. State in `state`; the runs in `model` (numbers from anim-core's RigidBody);
// drawing by View3D (bricks, the integrated matrix's edges, ω and L) and three Plots.

import { Grip } from '../../gpu/grip';
import { Colors, SceneBuilder, type Rgb } from '../../gpu/scene';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { formula, math } from '../../ui/mathml';
import { fmtExp, fmtList } from '../../ui/numbers';
import { Plot } from '../../ui/plot';
import { beginBodies, preloadBodies, fieldset, fmt, layout, player, plotCanvas, readout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { INTEGRATORS, SIZE, flipInterval, log10Abs, sampleAt, simulate, type IntegratorName, type Runs } from './model';
import { DURATION, STEPS_MS, readState, writeState, type SpinAxis } from './state';
import { S } from './strings';

/** `RigidBody` comes in a module of its own, its download started with this demo's code. */
const bodies = preloadBodies();

/** Each integrator's colour: in the plots (CSS) and for its box's tint and arrows in 3D (linear RGB). */
const COLOR: Record<IntegratorName, { css: string; rgb: Rgb }> = {
  'matrix-euler': { css: '#d9534f', rgb: [0.75, 0.1, 0.08] },
  'quaternion-euler-unnormalized': { css: '#e39a2d', rgb: [0.85, 0.4, 0.03] },
  'quaternion-euler': { css: '#4a90d9', rgb: [0.1, 0.3, 0.75] },
  'exponential-map': { css: '#2e9e6b', rgb: [0.05, 0.45, 0.2] },
};
const SHORT: Record<IntegratorName, 'short_me' | 'short_qr' | 'short_qn' | 'short_ex'> = {
  'matrix-euler': 'short_me',
  'quaternion-euler-unnormalized': 'short_qr',
  'quaternion-euler': 'short_qn',
  'exponential-map': 'short_ex',
};
/** The boxes' x positions, left to right in INTEGRATORS' order. */
const SPACING = 2.3;
const EDGES = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]] as const;

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let runs: Runs = simulate(m, state);

  /** A box held by the pointer (with the floor on): which one, and the drag's samples. */
  let held: Grip | null = null;
  const offsetOf = (i: number) => (i - (INTEGRATORS.length - 1) / 2) * SPACING;
  /** Where box `i` is drawn at sample `k`: its run's position, moved to its place in the row (or held by the pointer). */
  const boxAt = (i: number, k: number): [number, number, number] => {
    const grip = held?.point;
    if (held && grip) return [grip[0]! - offsetOf(held.index) + offsetOf(i), grip[1]!, grip[2]!];
    const p = runs.runs[i]!.position.subarray(3 * k, 3 * k + 3);
    return [offsetOf(i) + p[0]!, p[1]!, p[2]!];
  };
  const { host, view } = view3d(ctx, s('threeLabel'), {
    camera: { target: [0, 0, 0], azimuth: 0.3, elevation: 0.3, distance: 9, fit: 4.4 },
    // With the floor on, a box can be grabbed and thrown: the run starts again where it is let go, at the
    // pointer's velocity then (Ten Minute Physics' pages throw their bodies the same way).
    handles: {
      points: () => (state.ground ? runs.runs.map((_, i) => boxAt(i, sampleAt(runs, state.time))) : []),
      drag: (index, p, t) => {
        held ??= new Grip(index);
        held.add(t, p);
        drawScene(sampleAt(runs, state.time));
      },
      release: () => {
        if (!held) return;
        const grip = held.point;
        if (!grip) { held = null; return; }
        const v = held.velocity();
        const at = [grip[0]! - offsetOf(held.index), grip[1]!, grip[2]!];
        held = null;
        launch([...at, ...v]);
      },
    },
  });
  const spinPlot = new Plot(plotCanvas(s('plotSpinLabel')), undefined, ctx.page.lang);
  const energyPlot = new Plot(plotCanvas(s('plotEnergyLabel')), undefined, ctx.page.lang);
  // With the floor on, E includes m g y and the impacts take energy: the caption says so.
  const energyCaption = h('figcaption', { 'data-value': 'energy-caption' });
  const detPlot = new Plot(plotCanvas(s('plotDetLabel')), undefined, ctx.page.lang);
  const table = h('div', { class: 'table-scroll' });
  const periodOut = h('div', {});
  const values = h('div', {});
  const notice = h('p', { class: 'note', role: 'status', 'data-value': 'rigid-notice' });

  function drawScene(k: number): void {
    const scene = new SceneBuilder();
    runs.runs.forEach((r, i) => {
      const [x, y, z] = boxAt(i, k);
      scene.body({ kind: 'brick', position: [x, y, z], rotation: r.orientation.subarray(4 * k, 4 * k + 4), tint: COLOR[r.integrator].rgb, tintAmount: 0.12, axes: 0.7 });
      // The matrix as integrated, applied to the brick's corners (row-major: p = R c).
      const R = r.matrix.subarray(9 * k, 9 * k + 9);
      const corner = (c: number): [number, number, number] => {
        const v = [c & 1 ? SIZE[0] / 2 : -SIZE[0] / 2, c & 2 ? SIZE[1] / 2 : -SIZE[1] / 2, c & 4 ? SIZE[2] / 2 : -SIZE[2] / 2];
        return [x + R[0]! * v[0]! + R[1]! * v[1]! + R[2]! * v[2]!, y + R[3]! * v[0]! + R[4]! * v[1]! + R[5]! * v[2]!, z + R[6]! * v[0]! + R[7]! * v[1]! + R[8]! * v[2]!];
      };
      for (const [a, b] of EDGES) scene.segment(corner(a), corner(b), Colors.yellow);
      // ω at 0.25 m per rad/s; L at 0.9 m per unit of its starting length (the same length for every box).
      const w = r.omega.subarray(3 * k, 3 * k + 3);
      const l = r.momentum.subarray(3 * k, 3 * k + 3);
      const scale = 0.9 / (runs.momentum0 || 1);
      scene.segment([x, y, z], [x + 0.25 * w[0]!, y + 0.25 * w[1]!, z + 0.25 * w[2]!], Colors.orange);
      scene.segment([x, y, z], [x + scale * l[0]!, y + scale * l[1]!, z + scale * l[2]!], Colors.purple);
    });
    void view.then((v) => v.setScene(scene.build()));
  }

  /** Fixed decimals while readable, powers of ten beyond (a diverging run reaches 10¹²). */
  const num = (v: number, digits: number) => (Math.abs(v) < 1e4 ? fmt(v, digits) : fmtExp(v, 3));

  function drawTable(k: number): void {
    const cell = (text: string, key?: string) => h('td', key ? { 'data-value': key } : {}, text);
    const rows = runs.runs.map((r) => {
      const status = r.divergedAt !== null && runs.times[k]! >= r.divergedAt ? `${s('diverged')} ${fmt(r.divergedAt, 2)} s` : s('ok');
      return h('tr', { 'data-integrator': r.integrator },
        h('th', { scope: 'row' }, h('span', { class: `swatch swatch-${r.integrator}`, 'aria-hidden': 'true' }), ' ', s(r.integrator)),
        cell(fmtExp(r.energy[k]!, 2), 'energy'),
        cell(num(r.det[k]!, 6), 'det'),
        cell(Number.isNaN(r.qNorm[k]!) ? '—' : num(r.qNorm[k]!, 9), 'norm'),
        cell(fmtExp(r.bodyMomentum[k]!, 2), 'body-momentum'),
        cell(status, 'status'));
    });
    replaceChildren(table, h('table', { class: 'readout-table' },
      h('caption', {}, `${s('table')} = ${fmt(runs.times[k]!, 2)} s`),
      h('thead', {}, h('tr', {}, ...[s('method'), s('energy'), s('det'), s('norm'), s('bodyL'), s('status')].map((c) => h('th', { scope: 'col' }, c)))),
      h('tbody', {}, ...rows)));
  }

  function drawPlots(): void {
    const xs = runs.times;
    const cursor = state.time;
    // The scale of the run that stays right (the others may grow without bound before they diverge).
    const exp = runs.runs.find((r) => r.integrator === 'exponential-map')!;
    const spinMax = Math.max(...Array.from(exp.spinComponent, Math.abs)) * 1.3 || 1;
    spinPlot.draw({
      x: [0, DURATION], y: [-spinMax, spinMax], xLabel: 's', yLabel: 'rad/s', cursor,
      series: runs.runs.map((r) => ({ xs, ys: r.spinComponent, color: COLOR[r.integrator].css, label: s(SHORT[r.integrator]), width: r.integrator === 'exponential-map' ? 2.5 : 1.5 })),
    });
    const percent = runs.runs.map((r) => Array.from(r.energy, (e) => 100 * e));
    const top = Math.min(100, Math.max(0.01, 1.1 * Math.max(...percent.flat().filter(Number.isFinite).map(Math.abs))));
    energyPlot.draw({
      x: [0, DURATION], y: [-top, top], xLabel: 's', yLabel: '%', cursor,
      series: runs.runs.map((r, i) => ({ xs, ys: percent[i]!, color: COLOR[r.integrator].css, label: s(SHORT[r.integrator]), width: 1.5 })),
    });
    detPlot.draw({
      x: [0, DURATION], y: [-16, 2], xLabel: 's', yLabel: 'log₁₀', cursor,
      series: runs.runs.flatMap((r) => [
        { xs, ys: Array.from(r.orthogonality, log10Abs), color: COLOR[r.integrator].css, label: s(SHORT[r.integrator]), width: 1.5 },
        { xs, ys: Array.from(r.det, (d) => log10Abs(d - 1)), color: COLOR[r.integrator].css, dash: [4, 3], width: 1 },
      ]),
    });
  }

  function drawPeriod(): void {
    const exp = runs.runs.find((r) => r.integrator === 'exponential-map')!;
    const interval = flipInterval(m, exp);
    replaceChildren(periodOut, readout([
      [s('period'), 'period', runs.period === null ? s('steady') : `${fmt(runs.period, 3)} s`],
      [s('measured'), 'measured-period', interval === null ? '—' : `${fmt(2 * interval, 3)} s`],
    ]));
    const diverged = runs.runs.filter((r) => r.divergedAt !== null);
    setText(notice, diverged.length ? `${diverged.map((r) => `${s(r.integrator)}: ${s('diverged')} ${fmt(r.divergedAt!, 2)} s`).join('; ')}. ${s('divergedNote')}` : '');
    notice.hidden = diverged.length === 0;
  }

  /** Everything that depends on the moment shown. */
  function show(): void {
    const k = sampleAt(runs, state.time);
    const exp = runs.runs.find((r) => r.integrator === 'exponential-map')!;
    const q = exp.orientation.subarray(4 * k, 4 * k + 4);
    const w = m.quatRotate(m.quatConj(q), exp.omega.subarray(3 * k, 3 * k + 3));
    // The matrix rule's own ω (its R has drifted, so its ω is not the exponential map's).
    const matrix = runs.runs.find((r) => r.integrator === 'matrix-euler')!;
    replaceChildren(values, readout([
      [s('time'), 'time', `${fmt(runs.times[k]!, 2)} s`],
      [s('qExp'), 'q', fmtList(q, 4)],
      [s('omegaBody'), 'omega-body', fmtList(w, 3)],
      [s('detGrowth'), 'det-growth', matrix.divergedAt !== null && runs.times[k]! >= matrix.divergedAt
        ? `${s('diverged')} ${fmt(matrix.divergedAt, 2)} s`
        : fmt(m.RigidBody.detGrowth('matrix-euler', matrix.omega.subarray(3 * k, 3 * k + 3), state.dt / 1000), 8)],
    ]));
    drawScene(k);
    drawTable(k);
    drawPlots();
    ctx.setUrlState(writeState(state));
  }

  /** A new start or step: the runs again. */
  function rerun(): void {
    runs = simulate(m, state);
    setText(energyCaption, s(state.ground ? 'plotEnergyGround' : 'plotEnergy'));
    drawPeriod();
    show();
  }

  const axisSel = h('select', { name: 'axis', 'aria-label': s('axis') }, ...(['largest', 'intermediate', 'smallest'] as const).map((a) => h('option', { value: a, selected: a === state.axis }, s(a))));
  axisSel.addEventListener('change', () => { state.axis = axisSel.value as SpinAxis; rerun(); });
  const spin = slider({ label: s('spin'), name: 'spin', min: 0.5, max: 10, step: 0.1, value: state.spin, unit: 'rad/s', onInput: (v) => { state.spin = v; rerun(); } });
  const tilt = slider({ label: s('tilt'), name: 'tilt', min: 0, max: 30, step: 0.1, value: state.tilt, unit: '°', onInput: (v) => { state.tilt = v; rerun(); } });
  const groundBox = h('input', { type: 'checkbox', name: 'ground', checked: state.ground });
  groundBox.addEventListener('change', () => { state.ground = groundBox.checked; throwSet.hidden = !state.ground; rerun(); });
  const dtSel = h('select', { name: 'dt', 'aria-label': s('step') }, ...STEPS_MS.map((v) => h('option', { value: String(v), selected: v === state.dt }, `${v} ms`)));
  dtSel.addEventListener('change', () => { state.dt = Number(dtSel.value); rerun(); });
  const timeSlider = slider({ label: s('time'), name: 't', min: 0, max: DURATION, step: 0.01, value: state.time, unit: 's', onInput: (v) => { state.time = v; show(); } });
  const play = player(ctx, DURATION, () => state.time / DURATION, (u) => {
    state.time = u * DURATION;
    timeSlider.set(Number(state.time.toFixed(2)));
    show();
  });
  const toStart = button(s('toStart'), () => { state.time = 0; timeSlider.set(0); show(); }, { class: 'small', 'data-action': 'to-start' });
  /** The keyboard's way to throw: the start's height and velocity on sliders (a drag sets them too). */
  const throwSliders = ([['throw-y', 1, -1, 5, 'm'], ['throw-vx', 3, -10, 10, 'm/s'], ['throw-vy', 4, -10, 10, 'm/s'], ['throw-vz', 5, -10, 10, 'm/s']] as const).map(([name, k, min, max, unit]) =>
    slider({ label: s(name.replace('-', '_') as 'throw_y'), name, min, max, step: 0.01, value: state.launch[k]!, unit, onInput: (v) => { const l = [...state.launch]; l[k] = v; launch(l); } }));
  /** Starts the runs again from `l` = `[x, y, z, vx, vy, vz]` (a throw), from t = 0. */
  function launch(l: number[]): void {
    state.launch = l.map((v) => Number(Math.min(100, Math.max(-100, v)).toFixed(3)));
    ([1, 3, 4, 5] as const).forEach((k, i) => { throwSliders[i]!.set(state.launch[k]!); });
    state.time = 0;
    timeSlider.set(0);
    rerun();
  }
  const throwSet = fieldset(s('throw'), h('p', { class: 'caption' }, s('throwNote')), ...throwSliders.map((x) => x.element),
    button(s('throwReset'), () => launch([0, 0, 0, 0, 0, 0]), { class: 'small', name: 'throw-reset' }));
  throwSet.hidden = !state.ground;

  layout(ctx, L('demoRigid'), s('lead'), [
    fieldset(s('start'), h('label', { class: 'row' }, s('axis'), ' ', axisSel), spin.element, tilt.element, h('label', { class: 'row' }, s('step'), ' ', dtSel), h('label', { class: 'row' }, groundBox, ' ', s('ground')), h('p', { class: 'caption' }, s('groundNote'))),
    fieldset(s('playback'), timeSlider.element, h('div', { class: 'row' }, play, toStart), values, periodOut),
    throwSet,
    notice,
  ], [
    host,
    h('p', { class: 'caption' }, s('caption')),
    table,
    h('figure', {}, spinPlot.canvas, h('figcaption', {}, s('plotSpin'), ' ', s('dzhanibekovNote'))),
    h('figure', {}, energyPlot.canvas, energyCaption),
    h('figure', {}, detPlot.canvas, h('figcaption', {}, s('plotDet'))),
    h('figure', {}, h('h2', {}, s('formulas')),
      h('p', {}, s('stateFormula')),
      math(formula('ω = R I^{−1} R^T L ,  E = L · ω / 2 ,  L ← L + τ Δt ,  P ← P + F Δt')),
      h('p', {}, s('rules')),
      math(formula('R ← R + Δt [ω]_{×} R')),
      math(formula('q ← (q + Δt ω q / 2) / ‖q + Δt ω q / 2‖')),
      math(formula('q ← exp(Δt ω_m / 2) q = (cos(‖ω_m‖ Δt / 2) , sin(‖ω_m‖ Δt / 2) ω_m / ‖ω_m‖) q')),
      h('p', {}, s('periodFormula')),
      math(formula('T = 4 K(k) / √((I_3 − I_2)(L^2 − 2E I_1) / (I_1 I_2 I_3)) ,  k^2 = (I_2 − I_1)(2E I_3 − L^2) / ((I_3 − I_2)(L^2 − 2E I_1))'))),
  ]);
  drawPeriod();
  show();
  await view;
}
