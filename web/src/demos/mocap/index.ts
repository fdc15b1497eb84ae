// The mocap demo (slide 1): a BVH recording — the bundled walk, or a file picked or dropped — played,
// scrubbed and slowed, its poses between frames by slerp per joint, by interpolated Euler channels or
// stepped, and how far those differ over the clip for a chosen joint. State in `state`; the clip and the
// plot's numbers in `model`; drawing by View3D (bones, axes, trail) and Plot.

import { errorText } from '../../app/errors';
import { concat } from '../../app/arrays';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { formula, math } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { drawSkeleton, drawStick, placed } from '../skeleton-view';
import { DEG, beginBodies, preloadBodies, fieldset, fmt, layout, player, plotCanvas, readout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { checkFileSize, differences, frameAt, openClip, trail, type Clip } from './model';
import { SKIN_VIEWS, SkinFigure, defaultTwist, skinFormulas, skinReadout, twistable, type SkinView } from '../skin-view';
import { CAMERA_MODES, FIGURES, SPEEDS, readState, writeState, type CameraMode, type Figure, type Interp } from './state';
import { CMU_SMALL, MIXAMO_TALL, type Rig } from './rigs';
import { exportSkinnedGlb } from './gltf-skin';
import { SKIN_OPTIONS } from '../skin-view';
import { withOwned } from '../../app/owned';
import { S } from './strings';
import WALK from './walk.bvh?raw';

/** `Skeleton` and `Bvh` come in a module of their own, its download started with this demo's code. */
const bodies = preloadBodies();

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let clip: Clip = openClip(m, WALK);
  /**
   * Whom the recording moves: its own skeleton, or a figure it is retargeted onto (anim-core's Retarget; with
   * "in place", the clip's own skeleton too), with the skin around it.
   */
  /** `twist`: the joints a twist can turn, `[joint, child]` (made once a body, read every frame). */
  interface Body { parents: ArrayLike<number>; rest: Float64Array; names: string[]; tips: (j: number) => boolean; twist: [number, number][]; retarget: InstanceType<typeof m.Retarget> | null; figure: SkinFigure }
  /** The hand-made pairs of the retarget (target joint → the recording's joint), from the page's text box. */
  let handMap: Record<string, string> = {};
  /** The skeleton of a second BVH file, to retarget onto (the student's own rig). */
  let fileRig: { name: string; rig: Rig } | null = null;
  function bodyOf(): Body {
    if (state.figure === 'file' && !fileRig) state.figure = 'clip';
    const rig = state.figure === 'mixamo' ? MIXAMO_TALL : state.figure === 'cmu' ? CMU_SMALL : state.figure === 'file' ? fileRig!.rig : null;
    if (!rig) {
      const rest = clip.bvh.restPositions();
      const retarget = state.inPlace ? new m.Retarget(clip.bvh, clip.parents, clip.bvh.offsets(), clip.names, { inPlace: true }) : null;
      return { parents: clip.parents, rest, names: clip.names, tips: (j) => clip.tips[j] === 1, twist: twistable(clip.parents, rest), retarget, figure: new SkinFigure(m, clip.parents, rest) };
    }
    const rest = withOwned(new m.Skeleton(rig.parents, rig.offsets), (sk) => sk.worldPositions());
    const retarget = new m.Retarget(clip.bvh, rig.parents, rig.offsets, rig.names, { inPlace: state.inPlace, map: handMap });
    const withChildren = new Set(rig.parents);
    return { parents: rig.parents, rest, names: rig.names, tips: (j) => !withChildren.has(j), twist: twistable(rig.parents, rest), retarget, figure: new SkinFigure(m, rig.parents, rest) };
  }
  let body = bodyOf();
  const retargetValues = h('div', {});
  /** The body for the state now; the old one is freed only once the new one is made (a refused file keeps it). */
  function newBody(): void {
    const next = bodyOf();
    body.figure.free();
    body.retarget?.free();
    body = next;
    if (!twistJoints().some(([j]) => j === state.twistJoint)) state.twistJoint = defaultTwist(body.parents, body.rest, body.names);
  }
  let source = s('sample');
  let diff = differences(m, clip, 0);

  /** Both skins side by side: each this far from the middle (world units), along x. */
  const apart = () => clip.extent + 0.6;
  const camera = () => ({ target: [0, 1.6, 0] as [number, number, number], azimuth: state.skin === 'both' ? 0 : 0.6, elevation: 0.32, distance: 10, fit: Math.max(2.2, 0.85 * clip.extent) + (state.skin === 'both' ? apart() + clip.extent : 0) });
  const { host, view } = view3d(ctx, s('threeLabel'), { camera: camera() });
  const info = h('div', {});
  const message = h('p', { class: 'note', role: 'status', 'data-value': 'mocap-message' }, source);
  const values = h('div', {});
  const peak = h('div', { class: 'row' });
  const toPeak = button(s('toPeak'), () => undefined, { class: 'small', 'data-action': 'to-peak' });
  const plot = new Plot(plotCanvas(s('plotLabel')), undefined, ctx.page.lang);
  const jointSel = h('select', { name: 'joint', 'aria-label': s('joint') });
  const twistSel = h('select', { name: 'tj', 'aria-label': s('twistJoint') });
  const skinValues = h('div', {});
  const cameraValues = h('div', {});
  /** The following camera: where it is, where it was a step before (slide 7's filter), at which clip time. */
  let follow: { c: number[]; prev: number[]; time: number } | null = null;

  /**
   * The camera behind the hips (`target`, scene units) by slide 6's filter or slide 7's, one step for the clip
   * time since the last update with α = 1 − e^(−Δt/τ) (slide 7's frame-rate fix); a jump (scrubbing, a loop)
   * puts it on the hips. Null with the camera free.
   */
  function followCamera(target: number[]): { c: number[]; alpha: number | null; dt: number; lag: number } | null {
    if (state.cam === 'free') { follow = null; return null; }
    const dt = follow ? Math.abs(state.time - follow.time) : 0;
    let alpha: number | null = null;
    if (!follow || dt > 0.5) follow = { c: target, prev: target, time: state.time };
    else if (dt > 0) {
      alpha = m.alphaFromTimeConstant(state.tau, dt);
      const next = state.cam === 'predictive' ? m.followStepPredictive(follow.prev, follow.c, target, alpha) : m.followStep(follow.c, target, alpha);
      follow = { c: Array.from(next as ArrayLike<number>), prev: follow.c, time: state.time };
    }
    const lag = m.followLagDistances([...follow.prev, ...follow.c], target)[0] ?? 0;
    return { c: follow.c, alpha, dt, lag };
  }

  /** What the view shows now: the bones, a skin, or both skins. */
  const caption = h('span', { 'data-value': 'skin-caption' });
  /** The bones, the other interpolation's lines and the trail: drawn but with both skins. */
  const baseCaption = h('span', {}, s('caption'));

  function clampState(): void {
    state.time = Math.min(Math.max(0, state.time), clip.bvh.duration);
    if (state.joint >= clip.names.length) state.joint = 0;
    if (!twistJoints().some(([j]) => j === state.twistJoint)) state.twistJoint = defaultTwist(body.parents, body.rest, body.names);
  }

  const twistJoints = () => body.twist;
  /** The twisted joint and its bone's far end, or null (no joint with one bone in this clip). */
  function twistBone(): [number, number] | null {
    return twistJoints().find(([j]) => j === state.twistJoint) ?? null;
  }

  function fillTwist(): void {
    replaceChildren(twistSel, ...twistJoints().map(([j]) => h('option', { value: String(j), selected: j === state.twistJoint }, `${j}: ${body.names[j]}`)));
  }

  function fillJoints(): void {
    replaceChildren(jointSel, ...clip.names.map((n, i) => (clip.tips[i] ? null : h('option', { value: String(i), selected: i === state.joint }, `${i}: ${n}`))));
  }

  function showInfo(): void {
    replaceChildren(info, h('dl', { class: 'readout' },
      h('dt', {}, s('joints')), h('dd', { 'data-testid': 'mocap-joints' }, String(clip.bvh.jointCount)),
      h('dt', {}, s('frames')), h('dd', { 'data-testid': 'mocap-frames' }, fmt(clip.bvh.frameCount, 0)),
      h('dt', {}, s('frameTime')), h('dd', {}, `${fmt(clip.bvh.frameTime * 1000, 2)} ms`),
      h('dt', {}, s('duration')), h('dd', {}, `${fmt(clip.bvh.duration, 3)} s`)));
  }

  function update(): void {
    clampState();
    const b = clip.bvh;
    const interp = state.interp;
    const other: Interp = interp === 'euler' ? 'slerp' : 'euler';
    const look = { scale: clip.scale, origin: clip.origin, joint: 0.045, axes: 0.2, tips: body.tips };
    const scene = new SceneBuilder();
    // The recording's pose, on the figure it moves (retargeted, or its own skeleton).
    const source = body.retarget ? body.retarget.pose(b, state.time, interp) : { rotations: b.worldRotations(state.time, interp), positions: b.worldPositions(state.time, interp) };
    // Both skins each frame (the numbers compare them), drawn as the view asks: one, or both side by side.
    const posed = body.figure.pose(state.skin, source.rotations, source.positions, twistBone(), state.twist, { scale: clip.scale, origin: clip.origin, apart: apart() });
    const surfaces = posed.surfaces;
    const pos = posed.positions;
    // The other interpolation's pose and the trail belong to the recording's own skeleton where it moves.
    const own = !body.retarget;
    if (state.skin === 'bones') drawSkeleton(scene, m, body.parents, pos, posed.rotations, look);
    if (state.skin !== 'both' && own) drawStick(scene, clip.parents, b.worldPositions(state.time, other), Colors.purple, look);
    if (body.retarget) {
      const map = body.retarget.mapping();
      replaceChildren(retargetValues, readout([
        [s('matched'), 'matched', `${map.filter((v) => v >= 0).length} / ${map.length}`],
        [s('rootScale'), 'root-scale', `× ${fmt(body.retarget.scale, 3)}`],
      ]));
    } else replaceChildren(retargetValues);
    if (state.trail && state.skin !== 'both' && own) {
      const pts = trail(clip, state.joint, state.time, interp);
      scene.polyline(Array.from({ length: pts.length / 3 }, (_, k) => placed(pts, k, look)), Colors.orange);
      scene.point(placed(pos, state.joint, look), Colors.orange, 0.07);
    }
    const cam = followCamera(placed(pos, 0, look));
    if (cam) {
      scene.point(cam.c as [number, number, number], Colors.yellow, 0.05);
      void view.then((v) => v.setCameraTarget(cam.c));
    }
    replaceChildren(cameraValues, cam ? readout([
      ['c', 'camera', cam.c.map((v) => fmt(v, 3)).join('; ')],
      ['α', 'alpha', cam.alpha === null ? '—' : `${fmt(cam.alpha, 4)} (Δt = ${fmt(cam.dt * 1000, 1)} ms, τ = ${fmt(state.tau, 2)} s)`],
      [s('lag'), 'lag', fmt(cam.lag, 3)],
    ]) : h('p', { class: 'caption' }, s('camFree')));
    const built = scene.build();
    const surface = concat(Float32Array, surfaces);
    void view.then((v) => v.setScene({ ...built, surface }));
    setText(caption, s(`caption_${state.skin}`));
    baseCaption.hidden = state.skin === 'both' || !own;
    replaceChildren(skinValues, skinReadout(posed.measured, s));
    const { frame, fraction } = frameAt(clip, state.time);
    const q = b.worldRotations(state.time, interp).subarray(4 * state.joint, 4 * state.joint + 4);
    const qOther = b.worldRotations(state.time, other).subarray(4 * state.joint, 4 * state.joint + 4);
    replaceChildren(values, readout([
      [s('time'), 'time', `${fmt(state.time, 3)} s`],
      [s('frame'), 'frame', `${frame} + ${fmt(fraction, 3)}`],
      [`${clip.names[state.joint]}: q`, 'q', Array.from(q, (v) => fmt(v, 4)).join('; ')],
      [`slerp ↔ ${s('eulerShort')}`, 'difference', `${fmt(m.rotationAngleBetween(q, qOther) / DEG, 3)}°`],
    ]));
    const k = diff.euler.indexOf(Math.max(...diff.euler));
    replaceChildren(peak, readout([[s('peak'), 'peak', `${fmt(diff.euler[k] ?? 0, 2)}° (${fmt(diff.times[k] ?? 0, 3)} s)`]]), toPeak);
    toPeak.onclick = () => {
      state.time = diff.times[k] ?? 0;
      timeSlider.set(Number(state.time.toFixed(3)));
      update();
    };
    const top = Math.max(5, ...diff.euler, ...diff.step) * 1.1;
    plot.draw({
      x: [0, Math.max(b.duration, 1e-6)], y: [0, top], xLabel: 's', yLabel: '°',
      series: [
        { xs: diff.times, ys: diff.step, color: '#8b93a1', label: s('stepShort'), width: 1 },
        { xs: diff.times, ys: diff.euler, color: '#b07be8', label: s('eulerShort'), width: 2 },
      ],
      cursor: state.time,
    });
    ctx.setUrlState(writeState(state));
  }

  function useClip(next: Clip, label: string): void {
    clip.bvh.free();
    clip = next;
    // The figure moved by the new recording (a retarget its joints do not match falls back to its own skeleton).
    let fresh: Body;
    try {
      fresh = bodyOf();
    } catch {
      state.figure = 'clip';
      fresh = bodyOf();
    }
    body.figure.free();
    body.retarget?.free();
    body = fresh;
    fillFigures();
    state.twistJoint = defaultTwist(body.parents, body.rest, body.names);
    source = label;
    state.time = 0;
    state.joint = 0;
    diff = differences(m, clip, 0);
    timeSlider.setRange(clip.bvh.duration);
    fillJoints();
    fillTwist();
    showInfo();
    void view.then((v) => v.setCameraPose(camera()));
    update();
  }

  function load(text: string, name: string): void {
    try {
      const next = openClip(m, text);
      useClip(next, `${s('loaded')}: ${name}`);
      setText(message, source);
      message.classList.remove('error');
    } catch (e) {
      // The clip shown stays; the message says why the file was refused, in the page's language.
      setText(message, `${name}: ${errorText(e, ctx.page.lang)}`);
      message.classList.add('error');
    }
  }

  function loadFile(file: File | undefined): void {
    if (!file) return;
    try {
      checkFileSize(file.size);
    } catch (e) {
      setText(message, `${file.name}: ${errorText(e, ctx.page.lang)}`);
      message.classList.add('error');
      return;
    }
    file.text().then((t) => load(t, file.name), (e: unknown) => { setText(message, errorText(e, ctx.page.lang)); });
  }

  /** The recording and its skin as a skinned glTF (.glb), its animation LINEAR (slerp) or STEP as played. */
  const exportGlb = button(s('glbExport'), () => {
    const skin = m.Skin.around(clip.parents, clip.bvh.restPositions(), SKIN_OPTIONS);
    const glb = withOwned(skin, (sk) => exportSkinnedGlb(clip.bvh, sk, state.interp === 'step' ? 'STEP' : 'LINEAR'));
    const url = URL.createObjectURL(new Blob([glb], { type: 'model/gltf-binary' }));
    const a = h('a', { href: url, download: 'recording.glb' });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
    setText(glbNote, state.interp === 'euler' ? `${s('glbExported')} ${s('glbEuler')}` : s('glbExported'));
  }, { class: 'small', 'data-action': 'glb-export' });
  const glbNote = h('p', { class: 'caption', role: 'status', 'data-value': 'glb-note' });
  const fileIn = h('input', { type: 'file', accept: '.bvh,text/plain', name: 'bvh-file', 'aria-label': s('file') });
  fileIn.addEventListener('change', () => {
    const f = fileIn.files?.[0];
    fileIn.value = '';
    loadFile(f);
  });
  host.addEventListener('dragover', (e) => { e.preventDefault(); });
  host.addEventListener('drop', (e) => {
    e.preventDefault();
    loadFile(e.dataTransfer?.files?.[0]);
  });

  const base = slider({ label: s('time'), name: 't', min: 0, max: clip.bvh.duration, step: 0.001, value: state.time, unit: 's', onInput: (v) => { state.time = v; update(); } });
  const timeSlider = Object.assign(base, {
    setRange(max: number) {
      for (const el of base.element.querySelectorAll('input')) el.max = String(max);
      base.set(0);
    },
  });
  // The loop's length is the clip's at the chosen speed, read on every frame (both change while it plays).
  const play = player(ctx, () => clip.bvh.duration / state.speed, () => (clip.bvh.duration > 0 ? state.time / clip.bvh.duration : 0), (u) => {
    state.time = u * clip.bvh.duration;
    timeSlider.set(Number(state.time.toFixed(3)));
    update();
  });
  const speedSel = h('select', { name: 'speed', 'aria-label': s('speed') }, ...SPEEDS.map((v) => h('option', { value: String(v), selected: v === state.speed }, `${fmt(v, 2)}×`)));
  speedSel.addEventListener('change', () => { state.speed = Number(speedSel.value); update(); });
  const interpSel = h('select', { name: 'interp', 'aria-label': s('interp') }, ...(['slerp', 'euler', 'step'] as const).map((v) => h('option', { value: v, selected: v === state.interp }, s(v))));
  interpSel.addEventListener('change', () => { state.interp = interpSel.value as Interp; update(); });
  jointSel.addEventListener('change', () => { state.joint = Number(jointSel.value); diff = differences(m, clip, state.joint); update(); });
  const trailBox = h('input', { type: 'checkbox', name: 'trail', checked: state.trail });
  trailBox.addEventListener('change', () => { state.trail = trailBox.checked; update(); });
  const skinSel = h('select', { name: 'skin', 'aria-label': s('skinView') }, ...SKIN_VIEWS.map((v) => h('option', { value: v, selected: v === state.skin }, s(`view_${v}`))));
  skinSel.addEventListener('change', () => {
    state.skin = skinSel.value as SkinView;
    void view.then((v) => v.setCameraPose(camera()));
    update();
  });
  twistSel.addEventListener('change', () => { state.twistJoint = Number(twistSel.value); update(); });
  const figureSel = h('select', { name: 'figure', 'aria-label': s('figure') });
  function fillFigures(): void {
    replaceChildren(figureSel, ...FIGURES.filter((v) => v !== 'file' || fileRig).map((v) => h('option', { value: v, selected: v === state.figure }, v === 'file' ? `${s('figure_file')}: ${fileRig!.name}` : s(`figure_${v}`))));
  }
  figureSel.addEventListener('change', () => { state.figure = figureSel.value as Figure; newBody(); fillTwist(); update(); });
  // A second BVH file's skeleton to retarget onto: its hierarchy only (its motion is not used).
  const targetMessage = h('p', { class: 'note', role: 'status', 'data-value': 'target-message' });
  const targetIn = h('input', { type: 'file', accept: '.bvh,text/plain', name: 'target-file', 'aria-label': s('targetFile') });
  targetIn.addEventListener('change', () => {
    const file = targetIn.files?.[0];
    targetIn.value = '';
    if (!file) return;
    file.text().then((text) => {
      try {
        checkFileSize(file.size);
        const before = { fileRig, figure: state.figure };
        fileRig = { name: file.name, rig: withOwned(m.Bvh.parse(text), (t) => ({ names: t.jointNames(), parents: Array.from(t.parents()), offsets: Array.from(t.offsets()) })) };
        state.figure = 'file';
        try {
          newBody();
        } catch (e) {
          fileRig = before.fileRig;
          state.figure = before.figure;
          throw e;
        }
        fillFigures();
        fillTwist();
        setText(targetMessage, `${s('loaded')}: ${file.name}`);
        targetMessage.classList.remove('error');
        update();
      } catch (e) {
        // The figure shown stays; the message says why, in the page's language.
        setText(targetMessage, `${file.name}: ${errorText(e, ctx.page.lang)}`);
        targetMessage.classList.add('error');
      }
    }, (e: unknown) => { setText(targetMessage, errorText(e, ctx.page.lang)); });
  });
  // The hand-made map: a line "target = source" a pair; applied when it changes, refused (and kept as it was) when a
  // name is not found.
  const mapBox = h('textarea', { name: 'retarget-map', rows: 3, spellcheck: 'false', 'aria-label': s('mapLabel'), placeholder: 'mixamorig:Spine1 = Chest' });
  const mapMessage = h('p', { class: 'note', role: 'status', 'data-value': 'map-message' });
  mapBox.addEventListener('change', () => {
    const before = handMap;
    handMap = Object.fromEntries(mapBox.value.split('\n').map((l) => l.split('=').map((x) => x.trim())).filter((p) => p.length === 2 && p[0] && p[1]).map((p) => [p[0]!, p[1]!]));
    try {
      newBody();
      setText(mapMessage, Object.keys(handMap).length ? s('mapUsed').replace('{n}', String(Object.keys(handMap).length)) : '');
      mapMessage.classList.remove('error');
      fillTwist();
      update();
    } catch (e) {
      handMap = before;
      setText(mapMessage, errorText(e, ctx.page.lang));
      mapMessage.classList.add('error');
    }
  });
  const inPlaceBox = h('input', { type: 'checkbox', name: 'inplace', checked: state.inPlace });
  inPlaceBox.addEventListener('change', () => { state.inPlace = inPlaceBox.checked; newBody(); update(); });
  const camSel = h('select', { name: 'cam', 'aria-label': s('cam') }, ...CAMERA_MODES.map((v) => h('option', { value: v, selected: v === state.cam }, s(`cam_${v}`))));
  camSel.addEventListener('change', () => {
    state.cam = camSel.value as CameraMode;
    // Free again: the camera back where the demo puts it.
    if (state.cam === 'free') void view.then((v) => v.setCameraPose(camera()));
    update();
  });
  const tauSlider = slider({ label: s('tau'), name: 'tau', min: 0.02, max: 3, step: 0.01, value: state.tau, unit: 's', onInput: (v) => { state.tau = v; update(); } });
  const twistSlider = slider({ label: s('twist'), name: 'twist', min: -180, max: 180, step: 1, value: state.twist, unit: '°', onInput: (v) => { state.twist = v; update(); } });

  clampState();
  if (state.joint !== 0) diff = differences(m, clip, state.joint);
  fillJoints();
  fillTwist();
  fillFigures();
  showInfo();
  layout(ctx, L('demoMocap'), s('lead'), [
    fieldset(s('clip'), message, h('label', { class: 'file' }, s('file'), ' ', fileIn), h('p', { class: 'caption' }, s('drop')), info, exportGlb, glbNote),
    fieldset(s('playback'), timeSlider.element, h('div', { class: 'row' }, play, h('label', {}, s('speed'), ' ', speedSel)), h('label', { class: 'row' }, s('interp'), ' ', interpSel), values),
    fieldset(s('joint'), h('label', { class: 'row' }, s('joint'), ' ', jointSel), h('label', { class: 'row' }, trailBox, ' ', s('trailLabel'))),
    fieldset(s('retarget'), h('label', { class: 'row' }, s('figure'), ' ', figureSel), h('label', { class: 'file' }, s('targetFile'), ' ', targetIn), targetMessage, h('label', { class: 'row' }, inPlaceBox, ' ', s('inPlace')), h('label', { class: 'stack' }, s('mapLabel'), mapBox), mapMessage, h('p', { class: 'caption' }, s('retargetNote')), retargetValues),
    fieldset(s('camera'), h('label', { class: 'row' }, s('cam'), ' ', camSel), tauSlider.element, cameraValues),
    fieldset(s('skin'), h('label', { class: 'row' }, s('skinView'), ' ', skinSel), h('label', { class: 'row' }, s('twistJoint'), ' ', twistSel), twistSlider.element, h('p', { class: 'caption' }, s('twistNote')), skinValues),
  ], [
    host,
    h('p', { class: 'caption' }, baseCaption, ' ', caption),
    h('figure', {}, plot.canvas, peak, h('figcaption', {}, s('plot'), ' ', s('wrapNote'))),
    h('figure', {}, h('h2', {}, s('formulas')),
      h('p', {}, s('channels')), math(formula('R = R_z(θ_1) · R_x(θ_2) · R_y(θ_3) ,  P_i = P_{p(i)} + W_{p(i)} · (o_i + t_i)')),
      h('p', {}, s('between')), math(formula('q(u) = slerp(q_k , q_{k+1} , u)')), math(formula('q_{Euler}(u) = R((1 − u) θ_k + u θ_{k+1})')),
      h('p', {}, s('camFormula')), math(formula('c_{n+1} = (1 − α) c_n + α T_{n+1} ,  α = 1 − e^{−Δt/τ}')),
      math(formula('c_{n+1} = (1 − α)(2 c_n − c_{n−1}) + α T_{n+1}')),
      ...skinFormulas(s)),
  ]);
  update();
  await view;
}
