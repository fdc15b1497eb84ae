// The elastic demo (slide 2): a cloth or a jelly cube as masses and springs, the same body integrated by
// explicit Euler, semi-implicit Euler and Verlet side by side, live; a run that explodes starts over with
// a notice; the cloth's free corners can be dragged. State in `state`; the simulations in `model` (numbers
// from anim-core's MassSpring); drawing by View3D (the cloth as a lit surface, the jelly's springs as
// lines) and a Plot of the energy.

import { concat } from '../../app/arrays';
import { Grip } from '../../gpu/grip';
import { type Rgb, SceneBuilder } from '../../gpu/scene';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { fmtList } from '../../ui/numbers';
import { formula, math } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { beginBodies, preloadBodies, fieldset, fmt, layout, plotCanvas, readout, ticker, view3d } from '../kit';
import type { DemoContext } from '../types';
import { CLOTH_N, HISTORY_SECONDS, INTEGRATORS, advance, clothHandles, start, total, type IntegratorName, type Sim } from './model';
import { STEPS_MS, readState, writeState, type BodyKind } from './state';
import { S } from './strings';

/** `MassSpring` comes in a module of its own, its download started with this demo's code. */
const bodies = preloadBodies();

const COLOR: Record<IntegratorName, { css: string; rgb: Rgb }> = {
  'explicit-euler': { css: '#d9534f', rgb: [0.7, 0.16, 0.12] },
  'semi-implicit-euler': { css: '#4a90d9', rgb: [0.16, 0.38, 0.75] },
  verlet: { css: '#2e9e6b', rgb: [0.1, 0.5, 0.25] },
};
/** The bodies' x offsets, left to right in INTEGRATORS' order. */
const SPACING = 1.5;

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let sims: Sim[] = start(m, state);
  let clock = 0;
  /** A cloth corner held by the pointer: which handle, and the drag's samples for the throw. */
  let held: Grip | null = null;
  const offset = (i: number) => (i - (INTEGRATORS.length - 1) / 2) * SPACING;

  const { host, view } = view3d(ctx, s('threeLabel'), {
    camera: { target: [0, 0, 0.3], azimuth: 0.5, elevation: 0.35, distance: 7, fit: 2.8 },
    handles: {
      points: () => (state.body === 'cloth'
        ? sims.flatMap((sim, i) => {
          const p = sim.system.positions();
          return clothHandles().map((k) => [p[3 * k]! + offset(i), p[3 * k + 1]!, p[3 * k + 2]!]);
        })
        : []),
      drag: (index, p, t) => {
        const sim = sims[Math.floor(index / 2)];
        if (!sim) return;
        const k = clothHandles()[index % 2]!;
        const at: [number, number, number] = [p[0] - offset(sims.indexOf(sim)), p[1], p[2]];
        held ??= new Grip(index);
        held.add(t, at);
        sim.system.pin(k, at);
        draw();
      },
      // Let go: thrown at the pointer's velocity over its last moments, or held there (`hold`).
      release: (index) => {
        const grip = held;
        held = null;
        const sim = sims[Math.floor(index / 2)];
        if (!grip || !sim || state.hold) return;
        throwWith(sim, [clothHandles()[index % 2]!], grip.velocity());
      },
    },
  });
  const plot = new Plot(plotCanvas(s('plotLabel')), undefined, ctx.page.lang);
  const table = h('div', { class: 'table-scroll' });
  const numbers = h('div', {});
  const notice = h('p', { class: 'note', role: 'status', 'data-value': 'elastic-notice', hidden: true });
  const thrown = h('p', { class: 'caption', 'data-value': 'thrown' }, s('notThrown'));

  /** Lets corners `ks` of `sim` go at velocity `v` (m/s), and says so. */
  function throwWith(sim: Sim, ks: readonly number[], v: readonly number[]): void {
    for (const k of ks) sim.system.release(k, v, state.dt / 1000);
    setText(thrown, `${s('thrown')}: ${fmtList(v, 2)} m/s`);
  }

  function drawScene(): void {
    const scene = new SceneBuilder();
    const parts: Float32Array[] = [];
    sims.forEach((sim, i) => {
      const x = offset(i);
      if (state.body === 'cloth') {
        const surface = sim.system.surface(COLOR[sim.integrator].rgb);
        for (let v = 0; v < surface.length; v += 9) surface[v] = surface[v]! + x;
        parts.push(surface);
        const p = sim.system.positions();
        for (const k of clothHandles()) scene.point([p[3 * k]! + x, p[3 * k + 1]!, p[3 * k + 2]!], [0.95, 0.8, 0.1], 0.04);
        for (let k = 0; k < CLOTH_N * CLOTH_N; k++) if (sim.system.isPinned(k) && !clothHandles().includes(k)) scene.point([p[3 * k]! + x, p[3 * k + 1]!, p[3 * k + 2]!], [0.5, 0.5, 0.55], 0.03);
      } else {
        const p = sim.system.positions();
        const springs = sim.system.springs();
        const kinds = sim.system.springKinds();
        const c = COLOR[sim.integrator].rgb;
        for (let j = 0; j < kinds.length; j++) {
          if (kinds[j] !== 0) continue;
          const [a, b] = [springs[2 * j]!, springs[2 * j + 1]!];
          scene.segment([p[3 * a]! + x, p[3 * a + 1]!, p[3 * a + 2]!], [p[3 * b]! + x, p[3 * b + 1]!, p[3 * b + 2]!], c);
        }
      }
    });
    const built = scene.build();
    const surface = concat(Float32Array, parts);
    void view.then((v) => v.setScene({ ...built, surface }));
  }

  function drawTable(): void {
    replaceChildren(table, h('table', { class: 'readout-table' },
      h('thead', {}, h('tr', {}, ...[s('method'), s('simTime'), s('energyNow'), s('blowUps')].map((c) => h('th', { scope: 'col' }, c)))),
      h('tbody', {}, ...sims.map((sim) => h('tr', { 'data-integrator': sim.integrator },
        h('th', { scope: 'row' }, h('span', { class: `swatch swatch-${sim.integrator}`, 'aria-hidden': 'true' }), ' ', s(sim.integrator)),
        h('td', { 'data-value': 'time' }, `${fmt(sim.time, 3)} s`),
        h('td', { 'data-value': 'energy' }, `${fmt(total(sim), 3)} J`),
        h('td', { 'data-value': 'blow-ups' }, sim.blowUps === 0 ? s('never') : `${sim.blowUps} (${s('blewUp')} ${fmt(sim.lastBlowUp!, 3)} s ${s('restarted')})`))))));
    const blown = sims.some((sim) => sim.blowUps > 0);
    notice.hidden = !blown;
    setText(notice, blown ? s('notice') : '');
  }

  function drawPlot(): void {
    const series = sims.map((sim) => ({ xs: sim.history.map((p) => p.t), ys: sim.history.map((p) => p.e), color: COLOR[sim.integrator].css, label: s(sim.integrator), width: 2 }));
    // The scale of the two that stay bounded (the explicit one leaves it on its way to exploding).
    const held = series.slice(1).flatMap((a) => a.ys);
    const lo = Math.min(0, ...held);
    const hi = Math.max(1e-3, ...held);
    const pad = 0.15 * (hi - lo) + 1e-3;
    plot.draw({ x: [Math.max(0, clock - HISTORY_SECONDS), Math.max(HISTORY_SECONDS, clock)], y: [lo - pad, hi + pad], xLabel: 's', yLabel: 'J', series });
  }

  function draw(): void {
    drawScene();
    drawTable();
    drawPlot();
  }

  /** The step's numbers: a point's mass, the bound of ω·Δt that decides the symplectic rules' stability, and the
   * factor by which explicit Euler enlarges that vibration every step. */
  function drawNumbers(): void {
    const system = sims[0]!.system;
    const bound = system.frequencyBound();
    numbers.replaceChildren(readout([
      [s('pointMass'), 'point-mass', `${fmt(1000 * system.pointMass(), 3)} g`],
      [s('omegaBound'), 'omega-bound', `${fmt(bound, 0)} rad/s`],
      [s('omegaDt'), 'omega-dt', fmt((bound * state.dt) / 1000, 3)],
      [s('eulerGrowth'), 'euler-growth', fmt(system.explicitEulerGrowth(state.dt / 1000), 6)],
    ]));
  }

  function restart(): void {
    for (const sim of sims) sim.system.free();
    sims = start(m, state);
    clock = 0;
    drawNumbers();
    draw();
    ctx.setUrlState(writeState(state));
  }

  function frame(dt: number): void {
    // At most a 30 Hz frame's worth at once: a stalled tab resumes instead of catching up for seconds.
    const seconds = Math.min(dt, 1 / 30) || 1 / 60;
    clock += seconds;
    advance(m, state, sims, seconds, clock);
    draw();
  }

  const bodySel = h('select', { name: 'body', 'aria-label': s('body') }, ...(['cloth', 'jelly'] as const).map((b) => h('option', { value: b, selected: b === state.body }, s(b))));
  bodySel.addEventListener('change', () => { state.body = bodySel.value as BodyKind; throwSet.hidden = state.body !== 'cloth'; restart(); });
  const stiffness = slider({ label: s('stiffness'), name: 'k', min: 20, max: 5000, step: 10, value: state.stiffness, unit: 'N/m', onInput: (v) => { state.stiffness = v; restart(); } });
  const damping = slider({ label: s('damping'), name: 'damping', min: 0, max: 0.05, step: 0.001, value: state.damping, unit: 'N·s/m', onInput: (v) => { state.damping = v; restart(); } });
  const dtSel = h('select', { name: 'dt', 'aria-label': s('step') }, ...STEPS_MS.map((v) => h('option', { value: String(v), selected: v === state.dt }, `${fmt(v, 2)} ms`)));
  dtSel.addEventListener('change', () => { state.dt = Number(dtSel.value); restart(); });
  const play = ticker(ctx, frame);
  const once = button(s('once'), () => frame(1 / 60), { class: 'small', 'data-action': 'step' });
  const again = button(s('restart'), restart, { class: 'small', 'data-action': 'restart' });
  const release = button(s('release'), () => {
    for (const sim of sims) for (const k of clothHandles()) if (sim.system.isPinned(k)) sim.system.pin(k, null);
    draw();
  }, { class: 'small', 'data-action': 'release' });
  const holdBox = h('input', { type: 'checkbox', name: 'hold', checked: state.hold });
  holdBox.addEventListener('change', () => { state.hold = holdBox.checked; ctx.setUrlState(writeState(state)); });
  /** The keyboard's way to throw: the velocity on sliders, then every free corner let go with it. */
  const flingSliders = (['x', 'y', 'z'] as const).map((axis, k) => slider({
    label: s(`fling_${axis}`), name: `fling-${axis}`, min: -10, max: 10, step: 0.1, value: state.fling[k]!, unit: 'm/s',
    onInput: (v) => { state.fling[k] = v; ctx.setUrlState(writeState(state)); },
  }));
  const fling = button(s('fling'), () => {
    for (const sim of sims) throwWith(sim, clothHandles(), state.fling);
    draw();
  }, { class: 'small', 'data-action': 'fling' });
  const throwSet = fieldset(s('throw'), h('p', { class: 'caption' }, s('throwNote')),
    h('label', { class: 'row' }, holdBox, ' ', s('hold')), ...flingSliders.map((x) => x.element), fling, thrown);
  throwSet.hidden = state.body !== 'cloth';

  layout(ctx, L('demoElastic'), s('lead'), [
    fieldset(s('body'), h('label', { class: 'row' }, s('body'), ' ', bodySel)),
    fieldset(s('material'), stiffness.element, damping.element, h('label', { class: 'row' }, s('step'), ' ', dtSel), numbers),
    fieldset(s('run'), h('div', { class: 'row' }, play, once, again), release),
    throwSet,
    notice,
  ], [
    host,
    h('p', { class: 'caption' }, s('caption')),
    table,
    h('figure', {}, plot.canvas, h('figcaption', {}, s('plot'), ' ', s('stability'))),
    h('figure', {}, h('h2', {}, s('formulas')),
      h('p', {}, s('force')),
      math(formula('F_a = −(k (‖d‖ − L) + c (v_a − v_b) · d / ‖d‖) d / ‖d‖ ,  F_b = −F_a')),
      h('p', {}, s('rules')),
      h('p', { class: 'caption' }, s('explicit-euler')), math(formula('x ← x + Δt v ,  v ← v + Δt a')),
      h('p', { class: 'caption' }, s('semi-implicit-euler')), math(formula('v ← v + Δt a ,  x ← x + Δt v')),
      h('p', { class: 'caption' }, s('verlet')), math(formula('x ← 2x − x_{p} + Δt^2 a'))),
  ]);
  drawNumbers();
  draw();
  ctx.setUrlState(writeState(state));
  await view;
}
