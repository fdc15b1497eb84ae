// The sky demo (the outline's "inne: oświetlenie, chmury"): a day's sun animated by keyframes — its path,
// colour, intensity and the sky's colour on slides 4–5's curves — over procedural clouds (Perlin noise's
// fBm, carried by the wind, changing in time) that shadow the ground. State in `state`; the numbers in
// `model` (all from anim-core's Sky in the bodies module); drawing by View3D (the renderer lit by the
// animated light, the clouds and the sun as soft particles, the ground as a surface) and two Plots.

import { type Rgb, SceneBuilder } from '../../gpu/scene';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { formula, math, mn } from '../../ui/mathml';
import { fmtList, listSeparator } from '../../ui/numbers';
import { Plot, type Series } from '../../ui/plot';
import { beginBodies, preloadBodies, DEG, fieldset, fmt, layout, plotCanvas, readout, ticker, view3d } from '../kit';
import type { DemoContext } from '../types';
import { EXTENT, HOUSES, LIGHT, PROFILE_SAMPLES, TREES, cloudOptions, createSky, dayCurves, keysOf, segment, type DayCurves, type Key } from './model';
import { DAY_RATES, INTERPOLATIONS, readState, writeState, type Interpolation } from './state';
import { S } from './strings';

/** `Sky` comes in the bodies module, its download started with this demo's code. */
const bodies = preloadBodies();

const HOUSE_TINT: Rgb = [0.78, 0.7, 0.58];
const ROOF_TINT: Rgb = [0.55, 0.16, 0.1];
const TREE_TINT: Rgb = [0.07, 0.25, 0.05];
const PATH_COLOR: Rgb = [0.75, 0.62, 0.2];
const CHANNELS = ['#d9534f', '#2e9e6b', '#4a90d9'] as const;
const INTENSITY = '#f0c419';
/** How often a playing demo writes its hour into the link, seconds. */
const LINK_EVERY = 1;

/** `7.5` → `7:30`. */
function clock(hour: number): string {
  const minutes = Math.round(hour * 60);
  return `${Math.floor(minutes / 60)}:${String(minutes % 60).padStart(2, '0')}`;
}

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  /** The clouds' fixed constants (anim-core's), for the formulas. */
  const constants = m.Sky.constants();
  const sep = listSeparator().trim();
  const sky = createSky(m, state);
  let time = 0;
  let curves: DayCurves = dayCurves(sky);
  let keys: Key[] = keysOf(sky);
  let path: number[] = [];
  let lastFrame = { cover: 0, sunshine: 1 };
  let sinceLink = 0;

  const { host, view } = view3d(ctx, s('threeLabel'), {
    camera: { target: [0, 1.2, 0], azimuth: -0.55, elevation: 0.32, distance: 14, fit: 6.5 },
    grid: false,
    summarize: () => `${s('hour')} ${clock(state.hour)}; ${s('elevation')} ${fmt(sky.light(state.hour)[LIGHT.elevation]! / DEG, 1)}°; ${s('cover')} ${fmt(100 * lastFrame.cover, 0)} %`,
  });
  const curvesPlot = new Plot(plotCanvas(s('curvesLabel')), undefined, ctx.page.lang);
  const profilePlot = new Plot(plotCanvas(s('profileLabel')), undefined, ctx.page.lang);
  const lightNumbers = h('div', {});
  const cloudNumbers = h('div', {});
  const live = h('div', {});

  /** The sun's path over the day, from the curves' hours (one lightAt call). */
  function tracePath(): void {
    const all = sky.lightAt(curves.hours);
    path = curves.hours.flatMap((_, i) => [0, 1, 2].map((k) => all[i * LIGHT.floats + LIGHT.position + k]!));
  }

  function swatch(linear: ArrayLike<number>): HTMLElement {
    const c = m.Sky.linearToSrgb([linear[0]!, linear[1]!, linear[2]!]);
    const el = h('span', { class: 'swatch', 'aria-hidden': 'true' });
    el.style.backgroundColor = `rgb(${[0, 1, 2].map((k) => Math.round(255 * c[k]!)).join(', ')})`;
    return el;
  }

  function drawScene(): void {
    lastFrame = sky.frame(state.hour, time);
    const scene = new SceneBuilder();
    for (const [x, z, yaw] of HOUSES) {
      const q = m.yprToQuat(yaw * DEG, 0, 0);
      scene.body({ kind: 'brick', position: [x, 0.3, z], scale: 0.6, rotation: q, tint: HOUSE_TINT });
      scene.body({ kind: 'brick', position: [x, 0.68, z], scale: 0.35, rotation: m.yprToQuat(yaw * DEG, 0, 90 * DEG), tint: ROOF_TINT });
    }
    for (const [x, z, r] of TREES) scene.point([x, r, z], TREE_TINT, r);
    scene.polyline(path, PATH_COLOR);
    const built = scene.build();
    void view.then((v) => v.setScene({ ...built, surface: sky.surface(), particles: sky.particles(), particleStyle: 'soft', lighting: sky.lighting(state.hour) }));
  }

  function drawNumbers(): void {
    const l = sky.light(state.hour);
    const [a, b] = segment(keys, state.hour);
    const raw = l[LIGHT.raw]!;
    const rows: [string, string, string | Node][] = [
      [s('hour'), 'hour', clock(state.hour)],
      [s('elevation'), 'elevation', `${fmt(l[LIGHT.elevation]! / DEG, 1)}°`],
      [s('intensity'), 'intensity', fmt(l[LIGHT.intensity]!, 3)],
      [s('rawIntensity'), 'raw-intensity', fmt(raw, 3)],
      [s('lightColor'), 'light-color', h('span', {}, swatch(l.subarray(LIGHT.color, LIGHT.color + 3)), ` ${fmtList(l.subarray(LIGHT.color, LIGHT.color + 3), 3)}`)],
      [s('skyColor'), 'sky-color', h('span', {}, swatch(l.subarray(LIGHT.sky, LIGHT.sky + 3)), ` ${fmtList(l.subarray(LIGHT.sky, LIGHT.sky + 3), 3)}`)],
      a === b ? [s('atKey'), 'segment', clock(a.hour)] : [s('between'), 'segment', `${clock(a.hour)} – ${clock(b.hour)}`],
    ];
    replaceChildren(lightNumbers, readout(rows));
    replaceChildren(cloudNumbers, readout([
      [s('cover'), 'cover', `${fmt(100 * lastFrame.cover, 1)} %`],
      [s('sunshine'), 'sunshine', `${fmt(100 * lastFrame.sunshine, 1)} %`],
      [s('cloudClock'), 'cloud-time', `${fmt(time, 1)} s`],
    ]));
    const [count, , , sum] = sky.octaves();
    replaceChildren(live,
      math(formula('I({0}) = {1},   Σ_{i=0}^{n−1} γ^i = {2} (n = {3})', mn(clock(state.hour)), mn(fmt(l[LIGHT.intensity]!, 3)), mn(fmt(sum!, 4)), mn(String(count)))));
  }

  function drawCurves(): void {
    const series: Series[] = [
      { xs: curves.hours, ys: curves.raw, color: '#888', dash: [4, 3], width: 1.5 },
      { xs: curves.hours, ys: curves.intensity, color: INTENSITY, label: s('intensity'), width: 2.5 },
      ...(['r', 'g', 'b'] as const).map((c, k) => ({ xs: curves.hours, ys: curves[c], color: CHANNELS[k]!, label: c, width: 1.5 })),
    ];
    const markers = keys.map((k) => ({ x: k.hour, y: k.intensity, color: INTENSITY }));
    curvesPlot.draw({ x: [0, 24], y: [-0.15, 1.1], xLabel: 'h', yLabel: '', series, markers, cursor: state.hour });
  }

  function drawProfile(): void {
    const rows = sky.octaveProfile(-EXTENT, EXTENT, 0, time, PROFILE_SAMPLES);
    const count = rows.length / PROFILE_SAMPLES;
    const xs = Array.from({ length: PROFILE_SAMPLES }, (_, i) => -EXTENT + (2 * EXTENT * i) / (PROFILE_SAMPLES - 1));
    const series: Series[] = Array.from({ length: count }, (_, k) => ({
      xs, ys: Array.from(rows.subarray(k * PROFILE_SAMPLES, (k + 1) * PROFILE_SAMPLES)),
      color: k === count - 1 ? '#4a90d9' : `rgba(74, 144, 217, ${0.15 + (0.45 * k) / Math.max(1, count - 1)})`,
      width: k === count - 1 ? 2.5 : 1,
      ...(k === count - 1 ? { label: `${count}` } : {}),
    }));
    series.push({ xs: [-EXTENT, EXTENT], ys: [state.threshold, state.threshold], color: '#d9534f', dash: [5, 4], width: 1.5, label: 'θ' });
    profilePlot.draw({ x: [-EXTENT, EXTENT], y: [-0.8, 0.8], xLabel: 'x (m)', yLabel: 'fBm', series });
  }

  function draw(): void {
    drawScene();
    drawNumbers();
    drawCurves();
    drawProfile();
  }

  function writeLink(): void {
    ctx.setUrlState(writeState(state));
  }

  const hour = slider({ label: s('hour'), name: 'hour', min: 0, max: 24, step: 0.05, value: state.hour, unit: 'h', onInput: (v) => { state.hour = v; draw(); writeLink(); } });
  const interp = h('select', { name: 'interp', 'aria-label': s('interpolation') }, ...INTERPOLATIONS.map((i) => h('option', { value: i, selected: i === state.interpolation }, s(i))));
  function setInterpolation(i: Interpolation): void {
    state.interpolation = i;
    interp.value = i;
    sky.setInterpolation(i);
    curves = dayCurves(sky);
    keys = keysOf(sky);
    tracePath();
  }
  interp.addEventListener('change', () => { setInterpolation(interp.value as Interpolation); draw(); writeLink(); });
  const rate = h('select', { name: 'rate', 'aria-label': s('rate') }, ...DAY_RATES.map((r) => h('option', { value: String(r), selected: r === state.rate }, `${fmt(r, 2)} ${s('hoursPerSecond')}`)));
  rate.addEventListener('change', () => { state.rate = Number(rate.value); writeLink(); });

  /** A cloud slider: the state's field, the same name in the link. */
  const cloud = (key: 'threshold' | 'octaves' | 'gain' | 'lacunarity' | 'scale' | 'wind' | 'windDir' | 'evolution' | 'seed', min: number, max: number, step: number, unit?: string) =>
    slider({
      label: s(key), name: key, min, max, step, value: state[key], ...(unit ? { unit } : {}),
      onInput: (v) => { state[key] = v; sky.setClouds(cloudOptions(state)); draw(); writeLink(); },
    }).element;

  const play = ticker(ctx, (dt) => {
    state.hour = (state.hour + state.rate * dt) % 24;
    time += dt;
    hour.set(Math.round(state.hour * 100) / 100);
    draw();
    sinceLink += dt;
    if (sinceLink >= LINK_EVERY) { sinceLink = 0; writeLink(); }
  });
  const again = button(s('restart'), () => { time = 0; draw(); }, { class: 'small', 'data-action': 'restart' });

  const verdict = h('p', { class: 'note', role: 'status', 'data-value': 'predict-verdict', hidden: true });
  const choices = (['predictZero', 'predictBelow', 'predictAbove'] as const).map((k) => button(s(k), () => {
    verdict.hidden = false;
    setText(verdict, s(k === 'predictBelow' ? 'predictRight' : 'predictWrong'));
    setInterpolation('catmull-rom');
    state.hour = 3;
    hour.set(3);
    draw();
    writeLink();
  }, { class: 'small', 'data-answer': k }));

  tracePath();
  layout(ctx, L('demoSky'), s('lead'), [
    fieldset(s('light'), hour.element, h('label', { class: 'row' }, s('interpolation'), ' ', interp), lightNumbers),
    fieldset(s('run'), h('div', { class: 'row' }, play, again), h('label', { class: 'row' }, s('rate'), ' ', rate)),
    fieldset(s('clouds'),
      cloud('threshold', -0.6, 0.6, 0.01), cloud('octaves', 1, 8, 1), cloud('gain', 0.2, 0.8, 0.01), cloud('lacunarity', 1.5, 3, 0.01),
      cloud('scale', 1, 8, 0.1, 'm'), cloud('wind', 0, 2, 0.01, 'm/s'), cloud('windDir', 0, 360, 1, '°'), cloud('evolution', 0, 0.3, 0.01, '1/s'), cloud('seed', 0, 999, 1),
      cloudNumbers),
  ], [
    host,
    h('p', { class: 'caption' }, s('caption')),
    h('figure', {}, h('p', {}, s('predict')), h('div', { class: 'row' }, ...choices), verdict),
    h('figure', {}, curvesPlot.canvas, h('figcaption', {}, s('curvesPlot'))),
    h('figure', {}, profilePlot.canvas, h('figcaption', {}, s('profilePlot'))),
    h('figure', {}, h('h2', {}, s('formulas')),
      h('p', {}, s('hermite')),
      math(formula('p(t) = p_i H_0(u) + (t_{i+1} − t_i) v_i H_1(u) + (t_{i+1} − t_i) v_{i+1} H_2(u) + p_{i+1} H_3(u)')),
      h('p', {}, s('tangents')),
      h('p', { class: 'caption' }, 'Catmull-Rom'), math(formula('v_i = (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1})')),
      h('p', { class: 'caption' }, 'ease in/out'), math(formula('v_i = 0')),
      h('p', { class: 'caption' }, s('linear')), math(formula('p(t) = (1 − u) p_i + u p_{i+1}')),
      h('p', {}, s('linearLight')),
      h('p', {}, s('noise')),
      math(formula('n(p) = Σ_c w_c(p) g_c · (p − c),   w_c(p) = Π_k (1 − f(|p_k − c_k|)),   f(t) = 6t^5 − 15t^4 + 10t^3')),
      h('p', {}, s('fbm')),
      math(formula('fBm(p) = Σ_{i=0}^{n−1} γ^i n(λ^i p + i δ) / Σ_{i=0}^{n−1} γ^i')),
      h('p', {}, s('advection')),
      // A decimal comma in the constant: the arguments are then separated by semicolons, as Polish writes lists.
      math(formula(`f(x, z, t) = fBm((x − w_x t)/s, (z − w_z t)/s, e t),   d = clamp((f − θ)/{0}${sep} 0${sep} 1)`, mn(fmt(constants.softness, 1)))),
      h('p', {}, s('shadow')),
      math(formula('T = 1 − {0} d(x + ℓ_x h/ℓ_y, z + ℓ_z h/ℓ_y)', mn(fmt(constants.shadowDarkness, 1)))),
      h('p', { class: 'caption' }, s('shadowNote')),
      live),
  ]);
  draw();
  writeLink();
  await view;
}
