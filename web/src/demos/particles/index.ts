// The particle-systems demo (slide 2): smoke, a fountain of sparks, a position-based fluid and a crowd of
// boids, live, from a seed. State in `state`; the simulations in `model` (numbers from anim-core's
// ParticleSystem, Fluid and Flock in the bodies module); drawing by View3D (camera-facing particles handed
// over as a view of wasm memory, the agents as airplanes oriented by their quaternions) and a Plot of the
// watched quantity.

import { fill } from '../../app/i18n';
import { BODY_LAYOUT, Colors, SceneBuilder, poseBodies } from '../../gpu/scene';
import { summarizeBodies } from '../../gpu/summary';
import type { CameraPose, View3D } from '../../gpu/view3d';
import { button, slider, type Slider } from '../../ui/controls';
import { h, setText } from '../../ui/dom';
import { formula, math } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { beginBodies, preloadBodies, fieldset, fmt, layout, plotCanvas, readout, ticker, view3d } from '../kit';
import type { DemoContext } from '../types';
import { ATTRACTOR, CROWD, FLUID, HISTORY_SECONDS, advance, apply, count, create, free, meanDensity, needsRestart, step, time, watched, type Sim } from './model';
import { AGENTS, COUNTS, PRESETS, readState, writeState, type ParticlesState, type Preset } from './state';
import { S } from './strings';

/** The particle classes come in the bodies module, its download started with this demo's code. */
const bodies = preloadBodies();

const CAMERA: Record<Preset, CameraPose> = {
  smoke: { target: [0.9, 1.6, 0], azimuth: 0.35, elevation: 0.15, distance: 7, fit: 2.4 },
  fountain: { target: [0, 0.8, 0], azimuth: 0.5, elevation: 0.3, distance: 5, fit: 1.6 },
  fluid: { target: [0, 0.6, 0], azimuth: 0, elevation: 0.08, distance: 3.2, fit: 1.1 },
  crowd: { target: [0, 0, 0], azimuth: 0.6, elevation: 0.45, distance: 10, fit: 3.4 },
};
/** The agents' airplanes, scaled from the mesh’s 2.4 m wingspan to about 17 cm. */
const AGENT_SCALE = 0.07;

/** The box's twelve edges (half sizes `hx, hy, hz` about `c`) as segments. */
function box(scene: SceneBuilder, c: readonly number[], half: readonly number[], color: readonly [number, number, number]): void {
  const corner = (i: number) => [0, 1, 2].map((k) => c[k]! + ((i >> k) & 1 ? half[k]! : -half[k]!)) as [number, number, number];
  for (let i = 0; i < 8; i++) for (let k = 0; k < 3; k++) if (!((i >> k) & 1)) scene.segment(corner(i), corner(i | (1 << k)), color);
}

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let sim: Sim = create(m, state);
  let shown: ParticlesState = { ...state };
  let history: { t: number; ys: number[] }[] = [];
  let stepMs = 0;
  /** The crowd's body records, reused frame to frame (grown when the crowd is). */
  let agentRecords = new Float32Array(0);

  const { host, view } = view3d(ctx, s('threeLabel'), { camera: CAMERA[state.preset], summarize: (b) => summary(b) });
  /**
   * The view once started. The particles cross as a view of the bodies module's memory, which the next
   * call that allocates there may detach: they are handed over in the same turn they are read.
   */
  let v3: View3D | null = null;
  const plot = new Plot(plotCanvas(s('plotLabel')), undefined, ctx.page.lang);
  const numbers = h('div', {});
  const caption = h('p', { class: 'caption' });
  const plotCaption = h('figcaption', {});
  const formulas = h('div', {});

  /** The view's text alternative (throttled by the view): what the particles are doing now. */
  function summary(agents: Float32Array): string {
    const fillIn = (key: 'summaryEmitter' | 'summaryFluid' | 'summaryCrowd', values: Record<string, string | number>) => fill(s(key), values);
    if (sim.kind === 'crowd') {
      const named = summarizeBodies(agents.subarray(agents.length - BODY_LAYOUT.floats), ctx.page.lang, (q) => m.quatToYpr(q));
      return `${fillIn('summaryCrowd', { n: count(sim), order: fmt(sim.flock.polarization(), 2) })} ${named}`;
    }
    const inst = sim.kind === 'emitter' ? sim.system.instances() : sim.fluid.instances();
    let top = 0, far = 0, front = -Infinity;
    for (let i = 0; i < inst.length; i += BODY_LAYOUT.particleFloats) {
      top = Math.max(top, inst[i + 1]!);
      far = Math.max(far, Math.abs(inst[i]!), Math.abs(inst[i + 2]!));
      front = Math.max(front, inst[i]!);
    }
    if (sim.kind === 'fluid') return fillIn('summaryFluid', { n: count(sim), top: fmt(top, 2), front: fmt(front, 2) });
    const what = s(sim.preset);
    return fillIn('summaryEmitter', { what: what.charAt(0).toUpperCase() + what.slice(1), n: count(sim), top: fmt(top, 2), far: fmt(far, 2) });
  }

  function drawScene(): void {
    if (!v3) return;
    const scene = new SceneBuilder();
    if (sim.kind === 'emitter') {
      scene.point([0, 0.02, 0], Colors.grey, 0.06);
      if (sim.preset === 'fountain' && state.attractor !== 0) scene.point([...ATTRACTOR], state.attractor > 0 ? Colors.yellow : Colors.purple, 0.05);
      const built = scene.build();
      v3.setScene({ ...built, particles: sim.system.instances(), particleStyle: 'soft' });
      return;
    }
    if (sim.kind === 'fluid') {
      box(scene, [0, 0.5 * FLUID.height, 0], [0.5 * FLUID.width, 0.5 * FLUID.height, 0.02], Colors.grey);
      const built = scene.build();
      v3.setScene({ ...built, particles: sim.fluid.instances(), particleStyle: 'solid' });
      return;
    }
    box(scene, [0, 0, 0], CROWD.half, Colors.grey);
    for (let k = 0; k < CROWD.obstacles.length; k += 4) {
      scene.body({ kind: 'sphere', position: CROWD.obstacles.slice(k, k + 3), scale: CROWD.obstacles[k + 3]!, rotation: [1, 0, 0, 0], tint: Colors.grey, opacity: 0.55 });
    }
    const built = scene.build();
    const poses = sim.flock.poses();
    const n = poses.length / BODY_LAYOUT.poseFloats;
    const fixed = built.bodies.length;
    if (agentRecords.length !== fixed + n * BODY_LAYOUT.floats) agentRecords = new Float32Array(fixed + n * BODY_LAYOUT.floats);
    agentRecords.set(built.bodies);
    poseBodies(agentRecords, fixed, poses, 'airplane', AGENT_SCALE);
    v3.setScene({ bodies: agentRecords, lines: built.lines });
  }

  function drawNumbers(): void {
    const rows: [string, string, string][] = [
      [s(sim.kind === 'crowd' ? 'agents' : 'alive'), 'count', fmt(count(sim), 0)],
      [s('simTime'), 'sim-time', `${fmt(time(sim), 2)} s`],
      [s('stepTime'), 'step-ms', `${fmt(stepMs, 2)} ms`],
    ];
    if (sim.kind === 'emitter') {
      rows.push([s('born'), 'born', fmt(sim.system.born, 0)], [s('lost'), 'lost', fmt(sim.system.lost, 0)]);
    } else if (sim.kind === 'fluid') {
      rows.push([s('density'), 'density', fmt(meanDensity(sim), 3)]);
    } else {
      rows.push([s('polarization'), 'polarization', fmt(sim.flock.polarization(), 3)]);
    }
    numbers.replaceChildren(readout(rows));
  }

  function drawPlot(): void {
    const t = time(sim);
    const xs = history.map((p) => p.t);
    const all = history.flatMap((p) => p.ys);
    // A count's axis goes at least to 10 (nothing born yet draws an empty plot, not ticks of 0.001 particles).
    const hi = sim.kind === 'crowd' ? 1 : Math.max(sim.kind === 'emitter' ? 10 : 1e-3, ...all) * 1.15;
    // The fluid's energies: kinetic, potential and their total (anim-core's `Fluid.energy()`).
    const FLUID_SERIES = [['#4a90d9', 'kinetic'], ['#e39a2d', 'potential'], ['#c8ccd4', 'total']] as const;
    plot.draw({
      x: [Math.max(0, t - HISTORY_SECONDS), Math.max(HISTORY_SECONDS, t)],
      y: [0, hi],
      xLabel: 's',
      yLabel: sim.kind === 'emitter' ? 'n' : sim.kind === 'fluid' ? 'J/kg' : '',
      series: sim.kind === 'fluid'
        ? FLUID_SERIES.map(([color, key], k) => ({ xs, ys: history.map((p) => p.ys[k] ?? 0), color, label: s(key), width: 2 }))
        : [{ xs, ys: history.map((p) => p.ys[0] ?? 0), color: '#4a90d9', width: 2 }],
    });
  }

  function record(): void {
    const t = time(sim);
    history.push({ t, ys: sim.kind === 'fluid' ? Array.from(sim.fluid.energy()) : [watched(sim)] });
    while (history.length && history[0]!.t < t - HISTORY_SECONDS) history.shift();
  }

  function draw(): void {
    drawScene();
    drawNumbers();
    drawPlot();
  }

  function describe(): void {
    const p = state.preset;
    setText(caption, s(p === 'smoke' ? 'captionSmoke' : p === 'fountain' ? 'captionFountain' : p === 'fluid' ? 'captionFluid' : 'captionCrowd'));
    setText(plotCaption, s(sim.kind === 'emitter' ? 'plotEmitter' : sim.kind === 'fluid' ? 'plotFluid' : 'plotCrowd'));
    const lines = sim.kind === 'emitter'
      ? [s('formulaEmitter'), 'v ← v + Δt (g + b (1 − t/T) e_y + c (u(x, t) − v)) ,  x ← x + Δt v', 'u = w (1 + γ n(t)) + A (sin(z) + cos(y), sin(x) + cos(z), sin(y) + cos(x))']
      : sim.kind === 'fluid'
        ? [s('formulaFluid'), 'ρ = Σ (1 − r/h)^2 ,  ρ_{n} = Σ (1 − r/h)^3', 'P = k (ρ − ρ_{0}) ,  P_{n} = k_{n} ρ_{n} ,  D = Δt^2 (P (1 − r/h) + P_{n} (1 − r/h)^2)']
        : [s('formulaCrowd'), 'a = w_s Σ d/‖d‖^2 + w_a (v_m − v) + w_c (x_m − x)', 'q (0, 0, 1) q^{−1} = v/‖v‖'];
    formulas.replaceChildren(h('p', {}, lines[0]!), ...lines.slice(1).map((f) => math(formula(f))));
    for (const [preset, list] of Object.entries(SLIDERS)) for (const c of list) c.element.hidden = preset !== p;
    countSel.parentElement!.hidden = sim.kind !== 'emitter';
    agentsSel.parentElement!.hidden = sim.kind !== 'crowd';
  }

  function restart(): void {
    free(sim);
    sim = create(m, state);
    history = [];
    stepMs = 0;
    record();
    if (state.preset !== shown.preset) v3?.setCameraPose(CAMERA[state.preset]);
    shown = { ...state };
    describe();
    draw();
    ctx.setUrlState(writeState(state));
  }

  /** A parameter moved: live where the simulation allows, else from the start. */
  function changed(): void {
    if (needsRestart(shown, state)) {
      restart();
      return;
    }
    apply(m, sim, state);
    shown = { ...state };
    ctx.setUrlState(writeState(state));
    draw();
  }

  function frame(dt: number): void {
    const t0 = performance.now();
    const taken = advance(sim, dt || 1 / 60);
    stepMs = performance.now() - t0;
    if (taken > 0) record();
    draw();
  }

  const presetSel = h('select', { name: 'preset', 'aria-label': s('system') }, ...PRESETS.map((p) => h('option', { value: p, selected: p === state.preset }, s(p))));
  presetSel.addEventListener('change', () => { state.preset = presetSel.value as Preset; changed(); });
  const countSel = h('select', { name: 'count', 'aria-label': s('count') }, ...COUNTS.map((c) => h('option', { value: String(c), selected: c === state.count }, fmt(c, 0))));
  countSel.addEventListener('change', () => { state.count = Number(countSel.value); changed(); });
  const agentsSel = h('select', { name: 'agents', 'aria-label': s('agents') }, ...AGENTS.map((c) => h('option', { value: String(c), selected: c === state.agents }, fmt(c, 0))));
  agentsSel.addEventListener('change', () => { state.agents = Number(agentsSel.value); changed(); });
  const seedOut = h('output', { 'data-value': 'seed' }, String(state.seed));
  const newSeed = button(s('newSeed'), () => {
    // The next seed in a fixed sequence (not Math.random: the run stays reproducible from the link).
    state.seed = (state.seed * 7919 + 17) % 1_000_000;
    setText(seedOut, String(state.seed));
    changed();
  }, { class: 'small', 'data-action': 'seed' });

  const num = (key: keyof ParticlesState & string, label: string, min: number, max: number, stepSize: number, unit = ''): Slider =>
    slider({ label, name: key, min, max, step: stepSize, value: state[key] as number, unit, onInput: (v) => { (state[key] as number) = v; changed(); } });
  const SLIDERS: Record<Preset, Slider[]> = {
    smoke: [num('wind', s('wind'), 0, 3, 0.05, 'm/s'), num('turbulence', s('turbulence'), 0, 1.5, 0.05, 'm/s')],
    fountain: [num('restitution', s('restitution'), 0, 1, 0.05), num('attractor', s('attractor'), -5, 5, 0.1, 'm³/s²')],
    fluid: [num('viscosity', s('viscosity'), 0, 3, 0.05, '1/s'), num('stiffness', s('stiffness'), 10, 200, 1, 'm/s²')],
    crowd: [num('separation', s('separation'), 0, 15, 0.5), num('alignment', s('alignment'), 0, 6, 0.1), num('cohesion', s('cohesion'), 0, 4, 0.1)],
  };

  const play = ticker(ctx, frame);
  const once = button(s('once'), () => { step(sim); record(); draw(); }, { class: 'small', 'data-action': 'step' });
  const again = button(s('restart'), restart, { class: 'small', 'data-action': 'restart' });

  layout(ctx, L('demoParticles'), s('lead'), [
    fieldset(s('system'),
      h('label', { class: 'row' }, s('system'), ' ', presetSel),
      h('label', { class: 'row' }, s('count'), ' ', countSel),
      h('label', { class: 'row' }, s('agents'), ' ', agentsSel),
      h('div', { class: 'row' }, h('span', {}, `${s('seed')}: `), seedOut, ' ', newSeed)),
    fieldset(s('params'), ...Object.values(SLIDERS).flat().map((c) => c.element)),
    fieldset(s('run'), h('div', { class: 'row' }, play, once, again), numbers),
  ], [
    host,
    caption,
    h('figure', {}, plot.canvas, plotCaption),
    h('figure', {}, h('h2', {}, s('formulas')), formulas),
  ]);
  record();
  describe();
  draw();
  ctx.setUrlState(writeState(state));
  v3 = await view;
  drawScene();
}
