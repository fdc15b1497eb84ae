// Yaw, pitch, roll (slides 10–11): the sliders, the matrix with the current numbers, the body, and the
// rotation built one step at a time about the moving axes (yaw, pitch, roll) or the fixed axes (roll,
// pitch, yaw), arriving at the same pose; the aviation convention as a switch.

import { strings } from '../../app/strings';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { button } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { math, matrix, matrix3, mo, row, sub } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, readout, slideNote, view3d, yprSliders } from '../kit';
import { listSeparator } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { readState, writeState } from './state';

const S = strings(
  {
    title: 'Yaw, pitch, roll: macierz obrotu',
    lead: 'Odchylenie (yaw) wokół osi y, pochylenie (pitch) wokół osi x, przechylenie (roll) wokół osi z; R = R(θy, j) ∘ R(θp, i) ∘ R(θr, k) (slajd 11). Dodatnie odchylenie skręca w lewo, dodatnie pochylenie opuszcza nos, dodatnie przechylenie opuszcza prawe skrzydło.',
    angles: 'Kąty',
    aviation: 'konwencja lotnicza (odchylenie w prawo, pochylenie: nos w górę)',
    steps: 'Krok po kroku',
    moving: 'osie ruchome: odchylenie, potem pochylenie, potem przechylenie',
    fixed: 'osie stałe: przechylenie, potem pochylenie, potem odchylenie',
    step: 'krok',
    matrix: 'Macierz M_R',
    misprint: 'Na slajdzie 11 są dwa błędy druku: w wierszu 1, kolumnie 2 jest „s_y s_p c_r − c_y c_p”, a powinno być s_y s_p c_r − c_y s_r; w wierszu 3, kolumnie 2 jest „c_y s_p c_r + s_y c_r”, a powinno być c_y s_p c_r + s_y s_r (iloczyn trzech obrotów; z błędami macierz nie jest ortogonalna). Powyżej poprawione.',
    quat: 'kwaternion q',
    back: 'z macierzy z powrotem (mat3ToYpr)',
    avNote: 'W konwencji lotniczej: ψ (odchylenie) = −θy, θ (pochylenie) = −θp, φ (przechylenie) = θr.',
    view: 'Samolot obracany krok po kroku; ślad pokazuje orientację końcową',
  },
  {
    title: 'Yaw, pitch, roll: the rotation matrix',
    lead: 'Yaw about y, pitch about x, roll about z; R = R_yaw ∘ R_pitch ∘ R_roll. Positive yaw steers left, positive pitch dips the nose, positive roll dips the right wing.',
    angles: 'Angles',
    aviation: 'aviation convention (yaw to the right, pitch nose up)',
    steps: 'Step by step',
    moving: 'moving axes: yaw, then pitch, then roll',
    fixed: 'fixed axes: roll, then pitch, then yaw',
    step: 'step',
    matrix: 'The matrix M_R',
    misprint: 'Slide 11 has two misprints: row 1, column 2 reads “s_y s_p c_r − c_y c_p” but should be s_y s_p c_r − c_y s_r; row 3, column 2 reads “c_y s_p c_r + s_y c_r” but should be c_y s_p c_r + s_y s_r (the product of the three rotations; with the misprints the matrix is not orthogonal). Corrected above.',
    quat: 'quaternion q',
    back: 'back from the matrix (mat3ToYpr)',
    avNote: 'In the aviation convention: ψ (yaw) = −θy, θ (pitch) = −θp, φ (roll) = θr.',
    view: 'The airplane turned step by step; the ghost shows the final orientation',
  },
);

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, state } = begin(ctx, S, readState);
  let angles = state.ypr;
  let { step, order, aviation } = state;

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.75, elevation: 0.35, distance: 7 } });
  const formula = h('div', { class: 'formula' });
  const values = h('div');
  const stepLabel = h('span', { 'data-value': 'step' });

  /** The lecture's angles (radians) of what the sliders show. */
  function lectureAngles(): [number, number, number] {
    const a = angles.map((v) => v * DEG);
    if (!aviation) return [a[0]!, a[1]!, a[2]!];
    const l = m.yprFromAviation(a[0]!, a[1]!, a[2]!);
    return [l[0]!, l[1]!, l[2]!];
  }

  function update(): void {
    const [y, pt, r] = lectureAngles();
    const qy = m.yprToQuat(y, 0, 0), qp = m.yprToQuat(0, pt, 0), qr = m.yprToQuat(0, 0, r);
    const full = m.yprToQuat(y, pt, r);
    // Moving axes: q_yaw, then q_yaw·q_pitch, then ·q_roll. Fixed axes: q_roll, then q_pitch·q_roll, then q_yaw·….
    const partial = order === 'moving'
      ? [[1, 0, 0, 0], qy, m.quatMul(qy, qp), full][step]!
      : [[1, 0, 0, 0], qr, m.quatMul(qp, qr), full][step]!;
    const M = m.yprToMat3(y, pt, r);
    const scene = new SceneBuilder()
      .body({ rotation: full, opacity: 0.22 })
      .body({ rotation: partial, axes: 1.7, up: 1.2 });
    // The axis of the next rotation, through the body: moving axes turn with it, fixed ones do not.
    if (step < 3) {
      const axisOrder = order === 'moving' ? [[0, 1, 0], [1, 0, 0], [0, 0, 1]] : [[0, 0, 1], [1, 0, 0], [0, 1, 0]];
      const local = axisOrder[step]!;
      const dir = order === 'moving' ? m.quatRotate(partial, local) : local;
      const c = [Colors.y, Colors.x, Colors.z][order === 'moving' ? step : [2, 1, 0][step]!]!;
      scene.segment(dir.map((v) => -2.6 * v) as number[], dir.map((v) => 2.6 * v) as number[], c);
    }
    void view.then((v) => v.setScene(scene.build()));
    stepLabel.textContent = `${step}/3`;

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
      ['θy, θp, θr', 'angles', `${fmt(y / DEG, 2)}°, ${fmt(pt / DEG, 2)}°, ${fmt(r / DEG, 2)}°`],
      [s('quat'), 'q', fmtList(full)],
      ['M_R', 'matrix', fmtList(M)],
      [s('back'), 'back', Array.from(back, (v) => `${fmt(v / DEG, 2)}°`).join(listSeparator())],
      ['det M_R', 'det', fmt(m.mat3Determinant(M), 6)],
    ]), aviation ? h('p', { class: 'note' }, s('avNote')) : null);
    ctx.setUrlState(writeState({ ypr: angles, step, order, aviation }));
  }

  const av = h('input', { type: 'checkbox', name: 'aviation', checked: aviation });
  av.addEventListener('change', () => { aviation = av.checked; update(); });
  const orderSel = h('select', { name: 'order', 'aria-label': s('steps') },
    h('option', { value: 'moving', selected: order === 'moving' }, s('moving')),
    h('option', { value: 'fixed', selected: order === 'fixed' }, s('fixed')));
  orderSel.addEventListener('change', () => { order = orderSel.value === 'fixed' ? 'fixed' : 'moving'; update(); });
  const stepButtons = [0, 1, 2, 3].map((k) => button(String(k), () => { step = k; update(); }, { class: 'small', 'data-step': String(k) }));

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('angles'), yprSliders(ctx, 'ypr', angles, (v) => { angles = v; update(); }).element, h('label', { class: 'check' }, av, ' ', s('aviation'))),
    fieldset(s('steps'), orderSel, h('div', { class: 'row' }, `${s('step')}: `, ...stepButtons, stepLabel)),
    fieldset(s('matrix'), values),
  ], [host, h('figure', {}, formula, slideNote(s('misprint')))]);
  update();
  await view;
}
