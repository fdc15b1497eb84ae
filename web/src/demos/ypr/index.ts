// Yaw, pitch, roll (slides 10–11): the sliders, the matrix with the current numbers, the body, and the
// rotation built one step at a time about the moving axes (yaw, pitch, roll) or the fixed axes (roll,
// pitch, yaw), arriving at the same pose; the aviation convention as a switch.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { button } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { math, matrix, matrix3, mo, row, sub } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, readout, slideNote, view3d, yprSliders } from '../kit';
import { listSeparator } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { S } from './strings';
import { readState, writeState } from './state';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the controls, written to the URL after each change.
  const { m, s, L, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.75, elevation: 0.35, distance: 7 } });
  const formula = h('div', { class: 'formula' });
  const values = h('div');
  const stepLabel = h('span', { 'data-value': 'step' });

  /** The lecture's angles (radians) of what the sliders show. */
  function lectureAngles(): [number, number, number] {
    const a = state.ypr.map((v) => v * DEG);
    if (!state.aviation) return [a[0]!, a[1]!, a[2]!];
    const l = m.yprFromAviation(a[0]!, a[1]!, a[2]!);
    return [l[0]!, l[1]!, l[2]!];
  }

  function update(): void {
    const [y, pt, r] = lectureAngles();
    const qy = m.yprToQuat(y, 0, 0), qp = m.yprToQuat(0, pt, 0), qr = m.yprToQuat(0, 0, r);
    const full = m.yprToQuat(y, pt, r);
    // Moving axes: q_yaw, then q_yaw·q_pitch, then ·q_roll. Fixed axes: q_roll, then q_pitch·q_roll, then q_yaw·….
    const partial = state.order === 'moving'
      ? [[1, 0, 0, 0], qy, m.quatMul(qy, qp), full][state.step]!
      : [[1, 0, 0, 0], qr, m.quatMul(qp, qr), full][state.step]!;
    const M = m.yprToMat3(y, pt, r);
    const scene = new SceneBuilder()
      .body({ rotation: full, opacity: 0.22 })
      .body({ rotation: partial, axes: 1.7, up: 1.2 });
    // The axis of the next rotation, through the body: moving axes turn with it, fixed ones do not.
    if (state.step < 3) {
      const axisOrder = state.order === 'moving' ? [[0, 1, 0], [1, 0, 0], [0, 0, 1]] : [[0, 0, 1], [1, 0, 0], [0, 1, 0]];
      const local = axisOrder[state.step]!;
      const dir = state.order === 'moving' ? m.quatRotate(partial, local) : local;
      const c = [Colors.y, Colors.x, Colors.z][state.order === 'moving' ? state.step : [2, 1, 0][state.step]!]!;
      scene.segment(dir.map((v) => -2.6 * v) as number[], dir.map((v) => 2.6 * v) as number[], c);
    }
    if (state.aviation) {
      // The aviation axes of slide 10's caption: x to the right and y down (the lecture's −x and −y), z ahead.
      const ax = m.quatRotate(full, [-1.5, 0, 0]), ay = m.quatRotate(full, [0, -1.5, 0]);
      scene.segment([0, 0, 0], ax, Colors.orange).point(ax, Colors.orange)
        .segment([0, 0, 0], ay, Colors.yellow).point(ay, Colors.yellow);
    }
    sliders.relabel(state.aviation ? [s('psi'), s('theta'), s('phi')] : [L('yaw'), L('pitch'), L('roll')]);
    void view.then((v) => v.setScene(scene.build()));
    setText(stepLabel, `${state.step}/3`);

    const cell = (t: string) => row(...t.split(' ').map((w) => sub(w[0]!, w.slice(2))));
    replaceChildren(
      formula,
      math(sub('M', 'R'), mo('='), matrix([
        [row(cell('s_y s_p s_r'), mo('+'), cell('c_y c_r')), row(cell('s_y s_p c_r'), mo('−'), cell('c_y s_r')), cell('s_y c_p')],
        [cell('c_p s_r'), cell('c_p c_r'), row(mo('−'), cell('s_p'))],
        [row(cell('c_y s_p s_r'), mo('−'), cell('s_y c_r')), row(cell('c_y s_p c_r'), mo('+'), cell('s_y s_r')), cell('c_y c_p')],
      ]), mo('='), matrix3(M)),
    );
    const back = m.mat3ToYpr(M);
    replaceChildren(values, readout([
      ['θy, θp, θr', 'angles', [y, pt, r].map((v) => `${fmt(v / DEG, 2)}°`).join(listSeparator())],
      [s('quat'), 'q', fmtList(full)],
      ['M_R', 'matrix', fmtList(M)],
      [s('back'), 'back', Array.from(back, (v) => `${fmt(v / DEG, 2)}°`).join(listSeparator())],
      ['det M_R', 'det', fmt(m.mat3Determinant(M), 6)],
    ]), state.aviation ? h('p', { class: 'note' }, s('avNote'), ' ', s('avAxes')) : null);
    ctx.setUrlState(writeState(state));
  }

  const sliders = yprSliders(ctx, 'ypr', state.ypr, (v) => { state.ypr = v; update(); });
  const av = h('input', { type: 'checkbox', name: 'aviation', checked: state.aviation });
  av.addEventListener('change', () => { state.aviation = av.checked; update(); });
  const orderSel = h('select', { name: 'order', 'aria-label': s('steps') },
    h('option', { value: 'moving', selected: state.order === 'moving' }, s('moving')),
    h('option', { value: 'fixed', selected: state.order === 'fixed' }, s('fixed')));
  orderSel.addEventListener('change', () => { state.order = orderSel.value === 'fixed' ? 'fixed' : 'moving'; update(); });
  const stepButtons = [0, 1, 2, 3].map((k) => button(String(k), () => { state.step = k; update(); }, { class: 'small', 'data-step': String(k) }));

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('angles'), sliders.element, h('label', { class: 'check' }, av, ' ', s('aviation'))),
    fieldset(s('steps'), orderSel, h('div', { class: 'row' }, `${s('step')}: `, ...stepButtons, stepLabel)),
    fieldset(s('matrix'), values),
  ], [host, h('figure', {}, formula, slideNote(s('misprint')))]);
  update();
  await view;
}
