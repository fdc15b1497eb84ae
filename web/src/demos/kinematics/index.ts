// The kinematics demo (slides 2–3): an arm or a torso with two arms, posed by joint angles (forward) or
// by a target dragged in 3D (inverse, four solvers side by side). State in `state`; the rigs and solves in
// `model`; numbers from anim-core; drawing by View3D (bones, joint axes, limits) and Plot (convergence).

import { Colors, SceneBuilder, type Rgb } from '../../gpu/scene';
import { select, slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { formula, math, mi } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { drawSkeleton, drawStick, placed } from '../skeleton-view';
import { SKIN_VIEWS, SkinFigure, defaultTwist, skinFormulas, skinReadout, twistable } from '../skin-view';
import { concat } from '../../app/arrays';
import { DEG, beginBodies, preloadBodies, fieldset, fmt, layout, plotCanvas, readout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { BALL_CONE, HINGE_RANGE, closedForm, forwardPose, hasPole, rigOf, skeleton, solveAll, targets, type Rig, type Solved } from './model';
import { METHODS, MAX_JOINTS, readState, writeState, type Method } from './state';
import { S } from './strings';
import { withOwned } from '../../app/owned';

/** `Skeleton` and `Bvh` come in a module of their own, its download started with this demo's code. */
const bodies = preloadBodies();

const METHOD_COLORS: Record<Method, Rgb> = { ccd: Colors.blue, fabrik: Colors.orange, 'jacobian-transpose': Colors.purple, dls: [0.1, 0.62, 0.45] };
const css = (c: Rgb) => `rgb(${c.map((v) => Math.round(255 * v ** (1 / 2.2))).join(',')})`; // pixels only
const LIMIT = 10;
/** Both skins side by side: each this far from the middle along x. */
const SKIN_APART = 2.2;
/** The methods' short names (the same in both languages), for the table and the plot's legend. */
const SHORT: Record<Method, string> = { ccd: 'CCD', fabrik: 'FABRIK', 'jacobian-transpose': 'Jᵀ', dls: 'DLS' };

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = await beginBodies(ctx, S, readState, bodies);
  let rig: Rig = rigOf(state);
  /** The view's start: wider with both skins side by side (each SKIN_APART from the middle). */
  function cameraPose() {
    return { target: [0.4, 2, 0] as [number, number, number], azimuth: state.skin === 'both' ? 0 : 0.55, elevation: 0.28, distance: 8, fit: state.skin === 'both' ? 3.4 + SKIN_APART : 3.4 };
  }
  /** The rig's rest pose (world positions), where its skin is made. */
  const restOf = (r: Rig) => withOwned(skeleton(m, r, 'none'), (sk) => sk.worldPositions());
  let rest = restOf(rig);
  let figure = new SkinFigure(m, rig.parents, rest);
  const skinValues = h('div', {});
  /** The twisted joint and its bone's far end, or null (the rig has no joint with one bone). */
  /** The joints a twist can turn (made once a rig, read every update). */
  let twistJoints = twistable(rig.parents, rest);
  const twistBone = (): [number, number] | null => twistJoints.find(([j]) => j === state.twistJoint) ?? null;
  const newRig = () => {
    rig = rigOf(state);
    rest = restOf(rig);
    twistJoints = twistable(rig.parents, rest);
    figure.free();
    figure = new SkinFigure(m, rig.parents, rest);
    if (!twistBone()) state.twistJoint = defaultTwist(rig.parents, rest, []);
  };
  if (!twistBone()) state.twistJoint = defaultTwist(rig.parents, rest, []);

  const { host, view } = view3d(ctx, s('threeLabel'), {
    camera: cameraPose(),
    handles: {
      points: () => (state.mode === 'ik' ? [...targets(rig, state), ...(hasPole(rig, state) ? [state.pole] : [])] : []),
      drag: (i, p) => {
        const c = p.map((v) => Math.min(LIMIT, Math.max(-LIMIT, Number(v.toFixed(3))))) as [number, number, number];
        // The planar arm's target and pole stay in its plane.
        if (rig.planar) c[2] = 0;
        if (i === rig.effectors.length) {
          state.pole = c;
          poleSliders.forEach((sl, k) => { sl.set(c[k]!); });
        } else {
          if (i === 0) state.target = c;
          else state.target2 = c;
          targetSliders[i]?.forEach((sl, k) => { sl.set(c[k]!); });
        }
        update();
      },
    },
  });
  const report = h('div', {});
  const table = h('div', { 'data-testid': 'ik-report' });
  const notes = h('div', {});
  const formulaBox = h('div', { 'data-value': 'kinematics-formula' });
  const convergence = new Plot(plotCanvas(s('convergenceLabel')), undefined, ctx.page.lang);
  let targetSliders: ReturnType<typeof slider>[][] = [];
  let poleSliders: ReturnType<typeof slider>[] = [];

  /** The skins the last pose drew (the scene's surface). */
  let surfaces: Float32Array[] = [];
  /**
   * The bones, joint axes and (optionally) limits of one pose — or its skin by either method or both, a joint
   * twisted first — and the skin's numbers; other poses as thin lines.
   */
  function drawPose(scene: SceneBuilder, pos0: Float64Array, rot0: Float64Array, limits: boolean): void {
    const posed = figure.pose(state.skin, rot0, pos0, twistBone(), state.twist, { scale: 1, origin: [0, 0, 0], apart: SKIN_APART });
    surfaces = posed.surfaces;
    replaceChildren(skinValues, skinReadout(posed.measured, s));
    const pos = posed.positions;
    const rot = posed.rotations;
    const at = (j: number) => placed(pos, j);
    if (state.skin === 'bones') drawSkeleton(scene, m, rig.parents, pos, rot);
    if (!limits) return;
    for (const j of rig.rotating) {
      const p = rig.parents[j]!;
      const wp = p < 0 ? [1, 0, 0, 0] : rot.subarray(4 * p, 4 * p + 4);
      const rest = rig.rest.get(j)!;
      const r = 0.35;
      const point = (q: ArrayLike<number>) => { const v = m.quatRotate(m.quatMul(wp, q), rest); return [pos[3 * j]! + r * v[0]!, pos[3 * j + 1]! + r * v[1]!, pos[3 * j + 2]! + r * v[2]!]; };
      if (state.limits === 'hinge' && j !== 0) {
        const axis = rig.axes.get(j)!;
        const arc = Array.from({ length: 33 }, (_, k) => point(m.quatFromAxisAngle(axis, -HINGE_RANGE + (2 * HINGE_RANGE * k) / 32)));
        scene.polyline([at(j), ...arc, at(j)], Colors.yellow);
      } else if (state.limits === 'ball') {
        // The cone's edge: the rest direction tilted by the cone's angle, swept about the rest direction.
        const tilt = m.quatFromAxisAngle(rest[1] !== 0 ? [1, 0, 0] : [0, 1, 0], BALL_CONE);
        const rim = Array.from({ length: 33 }, (_, k) => point(m.quatMul(m.quatFromAxisAngle(rest, (k / 32) * 360 * DEG), tilt)));
        scene.polyline(rim, Colors.yellow);
        for (const k of [0, 8, 16, 24]) scene.segment(at(j), rim[k]!, Colors.yellow);
      }
    }
  }

  function update(): void {
    const scene = new SceneBuilder();
    let solved: Solved[] = [];
    if (state.mode === 'fk') {
      withOwned(forwardPose(m, rig, state.angles), (sk) => {
        drawPose(scene, sk.worldPositions(), sk.worldRotations(), false);
        const p = sk.worldPositions();
        const e = rig.effectors.map((j) => `(${fmt(p[3 * j]!, 3)}; ${fmt(p[3 * j + 1]!, 3)}; ${fmt(p[3 * j + 2]!, 3)})`).join(', ');
        replaceChildren(report, readout([[s('effector'), 'effector', e]]));
      });
      replaceChildren(table);
      replaceChildren(notes);
    } else {
      solved = solveAll(m, rig, state);
      const chosen = solved.find((r) => r.method === state.method)!;
      drawPose(scene, chosen.positions, chosen.rotations, state.limits !== 'none');
      for (const r of solved) {
        if (r.method === state.method) continue;
        drawStick(scene, rig.parents, r.positions, METHOD_COLORS[r.method]);
      }
      for (const t of targets(rig, state)) scene.point(t, Colors.yellow, 0.13);
      if (hasPole(rig, state)) {
        // The pole, and a line from the chain's bend (its middle joint) towards it.
        const mid = Math.floor(rig.effectors[0]! / 2);
        scene.point(state.pole, Colors.purple, 0.11);
        scene.segment([chosen.positions[3 * mid]!, chosen.positions[3 * mid + 1]!, chosen.positions[3 * mid + 2]!], state.pole, Colors.purple);
      }
      const yes = (b: boolean) => (b ? s('yes') : s('no'));
      const p = chosen.positions;
      const e = rig.effectors.map((j) => `(${fmt(p[3 * j]!, 3)}; ${fmt(p[3 * j + 1]!, 3)}; ${fmt(p[3 * j + 2]!, 3)})`).join(', ');
      replaceChildren(report, readout([
        [s('effector'), 'effector', e],
        [`${s(state.method)}: ${s('iters')}`, 'iterations', String(chosen.iterations)],
        [s('error'), 'error', fmt(chosen.error, 6)],
        ...(hasPole(rig, state) ? [[s('poleTurn'), 'pole-turn', `${fmt(chosen.poleTurn / DEG, 2)}°`] as [string, string, string]] : []),
      ]));
      const exact = closedForm(m, rig, state, solved);
      const branch = (b: 'up' | 'down') => s(b === 'up' ? 'elbowUp' : 'elbowDown');
      const angles = (a: ArrayLike<number>) => `${fmt(a[0]! / DEG, 2)}°; ${fmt(a[1]! / DEG, 2)}°`;
      replaceChildren(table, h('table', { class: 'readout-table' },
        h('thead', {}, h('tr', {}, h('th', {}, s('solver')), h('th', {}, s('iters')), h('th', {}, s('error')), h('th', {}, s('reached')),
          ...(exact ? [h('th', {}, s('nearestElbow')), h('th', {}, s('fromClosed'))] : []))),
        h('tbody', {}, ...solved.map((r, i) => h('tr', { 'data-method': r.method, class: r.method === state.method ? 'chosen' : '' },
          h('th', { scope: 'row' }, h('span', { class: `swatch swatch-${r.method}`, 'aria-hidden': 'true' }), ' ', SHORT[r.method]),
          h('td', { 'data-value': `${r.method}-iterations` }, String(r.iterations)),
          h('td', { 'data-value': `${r.method}-error` }, fmt(r.error, 6)),
          h('td', { 'data-value': `${r.method}-reached` }, yes(r.reached)),
          ...(exact ? [h('td', { 'data-value': `${r.method}-elbow` }, branch(exact.nearest[i]!.branch)), h('td', { 'data-value': `${r.method}-from-exact` }, fmt(exact.nearest[i]!.distance, 6))] : []))),
          ...(exact ? (['up', 'down'] as const).map((b) => h('tr', { 'data-method': `exact-${b}` },
            h('th', { scope: 'row' }, `${s('closedForm')}, ${branch(b)}`),
            h('td', { colspan: '5', 'data-value': `exact-${b}` }, `${s('closedAngles')} = ${angles((b === 'up' ? exact.up : exact.down).angles)}`))) : [])),
        ));
      replaceChildren(notes,
        chosen.reachable ? null : h('p', { class: 'note', 'data-value': 'unreachable' }, s('unreachable')),
        state.start === 'straight' ? h('p', { class: 'note' }, s('singular')) : null,
        rig.effectors.length === 2 ? h('p', { class: 'note' }, s('treeNote')) : null,
        rig.planar ? h('p', { class: 'note' }, s('planarNote')) : null,
        state.limits !== 'none' ? h('p', { class: 'note' }, s('limitNote')) : null);
      const floor = -6;
      const lg = (e: number) => Math.max(floor, e > 0 ? Math.log10(e) : floor); // pixels only
      const most = Math.max(1, ...solved.map((r) => r.history.length - 1));
      convergence.draw({
        x: [0, most], y: [floor, Math.max(1, ...solved.map((r) => lg(r.history[0]!))) + 0.2], xLabel: s('iters'), yLabel: 'log₁₀',
        series: solved.map((r) => ({ xs: Array.from(r.history, (_, k) => k), ys: Array.from(r.history, lg), color: css(METHOD_COLORS[r.method]), label: SHORT[r.method], width: r.method === state.method ? 3 : 1.5 })),
      });
    }
    const built = scene.build();
    const surface = concat(Float32Array, surfaces);
    void view.then((v) => v.setScene({ ...built, surface }));
    showFormulas();
    ctx.setUrlState(writeState(state));
  }

  function showFormulas(): void {
    const parts: (HTMLElement | null)[] = [h('p', {}, s('fkFormula')), math(formula('W_i = W_{p(i)} · q_i ,  P_i = P_{p(i)} + W_{p(i)} · o_i · W_{p(i)}^{−1}'))];
    if (state.mode === 'ik') {
      const f: Record<Method, [string, string[]]> = {
        ccd: [s('ccdFormula'), ['q_j ← W_{p(j)}^{−1} · Rot(s − P_j , t − P_j) · W_j']],
        fabrik: [s('fabrikFormula'), ['p_i ← p_{i+1} + d_i · (p_i − p_{i+1}) / ‖p_i − p_{i+1}‖ ,  p_n = t', 'p_{i+1} ← p_i + d_i · (p_{i+1} − p_i) / ‖p_{i+1} − p_i‖ ,  p_0 = P_0']],
        'jacobian-transpose': [s('jtFormula'), ['J_{·k} = a_k × (s − P_j) ,  e = t − s', 'Δθ = α J^T e ,  α = ⟨e, J J^T e⟩ / ‖J J^T e‖^2']],
        dls: [s('dlsFormula'), ['Δθ = J^T (J J^T + λ^2 I)^{−1} e']],
      };
      const [text, lines] = f[state.method];
      parts.push(h('p', {}, text), ...lines.map((l) => math(formula(l))));
      if (rig.planar) {
        parts.push(h('p', {}, s('closedFormula')),
          math(formula('d^2 = x^2 + y^2 ,  cos θ_2 = (d^2 − l_1^2 − l_2^2) / (2 l_1 l_2) ,  θ_2 = ± arccos(…)')),
          math(formula('θ_1 = {0}(y, x) − {0}(l_2 sin θ_2 , l_1 + l_2 cos θ_2)', mi('atan2'))));
      }
    }
    parts.push(...skinFormulas(s));
    replaceChildren(formulaBox, ...parts);
  }

  function controls(): (HTMLElement | null)[] {
    const rebuild = () => { newRig(); render(); };
    const skinSet = fieldset(s('skin'),
      select({ name: 'skin', label: s('skinView'), value: state.skin, options: SKIN_VIEWS.map((v) => [v, s(`view_${v}`)] as const), onChange: (v) => { state.skin = v; void view.then((w) => w.setCameraPose(cameraPose())); update(); } }).element,
      select({ name: 'tj', label: s('twistJoint'), value: String(state.twistJoint), options: twistJoints.map(([j]) => [String(j), s('jointN').replace('{j}', String(j))] as const), onChange: (v) => { state.twistJoint = Number(v); update(); } }).element,
      slider({ label: s('twist'), name: 'twist', min: -180, max: 180, step: 1, value: state.twist, unit: '°', onInput: (v) => { state.twist = v; update(); } }).element,
      h('p', { class: 'caption' }, s('twistNote')), skinValues);
    const top = fieldset(s('rig'),
      select({ name: 'mode', label: s('mode'), value: state.mode, options: [['fk', s('modeFk')], ['ik', s('modeIk')]], onChange: (v) => { state.mode = v; render(); } }).element,
      select({ name: 'rig', label: s('rig'), value: state.rig, options: [['arm', s('rigArm')], ['tree', s('rigTree')], ['planar', s('rigPlanar')]], onChange: (v) => { state.rig = v; rebuild(); } }).element,
      state.rig === 'arm' ? slider({ label: s('joints'), name: 'joints', min: 3, max: MAX_JOINTS, step: 1, value: state.joints, onInput: (v) => { state.joints = v; rebuild(); } }).element : null);
    if (state.mode === 'fk') {
      const axisName = (j: number) => { const a = rig.axes.get(j)!; return a[1] ? s('axisY') : a[2] ? s('axisZ') : s('axisX'); };
      return [top, fieldset(s('angles'), ...rig.rotating.map((j, k) => slider({
        label: `${s('joint')} ${j} (${axisName(j)})`, name: `a${k}`, min: -180, max: 180, step: 1, value: state.angles[k] ?? 0, unit: '°',
        onInput: (v) => { state.angles[k] = v; update(); },
      }).element)), report, skinSet];
    }
    // The planar arm's target has no z: it lies in the arm's plane.
    const xyz = (name: string, value: [number, number, number], set: (v: [number, number, number]) => void) => (rig.planar ? ['x', 'y'] : ['x', 'y', 'z']).map((axis, k) => slider({
      label: axis, name: `${name}-${axis}`, min: -LIMIT, max: LIMIT, step: 0.01, value: value[k]!,
      onInput: (v) => { const c: [number, number, number] = [...value]; c[k] = v; value = c; set(c); update(); },
    }));
    targetSliders = [xyz('t1', state.target, (v) => { state.target = v; })];
    if (rig.effectors.length === 2) targetSliders.push(xyz('t2', state.target2, (v) => { state.target2 = v; }));
    poleSliders = xyz('pole', state.pole, (v) => { state.pole = v; });
    const poleBox = h('input', { type: 'checkbox', name: 'bend', checked: state.poleOn });
    poleBox.addEventListener('change', () => { state.poleOn = poleBox.checked; update(); });
    // The pole bends one chain: the arm's or the planar arm's (the torso's two hands have a chain each).
    const poleSet = rig.effectors.length === 1
      ? fieldset(s('pole'), h('label', { class: 'row' }, poleBox, ' ', s('poleOn')), h('div', { class: 'triple' }, ...poleSliders.map((x) => x.element)), h('p', { class: 'caption' }, s('poleNote')))
      : null;
    return [
      top,
      fieldset(s('solver'),
        select({ name: 'method', label: s('solver'), value: state.method, options: METHODS.map((k) => [k, s(k)] as const), onChange: (v) => { state.method = v; update(); } }).element,
        select({ name: 'limits', label: s('limits'), value: state.limits, options: [['none', s('limitsNone')], ['hinge', s('limitsHinge')], ['ball', s('limitsBall')]], onChange: (v) => { state.limits = v; update(); } }).element,
        select({ name: 'start', label: s('start'), value: state.start, options: [['bent', s('startBent')], ['straight', s('startStraight')]], onChange: (v) => { state.start = v; update(); } }).element,
        slider({ label: s('damping'), name: 'damping', min: 0, max: 2, step: 0.005, value: state.damping, onInput: (v) => { state.damping = v; update(); } }).element,
        slider({ label: s('iterations'), name: 'iterations', min: 1, max: 1000, step: 1, value: state.iterations, onInput: (v) => { state.iterations = v; update(); } }).element),
      fieldset(s('target'), h('div', { class: 'triple' }, ...targetSliders[0]!.map((x) => x.element))),
      targetSliders[1] ? fieldset(s('target2'), h('div', { class: 'triple' }, ...targetSliders[1].map((x) => x.element))) : null,
      poleSet,
      fieldset(s('result'), report, notes),
      skinSet,
    ];
  }

  function render(): void {
    // The controls are rebuilt (a mode or rig has other controls): the focused one keeps the focus.
    const focused = document.activeElement instanceof HTMLElement && ctx.root.contains(document.activeElement) ? document.activeElement.getAttribute('name') : null;
    layout(ctx, L('demoKinematics'), s('lead'), controls(), [
      host,
      h('p', { class: 'caption' }, s(state.mode === 'ik' ? 'caption' : 'captionFk')),
      state.mode === 'ik' ? h('figure', {}, h('h2', {}, s('report')), table) : null,
      h('figure', {}, h('h2', {}, s('formulas')), formulaBox),
      state.mode === 'ik' ? h('figure', {}, convergence.canvas, h('figcaption', {}, s('convergence'))) : null,
    ]);
    if (focused) ctx.root.querySelector<HTMLElement>(`[name="${CSS.escape(focused)}"]`)?.focus();
    update();
  }

  render();
  await view;
}
