// The quaternion demo's data: the quaternions of slide 15 (q_α, q_β, q_γ and the units) and its
// exercises, in the slide's order; reading a typed answer, and writing an exact value as the slide does.

import { parseExpression } from '../../ui/expr';

import { exactForm } from '../../ui/numbers';

export { exactForm };

const R = Math.SQRT1_2;

/** The presets of the calculator: slide 15's q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2, and 1, i, j, k. */
export const PRESETS: Record<string, number[]> = {
  'q_α': [R, 0, R, 0], 'q_β': [R, 0, 0, R], 'q_γ': [2, 0, 0, 0], '1': [1, 0, 0, 0], i: [0, 1, 0, 0], j: [0, 0, 1, 0], k: [0, 0, 0, 1],
};

export type Op = 'add' | 'sub' | 'mul' | 'conj' | 'norm' | 'inv';

/** The exercises of slide 15, in its order: an operation and the preset(s) it takes. */
export const EXERCISES: [Op, string, string?][] = [
  ['add', 'q_α', 'q_β'], ['sub', 'q_α', 'q_β'], ['add', 'q_α', 'q_γ'], ['sub', 'q_α', 'q_γ'],
  ['mul', 'q_α', 'q_β'], ['mul', 'q_β', 'q_α'], ['mul', 'q_α', 'q_γ'], ['mul', 'q_γ', 'q_α'],
  ['conj', 'q_α'], ['conj', 'q_β'], ['conj', 'q_γ'], ['norm', 'q_α'], ['norm', 'q_β'], ['norm', 'q_γ'],
  ['inv', 'q_α'], ['inv', 'q_β'], ['inv', 'q_γ'],
];

/**
 * The numbers of a typed answer. Separated by semicolons (`0,5; 0,5`, the Polish way, where the comma is
 * the decimal separator), or by a comma and a space, or by spaces (`0.5, 0.5`, `0.5 0.5`); each may be an
 * expression (`√2/2`, `sqrt(2)/2`, `1/2`, `−1`). Throws an Error naming the part it cannot read.
 */
export function parseAnswer(text: string): number[] {
  const parts = text.includes(';') ? text.split(';') : text.trim().split(/,\s+|\s+/);
  return parts.map((t) => t.trim()).filter((t) => t !== '').map(parseExpression);
}

/**
 * `q₀ + q₁i + q₂j + q₃k` written exactly (`√2/2 + √2/2j`) when every component is one of the slides' exact
 * values and at least one is not a whole number; else null (the decimals say it all).
 */
export function quaternionExact(q: ArrayLike<number>): string | null {
  const forms = Array.from(q, (v) => exactForm(v));
  if (forms.some((f) => f === null) || forms.every((f) => !f!.includes('/') && !f!.includes('√'))) return null;
  const terms = forms.flatMap((f, k) => (f === '0' ? [] : [{ f: f!, unit: ['', 'i', 'j', 'k'][k]! }]));
  if (terms.length === 0) return '0';
  return terms.map(({ f, unit }, i) => {
    const neg = f.startsWith('−');
    const body = neg ? f.slice(1) : f;
    const sign = i === 0 ? (neg ? '−' : '') : neg ? ' − ' : ' + ';
    return `${sign}${body}${unit}`;
  }).join('');
}
