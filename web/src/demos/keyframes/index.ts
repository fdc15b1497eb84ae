// Keyframes: a timeline of keys for position and orientation; add, move, delete keys; Hermite, Catmull-Rom,
// ease in/out or linear for position, slerp or squad for orientation, Euler angles for comparison; play,
// pause, scrub; export and import as JSON. The model lives in model.ts; sampling is anim-core's.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { prepare2d } from '../../ui/canvas2d';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { LiveRegion } from '../../ui/live';
import { DEG, begin, fieldset, fmt, fmtList, layout, player, readout, view3d, yprSliders } from '../kit';
import { factor, formula, math, mn, quaternion } from '../../ui/mathml';
import { errorText } from '../../app/errors';
import type { DemoContext } from '../types';
import { S } from './strings';
import { readState, writeState } from './state';
import { MAX_GLTF_BYTES, exportGltf, importGltf } from './gltf';
import { MAX_JSON_CHARS, ORIENTATION_MODES, POSITION_MODES, checkFileSize, fromJson, segmentAt, sortKeys, timesDistinct, toJson, type Animation } from './model';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state (the animation and the time shown), written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);
  let selected = 0;

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.5, elevation: 0.55, distance: 11, fit: 4 } });
  const timeline = h('canvas', { class: 'plot timeline', 'aria-label': `${s('timeline')} ${s('timelineKeys')}`, tabindex: '0', role: 'application', 'aria-keyshortcuts': 'Enter ArrowLeft ArrowRight' });
  const timelineLive = new LiveRegion({ 'data-value': 'timeline-announcement' });
  const keyBox = h('div');
  const values = h('div');
  const formulaBox = h('div', { 'data-value': 'segment-formulas' });
  const message = h('p', { class: 'note', role: 'status' });
  const jsonOut = h('textarea', { rows: 8, readonly: true, 'aria-label': s('exportJson'), class: 'json' });
  // One character over the import's limit: a longer paste is cut there by the browser (maxlength), and
  // the import then says "too long" instead of "not JSON" about a file that was merely cut.
  const jsonIn = h('textarea', { rows: 6, 'aria-label': s('importJson'), class: 'json', maxlength: String(MAX_JSON_CHARS + 1) });
  const fileIn = h('input', { type: 'file', accept: '.json,application/json', 'aria-label': s('importFile'), 'data-action': 'import-file' });

  const track = () => {
    const keys = sortKeys(state.anim.keys);
    return {
      times: keys.map((k) => k.time),
      values: keys.flatMap((k) => k.position),
      tangents: keys.flatMap((k) => k.tangent),
      rotations: keys.flatMap((k) => Array.from(m.yprToQuat(k.ypr[0] * DEG, k.ypr[1] * DEG, k.ypr[2] * DEG))),
    };
  };

  /** Everything but the key editor (whose sliders may be in a drag). */
  function redraw(): void {
    const current = state.anim.keys[selected];
    state.anim.keys = sortKeys(state.anim.keys);
    // The selection follows its key when sorting moves it.
    selected = current ? Math.max(0, state.anim.keys.indexOf(current)) : Math.min(selected, state.anim.keys.length - 1);
    const tr = track();
    const samples = Array.from({ length: 121 }, (_, i) => (i / 120) * state.anim.duration);
    const path = m.samplePositionTrack(tr.times, tr.values, tr.tangents, state.anim.position, samples);
    const oris = m.sampleOrientationTrack(tr.times, tr.rotations, state.anim.orientation, samples);
    const pos = m.samplePositionTrack(tr.times, tr.values, tr.tangents, state.anim.position, [state.time]);
    const ori = m.sampleOrientationTrack(tr.times, tr.rotations, state.anim.orientation, [state.time]);
    const scene = new SceneBuilder().polyline(path, Colors.orange);
    const nose: number[][] = [];
    for (let i = 0; i < samples.length; i++) {
      const r = m.quatRotate(oris.subarray(4 * i, 4 * i + 4), [0, 0, 0.6]);
      nose.push([path[3 * i]! + r[0]!, path[3 * i + 1]! + r[1]!, path[3 * i + 2]! + r[2]!]);
    }
    scene.polyline(nose, Colors.yellow);
    state.anim.keys.forEach((k, i) => {
      scene.body({ position: k.position, rotation: tr.rotations.slice(4 * i, 4 * i + 4), scale: 0.45, opacity: i === selected ? 0.5 : 0.22 });
    });
    scene.body({ position: pos, rotation: ori, scale: 0.55, axes: 1.4 });
    void view.then((v) => v.setScene(scene.build()));
    drawTimeline();
    replaceChildren(values, readout([
      [`${s('position')} (${fmt(state.time, 2)} s)`, 'position', fmtList(pos, 3)],
      [s('orientation'), 'orientation', fmtList(ori)],
    ]));
    showFormulas(pos, ori);
    jsonOut.value = toJson(state.anim);
    ctx.setUrlState(writeState(state));
  }

  /** The formulas that give the pose at t: the segment's u, then the position's and orientation's rule. */
  function showFormulas(pos: ArrayLike<number>, ori: ArrayLike<number>): void {
    const seg = segmentAt(state.anim.keys, state.time);
    const N = (v: number) => factor(v, 3);
    const vec = (v: ArrayLike<number>) => formula('({0}; {1}; {2})', mn(v[0]!, 3), mn(v[1]!, 3), mn(v[2]!, 3));
    if (seg.kind !== 'between') {
      const k = seg.key + 1;
      replaceChildren(formulaBox,
        h('p', { class: 'caption' }, s(seg.kind === 'before' ? 'heldFirst' : 'heldLast')),
        math(formula(`p(t) = p_${k} = {0},   q(t) = q_${k}`, vec(pos))));
      return;
    }
    const { i, u, dt } = seg;
    const [a, b] = [i + 1, i + 2];
    const [ta, tb] = [state.anim.keys[i]!.time, state.anim.keys[i + 1]!.time];
    const [h0, h1, h2, h3] = Array.from(m.hermiteBasis(u));
    const position = state.anim.position === 'linear'
      ? [math(formula(`p(t) = (1 − u) p_${a} + u p_${b} = {0}`, vec(pos)))]
      : [
          math(formula(`p(t) = p_${a} H_0(u) + Δt v_${a} H_1(u) + Δt v_${b} H_2(u) + p_${b} H_3(u),   Δt = t_${b} − t_${a} = {0}`, N(dt))),
          math(formula('H_0 = {0},   H_1 = {1},   H_2 = {2},   H_3 = {3},   p(t) = {4}', N(h0!), N(h1!), N(h2!), N(h3!), vec(pos))),
          h('p', { class: 'caption' }, s(`velocity-${state.anim.position}`)),
          state.anim.position === 'catmull-rom' ? math(formula('v_i = (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1})')) : null,
        ];
    const orientation = {
      slerp: `q(t) = slerp(q_${a}, q_${b}, u)`,
      squad: `q(t) = slerp(slerp(q_${a}, q_${b}, u), slerp(s_${a}, s_${b}, u), 2u(1 − u))`,
      euler: `(ψ, θ, φ)(t) = (1 − u)(ψ, θ, φ)_${a} + u (ψ, θ, φ)_${b}`,
    }[state.anim.orientation];
    replaceChildren(formulaBox,
      h('p', { class: 'caption' }, s('segment')),
      math(formula(`u = (t − t_${a})/(t_${b} − t_${a}) = ({0} − {1})/({2} − {3}) = {4}`, N(state.time), N(ta), N(tb), N(ta), N(u))),
      ...position,
      h('p', { class: 'caption' }, s(`rule-${state.anim.orientation}`)),
      math(formula(orientation)),
      math(formula('q(t) = {0}', quaternion(ori, 3))));
  }

  function update(): void {
    redraw();
    renderKeyEditor();
  }

  function renderKeyEditor(): void {
    const k = state.anim.keys[selected];
    if (!k) { replaceChildren(keyBox); return; }
    const vec = (name: string, v: number[], lo: number, hi: number) => h('div', { class: 'triple' }, ...['x', 'y', 'z'].map((c, i) =>
      slider({ label: `${name} ${c}`, name: `${name}-${c}`, min: lo, max: hi, step: 0.1, value: v[i]!, onInput: (x) => { v[i] = x; redraw(); } }).element));
    const timeS = slider({ label: s('time'), name: 'key-time', min: 0, max: state.anim.duration, step: 0.05, value: k.time, unit: 's', onInput: (x) => {
      const old = k.time;
      k.time = x;
      if (!timesDistinct(state.anim.keys)) { k.time = old; setText(message, s('sameTime')); return; }
      redraw();
    } });
    replaceChildren(keyBox,
      h('p', { 'data-value': 'selected' }, `#${selected + 1} / ${state.anim.keys.length}`),
      timeS.element, vec(s('position'), k.position, -5, 5),
      h('p', { class: 'caption' }, s('orientation')), yprSliders(ctx, 'key', k.ypr, (v) => { k.ypr = v; redraw(); }).element,
      state.anim.position === 'hermite' ? vec(s('tangent'), k.tangent, -6, 6) : null);
  }

  function drawTimeline(): void {
    const canvas = prepare2d(timeline);
    if (!canvas) return;
    const { g, w, h: hh } = canvas;
    const x = (time: number) => 12 + (time / state.anim.duration) * (w - 24);
    g.strokeStyle = '#5b6472'; g.beginPath(); g.moveTo(x(0), hh / 2); g.lineTo(x(state.anim.duration), hh / 2); g.stroke();
    g.fillStyle = '#9aa4b2'; g.font = '11px system-ui'; g.textAlign = 'center';
    for (let s2 = 0; s2 <= state.anim.duration; s2++) g.fillText(`${s2}s`, x(s2), hh - 4);
    state.anim.keys.forEach((k, i) => {
      g.fillStyle = i === selected ? '#f08c1a' : '#e6e9ee';
      g.beginPath(); g.moveTo(x(k.time), hh / 2 - 9); g.lineTo(x(k.time) + 7, hh / 2); g.lineTo(x(k.time), hh / 2 + 9); g.lineTo(x(k.time) - 7, hh / 2); g.fill();
    });
    g.strokeStyle = '#f08c1a'; g.beginPath(); g.moveTo(x(state.time), 4); g.lineTo(x(state.time), hh - 16); g.stroke();
  }
  let dragKey: number | null = null;
  const timeAt = (e: PointerEvent) => { const r = timeline.getBoundingClientRect(); return Math.min(state.anim.duration, Math.max(0, ((e.clientX - r.left - 12) / (r.width - 24)) * state.anim.duration)); };
  timeline.addEventListener('pointerdown', (e) => {
    const time = timeAt(e);
    const near = state.anim.keys.findIndex((k) => Math.abs(k.time - time) < state.anim.duration * 0.03);
    if (near >= 0) { selected = near; dragKey = near; timeline.setPointerCapture(e.pointerId); update(); }
    else { state.time = time; tSlider.set(Number(state.time.toFixed(2))); update(); }
  });
  timeline.addEventListener('pointermove', (e) => {
    if (dragKey === null) return;
    const k = state.anim.keys[dragKey]!;
    const old = k.time;
    k.time = Math.round(timeAt(e) * 20) / 20;
    if (!timesDistinct(state.anim.keys)) k.time = old;
    update();
    dragKey = state.anim.keys.indexOf(k);
  });
  timeline.addEventListener('pointerup', () => (dragKey = null));
  /** "Key 2 of 4 at 2.00 s", for the keyboard's moves. */
  const announceKey = () => {
    const k = state.anim.keys[selected];
    if (k) timelineLive.set(s('keyAt').replace('{i}', String(selected + 1)).replace('{n}', String(state.anim.keys.length)).replace('{t}', fmt(k.time, 2)));
  };
  timeline.addEventListener('focus', announceKey);
  timeline.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      // The next key (Shift: the previous), as a click on it would select it.
      e.preventDefault();
      const n = state.anim.keys.length;
      selected = (selected + (e.shiftKey ? n - 1 : 1)) % n;
      update();
      announceKey();
      return;
    }
    const dir = e.key === 'ArrowLeft' ? -1 : e.key === 'ArrowRight' ? 1 : 0;
    const k = state.anim.keys[selected];
    if (!dir || !k) return;
    e.preventDefault();
    // As a drag by the same amount: 0.05 s a press (Shift: 0.5 s), within the animation, never onto another key.
    const old = k.time;
    k.time = Math.min(state.anim.duration, Math.max(0, Math.round((old + dir * (e.shiftKey ? 0.5 : 0.05)) * 20) / 20));
    if (!timesDistinct(state.anim.keys)) k.time = old;
    update();
    selected = state.anim.keys.indexOf(k);
    announceKey();
  });

  const posSel = h('select', { name: 'position-mode', 'aria-label': s('posMode') }, ...POSITION_MODES.map((x) => h('option', { value: x, selected: state.anim.position === x }, s(`mode-${x}`))));
  posSel.addEventListener('change', () => { state.anim.position = posSel.value as Animation['position']; update(); });
  const oriSel = h('select', { name: 'orientation-mode', 'aria-label': s('oriMode') }, ...ORIENTATION_MODES.map((x) => h('option', { value: x, selected: state.anim.orientation === x }, s(`mode-${x}`))));
  oriSel.addEventListener('change', () => { state.anim.orientation = oriSel.value as Animation['orientation']; update(); });
  const tSlider = slider({ label: s('time'), name: 'time', min: 0, max: state.anim.duration, step: 0.01, value: state.time, unit: 's', onInput: (v) => { state.time = v; update(); } });
  const play = player(ctx, state.anim.duration, () => state.time / state.anim.duration, (x) => { state.time = x * state.anim.duration; tSlider.set(Number(state.time.toFixed(2))); update(); });
  const addB = button(s('add'), () => {
    if (state.anim.keys.some((k) => Math.abs(k.time - state.time) < 1e-9)) { setText(message, s('sameTime')); return; }
    const tr = track();
    const p = m.samplePositionTrack(tr.times, tr.values, tr.tangents, state.anim.position, [state.time]);
    const q = m.sampleOrientationTrack(tr.times, tr.rotations, state.anim.orientation, [state.time]);
    const a = m.quatToYpr(q);
    const key = { time: state.time, position: [p[0]!, p[1]!, p[2]!] as [number, number, number], ypr: [a[0]! / DEG, a[1]! / DEG, a[2]! / DEG].map((v) => Math.round(v)) as [number, number, number], tangent: [0, 0, 0] as [number, number, number] };
    state.anim.keys.push(key);
    state.anim.keys = sortKeys(state.anim.keys);
    selected = state.anim.keys.indexOf(key);
    setText(message, '');
    update();
  }, { 'data-action': 'add-key' });
  const removeB = button(s('remove'), () => {
    if (state.anim.keys.length <= 1) { setText(message, s('needOne')); return; }
    state.anim.keys.splice(selected, 1);
    selected = Math.max(0, selected - 1);
    update();
  }, { 'data-action': 'remove-key' });
  /** Says in the page's language why nothing was loaded (the animation stays as it was). */
  const refuse = (e: unknown) => {
    setText(message, `${s('importError')}${errorText(e, ctx.page.lang)}`);
  };
  /** Replaces the animation by the one in `text`, or refuses it. */
  const load = (text: string) => {
    try {
      state.anim = fromJson(text);
      selected = 0;
      state.time = Math.min(state.time, state.anim.duration);
      posSel.value = state.anim.position;
      oriSel.value = state.anim.orientation;
      setText(message, s('imported'));
      update();
    } catch (e) {
      refuse(e);
    }
  };
  const loadB = button(s('load'), () => load(jsonIn.value), { 'data-action': 'import' });

  // glTF 2.0: a download of the animation, and a file read back (see gltf.ts for what maps to what).
  const gltfSampling = h('select', { name: 'gltf-sampling', 'aria-label': s('gltfSampling') },
    h('option', { value: 'as-played' }, s('gltfAsPlayed')), h('option', { value: 'step' }, s('gltfStep')));
  // A div, not the import's p.note: each panel has its own status line.
  const gltfMessage = h('div', { class: 'note', role: 'status', 'data-value': 'gltf-message' });
  const gltfOut = button(s('gltfExport'), () => {
    const doc = exportGltf(m, state.anim, gltfSampling.value === 'step' ? 'step' : 'as-played');
    const url = URL.createObjectURL(new Blob([JSON.stringify(doc)], { type: 'model/gltf+json' }));
    const a = h('a', { href: url, download: 'keyframes.gltf' });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
    setText(gltfMessage, state.anim.orientation === 'slerp' ? s('gltfExported') : `${s('gltfExported')} ${s('gltfNoSquad')}`);
  }, { 'data-action': 'gltf-export' });
  const gltfIn = h('input', { type: 'file', accept: '.gltf,.glb,model/gltf+json,model/gltf-binary', 'aria-label': s('gltfImport'), 'data-action': 'gltf-import' });
  gltfIn.addEventListener('change', () => {
    const file = gltfIn.files?.[0];
    gltfIn.value = '';
    if (!file) return;
    const refuseGltf = (e: unknown) => { setText(gltfMessage, `${s('importError')}${errorText(e, ctx.page.lang)}`); };
    if (file.size > MAX_GLTF_BYTES) {
      refuseGltf(Object.assign(new Error('too large'), { code: 'file-too-large', params: { length: file.size, max: MAX_GLTF_BYTES } }));
      return;
    }
    file.arrayBuffer().then((buf) => {
      try {
        const { animation, notes } = importGltf(m, new Uint8Array(buf), state.anim.duration);
        state.anim = animation;
        selected = 0;
        state.time = Math.min(state.time, state.anim.duration);
        posSel.value = state.anim.position;
        oriSel.value = state.anim.orientation;
        setText(gltfMessage, [s('imported'), ...notes.map((n) => s(n === 'step-as-linear' ? 'gltfStepRead' : n === 'other-channels' ? 'gltfOtherChannels' : 'gltfTangents'))].join(' '));
        update();
      } catch (e) {
        refuseGltf(e);
      }
    }, refuseGltf);
  });
  fileIn.addEventListener('change', () => {
    const file = fileIn.files?.[0];
    fileIn.value = '';
    if (!file) return;
    // The size first: a 100 MB file is refused without reading a byte of it.
    try {
      checkFileSize(file.size);
    } catch (e) {
      refuse(e);
      return;
    }
    file.text().then(load, refuse);
  });

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('time'), tSlider.element, play, h('label', {}, s('posMode'), ' ', posSel), h('label', {}, s('oriMode'), ' ', oriSel), values),
    fieldset(s('key'), h('div', { class: 'row' }, addB, removeB), message, keyBox),
  ], [
    host,
    h('figure', {}, timeline, timelineLive.element, h('figcaption', {}, s('timeline'), ' ', s('timelineKeys'))),
    h('figure', {}, h('h2', {}, s('formulas')), formulaBox),
    h('div', { class: 'plots' },
      h('figure', {}, h('h2', {}, s('exportJson')), jsonOut),
      h('figure', {}, h('h2', {}, s('importJson')), jsonIn, h('div', { class: 'row' }, loadB, h('label', { class: 'file' }, s('importFile'), ' ', fileIn)))),
    h('figure', {}, h('h2', {}, 'glTF 2.0'), h('p', {}, s('gltfNote')),
      h('div', { class: 'row' }, h('label', {}, s('gltfSampling'), ' ', gltfSampling), gltfOut),
      h('div', { class: 'row' }, h('label', { class: 'file' }, s('gltfImport'), ' ', gltfIn)), gltfMessage),
  ]);
  update();
  await view;
}
