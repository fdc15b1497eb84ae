// Quaternion → matrix → quaternion (slide 17): the slide's formulas with the current numbers, which
// branch the robust conversion took and why, and how the naive trace formula fails near 180°.

import { strings } from '../../app/strings';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { slider } from '../../ui/controls';
import { h, replaceChildren } from '../../ui/dom';
import { math, matrix3, mo, quaternion, sub } from '../../ui/mathml';
import { Plot } from '../../ui/plot';
import { DEG, begin, fieldset, fmt, fmtList, layout, plotCanvas, readout, slideNote, view3d } from '../kit';
import { fmtExp, listSeparator } from '../../ui/numbers';
import type { DemoContext } from '../types';
import { readState, writeState } from './state';

const S = strings(
  {
    title: 'Kwaternion ↔ macierz obrotu',
    lead: 'Slajd 17: z q macierz M_R, a z macierzy z powrotem q — z sum i różnic wyrazów pozadiagonalnych i ze śladu. Blisko 180° q₀ → 0 i dzielenie przez q₀ zawodzi; odporna metoda zaczyna od największej składowej.',
    input: 'Obrót',
    axis: 'kierunek osi',
    azimuth: 'azymut osi',
    elevation: 'wzniesienie osi',
    angle: 'kąt θ',
    robust: 'odporna metoda (gałąź wg największej składowej)',
    naive: 'naiwnie: q₀ = √(1 + Tr M)/2, reszta przez 4q₀',
    branch: 'wybrana gałąź',
    candidates: '4q₀², 4q₁², 4q₂², 4q₃² z przekątnej',
    err: 'błąd (kąt obrotu od q)',
    note: 'Na slajdzie indeksy wyrazów są od 1 (m₁,₁ … m₃,₃), a równanie „2m₀,₀ − Tr M = 4q₀² − 1” powinno brzmieć Tr M = 4q₀² − 1 (Tr M = m₁,₁ + m₂,₂ + m₃,₃); pozostałe trzy, 2mᵢ,ᵢ − Tr M = 4qᵢ² − 1, są poprawne.',
    plot: 'Błąd naiwnej metody (log₁₀ stopni) w funkcji odległości od 180° (log₁₀ stopni); odporna: poniżej 10⁻¹³',
    view: 'Samolot z odpornym q (pełny) i z naiwnym q (duch)',
  },
  {
    title: 'Quaternion ↔ rotation matrix',
    lead: 'Slide 17: from q the matrix M_R, and from the matrix back to q — from sums and differences of off-diagonal entries and from the trace. Near 180° q₀ → 0 and dividing by q₀ fails; the robust method starts from the largest component.',
    input: 'Rotation',
    axis: 'axis direction',
    azimuth: 'axis azimuth',
    elevation: 'axis elevation',
    angle: 'angle θ',
    robust: 'robust method (branch on the largest component)',
    naive: 'naive: q₀ = √(1 + Tr M)/2, the rest divided by 4q₀',
    branch: 'branch taken',
    candidates: '4q₀², 4q₁², 4q₂², 4q₃² from the diagonal',
    err: 'error (rotation angle from q)',
    note: 'The slide indexes entries from 1 (m₁,₁ … m₃,₃), and its equation “2m₀,₀ − Tr M = 4q₀² − 1” should read Tr M = 4q₀² − 1 (Tr M = m₁,₁ + m₂,₂ + m₃,₃); the other three, 2mᵢ,ᵢ − Tr M = 4qᵢ² − 1, are right.',
    plot: 'Error of the naive method (log₁₀ degrees) against the distance from 180° (log₁₀ degrees); the robust one stays below 10⁻¹³',
    view: 'The airplane with the robust q (solid) and with the naive q (ghost)',
  },
);

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, state } = begin(ctx, S, readState);
  const { dir, angle: angle0 } = state;
  let angle = angle0;

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.7, elevation: 0.35, distance: 6.5 } });
  const formulas = h('div', { class: 'formula' });
  const values = h('div');
  const plot = new Plot(plotCanvas(s('plot')));

  // The axis from its azimuth and elevation: +z turned by yaw = azimuth, then pitched up by the elevation
  // (the lecture's pitch turns the nose down, hence −elevation).
  const axisOf = () => Array.from(m.quatRotate(m.yprToQuat(dir[0]! * DEG, -dir[1]! * DEG, 0), [0, 0, 1]));

  function update(): void {
    const axis = axisOf();
    const q = m.quatFromAxisAngle(axis, angle * DEG);
    const M = m.quatToMat3(q);
    const { q: robust, branch, trace: tr, candidates: cand } = m.mat3ToQuatDetailed(M);
    const naive = m.mat3ToQuatNaive(M);
    const naiveOk = naive.every((c) => Number.isFinite(c)) && m.quatNorm(naive) > 0;
    const scene = new SceneBuilder().body({ rotation: robust, axes: 1.6 });
    if (naiveOk) scene.body({ rotation: naive, opacity: 0.3, tint: Colors.x, tintAmount: 0.6 });
    scene.segment(axis.map((c) => -2.5 * c), axis.map((c) => 2.5 * c), Colors.yellow);
    void view.then((v) => v.setScene(scene.build()));
    replaceChildren(formulas,
      math(mo('q'), mo('='), quaternion(q, 6)),
      math(sub('M', 'R'), mo('='), matrix3(M, 6)));
    replaceChildren(values, readout([
      ['Tr M', 'trace', fmt(tr, 8)],
      [s('candidates'), 'candidates', Array.from(cand, (c) => fmt(c, 6)).join(listSeparator())],
      // The branch is named by the component computed first, in the slide's notation q₀ … q₃.
      [s('branch'), 'branch', `q${'₀₁₂₃'['wxyz'.indexOf(branch)] ?? ''}`],
      [s('robust'), 'robust', fmtList(robust, 8)],
      [s('err'), 'robust-error', `${fmtExp(m.rotationAngleBetween(robust, q) / DEG)}°`],
      [s('naive'), 'naive', fmtList(naive, 8)],
      [s('err'), 'naive-error', naiveOk ? `${fmtExp(m.rotationAngleBetween(naive, q) / DEG)}°` : 'NaN'],
    ]));
    // The naive error near 180°, sampled on a log scale of the distance.
    const xs: number[] = [], ys: number[] = [], yr: number[] = [];
    for (let e = -9; e <= 1; e += 0.125) {
      const qa = m.quatFromAxisAngle(axis, (180 - 10 ** e) * DEG);
      const Ma = m.quatToMat3(qa);
      const n = m.mat3ToQuatNaive(Ma);
      const good = n.every((c) => Number.isFinite(c)) && m.quatNorm(n) > 0;
      xs.push(e);
      ys.push(good ? Math.log10(Math.max(1e-16, m.rotationAngleBetween(n, qa) / DEG)) : 3);
      yr.push(Math.log10(Math.max(1e-16, m.rotationAngleBetween(m.mat3ToQuat(Ma), qa) / DEG)));
    }
    plot.draw({
      x: [-9, 1], y: [-16, 3], xLabel: 'log₁₀(180° − θ)', yLabel: 'log₁₀ err (°)',
      series: [{ xs, ys, color: '#e5534b', label: 'naive' }, { xs, ys: yr, color: '#46b45a', label: 'robust' }],
      ...(angle < 180 ? { cursor: Math.log10(Math.max(1e-9, 180 - angle)) } : {}),
    });
    ctx.setUrlState(writeState({ dir, angle }));
  }

  const sliders = [
    slider({ label: s('azimuth'), name: 'azimuth', min: -180, max: 180, step: 1, value: dir[0]!, unit: '°', onInput: (v) => { dir[0] = v; update(); } }),
    slider({ label: s('elevation'), name: 'elevation', min: -90, max: 90, step: 1, value: dir[1]!, unit: '°', onInput: (v) => { dir[1] = v; update(); } }),
    slider({ label: s('angle'), name: 'angle', min: 0, max: 360, step: 0.0001, value: angle, unit: '°', onInput: (v) => { angle = v; update(); } }),
  ];
  layout(ctx, s('title'), s('lead'), [
    fieldset(s('input'), ...sliders.map((x) => x.element)),
    fieldset(s('branch'), values),
  ], [host, h('figure', {}, formulas, slideNote(s('note'))), h('figure', {}, plot.canvas, h('figcaption', {}, s('plot')))]);
  update();
  await view;
}
