// Quaternions (slides 13–16): a calculator with the exercises' q_α, q_β, q_γ as presets, an exercise mode
// that checks a typed answer, the i, j, k table, v ↦ q·v·q⁻¹ in 3D, axis–angle ↔ quaternion, q and −q.

import { formatParam } from '../../app/params';
import { Colors, SceneBuilder } from '../../gpu/scene';
import { button, slider } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { formula, math, mathInline, mi, mn, num, quaternionInline } from '../../ui/mathml';
import { DEG, begin, fieldset, fmt, fmtList, layout, readout, view3d } from '../kit';
import { listSeparator } from '../../ui/numbers';
import { errorText } from '../../app/errors';
import type { DemoContext } from '../types';
import { S } from './strings';
import { EXERCISES, PRESETS, exactForm, parseAnswer, quaternionExact, type Op } from './model';
import { readState, writeState } from './state';

export async function mount(ctx: DemoContext): Promise<void> {
  // One mutable state: the inputs and presets write into state.a, state.b and state.axis, written to the
  // URL after each change.
  const { m, s, state } = begin(ctx, S, readState);

  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.7, elevation: 0.4, distance: 6 } });
  const results = h('div');
  const rotation = h('div');
  const exerciseBox = h('div');
  const unitBox = h('div', { 'data-value': 'unit-formulas' });
  const inputsA: HTMLInputElement[] = [], inputsB: HTMLInputElement[] = [];

  function op(o: Op, x: number[], y?: number[]): Float64Array | number {
    switch (o) {
      case 'add': return m.quatAdd(x, y!);
      case 'sub': return m.quatSub(x, y!);
      case 'mul': return m.quatMul(x, y!);
      case 'conj': return m.quatConj(x);
      case 'norm': return m.quatNorm(x);
      case 'inv': return m.quatInv(x);
    }
  }
  const opText = (o: Op, x: string, y?: string) =>
    ({ add: `${x} + ${y}`, sub: `${x} − ${y}`, mul: `${x} · ${y}`, conj: `${x}*`, norm: `‖${x}‖`, inv: `${x}⁻¹` })[o];

  function updateCalc(): void {
    const rows: [string, string, Node][] = [];
    // Decimals, and the exact value beside them where the slide would write one (½, √2/2).
    const show = (v: Float64Array | number) => {
      if (typeof v === 'number') {
        const e = exactForm(v);
        return h('span', {}, mathInline(mi(fmt(v))), e && /[/√]/.test(e) ? h('span', { class: 'exact' }, ` = ${e}`) : null);
      }
      const e = quaternionExact(v);
      return h('span', {}, quaternionInline(v), e ? h('span', { class: 'exact' }, ` = ${e}`) : null);
    };
    for (const [label, key, f] of [
      ['a + b', 'sum', () => op('add', state.a, state.b)], ['a − b', 'diff', () => op('sub', state.a, state.b)],
      ['a · b', 'ab', () => op('mul', state.a, state.b)], ['b · a', 'ba', () => op('mul', state.b, state.a)],
      ['a*', 'conj-a', () => op('conj', state.a)], ['b*', 'conj-b', () => op('conj', state.b)],
      ['‖a‖', 'norm-a', () => op('norm', state.a)], ['‖b‖', 'norm-b', () => op('norm', state.b)],
      ['a⁻¹', 'inv-a', () => op('inv', state.a)], ['b⁻¹', 'inv-b', () => op('inv', state.b)],
    ] as [string, string, () => Float64Array | number][]) {
      let v: Node;
      try { v = show(f()); } catch { v = document.createTextNode(s('zero')); }
      rows.push([label, key, v]);
    }
    replaceChildren(results, readout(rows.map(([l, k, v]) => [l, k, v])));
  }

  function updateRotation(): void {
    let q: Float64Array;
    try {
      q = m.quatFromAxisAngle(state.axis, state.angle * DEG);
    } catch (e) {
      replaceChildren(rotation, h('p', { class: 'bad' }, errorText(e, ctx.page.lang)));
      return;
    }
    const qq = state.negate ? q.map((v) => -v) : q;
    const v = [1.4, 0.2, 0.4];
    const rv = m.quatRotate(qq, v);
    const aa = m.quatToAxisAngle(qq);
    const u = aa.axis;
    const scene = new SceneBuilder()
      .body({ rotation: qq, scale: 0.6, opacity: 0.35 })
      .segment(Array.from(u, (c) => -2.4 * c), Array.from(u, (c) => 2.4 * c), Colors.yellow)
      .segment([0, 0, 0], v, Colors.white).point(v, Colors.white)
      .segment([0, 0, 0], rv, Colors.orange).point(rv, Colors.orange);
    // The arc v swept: q(t)·v·q(t)⁻¹ for t from 0 to 1.
    const arc = Array.from({ length: 41 }, (_, i) => m.quatRotate(m.slerp([1, 0, 0, 0], qq, i / 40), v));
    scene.polyline(arc.map((x) => Array.from(x)), Colors.orange);
    void view.then((vw) => vw.setScene(scene.build()));
    replaceChildren(rotation, readout([
      [s('fromAA'), 'q', fmtList(qq)],
      ['v', 'v', fmtList(v)],
      ['q·v·q⁻¹', 'rotated', fmtList(rv)],
      [s('toAA'), 'axis-angle', `${fmtList(u)}${listSeparator()}${fmt(aa.angle / DEG, 2)}°`],
    ]), state.negate ? h('p', { class: 'note' }, s('negNote')) : null);
    showUnitFormulas(qq, aa.angle, u);
  }

  /** Slide 13 with the rotation's own numbers: ‖q‖² = 1, θ = 2 arccos q₀, u = (q₁, q₂, q₃)/sin(θ/2). */
  function showUnitFormulas(q: ArrayLike<number>, theta: number, u: ArrayLike<number>): void {
    const sep = listSeparator().trim();
    const norm = m.quatNorm(q);
    const sinHalf = m.quatNorm([0, q[1]!, q[2]!, q[3]!]); // ‖(q₁, q₂, q₃)‖ = sin(θ/2) for a unit q
    replaceChildren(unitBox,
      math(formula('‖q‖² = q_0^2 + q_1^2 + q_2^2 + q_3^2 = {0} = 1', mn(norm * norm, 6))),
      math(formula('θ = 2 arccos q_0 = 2 arccos({0}) = {1}', mn(q[0]!), mn(`${num(theta / DEG, 2)}°`))),
      math(formula(`u = (q_1${sep} q_2${sep} q_3) / sin(θ/2) = ({0}${sep} {1}${sep} {2}) / {3} = ({4}${sep} {5}${sep} {6})`,
        mn(q[1]!), mn(q[2]!), mn(q[3]!), mn(sinHalf), mn(u[0]!), mn(u[1]!), mn(u[2]!))));
  }

  function updateExercise(): void {
    const [o, x, y] = EXERCISES[state.exercise]!;
    const expected = op(o, PRESETS[x]!, y ? PRESETS[y] : undefined);
    const input = h('input', { type: 'text', name: 'answer', 'aria-label': s('answerHelp'), size: 36, placeholder: s(typeof expected === 'number' ? 'placeholder1' : 'placeholder4') });
    const verdict = h('p', { 'data-value': 'verdict' });
    const checkB = button(s('check'), () => {
      try {
        const got = parseAnswer(input.value);
        const want = typeof expected === 'number' ? [expected] : Array.from(expected);
        const ok = got.length === want.length && got.every((g, i) => Math.abs(g - want[i]!) < 1e-3);
        verdict.className = ok ? 'ok' : 'bad';
        const want1 = (v: number) => { const e = exactForm(v); return e === null ? fmt(v) : `${e} ≈ ${fmt(v)}`; };
        setText(verdict, ok ? s('correct') : `${s('wrong')}${typeof expected === 'number' ? want1(expected) : `(${Array.from(expected, want1).join(listSeparator())})`}`);
      } catch (e) {
        verdict.className = 'bad';
        setText(verdict, `${s('unreadable')}${errorText(e, ctx.page.lang)}`);
      }
    }, { 'data-action': 'check' });
    input.addEventListener('keydown', (e) => { if (e.key === 'Enter') checkB.click(); });
    replaceChildren(exerciseBox,
      h('p', {}, 'q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2'),
      h('p', { class: 'task', 'data-value': 'task' }, `${state.exercise + 1}/${EXERCISES.length}: ${opText(o, x, y)} = ?`),
      h('p', { class: 'caption' }, s('answerHelp')), input, ' ', checkB, verdict,
      button(s('newExercise'), () => { state.exercise = (state.exercise + 1) % EXERCISES.length; update(); }, { class: 'small' }));
  }

  function update(): void {
    updateCalc();
    updateRotation();
    updateExercise();
    ctx.setUrlState(writeState(state));
  }

  const quatInputs = (name: string, q: number[], list: HTMLInputElement[]) => h('div', { class: 'row quat-in' },
    ...['q₀', 'q₁', 'q₂', 'q₃'].map((c, i) => {
      const inp = h('input', { type: 'number', step: 'any', value: formatParam(q[i]!, 6), name: `${name}-q${i}`, 'aria-label': `${name}: ${c}` });
      inp.addEventListener('input', () => { const v = Number(inp.value); if (inp.value !== '' && Number.isFinite(v)) { q[i] = v; update(); } });
      list.push(inp);
      return h('label', {}, c, ' ', inp);
    }));
  const presetButtons = (q: number[], list: HTMLInputElement[]) => h('div', { class: 'row presets' },
    ...Object.entries(PRESETS).map(([name, v]) => button(name, () => {
      v.forEach((x, i) => { q[i] = x; list[i]!.value = formatParam(x, 6); });
      update();
    }, { class: 'small' })));
  const tableEl = h('table', { class: 'grid-table', 'data-value': 'ijk' },
    h('tr', {}, h('th', {}, '·'), ...['1', 'i', 'j', 'k'].map((c) => h('th', {}, c))),
    ...['1', 'i', 'j', 'k'].map((r) => h('tr', {}, h('th', {}, r), ...['1', 'i', 'j', 'k'].map((c) => {
      const v = m.quatMul(PRESETS[r]!, PRESETS[c]!);
      const idx = Array.from(v).findIndex((x) => x !== 0);
      return h('td', {}, `${(v[idx] ?? 0) < 0 ? '−' : ''}${['1', 'i', 'j', 'k'][idx] ?? '0'}`);
    }))));
  const axisInputs = h('div', { class: 'row quat-in' }, ...['x', 'y', 'z'].map((c, i) => {
    const inp = h('input', { type: 'number', step: 'any', value: formatParam(state.axis[i]!, 4), name: `axis-${c}`, 'aria-label': `${s('axis')} ${c}` });
    inp.addEventListener('input', () => { const v = Number(inp.value); if (inp.value !== '' && Number.isFinite(v)) { state.axis[i] = v; update(); } });
    return h('label', {}, c, ' ', inp);
  }));
  const angleSlider = slider({ label: s('angle'), name: 'angle', min: -360, max: 360, step: 1, value: state.angle, unit: '°', onInput: (v) => { state.angle = v; update(); } });
  const neg = h('input', { type: 'checkbox', name: 'neg', checked: state.negate });
  neg.addEventListener('change', () => { state.negate = neg.checked; update(); });

  layout(ctx, s('title'), s('lead'), [
    fieldset(s('calc'), h('p', { class: 'caption' }, s('presets')),
      h('p', {}, 'a ='), quatInputs('a', state.a, inputsA), presetButtons(state.a, inputsA),
      h('p', {}, 'b ='), quatInputs('b', state.b, inputsB), presetButtons(state.b, inputsB)),
    fieldset(s('results'), results),
    fieldset(s('exercise'), exerciseBox),
  ], [
    host,
    h('figure', {}, h('h2', {}, s('rotate')), h('p', {}, s('axis')), axisInputs, angleSlider.element,
      h('label', { class: 'check' }, neg, ' ', s('negate')), rotation),
    h('figure', {}, h('h2', {}, s('table')), h('div', { class: 'table-box' }, tableEl),
      math(formula('i^2 = j^2 = k^2 = ijk = −1'))),
    h('figure', {}, h('h2', {}, s('field')),
      math(formula('ℚ = { q_0 + q_1 i + q_2 j + q_3 k : q_i ∈ ℝ }')),
      h('p', { class: 'caption' }, s('embed')),
      math(formula('ℝ ⊂ ℚ: a ↦ a + 0i + 0j + 0k,    ℝ^3 ⊂ ℚ: v ↦ v_1 i + v_2 j + v_3 k')),
      math(formula('q^* = q_0 − q_1 i − q_2 j − q_3 k,    ‖q‖ = √(q_0^2 + q_1^2 + q_2^2 + q_3^2),    q^{−1} = q^*/‖q‖²')),
      h('p', { class: 'caption' }, s('unit')), unitBox),
  ]);
  update();
  await view;
}
