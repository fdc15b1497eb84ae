// Modelling orientation (slides 8–9): the "up" direction of a camera and a spaceship, and why the average
// of two rotation matrices is not a rotation — its determinant and column lengths, what it does to the
// body's axes, next to the nearest true rotation and the slerp midpoint.

import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { frac, math, matrix, mn, mo, num, row } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, readout, view3d } from '../kit';
import { exactForm } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { S } from './strings';
import { readState, writeState } from './state';

/** A matrix entry as the slide writes it: ½ rather than 0.5 where the value is one of the slides' exact ones. */
function exactCell(v: number): Element {
  const e = exactForm(v);
  return e === '1/2' ? frac(mn('1'), mn('2')) : e === '−1/2' ? row(mo('−'), frac(mn('1'), mn('2'))) : mn(e ?? num(v, 2));
}

/** Where the spaceship's vertical loop is centred, and its radius. */
const LOOP_RADIUS = 1.2;
const LOOP_CENTRE = [-2.5, 1.4, -1.0];

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state, changed by the controls, written to the URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.8, elevation: 0.45, distance: 9 } });
  const values = h('div');
  const formula = h('div', { class: 'formula' });
  const note = h('p', { class: 'note' });
  const upBox = h('div'), avgBox = h('div');

  function update(): void {
    upBox.hidden = state.part !== 'up';
    avgBox.hidden = state.part !== 'avg';
    const scene = new SceneBuilder();
    if (state.part === 'up') {
      // On a circle of radius 4 around the target: +z·4 turned by the azimuth, lifted by the height.
      const around = m.quatRotate(m.yprToQuat(state.azimuth * DEG, 0, 0), [0, 0, 4]);
      const camPos = [around[0]!, state.height, around[2]!];
      const target = [0, 0, 0];
      const forward = target.map((v, i) => v - camPos[i]!);
      // "Up": the world y, turned about the view direction by the slider.
      const up = m.quatRotate(m.quatFromAxisAngle(forward, state.upRoll * DEG), [0, 1, 0]);
      const qc = m.lookRotation(forward, up);
      // The spaceship flies a vertical loop (radius LOOP_RADIUS, centre LOOP_CENTRE) and its "up" travels with it:
      // everything about it is the loop's turn R_x(loop) applied to the ship at the bottom (flying +z, up +y).
      const turn = m.quatFromAxisAngle([1, 0, 0], -state.loop * DEG);
      const at = m.quatRotate(turn, [0, -LOOP_RADIUS, 0]);
      const shipPos = LOOP_CENTRE.map((c, i) => c + at[i]!);
      const velocity = m.quatRotate(turn, [0, 0, 1]);
      const shipUp = m.quatRotate(turn, [0, 1, 0]);
      const qs = m.lookRotation(velocity, shipUp);
      scene.body({ rotation: [1, 0, 0, 0], axes: 1.4 })
        .body({ kind: 'camera', position: camPos, rotation: qc, scale: 0.9, axes: 1.2, up: 1.5 })
        .body({ kind: 'camera', position: shipPos, rotation: qs, scale: 0.6, up: 2, tint: Colors.purple, tintAmount: 0.35 })
        .segment(camPos, target, Colors.grey);
      // The loop, drawn as 48 chords (the bottom point turned by k/48 of a full turn about x); then the
      // ship as it would be with the world's "up", the camera's rule: at the top it flies head up instead
      // of back to the centre, and through the vertical the rule has no answer at all.
      const ring = Array.from({ length: 49 }, (_, k) => {
        const p = m.quatRotate(m.quatFromAxisAngle([1, 0, 0], (k / 48) * 360 * DEG), [0, -LOOP_RADIUS, 0]);
        return LOOP_CENTRE.map((c, i) => c + p[i]!);
      });
      scene.polyline(ring, Colors.purple);
      let worldUpShip: Float64Array | null = null;
      try {
        worldUpShip = m.lookRotation(velocity, [0, 1, 0]);
        scene.body({ kind: 'camera', position: shipPos, rotation: worldUpShip, scale: 0.6, up: 2, opacity: 0.3 });
      } catch {
        // Flying straight up or down: the world's up is parallel to the view, no orientation follows.
      }
      setText(note, s('upNote'));
      replaceChildren(values, readout([
        [s('forward'), 'forward', fmtList(forward, 3)],
        [s('upVec'), 'up', fmtList(up, 3)],
        [s('qCamera'), 'q-camera', fmtList(qc)],
        [s('shipUp'), 'ship-up', fmtList(shipUp, 3)],
        [s('shipWorldUp'), 'ship-world-up', worldUpShip ? fmtList(m.quatRotate(worldUpShip, [0, 1, 0]), 3) : s('undetermined')],
      ]));
      replaceChildren(formula);
    } else {
      const ry = m.yprToMat3(90 * DEG, 0, 0);
      const rz = m.yprToMat3(0, 0, 90 * DEG);
      const avg = m.mat3Average(ry, rz);
      const d = m.mat3Defect(avg);
      const near = m.nearestRotation(avg);
      const mid = m.slerpShortest(m.mat3ToQuat(ry), m.mat3ToQuat(rz), 0.5);
      scene.body({ position: [-3.2, 0, 0], rotation: m.mat3ToQuat(ry), axes: 1.3, scale: 0.8 })
        .body({ position: [3.2, 0, 0], rotation: m.mat3ToQuat(rz), axes: 1.3, scale: 0.8 })
        .body({ rotation: near.q, scale: 1, opacity: 0.3 });
      // Where the average sends the body axes: its columns, as arrows from the origin.
      [Colors.x, Colors.y, Colors.z].forEach((c, k) => {
        const col = [avg[k]!, avg[3 + k]!, avg[6 + k]!];
        scene.body({ kind: 'arrow', rotation: m.quatFromTwoVectors([0, 1, 0], col), scale: 2 * d.columnLengths[k]!, tint: c });
      });
      setText(note, s('avgNote'));
      replaceChildren(formula, math(
        frac(mn('1'), mn('2')), mo('['), matrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]].map((r) => r.map((v) => mn(String(v).replace('-', '−'))))), mo('+'),
        matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]].map((r) => r.map((v) => mn(String(v).replace('-', '−'))))), mo(']'), mo('='), matrix([0, 1, 2].map((r) => [0, 1, 2].map((c) => exactCell(avg[3 * r + c]!))))),
      );
      replaceChildren(values, readout([
        [s('det'), 'det', fmt(d.determinant, 6)],
        [s('lengths'), 'lengths', fmtList(d.columnLengths)],
        [s('orth'), 'orth', fmt(d.orthogonality, 4)],
        [s('isRot'), 'is-rotation', m.isRotation(avg) ? s('yes') : s('no')],
        [s('nearest'), 'nearest', fmtList(near.q)],
        [s('slerpMid'), 'slerp-mid', fmtList(mid)],
      ]));
    }
    void view.then((v) => v.setScene(scene.build()));
    ctx.setUrlState(writeState(state));
  }

  const partSel = h('select', { name: 'part', 'aria-label': s('part') },
    h('option', { value: 'avg', selected: state.part === 'avg' }, s('partAvg')),
    h('option', { value: 'up', selected: state.part === 'up' }, s('partUp')));
  partSel.addEventListener('change', () => { state.part = partSel.value === 'up' ? 'up' : 'avg'; update(); });
  upBox.append(
    slider({ label: s('orbit'), name: 'az', min: -180, max: 180, step: 1, value: state.azimuth, unit: '°', onInput: (v) => { state.azimuth = v; update(); } }).element,
    slider({ label: s('height'), name: 'h', min: -3, max: 3, step: 0.05, value: state.height, onInput: (v) => { state.height = v; update(); } }).element,
    slider({ label: s('roll'), name: 'roll', min: -180, max: 180, step: 1, value: state.upRoll, unit: '°', onInput: (v) => { state.upRoll = v; update(); } }).element,
    slider({ label: s('loop'), name: 'loop', min: -180, max: 180, step: 1, value: state.loop, unit: '°', onInput: (v) => { state.loop = v; update(); } }).element,
  );
  layout(ctx, s('title'), s('lead'), [
    fieldset(s('part'), partSel, upBox, avgBox),
    fieldset(s('numbers'), values),
  ], [host, note, h('figure', {}, formula)]);
  update();
  await view;
}
