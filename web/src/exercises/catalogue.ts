// The exercises, two or more per demo, built from the slides' own examples: each names its slide, draws its
// numbers from stated ranges, sets its demo to the question's state and takes its truth from the math API.

import { list, url } from './url';
import type { MathApi } from '../app/runtime';
import { DEG } from '../app/units';
import { fmtShort } from '../ui/numbers';
import { BODY_EXERCISES } from './catalogue-bodies';
import type { Exercise, Params } from './types';

const deg = (v: ArrayLike<number>) => Array.from(v, (x) => x / DEG);
/** Slide 15's q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2. */
const R = Math.SQRT1_2;
const SLIDE15: Record<string, number[]> = { 'q_α': [R, 0, R, 0], 'q_β': [R, 0, 0, R], 'q_γ': [2, 0, 0, 0] };
const PAIRS: [string, string][] = [['q_α', 'q_β'], ['q_β', 'q_α'], ['q_α', 'q_γ'], ['q_γ', 'q_α']];
const AXES = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const AXIS_NAMES = ['x', 'y', 'z'];
/** Unit quaternions for the sphere's commuting question: i, j, k and the 90° turns about x, y, z. */
const UNITS = [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [R, R, 0, 0], [R, 0, R, 0], [R, 0, 0, R]];
const UNIT_NAMES = ['i', 'j', 'k', '(1 + i)/√2', '(1 + j)/√2', '(1 + k)/√2'];

/** α as the slide writes its own, 1/3, and any other as the page writes numbers. */
const thirdOr = (v: number) => (Math.abs(v - 1 / 3) < 1e-12 ? '1/3' : fmtShort(v, 4));

/** The four triples of the twins question: the true other triple and three that are not the same pose. */
function twinOptions(m: MathApi, p: Params): number[][] {
  const w = (a: number) => m.wrapAngle(a * DEG) / DEG;
  const { y, pt, r } = p as { y: number; pt: number; r: number };
  return [
    deg(m.equivalentYpr(y * DEG, pt * DEG, r * DEG)),
    [w(y + 180), w(pt + 180), r],
    [w(-y), w(180 - pt), w(r + 180)],
    [w(y + 180), -pt, w(r + 180)],
  ];
}
const tripleText = (t: readonly number[]) => `(${t.map((v) => `${Number(v.toFixed(2))}°`).join(', ')})`;

const LECTURE_EXERCISES: readonly Exercise[] = [
  {
    id: 'basis', demo: 'hermite', slide: '5',
    title: { pl: 'Baza Hermite’a w punkcie u', en: 'The Hermite basis at u' },
    prompt: { pl: 'Ile wynoszą H₀(u), H₁(u), H₂(u), H₃(u) dla u = {u}? Podaj cztery liczby.', en: 'What are H₀(u), H₁(u), H₂(u), H₃(u) at u = {u}? Give four numbers.' },
    ranges: { u: { min: 0.1, max: 0.9, step: 0.05 } }, defaults: { u: 0.25 },
    answer: { kind: 'vector', n: 4, tolerance: 0.005 },
    setup: (_m, p) => ({ gu: url(p.u!) }),
    truth: (m, p) => Array.from(m.hermiteBasis(p.u!)),
  },
  {
    id: 'value', demo: 'hermite', slide: '4–5',
    title: { pl: 'Punkt krzywej Hermite’a', en: 'A point of a Hermite curve' },
    prompt: {
      pl: 'Krzywa q(u) = x₀H₀(u) + v₀H₁(u) + v₁H₂(u) + x₁H₃(u) z x₀ = {x0}, v₀ = {v0}, v₁ = {v1}, x₁ = {x1}. Ile wynosi q(u) dla u = {u}?',
      en: 'The curve q(u) = x₀H₀(u) + v₀H₁(u) + v₁H₂(u) + x₁H₃(u) with x₀ = {x0}, v₀ = {v0}, v₁ = {v1}, x₁ = {x1}. What is q(u) at u = {u}?',
    },
    ranges: { x0: { min: -2, max: 2, step: 0.5 }, v0: { min: -3, max: 3, step: 0.5 }, v1: { min: -3, max: 3, step: 0.5 }, x1: { min: -2, max: 2, step: 0.5 }, u: { min: 0.1, max: 0.9, step: 0.1 } },
    defaults: { x0: 0, v0: 4, v1: -2, x1: 1, u: 0.5 },
    answer: { kind: 'number', tolerance: 0.005 },
    setup: (_m, p) => ({ gen: list([p.x0!, p.v0!, p.v1!, p.x1!]), gu: url(p.u!) }),
    truth: (m, p) => [m.hermite(p.x0!, p.v0!, p.v1!, p.x1!, p.u!) as number],
  },
  {
    id: 'filter', demo: 'follow', slide: '6',
    title: { pl: 'Kamera po n klatkach filtru', en: 'The camera after n frames of the filter' },
    prompt: {
      pl: 'Filtr ze slajdu 6: cᵢ₊₁ = (1 − α)cᵢ + αTᵢ₊₁. Kamera startuje w c₀ = 0, cel stoi w T = 1, α = {alpha}. Gdzie jest kamera po n = {n} klatkach?',
      en: 'Slide 6’s filter: cᵢ₊₁ = (1 − α)cᵢ + αTᵢ₊₁. The camera starts at c₀ = 0, the target stands at T = 1, α = {alpha}. Where is the camera after n = {n} frames?',
    },
    ranges: { n: { min: 1, max: 10, step: 1 }, alpha: { min: 0.1, max: 0.5, step: 0.05 } }, defaults: { n: 3, alpha: 0.3 },
    answer: { kind: 'number', tolerance: 0.002 },
    setup: (_m, p) => ({ path: 'stop', alpha: url(p.alpha!) }),
    truth: (m, p) => { const c = m.followSimulate([0], new Array<number>(p.n!).fill(1), p.alpha!, false); return [c[c.length - 1]!]; },
  },
  {
    id: 'tau', demo: 'follow', slide: '6',
    title: { pl: 'α ze stałej czasowej', en: 'α from a time constant' },
    prompt: {
      pl: 'To samo wygładzenie przy każdej liczbie klatek: α = 1 − e^(−Δt/τ). Ile wynosi α dla τ = {tau} s przy {fps} klatkach na sekundę?',
      en: 'The same smoothing at every frame rate: α = 1 − e^(−Δt/τ). What is α for τ = {tau} s at {fps} frames a second?',
    },
    ranges: { tau: { min: 0.1, max: 1, step: 0.05 }, fps: { values: [30, 60, 120] } }, defaults: { tau: 0.25, fps: 60 },
    answer: { kind: 'number', tolerance: 0.0005 },
    setup: (_m, p) => ({ fps: String(p.fps), tau: '1' }),
    truth: (m, p) => [m.alphaFromTimeConstant(p.tau!, 1 / p.fps!)],
  },
  {
    id: 'det', demo: 'orientation', slide: '9',
    title: { pl: 'Wyznacznik średniej dwóch obrotów', en: 'The determinant of an average of two rotations' },
    prompt: {
      pl: 'Slajd 9: A to odchylenie o 90°, B przechylenie o 90°. Ile wynosi det((A + B)/2)? (Obrót ma wyznacznik 1.)',
      en: 'Slide 9: A is a yaw by 90°, B a roll by 90°. What is det((A + B)/2)? (A rotation has determinant 1.)',
    },
    ranges: {}, defaults: {},
    answer: { kind: 'number', tolerance: 0.005 },
    setup: () => ({ part: 'avg' }),
    truth: (m) => [m.mat3Determinant(m.mat3Average(m.yprToMat3(90 * DEG, 0, 0), m.yprToMat3(0, 0, 90 * DEG)))],
  },
  {
    id: 'column', demo: 'orientation', slide: '9',
    title: { pl: 'Długość kolumny średniej', en: 'A column of the average' },
    prompt: {
      pl: 'Ta sama średnia (A + B)/2 odchylenia i przechylenia o 90°: jaką długość ma jej pierwsza kolumna? (W macierzy obrotu każda ma długość 1.)',
      en: 'The same average (A + B)/2 of a 90° yaw and a 90° roll: how long is its first column? (In a rotation matrix each is 1 long.)',
    },
    ranges: {}, defaults: {},
    answer: { kind: 'number', tolerance: 0.005 },
    setup: () => ({ part: 'avg' }),
    truth: (m) => [m.mat3Defect(m.mat3Average(m.yprToMat3(90 * DEG, 0, 0), m.yprToMat3(0, 0, 90 * DEG))).columnLengths[0]!],
  },
  {
    id: 'entry', demo: 'ypr', slide: '11',
    title: { pl: 'Wyraz macierzy R', en: 'An entry of the matrix R' },
    prompt: {
      pl: 'R = R_y(θy)·R_x(θp)·R_z(θr) dla (θy, θp, θr) = ({y}°, {pt}°, {r}°). Ile wynosi wyraz m₁₃ (wiersz 1, kolumna 3)?',
      en: 'R = R_y(θy)·R_x(θp)·R_z(θr) for (θy, θp, θr) = ({y}°, {pt}°, {r}°). What is the entry m₁₃ (row 1, column 3)?',
    },
    ranges: { y: { min: -180, max: 180, step: 15 }, pt: { min: -75, max: 75, step: 15 }, r: { min: -180, max: 180, step: 15 } },
    defaults: { y: 40, pt: -25, r: 30 },
    answer: { kind: 'number', tolerance: 0.005 },
    setup: (_m, p) => ({ ypr: list([p.y!, p.pt!, p.r!]) }),
    truth: (m, p) => [m.yprToMat3(p.y! * DEG, p.pt! * DEG, p.r! * DEG)[2]!],
  },
  {
    id: 'aviation', demo: 'ypr', slide: '10',
    title: { pl: 'Ten sam obrót w konwencji lotniczej', en: 'The same rotation in aviation’s convention' },
    prompt: {
      pl: 'Odchylenie, pochylenie, przechylenie z wykładu: ({y}°, {pt}°, {r}°). Ile wynoszą ψ, θ, φ w konwencji lotniczej z podpisu slajdu 10 (ψ w prawo, θ nosem w górę, φ prawym skrzydłem w dół)?',
      en: 'The lecture’s yaw, pitch, roll: ({y}°, {pt}°, {r}°). What are ψ, θ, φ in the aviation convention of slide 10’s caption (ψ to the right, θ nose up, φ right wing down)?',
    },
    ranges: { y: { min: -180, max: 180, step: 15 }, pt: { min: -75, max: 75, step: 15 }, r: { min: -180, max: 180, step: 15 } },
    defaults: { y: 40, pt: -25, r: 30 },
    answer: { kind: 'angles', n: 3, tolerance: 0.5 },
    setup: (_m, p) => ({ ypr: list([p.y!, p.pt!, p.r!]) }),
    truth: (m, p) => deg(m.yprToAviation(p.y! * DEG, p.pt! * DEG, p.r! * DEG)),
  },
  {
    id: 'wrap', demo: 'euler-troubles', slide: '12',
    title: { pl: 'W połowie drogi przez ±180°', en: 'Halfway across ±180°' },
    prompt: {
      pl: 'Kąt przechodzi z {a}° do {b}° najkrótszą drogą. Ile wynosi w połowie (α = 0,5)? (Naiwna średnia to ({a}° + {b}°)/2.)',
      en: 'An angle goes from {a}° to {b}° the short way. What is it halfway (α = 0.5)? (The naive average is ({a}° + {b}°)/2.)',
    },
    ranges: { a: { min: 120, max: 175, step: 5 }, b: { min: -175, max: -120, step: 5 } }, defaults: { a: 170, b: -170 },
    answer: { kind: 'angles', n: 1, tolerance: 0.5 },
    setup: (_m, p) => ({ part: 'wrap', wrap: list([p.a!, p.b!]), t: '0.5' }),
    truth: (m, p) => [m.lerpAngleShortest(p.a! * DEG, p.b! * DEG, 0.5) / DEG],
  },
  {
    id: 'twins', demo: 'euler-troubles', slide: '12',
    title: { pl: 'Dwie trójki, jedna orientacja', en: 'Two triples, one orientation' },
    prompt: {
      pl: 'Która trójka (odchylenie, pochylenie, przechylenie) daje tę samą orientację co ({y}°, {pt}°, {r}°)?',
      en: 'Which triple (yaw, pitch, roll) gives the same orientation as ({y}°, {pt}°, {r}°)?',
    },
    ranges: { y: { min: -150, max: 150, step: 10 }, pt: { min: -70, max: 70, step: 10 }, r: { min: -150, max: 150, step: 10 } },
    defaults: { y: 30, pt: 40, r: -20 },
    answer: { kind: 'choice', options: (m, p) => twinChoices(m, p) },
    setup: (_m, p) => ({ part: 'twins', twin: list([p.y!, p.pt!, p.r!]) }),
    truth: (m, p) => {
      const q = m.yprToQuat(p.y! * DEG, p.pt! * DEG, p.r! * DEG);
      const i = twinOptions(m, p).findIndex((t) => m.rotationAngleBetween(m.yprToQuat(t[0]! * DEG, t[1]! * DEG, t[2]! * DEG), q) < 1e-9);
      return String(i);
    },
  },
  {
    id: 'product', demo: 'quaternions', slide: '15',
    title: { pl: 'Iloczyn kwaternionów ze slajdu 15', en: 'A product of slide 15' },
    prompt: {
      pl: 'Slajd 15: q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2. Ile wynosi {pair}? Podaj (q₀, q₁, q₂, q₃).',
      en: 'Slide 15: q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2. What is {pair}? Give (q₀, q₁, q₂, q₃).',
    },
    ranges: { pair: { values: [0, 1, 2, 3] } }, defaults: { pair: 0 },
    answer: { kind: 'quaternion', sign: 'exact', tolerance: 0.002 },
    show: { pair: (v) => PAIRS[v]!.join(' · ') },
    setup: (_m, p) => { const [a, b] = PAIRS[p.pair!]!; return { a: list(SLIDE15[a]!), b: list(SLIDE15[b]!) }; },
    truth: (m, p) => { const [a, b] = PAIRS[p.pair!]!; return Array.from(m.quatMul(SLIDE15[a]!, SLIDE15[b]!)); },
  },
  {
    id: 'rotate', demo: 'quaternions', slide: '16',
    title: { pl: 'Obrót wektora: q·v·q⁻¹', en: 'Turning a vector: q·v·q⁻¹' },
    prompt: {
      pl: 'q to obrót o {angle}° wokół osi {axis}, v = (1,4; 0,2; 0,4). Ile wynosi q·v·q⁻¹? Podaj trzy liczby.',
      en: 'q is the turn by {angle}° about the {axis} axis, v = (1.4, 0.2, 0.4). What is q·v·q⁻¹? Give three numbers.',
    },
    ranges: { angle: { min: 30, max: 330, step: 30 }, axis: { values: [0, 1, 2] } }, defaults: { angle: 90, axis: 1 },
    answer: { kind: 'vector', n: 3, tolerance: 0.005 },
    show: { axis: (v) => AXIS_NAMES[v]! },
    setup: (_m, p) => ({ axis: list(AXES[p.axis!]!), angle: url(p.angle!) }),
    truth: (m, p) => Array.from(m.quatRotate(m.quatFromAxisAngle(AXES[p.axis!]!, p.angle! * DEG), [1.4, 0.2, 0.4])),
  },
  {
    id: 'trace', demo: 'quat-matrix', slide: '17',
    title: { pl: 'Ślad macierzy obrotu', en: 'The trace of a rotation matrix' },
    prompt: {
      pl: 'Obrót o {angle}° wokół dowolnej osi. Ile wynosi ślad Tr R = m₁₁ + m₂₂ + m₃₃ jego macierzy? (Slajd 17: ślad wyznacza q₀.)',
      en: 'A turn by {angle}° about any axis. What is the trace Tr R = m₁₁ + m₂₂ + m₃₃ of its matrix? (Slide 17: the trace gives q₀.)',
    },
    ranges: { angle: { min: 10, max: 350, step: 10 }, az: { min: -180, max: 180, step: 15 }, el: { min: -60, max: 60, step: 15 } },
    defaults: { angle: 120, az: 35, el: 20 },
    answer: { kind: 'number', tolerance: 0.005 },
    setup: (_m, p) => ({ axis: list([p.az!, p.el!]), angle: url(p.angle!) }),
    truth: (m, p) => { const r = m.quatToMat3(m.quatFromAxisAngle([1, 0, 0], p.angle! * DEG)); return [r[0]! + r[4]! + r[8]!]; },
  },
  {
    id: 'q', demo: 'quat-matrix', slide: '17',
    title: { pl: 'Kwaternion obrotu wokół osi x', en: 'The quaternion of a turn about x' },
    prompt: {
      pl: 'Macierz R to obrót o {angle}° wokół osi x. Jaki kwaternion (q₀, q₁, q₂, q₃) ma ten obrót? (q i −q to ten sam obrót: oba są dobrą odpowiedzią.)',
      en: 'The matrix R is the turn by {angle}° about the x axis. Which quaternion (q₀, q₁, q₂, q₃) is this rotation? (q and −q are the same rotation: both are right.)',
    },
    ranges: { angle: { min: 10, max: 350, step: 10 } }, defaults: { angle: 120 },
    answer: { kind: 'quaternion', sign: 'rotation', tolerance: 0.002 },
    setup: (_m, p) => ({ axis: '90,0', angle: url(p.angle!) }),
    truth: (m, p) => Array.from(m.mat3ToQuat(m.quatToMat3(m.quatFromAxisAngle([1, 0, 0], p.angle! * DEG)))),
  },
  {
    id: 'third', demo: 'slerp', slide: '18',
    title: { pl: 'slerp od 1 do i', en: 'slerp from 1 to i' },
    prompt: {
      pl: 'Slajd 18: slerp(1, i, α) dla α = {t}. Podaj (q₀, q₁, q₂, q₃). (Kąt w ℝ⁴ między 1 a i to φ = 90°.)',
      en: 'Slide 18: slerp(1, i, α) at α = {t}. Give (q₀, q₁, q₂, q₃). (The angle in ℝ⁴ between 1 and i is φ = 90°.)',
    },
    ranges: { t: { min: 0.1, max: 0.9, step: 0.05 } }, defaults: { t: 1 / 3 },
    answer: { kind: 'quaternion', sign: 'exact', tolerance: 0.002 },
    show: { t: thirdOr },
    setup: (m, p) => ({ q0: '0,0,0', q1: list(deg(m.quatToYpr([0, 1, 0, 0]))), t: url(p.t!), way: 'slide' }),
    truth: (m, p) => Array.from(m.slerp([1, 0, 0, 0], [0, 1, 0, 0], p.t!)),
  },
  {
    id: 'way', demo: 'slerp', slide: '18',
    title: { pl: 'Którędy pójdzie slerp?', en: 'Which way will slerp go?' },
    prompt: {
      pl: 'q₁ i q₂ to kwaterniony kątów ({y1}°, 0°, 0°) i ({y2}°, {p2}°, 0°) z yprToQuat. Najkrótsza droga slerp idzie do q₂ czy do −q₂?',
      en: 'q₁ and q₂ are the quaternions of the angles ({y1}°, 0°, 0°) and ({y2}°, {p2}°, 0°) by yprToQuat. Does slerp’s shortest way go to q₂ or to −q₂?',
    },
    ranges: { y1: { min: -150, max: 150, step: 30 }, y2: { min: -180, max: 180, step: 30 }, p2: { min: -60, max: 60, step: 30 } },
    defaults: { y1: -30, y2: 170, p2: 30 },
    answer: { kind: 'choice', options: (_m, _p, lang) => [{ id: 'q2', label: lang === 'pl' ? 'do q₂ (q₁·q₂ ≥ 0)' : 'to q₂ (q₁·q₂ ≥ 0)' }, { id: '-q2', label: lang === 'pl' ? 'do −q₂ (q₁·q₂ < 0)' : 'to −q₂ (q₁·q₂ < 0)' }] },
    setup: (_m, p) => ({ q0: list([p.y1!, 0, 0]), q1: list([p.y2!, p.p2!, 0]), way: 'short' }),
    truth: (m, p) => (m.quatDot(m.yprToQuat(p.y1! * DEG, 0, 0), m.yprToQuat(p.y2! * DEG, p.p2! * DEG, 0)) < 0 ? '-q2' : 'q2'),
  },
  {
    id: 'image', demo: 'quaternion-sphere', slide: '18',
    title: { pl: 'Gdzie leży slerp na rysunku?', en: 'Where does slerp land in the picture?' },
    prompt: {
      pl: 'Rzut stereograficzny z −1: σ(w, v) = v/(1 + w). Gdzie w ℝ³ leży q = slerp(1, i, α) dla α = {t}? Podaj trzy liczby.',
      en: 'Stereographic projection from −1: σ(w, v) = v/(1 + w). Where in ℝ³ is q = slerp(1, i, α) for α = {t}? Give three numbers.',
    },
    ranges: { t: { min: 0.1, max: 0.9, step: 0.05 } }, defaults: { t: 1 / 3 },
    answer: { kind: 'vector', n: 3, tolerance: 0.005 },
    show: { t: thirdOr },
    setup: (_m, p) => ({ q1: '1,0,0,0', q2: '0,1,0,0', t: url(p.t!), pole: '-1' }),
    truth: (m, p) => Array.from(m.stereographic(m.slerp([1, 0, 0, 0], [0, 1, 0, 0], p.t!), [-1, 0, 0, 0])!),
  },
  {
    id: 'commute', demo: 'quaternion-sphere', slide: '14',
    title: { pl: 'Czy p·q = q·p?', en: 'Is p·q = q·p?' },
    prompt: {
      pl: 'p = {p}, q = {q}. Czy p·q i q·p to ten sam punkt sfery?',
      en: 'p = {p}, q = {q}. Are p·q and q·p the same point of the sphere?',
    },
    ranges: { p: { values: [0, 1, 2, 3, 4, 5] }, q: { values: [0, 1, 2, 3, 4, 5] } }, defaults: { p: 4, q: 3 },
    answer: { kind: 'choice', options: (_m, _p, lang) => [{ id: 'yes', label: lang === 'pl' ? 'tak, p·q = q·p' : 'yes, p·q = q·p' }, { id: 'no', label: lang === 'pl' ? 'nie, p·q ≠ q·p' : 'no, p·q ≠ q·p' }] },
    show: { p: (v) => UNIT_NAMES[v]!, q: (v) => UNIT_NAMES[v]! },
    setup: (_m, p) => ({ q1: list(UNITS[p.q!]!), q2: list(UNITS[p.q!]!), t: '0', p: list(UNITS[p.p!]!), side: 'left', pole: '-k' }),
    truth: (m, p) => (m.quatNorm(m.quatSub(m.quatMul(UNITS[p.p!]!, UNITS[p.q!]!), m.quatMul(UNITS[p.q!]!, UNITS[p.p!]!))) < 1e-12 ? 'yes' : 'no'),
  },
  {
    id: 'quat', demo: 'convert', slide: '13',
    title: { pl: 'Kwaternion trójki z wykładu', en: 'The quaternion of a lecture triple' },
    prompt: {
      pl: 'Jaki kwaternion (w, x, y, z) ma orientacja odchylenia {y}°, pochylenia {pt}°, przechylenia {r}° (R = R_y·R_x·R_z)? Znak dowolny: q i −q to ten sam obrót.',
      en: 'Which quaternion (w, x, y, z) is the orientation of yaw {y}°, pitch {pt}°, roll {r}° (R = R_y·R_x·R_z)? Either sign: q and −q are one rotation.',
    },
    ranges: { y: { min: -90, max: 90, step: 30 }, pt: { min: -60, max: 60, step: 30 }, r: { min: -90, max: 90, step: 30 } },
    defaults: { y: 30, pt: 0, r: 0 },
    answer: { kind: 'quaternion', sign: 'rotation', tolerance: 0.002 },
    setup: (_m, p) => ({ from: 'ypr', in: `${p.y}, ${p.pt}, ${p.r}` }),
    truth: (m, p) => Array.from(m.yprToQuat(p.y! * DEG, p.pt! * DEG, p.r! * DEG)),
  },
  {
    id: 'other', demo: 'convert', slide: '12',
    title: { pl: 'Druga trójka kątów ZXZ', en: 'The other ZXZ triple' },
    prompt: {
      pl: 'Kąty Eulera ZXZ (wewnętrzne) ({a}°, {b}°, {c}°). Jaka druga trójka ZXZ daje ten sam obrót (β w przedziale (−180°, 0°))?',
      en: 'ZXZ Euler angles (intrinsic) ({a}°, {b}°, {c}°). Which other ZXZ triple gives the same rotation (β in (−180°, 0°))?',
    },
    ranges: { a: { min: -150, max: 150, step: 30 }, b: { min: 20, max: 160, step: 20 }, c: { min: -150, max: 150, step: 30 } },
    defaults: { a: 30, b: 60, c: -45 },
    answer: { kind: 'angles', n: 3, tolerance: 0.5 },
    setup: (_m, p) => ({ from: 'euler', order: 'ZXZ', kind: 'intrinsic', in: `${p.a}, ${p.b}, ${p.c}` }),
    truth: (m, p) => deg(m.equivalentEuler('ZXZ', true, p.a! * DEG, p.b! * DEG, p.c! * DEG)),
  },
];


/** The quaternion demo's turn: about axis `axis` (x, y, z) by `angle` degrees. */
const turnOf = (m: MathApi, p: Params) => m.quatFromAxisAngle(AXES[p.axis!]!, p.angle! * DEG);
/** The quat-matrix demo's rotation: its axis from azimuth and elevation, as the demo turns +z to it. */
const axisOf = (m: MathApi, p: Params) => m.quatRotate(m.yprToQuat(p.az! * DEG, -p.el! * DEG, 0), [0, 0, 1]);
const matrixOf = (m: MathApi, p: Params) => m.quatToMat3(m.quatFromAxisAngle(axisOf(m, p), p.angle! * DEG));
const round4 = (v: number) => Number(v.toFixed(4));

/** Orientation questions: the student turns a ghost airplane; scored by the angle between the guess and the truth. */
const TURNS: readonly Exercise[] = [
  {
    id: 'turn', demo: 'quaternions', slide: '13, 16',
    title: { pl: 'Obróć samolot do kwaternionu', en: 'Turn the airplane to a quaternion' },
    prompt: {
      pl: 'q = ({q0}, {q1}, {q2}, {q3}). Obróć swój samolot do orientacji q (θ = 2·arccos q₀, oś u = (q₁, q₂, q₃)/sin(θ/2)).',
      en: 'q = ({q0}, {q1}, {q2}, {q3}). Turn your airplane to the orientation q (θ = 2·arccos q₀, axis u = (q₁, q₂, q₃)/sin(θ/2)).',
    },
    ranges: { angle: { min: 30, max: 330, step: 30 }, axis: { values: [0, 1, 2] } }, defaults: { angle: 90, axis: 1 },
    answer: { kind: 'orientation', tolerance: 10 },
    given: (m, p) => { const q = turnOf(m, p); return { q0: round4(q[0]!), q1: round4(q[1]!), q2: round4(q[2]!), q3: round4(q[3]!) }; },
    setup: (_m, p) => ({ axis: AXES[p.axis!]!.join(','), angle: String(p.angle) }),
    truth: (m, p) => Array.from(turnOf(m, p)),
  },
  {
    id: 'turn', demo: 'quat-matrix', slide: '17',
    title: { pl: 'Obróć samolot do macierzy', en: 'Turn the airplane to a matrix' },
    prompt: {
      pl: 'R = [{m11} {m12} {m13}; {m21} {m22} {m23}; {m31} {m32} {m33}] (wierszami). Jej kolumny to obrazy osi x, y, z. Obróć swój samolot do orientacji R.',
      en: 'R = [{m11} {m12} {m13}; {m21} {m22} {m23}; {m31} {m32} {m33}] (by rows). Its columns are the images of the x, y, z axes. Turn your airplane to the orientation R.',
    },
    ranges: { angle: { min: 30, max: 180, step: 30 }, az: { min: -180, max: 180, step: 45 }, el: { min: -45, max: 45, step: 45 } },
    defaults: { angle: 90, az: 90, el: 0 },
    answer: { kind: 'orientation', tolerance: 10 },
    given: (m, p) => {
      const r = matrixOf(m, p);
      return Object.fromEntries([0, 1, 2].flatMap((i) => [0, 1, 2].map((j) => [`m${i + 1}${j + 1}`, round4(r[3 * i + j]!)])));
    },
    setup: (_m, p) => ({ axis: `${p.az},${p.el}`, angle: String(p.angle) }),
    truth: (m, p) => Array.from(m.mat3ToQuat(matrixOf(m, p))),
  },
  {
    id: 'halfway', demo: 'slerp', slide: '18',
    title: { pl: 'Samolot w połowie slerp', en: 'The airplane halfway through slerp' },
    prompt: {
      pl: 'q₁: odchylenie {y1}°; q₂: odchylenie {y2}°, pochylenie {p2}° (przechylenia 0°). Obróć swój samolot do slerp(q₁, q₂, ½) po najkrótszym łuku.',
      en: 'q₁: yaw {y1}°; q₂: yaw {y2}°, pitch {p2}° (rolls 0°). Turn your airplane to slerp(q₁, q₂, ½) by the shortest arc.',
    },
    ranges: { y1: { min: -90, max: 90, step: 30 }, y2: { min: -150, max: 150, step: 30 }, p2: { min: -60, max: 60, step: 30 } },
    defaults: { y1: -30, y2: 120, p2: -30 },
    answer: { kind: 'orientation', tolerance: 10 },
    setup: (_m, p) => ({ q0: list([p.y1!, 0, 0]), q1: list([p.y2!, p.p2!, 0]), t: '0.5', way: 'short' }),
    truth: (m, p) => Array.from(m.slerpShortest(m.yprToQuat(p.y1! * DEG, 0, 0), m.yprToQuat(p.y2! * DEG, p.p2! * DEG, 0), 0.5)),
  },
  {
    id: 'aviation-turn', demo: 'ypr', slide: '10',
    title: { pl: 'Obróć samolot według kątów lotniczych', en: 'Turn the airplane by aviation’s angles' },
    prompt: {
      pl: 'Kąty lotnicze z podpisu slajdu 10: ψ = {psi}° (w prawo), θ = {theta}° (nosem w górę), φ = {phi}° (prawym skrzydłem w dół). Obróć swój samolot do tej orientacji suwakami odchylenia, pochylenia i przechylenia z wykładu.',
      en: 'Aviation’s angles from slide 10’s caption: ψ = {psi}° (to the right), θ = {theta}° (nose up), φ = {phi}° (right wing down). Turn your airplane to this orientation with the lecture’s yaw, pitch and roll sliders.',
    },
    ranges: { psi: { min: -90, max: 90, step: 30 }, theta: { min: -60, max: 60, step: 30 }, phi: { min: -90, max: 90, step: 30 } },
    defaults: { psi: 30, theta: 20, phi: -45 },
    answer: { kind: 'orientation', tolerance: 10 },
    setup: (m, p) => ({ ypr: list(deg(m.yprFromAviation(p.psi! * DEG, p.theta! * DEG, p.phi! * DEG))), aviation: '1' }),
    truth: (m, p) => { const y = m.yprFromAviation(p.psi! * DEG, p.theta! * DEG, p.phi! * DEG); return Array.from(m.yprToQuat(y[0]!, y[1]!, y[2]!)); },
  },
  {
    id: 'unity', demo: 'convert', slide: '10–11',
    title: { pl: 'Orientacja z Unity', en: 'An orientation from Unity' },
    prompt: {
      pl: 'W Unity (lewoskrętnym: x w prawo, y w górę, z do przodu) obiekt ma Quaternion.Euler({x}, {y}, {z}): najpierw z wokół z, potem x wokół x, potem y wokół y. Obróć nasz samolot (nos +z, góra +y, lewe skrzydło +x) do tej samej orientacji.',
      en: 'In Unity (left-handed: x right, y up, z forward) an object has Quaternion.Euler({x}, {y}, {z}): first z about z, then x about x, then y about y. Turn our airplane (nose +z, up +y, left wing +x) to the same orientation.',
    },
    ranges: { x: { min: -60, max: 60, step: 30 }, y: { min: -150, max: 150, step: 30 }, z: { min: -60, max: 60, step: 30 } },
    defaults: { x: 0, y: 90, z: 0 },
    answer: { kind: 'orientation', tolerance: 10 },
    setup: (_m, p) => ({ from: 'unity-euler', in: `${p.x}, ${p.y}, ${p.z}` }),
    truth: (m, p) => Array.from(m.quatMirror(m.eulerToQuat('YXZ', true, p.y! * DEG, p.x! * DEG, p.z! * DEG), 'x')),
  },
];

/** Questions answered by a point dragged on a plot. */
const POINTS: readonly Exercise[] = [
  {
    id: 'point', demo: 'hermite', slide: '4–5',
    title: { pl: 'Wskaż punkt krzywej Hermite’a', en: 'Point at a Hermite curve’s point' },
    prompt: {
      pl: 'Krzywa q(u) = x₀H₀(u) + v₀H₁(u) + v₁H₂(u) + x₁H₃(u) z x₀ = {x0}, v₀ = {v0}, v₁ = {v1}, x₁ = {x1}: wykres pokazuje jej końce i styczne. Przeciągnij punkt do (u, q(u)) dla u = {u}.',
      en: 'The curve q(u) = x₀H₀(u) + v₀H₁(u) + v₁H₂(u) + x₁H₃(u) with x₀ = {x0}, v₀ = {v0}, v₁ = {v1}, x₁ = {x1}: the plot shows its ends and tangents. Drag the point to (u, q(u)) at u = {u}.',
    },
    ranges: { x0: { min: -1, max: 1, step: 0.5 }, v0: { min: -3, max: 3, step: 1 }, v1: { min: -3, max: 3, step: 1 }, x1: { min: -1, max: 1, step: 0.5 }, u: { min: 0.2, max: 0.8, step: 0.1 } },
    defaults: { x0: 0, v0: 3, v1: -2, x1: 1, u: 0.5 },
    answer: {
      kind: 'point', tolerance: 0.05, start: [0.5, 0],
      plot: (_m, p) => ({
        x: [-0.1, 1.1], y: [-2, 2.5], xLabel: 'u', yLabel: 'q',
        series: [],
        markers: [{ x: 0, y: p.x0!, color: '#4a8cff', label: 'x₀' }, { x: 1, y: p.x1!, color: '#4a8cff', label: 'x₁' }],
        arrows: [{ x: 0, y: p.x0!, dx: 0.2, dy: 0.2 * p.v0!, color: '#46b45a', label: 'v₀' }, { x: 1, y: p.x1!, dx: -0.2, dy: -0.2 * p.v1!, color: '#46b45a', label: 'v₁' }],
      }),
    },
    setup: (_m, p) => ({ gen: list([p.x0!, p.v0!, p.v1!, p.x1!]), gu: url(p.u!) }),
    truth: (m, p) => [p.u!, m.hermite(p.x0!, p.v0!, p.v1!, p.x1!, p.u!) as number],
  },
  {
    id: 'chase', demo: 'follow', slide: '6',
    title: { pl: 'Gdzie będzie kamera?', en: 'Where will the camera be?' },
    prompt: {
      pl: 'Kamera startuje w (0, 0) i goni cel stojący w ({tx}, {tz}) filtrem ze slajdu 6 z α = {alpha}. Przeciągnij punkt tam, gdzie będzie po {n} klatkach.',
      en: 'The camera starts at (0, 0) and chases a target standing at ({tx}, {tz}) with slide 6’s filter, α = {alpha}. Drag the point to where it is after {n} frames.',
    },
    ranges: { tx: { min: 0.5, max: 2, step: 0.25 }, tz: { min: -1, max: 1, step: 0.25 }, alpha: { min: 0.2, max: 0.5, step: 0.05 }, n: { min: 1, max: 5, step: 1 } },
    defaults: { tx: 2, tz: 1, alpha: 0.3, n: 2 },
    answer: {
      kind: 'point', tolerance: 0.03, start: [0, 0],
      plot: (_m, p) => ({
        x: [-0.5, 2.5], y: [-1.5, 1.5], xLabel: 'x', yLabel: 'z', series: [],
        markers: [{ x: 0, y: 0, color: '#4a8cff', label: 'c₀' }, { x: p.tx!, y: p.tz!, color: '#e5534b', label: 'T' }],
      }),
    },
    setup: (_m, p) => ({ path: 'stop', alpha: url(p.alpha!) }),
    truth: (m, p) => {
      const c = m.followSimulate([0, 0], Array.from({ length: p.n! }, () => [p.tx!, p.tz!]).flat(), p.alpha!, false);
      return [c[c.length - 2]!, c[c.length - 1]!];
    },
  },
];

/** Every exercise: the lecture's demos first, then the demos of bodies. */
export const EXERCISES: readonly Exercise[] = [...LECTURE_EXERCISES, ...TURNS, ...POINTS, ...BODY_EXERCISES];

/** The twins question's options, in an order drawn from its parameters (the true one not always first). */
export function twinChoices(m: MathApi, p: Params): { id: string; label: string }[] {
  const options = twinOptions(m, p).map((t, i) => ({ id: String(i), label: tripleText(t) }));
  const shift = Math.abs(Math.round(p.y! + p.pt! + p.r!)) % options.length;
  return [...options.slice(shift), ...options.slice(0, shift)];
}

export function findExercise(demo: string, id: string): Exercise | undefined {
  return EXERCISES.find((e) => e.demo === demo && e.id === id);
}

export const ofDemo = (demo: string): Exercise[] => EXERCISES.filter((e) => e.demo === demo);
