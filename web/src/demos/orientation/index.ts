// Modelling orientation (slides 8–9): the "up" direction of a camera and a spaceship, and why the average
// of two rotation matrices is not a rotation — its determinant and column lengths, what it does to the
// body's axes, next to the nearest true rotation and the slerp midpoint.

import { strings } from '../../app/strings';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { frac, math, matrix, matrix3, mn, mo } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, readout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { readState, writeState } from './state';

const S = strings(
  {
    title: 'Modelowanie orientacji',
    lead: 'Orientację bryły wyznacza kierunek, w którym patrzy, i kierunek „w górę” (slajd 8: kierunek „Up”). Macierze obrotu nie nadają się do uśredniania: średnia dwóch obrotów nie jest obrotem (slajd 9).',
    up: 'Kierunek „up”',
    part: 'Przykład',
    partUp: 'kamera i statek z kierunkiem „up”',
    partAvg: 'średnia dwóch macierzy obrotu (slajd 9)',
    orbit: 'położenie kamery (azymut)',
    height: 'wysokość kamery',
    roll: 'obrót „up” wokół kierunku patrzenia',
    upNote: 'Kamera patrzy na samolot (oś z kamery), a jej oś y jest jak najbliżej wybranego kierunku „up”. Bez „up” obrót wokół kierunku patrzenia byłby nieokreślony.',
    avg: 'Średnia macierzy',
    numbers: 'Liczby',
    det: 'wyznacznik',
    lengths: 'długości kolumn',
    orth: 'max |MᵀM − I|',
    isRot: 'czy to obrót?',
    yes: 'tak',
    no: 'nie',
    nearest: 'najbliższy obrót (Horn)',
    slerpMid: 'środek slerp',
    avgNote: 'Strzałki pokazują, dokąd średnia macierz przenosi osie x, y, z samolotu: skrócone do √2/2 i nieprostopadłe. Najbliższy prawdziwy obrót to dokładnie środek slerp dwóch obrotów (półprzezroczysty samolot).',
    view: 'Scena orientacji',
    forward: 'kierunek patrzenia',
    upVec: 'kierunek „up”',
    qCamera: 'q (kamera)',
  },
  {
    title: 'Modelling orientation',
    lead: 'A body’s orientation is fixed by the direction it looks in and an “up” direction (slide 8). Rotation matrices cannot be averaged: the average of two rotations is not a rotation (slide 9).',
    up: 'The “up” direction',
    part: 'Example',
    partUp: 'a camera and a spaceship with an “up”',
    partAvg: 'the average of two rotation matrices (slide 9)',
    orbit: 'camera position (azimuth)',
    height: 'camera height',
    roll: 'turn “up” about the view direction',
    upNote: 'The camera looks at the airplane (its z axis), and its y axis is as close to the chosen “up” as possible. Without “up”, the turn about the view direction would be undetermined.',
    avg: 'The average matrix',
    numbers: 'Numbers',
    det: 'determinant',
    lengths: 'column lengths',
    orth: 'max |MᵀM − I|',
    isRot: 'a rotation?',
    yes: 'yes',
    no: 'no',
    nearest: 'nearest rotation (Horn)',
    slerpMid: 'slerp midpoint',
    avgNote: 'The arrows show where the average matrix sends the body’s x, y, z axes: shortened to √2/2 and not perpendicular. The nearest true rotation is exactly the slerp midpoint of the two rotations (translucent airplane).',
    view: 'The orientation scene',
    forward: 'forward',
    upVec: 'up',
    qCamera: 'q (camera)',
  },
);

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, state } = begin(ctx, S, readState);
  let { part, azimuth, height, upRoll } = state;

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.8, elevation: 0.45, distance: 9 } });
  const values = h('div');
  const formula = h('div', { class: 'formula' });
  const note = h('p', { class: 'note' });
  const upBox = h('div'), avgBox = h('div');

  function update(): void {
    upBox.hidden = part !== 'up';
    avgBox.hidden = part !== 'avg';
    const scene = new SceneBuilder();
    if (part === 'up') {
      // On a circle of radius 4 around the target: +z·4 turned by the azimuth, lifted by the height.
      const around = m.quatRotate(m.yprToQuat(azimuth * DEG, 0, 0), [0, 0, 4]);
      const camPos = [around[0]!, height, around[2]!];
      const target = [0, 0, 0];
      const forward = target.map((v, i) => v - camPos[i]!);
      // "Up": the world y, turned about the view direction by the slider.
      const up = m.quatRotate(m.quatFromAxisAngle(forward, upRoll * DEG), [0, 1, 0]);
      const qc = m.lookRotation(forward, up);
      const shipPos = [-2.5, 0.8, -1.5];
      const qs = m.lookRotation(target.map((v, i) => v - shipPos[i]!), up);
      scene.body({ rotation: [1, 0, 0, 0], axes: 1.4 })
        .body({ kind: 'camera', position: camPos, rotation: qc, scale: 0.9, axes: 1.2, up: 1.5 })
        .body({ kind: 'camera', position: shipPos, rotation: qs, scale: 0.6, up: 2, tint: Colors.purple, tintAmount: 0.35 })
        .segment(camPos, target, Colors.grey);
      note.textContent = s('upNote');
      replaceChildren(values, readout([
        [s('forward'), 'forward', fmtList(forward, 3)],
        [s('upVec'), 'up', fmtList(up, 3)],
        [s('qCamera'), 'q-camera', fmtList(qc)],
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
      note.textContent = s('avgNote');
      replaceChildren(formula, math(
        frac(mn('1'), mn('2')), mo('['), matrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]].map((r) => r.map((v) => mn(String(v).replace('-', '−'))))), mo('+'),
        matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]].map((r) => r.map((v) => mn(String(v).replace('-', '−'))))), mo(']'), mo('='), matrix3(avg, 2)),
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
    ctx.setUrlState(writeState({ part, azimuth, height, upRoll }));
  }

  const partSel = h('select', { name: 'part', 'aria-label': s('part') },
    h('option', { value: 'avg', selected: part === 'avg' }, s('partAvg')),
    h('option', { value: 'up', selected: part === 'up' }, s('partUp')));
  partSel.addEventListener('change', () => { part = partSel.value === 'up' ? 'up' : 'avg'; update(); });
  upBox.append(
    slider({ label: s('orbit'), name: 'az', min: -180, max: 180, step: 1, value: azimuth, unit: '°', onInput: (v) => { azimuth = v; update(); } }).element,
    slider({ label: s('height'), name: 'h', min: -3, max: 3, step: 0.05, value: height, onInput: (v) => { height = v; update(); } }).element,
    slider({ label: s('roll'), name: 'roll', min: -180, max: 180, step: 1, value: upRoll, unit: '°', onInput: (v) => { upRoll = v; update(); } }).element,
  );
  layout(ctx, s('title'), s('lead'), [
    fieldset(s('part'), partSel, upBox, avgBox),
    fieldset(s('numbers'), values),
  ], [host, note, h('figure', {}, formula)]);
  update();
  await view;
}
