// The rotation converter (slides 8–17): a rotation typed or pasted in any notation, shown in every other with
// its convention in words, the snippets other tools take, and the gimbal-lock flag with the other triple.
// State in `state`, reading and converting in `model` (the math API), the page here.

import { errorText } from '../../app/errors';
import { SceneBuilder } from '../../gpu/scene';
import { button, select } from '../../ui/controls';
import { h, replaceChildren, setText } from '../../ui/dom';
import { formula, math, matrix3, mn, quaternion } from '../../ui/mathml';
import { listSeparator } from '../../ui/numbers';
import { DEG, begin, fieldset, fmt, fmtList, layout, view3d } from '../kit';
import type { DemoContext } from '../types';
import { NEAR_LOCK, ReadError, convert, readRotation, snippets, type Conversions, type Read } from './model';
import { FORMATS, ORDERS, readState, writeState, type Format, type Kind, type Order, type Unit } from './state';
import { S } from './strings';

const EXAMPLES: { key: 'exLock' | 'exHalf' | 'exThree'; from: Format; text: string; unit: Unit }[] = [
  { key: 'exLock', from: 'ypr', text: '40, 90, 25', unit: 'deg' },
  { key: 'exHalf', from: 'wxyz', text: '0; √2/2; √2/2; 0', unit: 'deg' },
  { key: 'exThree', from: 'xyzw', text: 'new THREE.Quaternion(0.1830127, 0.5, 0.1830127, 0.8268354)', unit: 'deg' },
];

export async function mount(ctx: DemoContext): Promise<void> {
  const { m, s, L, state } = begin(ctx, S, readState);
  const { host, view } = view3d(ctx, s('view'), { camera: { azimuth: 0.6, elevation: 0.35, distance: 6 } });
  const message = h('p', { class: 'note', role: 'status', 'data-value': 'read-note' });
  const outputs = h('div', { 'data-testid': 'convert-outputs' });
  const codeBox = h('div', { 'data-testid': 'convert-snippets' });
  const formulaBox = h('div', { 'data-value': 'convert-formulas' });
  let last: Read | null = null;

  const angle = (rad: number) => (state.unit === 'deg' ? `${fmt(rad / DEG, 4)}°` : fmt(rad, 6));
  const angles = (v: ArrayLike<number>) => Array.from(v, angle).join(listSeparator());
  const fill = (text: string, params: Record<string, string>) => text.replace(/\{(\w+)\}/g, (_w, k: string) => params[k] ?? '');

  function rows(c: Conversions): HTMLElement {
    const [a, b, cc] = [...state.order].map((x) => x.toLowerCase()) as [string, string, string];
    const proper = a === cc;
    const list: [string, string, string, string][] = [
      [s('o_wxyz'), 'wxyz', fmtList(c.q, 6), s('c_wxyz')],
      [s('o_minus'), 'minus', fmtList(c.minus, 6), s('c_minus')],
      [s('o_xyzw'), 'xyzw', fmtList([c.q[1]!, c.q[2]!, c.q[3]!, c.q[0]!], 6), s('c_xyzw')],
      [s('o_axis'), 'axis', fmtList(c.axis, 6), s('c_axis')],
      [s('o_angle'), 'angle', angle(c.angle), s('c_angle')],
      [s('o_rotvec'), 'rotvec', fmtList(c.rotvec, 6), s('c_rotvec')],
      [s('o_matrix'), 'matrix', [0, 1, 2].map((r) => fmtList(c.matrix.subarray(3 * r, 3 * r + 3), 6)).join('\n'), s('c_matrix')],
      [fill(s('o_euler'), { order: `${state.order} (${s(state.kind)})` }), 'euler', angles(c.euler.angles), fill(s(state.kind === 'intrinsic' ? 'c_eulerIn' : 'c_eulerEx'), { a, b, c: cc })],
      [s('o_other'), 'euler-other', angles(c.euler.other), s(proper ? 'c_otherProper' : 'c_otherTb')],
      [s('o_ypr'), 'ypr', angles(c.ypr.angles), s('c_ypr')],
      [s('o_yprOther'), 'ypr-other', angles(c.ypr.other), s('c_yprOther')],
      [s('o_aviation'), 'aviation', angles(c.aviation), s('c_aviation')],
      [s('o_unity'), 'unity', fmtList(c.unity.q, 6), s('c_unity')],
      [s('o_unityEuler'), 'unity-euler', c.unity.euler.map((d) => `${fmt(d, 4)}°`).join(listSeparator()), s('c_unityEuler')],
    ];
    const locks = [
      c.euler.lock < NEAR_LOCK ? h('p', { class: 'bad', 'data-value': 'lock-euler' }, `${state.order}: ${fill(s('lock'), { f: proper ? 'sin' : 'cos', d: fmt(c.euler.lock, 4) })}`) : null,
      c.ypr.lock < NEAR_LOCK ? h('p', { class: 'bad', 'data-value': 'lock-ypr' }, `${s('o_ypr')}: ${fill(s('lock'), { f: 'cos', d: fmt(c.ypr.lock, 4) })}`) : null,
    ];
    return h('div', {},
      ...locks,
      h('dl', { class: 'readout conversions' }, ...list.flatMap(([label, key, value, words]) => [
        h('dt', {}, label),
        h('dd', {}, h('span', { 'data-value': key }, value), h('br', {}), h('small', { class: 'convention' }, words)),
      ])));
  }

  function showSnippets(c: Conversions): void {
    replaceChildren(codeBox, ...snippets(c).map(({ id, text }) => {
      const copy = button(s('copy'), () => {
        void navigator.clipboard?.writeText(text).then(() => setText(copy, s('copied')), () => window.prompt(s('copy'), text));
      }, { class: 'small', 'aria-label': `${s('copy')}: ${s(`s_${id}` as 's_gltf')}` });
      return h('div', { class: 'snippet' }, h('span', {}, s(`s_${id}` as 's_gltf')), h('code', { 'data-copy': id }, text), copy);
    }));
  }

  /** Slides 13 and 17's formulas and the Euler product with the current numbers. */
  function showFormulas(c: Conversions): void {
    const [a, b, cc] = [...state.order];
    const deg = (v: number) => mn(angle(v));
    const e = c.euler.angles;
    const product = state.kind === 'intrinsic' ? `R = R_${a}({0})·R_${b}({1})·R_${cc}({2})` : `R = R_${cc}({2})·R_${b}({1})·R_${a}({0})`;
    replaceChildren(formulaBox,
      math(formula('q = (cos(θ/2), sin(θ/2)·u) = {0},  θ = {1}', quaternion(c.q, 6), deg(c.angle))),
      math(formula('q ≡ −q = {0}', quaternion(c.minus, 6))),
      math(formula('R = {0}', matrix3(c.matrix, 6))),
      math(formula(product, deg(e[0]!), deg(e[1]!), deg(e[2]!))),
      math(formula('R = R_y(θ_y)·R_x(θ_p)·R_z(θ_r),  (θ_y, θ_p, θ_r) = ({0}, {1}, {2})', deg(c.ypr.angles[0]!), deg(c.ypr.angles[1]!), deg(c.ypr.angles[2]!))));
  }

  function update(): void {
    let read: Read | null = null;
    try {
      read = readRotation(m, state);
      const n = read.note;
      setText(message, n === null ? '' : n.kind === 'normalised' ? fill(s('normalised'), { n: fmt(n.norm, 6) })
        : fill(s('nearest'), { o: fmt(n.orthogonality, 4), d: fmt(n.determinant, 4) }));
    } catch (e) {
      setText(message, e instanceof ReadError
        ? (e.code === 'count' ? fill(s('count'), { w: String(e.wanted), f: String(e.found) }) : e.code === 'zero' ? s('zero') : s('unreadable'))
        : `${errorText(e, ctx.page.lang)} ${s('unreadable')}`);
    }
    ctx.setUrlState(writeState(state));
    if (read) last = read;
    if (!last) return;
    const c = convert(m, last.q, state);
    replaceChildren(outputs, rows(c));
    showSnippets(c);
    showFormulas(c);
    const scene = new SceneBuilder().body({ rotation: c.q, scale: 1.3, axes: 1.4, up: 1 });
    void view.then((v) => v.setScene(scene.build()));
  }

  const input = h('textarea', { name: 'text', class: 'value', rows: 3, spellcheck: 'false' });
  input.value = state.text;
  input.addEventListener('input', () => { state.text = input.value; update(); });
  const from = select<Format>({ name: 'from', label: s('from'), value: state.from, options: FORMATS.map((f) => [f, s(`f_${f}`)] as const), onChange: (v) => { state.from = v; update(); } });
  const unit = select<Unit>({ name: 'unit', label: s('unit'), value: state.unit, options: [['deg', s('deg')], ['rad', s('rad')]], onChange: (v) => { state.unit = v; update(); } });
  const order = select<Order>({ name: 'order', label: s('order'), value: state.order, options: ORDERS.map((o) => [o, o] as const), onChange: (v) => { state.order = v; update(); } });
  const kind = select<Kind>({ name: 'kind', label: s('kind'), value: state.kind, options: [['intrinsic', s('intrinsic')], ['extrinsic', s('extrinsic')]], onChange: (v) => { state.kind = v; update(); } });
  const examples = EXAMPLES.map((e) => button(s(e.key), () => {
    Object.assign(state, { from: e.from, text: e.text, unit: e.unit });
    from.set(e.from); unit.set(e.unit); input.value = e.text;
    update();
  }, { class: 'small', name: `example-${e.key}` }));

  layout(ctx, L('demoConvert'), s('lead'), [
    fieldset(s('input'), from.element, h('label', { class: 'stack' }, s('value'), input), h('p', { class: 'caption' }, s('hint')), unit.element, order.element, kind.element, message),
    fieldset(s('examples'), h('div', { class: 'row wrap' }, ...examples)),
  ], [
    host,
    h('figure', {}, h('h2', {}, s('outputs')), outputs),
    h('figure', {}, h('h2', {}, s('formulas')), formulaBox),
    h('figure', {}, h('h2', {}, s('snippets')), codeBox),
  ]);
  update();
  await view;
}
