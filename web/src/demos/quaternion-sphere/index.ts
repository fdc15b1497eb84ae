// The quaternion-sphere demo (slides 13, 14, 16, 18): the unit 3-sphere S³ drawn in ℝ³ by stereographic
// projection, with slerp's great-circle arc, lerp's chord and nlerp's point on it, q and −q as antipodes, the
// slices, and left or right multiplication moving the whole sphere. State in `state`, the numbers in `model`
// (anim-core through the math API), drawing here.

import { Colors, SceneBuilder, type Rgb } from '../../gpu/scene';
import { button, select, slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { formula, math, mi, mn, mo, mspace, quaternion, row, sub } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, player, readout, view3d, yprSliders, type Triple } from '../kit';
import type { DemoContext } from '../types';
import { RADIUS, SLICES, sphereModel, unit, type Image, type SphereModel } from './model';
import { POLES, readState, writeState, type Pole, type Side, type Way } from './state';
import { S } from './strings';

const dim = (c: Rgb, k: number): Rgb => [c[0] * k, c[1] * k, c[2] * k];
const SLICE_COLORS: Record<string, Rgb> = { ij: dim(Colors.z, 0.5), ik: dim(Colors.y, 0.5), jk: dim(Colors.x, 0.5), ijk: Colors.grey };
/** Where the airplanes stand, beside the ball the picture is cut to: q₁, q(α), q₂, p·q(α), q(α)·p. */
const HANGAR = [1.6, 0.8, 0, -0.8, -1.6].map((y) => [RADIUS + 0.5, y, 0] as const);

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = begin(ctx, S, readState);
  const { host, view } = view3d(ctx, s('view'), { grid: false, camera: { target: [0.8, 0, 0], azimuth: 0.35, elevation: 0.3, distance: 6, fit: 2.7 } });
  const values = h('div', { 'data-testid': 'sphere-readout' });
  const notes = h('div');
  const formulaBox = h('div', { 'data-value': 'sphere-formulas' });
  const ypr = (q: ArrayLike<number>): Triple => Array.from(m.quatToYpr(q), (a) => Math.round(a / DEG)) as Triple;

  /** The point for a new rotation from the sliders, with the sign the point had (the nearer of ±q). */
  const keepSign = (old: number[], v: Triple): number[] => Array.from(m.shortestEnd(unit(m, old), m.yprToQuat(v[0] * DEG, v[1] * DEG, v[2] * DEG)));

  function draw(model: SphereModel): void {
    const scene = new SceneBuilder();
    // The most telling first: where two lines coincide (slerp's arc on a slice's circle), the first drawn shows.
    scene.segments(model.paths.taken, Colors.orange);
    scene.segments(model.paths.chord, Colors.white);
    scene.segments(model.paths.ray, Colors.yellow);
    scene.segments(model.paths.thirdRay, dim(Colors.yellow, 0.6));
    scene.segments(model.paths.other, dim(Colors.orange, 0.4));
    if (model.mul) scene.segments(model.mul.orbits, dim(Colors.purple, 0.7));
    scene.segments(model.paths.circle, dim(Colors.white, 0.35));
    for (const slice of model.slices) scene.segments(slice.segments, SLICE_COLORS[slice.key]!);
    const dot = (p: Image, color: Rgb, radius: number, opacity = 1) => {
      if (p) scene.body({ kind: 'sphere', position: p, scale: radius, rotation: [1, 0, 0, 0], tint: color, opacity });
    };
    const im = model.images;
    dot(im.q1, Colors.blue, 0.11);
    dot(im.q2, Colors.purple, 0.11);
    dot(im.minusQ1, Colors.blue, 0.09, 0.45);
    dot(im.minusQ2, Colors.purple, 0.09, 0.45);
    dot(im.slerp, Colors.orange, 0.12);
    dot(im.lerp, Colors.white, 0.09);
    dot(im.nlerp, Colors.yellow, 0.09);
    if (im.third) {
      dot(im.third.slerp, Colors.orange, 0.065);
      dot(im.third.lerp, Colors.white, 0.055);
      dot(im.third.nlerp, Colors.yellow, 0.055);
    }
    const planes: [Float64Array | null, Image, Rgb][] = [[model.q1, im.q1, Colors.blue], [model.slerp, im.slerp, Colors.orange], [model.q2, im.q2, Colors.purple]];
    if (model.mul) {
      for (const p of model.mul.moved) dot(p, Colors.white, 0.05);
      dot(model.mul.images.pq, Colors.x, 0.1);
      dot(model.mul.images.qp, Colors.y, 0.1);
      planes.push([model.mul.pq, model.mul.images.pq, Colors.x], [model.mul.qp, model.mul.images.qp, Colors.y]);
    }
    planes.forEach(([q, p, color], i) => {
      const at = HANGAR[i]!;
      if (q) scene.body({ position: at, rotation: q, scale: 0.26, tint: color, tintAmount: 0.35 });
      if (p) scene.segment(at, p, dim(color, 0.45));
    });
    void view.then((v) => v.setScene(scene.build()));
  }

  /** A point's image, or where it is when it has none (within 1e-6 of the pole: at infinity). */
  const where = (p: Image) => (p ? fmtList(p) : s('atPole'));

  function show(model: SphereModel): void {
    const rows: [string, string, string][] = [
      ['q₁', 'q1', fmtList(model.q1)],
      ['q₂', 'q2', fmtList(model.q2)],
      [s('dot'), 'dot', fmt(model.dot)],
      [s('phi'), 'phi', `${fmt(model.phi / DEG, 2)}°`],
      [`slerp(α = ${fmt(state.t, 3)})`, 'slerp', model.slerp ? fmtList(model.slerp) : '—'],
      [`lerp(α = ${fmt(state.t, 3)})`, 'lerp', fmtList(model.lerp)],
      [s('lerpNorm'), 'lerp-norm', fmt(model.lerpNorm)],
      [`nlerp(α = ${fmt(state.t, 3)})`, 'nlerp', fmtList(model.nlerp)],
      [s('image'), 'image', where(model.images.slerp)],
      ['σ(q₁)', 'image-q1', where(model.images.q1)],
      ['σ(−q₁)', 'image-minus-q1', where(model.images.minusQ1)],
    ];
    for (const slice of model.slices) {
      const im = slice.image;
      rows.push([s(`slice_${slice.key}` as 'slice_ij'), `slice-${slice.key}`, im.kind === 'sphere'
        ? s('sphereOf').replace('{c}', fmtList(im.center, 3)).replace('{r}', fmt(im.radius, 3))
        : s('planeOf').replace('{n}', fmtList(im.normal, 3))]);
    }
    if (model.mul) {
      rows.push(['p', 'p', fmtList(model.mul.p)], ['p·q(α)', 'pq', fmtList(model.mul.pq)], ['q(α)·p', 'qp', fmtList(model.mul.qp)],
        ['‖p·q(α) − q(α)·p‖', 'apart', fmt(model.mul.apart)]);
    }
    const noteLines: (HTMLElement | null)[] = [
      h('p', { class: 'note', 'data-value': 'way-note' }, state.way === 'given' ? s('given') : model.dot < 0 ? s('flipped') : s('notFlipped')),
      model.paths.circle.length === 0 ? h('p', { class: 'note' }, s('same')) : null,
      model.slerp ? null : h('p', { class: 'note' }, s('antipodal')),
      model.mul ? h('p', { class: 'note', 'data-value': 'commute' }, model.mul.apart < 1e-9 ? s('commute') : s('noCommute')) : null,
      model.mul ? h('p', { class: 'note' }, model.mul.pBeta ? s('mulNote') : s('minusOne')) : null,
    ];
    replaceChildren(values, readout(rows));
    replaceChildren(notes, ...noteLines);
    showFormulas(model);
  }

  /** Slides 13–18's formulas with the current numbers: σ, slerp with its weights, lerp's norm, the products. */
  function showFormulas(model: SphereModel): void {
    const q = (k: string) => sub('q', k);
    const parts: HTMLElement[] = [
      h('p', {}, s('projection')),
      math(formula(`σ(q) = v/(1 + w),  (w, v) = −P̄·q,  P = ${state.pole.replace('-', '−')}`)),
      math(formula('σ(q(α)) = {0}', model.images.slerp ? mn(fmtList(model.images.slerp)) : mi('∞'))),
    ];
    if (model.weights && model.slerp) {
      const [w1, w2] = model.weights;
      parts.push(math(formula('slerp(q_1, q_2, α) = sin((1 − α)φ)/sin φ · q_1 + sin(αφ)/sin φ · q_2,  cos φ = q_1·q_2')),
        math(mi('φ'), mo('='), mn(`${fmt(model.phi / DEG, 2)}°`), mo(';'), mspace(), mi('slerp'), mo('='), mn(fmt(w1!)), mo('·'), q('1'), mo('+'),
          mn(fmt(w2!)), mo('·'), state.way === 'short' && model.dot < 0 ? row(mo('−'), q('2')) : q('2'), mo('='), quaternion(model.slerp)));
    }
    parts.push(math(formula('lerp = (1 − α)q_1 + α q_2,  ‖lerp‖ = {0},  nlerp = lerp/‖lerp‖ = {1}', mn(fmt(model.lerpNorm)), quaternion(model.nlerp))),
      h('p', {}, s('chordNote')));
    if (model.mul) {
      parts.push(math(formula('p·q(α) = {0},  q(α)·p = {1}', quaternion(model.mul.pq), quaternion(model.mul.qp))));
    }
    replaceChildren(formulaBox, ...parts);
  }

  function update(): void {
    const model = sphereModel(m, state);
    draw(model);
    show(model);
    ctx.setUrlState(writeState(state));
  }

  const sliders1 = yprSliders(ctx, 'a', ypr(unit(m, state.q1)), (v) => { state.q1 = keepSign(state.q1, v); update(); });
  const sliders2 = yprSliders(ctx, 'b', ypr(unit(m, state.q2)), (v) => { state.q2 = keepSign(state.q2, v); update(); });
  const slidersP = yprSliders(ctx, 'p', ypr(unit(m, state.p)), (v) => { state.p = keepSign(state.p, v); update(); });
  const negate1 = button(s('negate1'), () => { state.q1 = state.q1.map((v) => -v); update(); }, { name: 'negate-q1' });
  const negate2 = button(s('negate2'), () => { state.q2 = state.q2.map((v) => -v); update(); }, { name: 'negate-q2' });
  const tSlider = slider({ label: s('alpha'), name: 't', min: 0, max: 1, step: 0.001, value: state.t, onInput: (v) => { state.t = v; update(); } });
  const play = player(ctx, 4, () => state.t, (t) => { state.t = t; tSlider.set(Number(t.toFixed(3))); update(); });
  const way = select<Way>({ name: 'way', label: s('way'), value: state.way, options: [['short', s('wayShort')], ['given', s('wayGiven')]], onChange: (v) => { state.way = v; update(); } });
  const check = (name: string, label: string, checked: boolean, on: (v: boolean) => void) => {
    const box = h('input', { type: 'checkbox', name, checked });
    box.addEventListener('change', () => { on(box.checked); update(); });
    return { box, element: h('label', { class: 'row' }, box, ' ', label) };
  };
  const third = check('third', s('third'), state.third, (v) => { state.third = v; });
  const sliceBoxes = SLICES.map((c) => check(`slice-${c.key}`, s(`slice_${c.key}`), state[c.key], (v) => { state[c.key] = v; }));
  const pole = select<Pole>({ name: 'pole', label: s('pole'), value: state.pole, options: POLES.map((p) => [p, p.replace('-', '−')] as const), onChange: (v) => { state.pole = v; update(); } });
  const side = select<Side>({ name: 'side', label: s('side'), value: state.side, options: [['off', s('sideOff')], ['left', s('sideLeft')], ['right', s('sideRight')]], onChange: (v) => { state.side = v; update(); } });
  const beta = slider({ label: s('beta'), name: 'beta', min: 0, max: 1, step: 0.01, value: state.beta, onInput: (v) => { state.beta = v; update(); } });
  const slide18 = button(s('slide18'), () => {
    Object.assign(state, { q1: [1, 0, 0, 0], q2: [0, 1, 0, 0], t: 1 / 3, way: 'short', third: true });
    sliders1.set(ypr(state.q1)); sliders2.set(ypr(state.q2)); tSlider.set(Number(state.t.toFixed(3))); way.set('short'); third.box.checked = true;
    update();
  }, { name: 'slide18' });

  layout(ctx, L('demoSphere'), s('lead'), [
    fieldset(s('q1'), sliders1.element, h('div', { class: 'row' }, negate1)),
    fieldset(s('q2'), sliders2.element, h('div', { class: 'row' }, negate2), h('p', { class: 'note' }, s('signNote'))),
    fieldset(s('interp'), tSlider.element, h('div', { class: 'row' }, play, slide18), way.element, third.element),
    fieldset(s('picture'), pole.element, h('p', {}, s('slices')), ...sliceBoxes.map((b) => b.element)),
    fieldset(s('mul'), side.element, h('p', {}, s('pYpr')), slidersP.element, beta.element),
  ], [
    host,
    h('p', { class: 'caption' }, s('legend')),
    values,
    notes,
    h('figure', {}, h('h2', {}, s('formulas')), formulaBox),
  ]);
  update();
  await view;
}
