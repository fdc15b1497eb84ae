// MathML built with DOM calls (browsers render MathML Core natively: no font or script to download).
// Text only ever goes through textContent.

import { fmt } from './numbers';

const NS = 'http://www.w3.org/1998/Math/MathML';
export type M = Element;
type Arg = M | string | number;

function el(tag: string, ...children: Arg[]): M {
  const e = document.createElementNS(NS, tag);
  for (const c of children) e.append(typeof c === 'object' ? c : mn(c));
  return e;
}

function leaf(tag: string, text: string): M {
  const e = document.createElementNS(NS, tag);
  e.textContent = text;
  return e;
}

/** A number, with a real minus sign, to `digits` decimals (trailing zeros kept for alignment), with the
 * page's decimal separator. */
export function num(v: number, digits = 4): string {
  return fmt(v, digits);
}

export const mi = (t: string) => leaf('mi', t);
export const mo = (t: string) => leaf('mo', t);
/** A number element: a number to `digits` decimals (see [`num`]), or a text as given. */
export function mn(v: string | number, digits = 4): M {
  return leaf('mn', typeof v === 'number' ? num(v, digits) : v);
}

/** A number as a factor in a product, bracketed when negative, as on paper: `2·(−0,125)`. */
export function factor(v: number, digits = 4): M {
  return v < 0 ? paren(mn(v, digits)) : mn(v, digits);
}
export const row = (...c: Arg[]) => el('mrow', ...c);
export const frac = (a: Arg, b: Arg) => el('mfrac', a, b);
export const sub = (a: Arg, b: Arg) => el('msub', typeof a === 'string' ? mi(a) : a, typeof b === 'string' ? mn(b) : b);
export const sup = (a: Arg, b: Arg) => el('msup', typeof a === 'string' ? mi(a) : a, typeof b === 'string' ? mn(b) : b);
export const sqrt = (a: Arg) => el('msqrt', a);
/**
 * A bracket that keeps the height of the text: without a math font (a fresh machine has DejaVu only)
 * Chromium stretches `(` and `)` around fractions and scripts to twice the line's height.
 */
export function bracket(t: string): M {
  const e = mo(t);
  e.setAttribute('stretchy', 'false');
  return e;
}
export const paren = (...c: Arg[]) => row(bracket('('), ...c, bracket(')'));
/** A space of `width` (em) between two parts of a formula. */
export function mspace(width = 0.6): M {
  const e = document.createElementNS(NS, 'mspace');
  e.setAttribute('width', `${width}em`);
  return e;
}

/** A matrix in parentheses from rows of cells. */
export function matrix(rows: readonly (readonly Arg[])[]): M {
  const t = el('mtable', ...rows.map((r) => el('mtr', ...r.map((c) => el('mtd', c)))));
  // Brackets drawn by CSS (styles.css, mtable.matrix): stretchy parentheses need a math font that not
  // every system has, and a bracket that stays small beside a 3-row table misleads.
  t.setAttribute('class', 'matrix');
  return t;
}

/** A numeric 3×3 matrix from 9 numbers, row-major. */
export function matrix3(m: ArrayLike<number>, digits = 4): M {
  return matrix([0, 1, 2].map((r) => [0, 1, 2].map((c) => mn(num(m[3 * r + c] ?? NaN, digits)))));
}

/** The terms of w + x·i + y·j + z·k, each with its sign; terms with zero omitted (all zero: `0k`). */
function quaternionTerms(q: ArrayLike<number>, digits: number): M[][] {
  const terms: M[][] = [];
  const units = ['', 'i', 'j', 'k'];
  for (let k = 0; k < 4; k++) {
    const v = q[k] ?? 0;
    if (Math.abs(v) < 0.5 * 10 ** -digits && !(k === 3 && terms.length === 0)) continue;
    const term: M[] = [];
    if (terms.length) term.push(mo(v < 0 ? '−' : '+'));
    else if (v < 0) term.push(mo('−'));
    term.push(mn(num(Math.abs(v), digits)));
    if (units[k]) term.push(mi(units[k]!));
    terms.push(term);
  }
  return terms;
}

/** A quaternion w + x·i + y·j + z·k as one MathML row, terms with zero omitted. */
export function quaternion(q: ArrayLike<number>, digits = 4): M {
  return row(...quaternionTerms(q, digits).flat());
}

/**
 * A quaternion for running text and readouts: one inline `<math>` per term in a `span.terms`, so that
 * a narrow box wraps it between terms (`0.5000 + 0.5000i` / `+ 0.5000j + 0.5000k`).
 */
export function quaternionInline(q: ArrayLike<number>, digits = 4): HTMLElement {
  const span = document.createElement('span');
  span.className = 'terms';
  quaternionTerms(q, digits).forEach((term, i) => {
    if (i) {
      // The space before is the text's (a place to wrap); the sign keeps its binary-operator space after.
      term[0]?.setAttribute('lspace', '0');
      term[0]?.setAttribute('rspace', '0.2222em');
      span.append(' ');
    }
    span.append(el('math', ...term));
  });
  return span;
}

/**
 * `<math display="block">` in a `div.formula` of its own, which scrolls sideways when the formula is
 * wider than the space it has (MathML does not wrap lines).
 */
export function math(...c: Arg[]): HTMLElement {
  const m = el('math', ...c);
  m.setAttribute('display', 'block');
  const box = document.createElement('div');
  box.className = 'formula';
  box.append(m);
  return box;
}

/** Inline `<math>`. */
export function mathInline(...c: Arg[]): M {
  return el('math', ...c);
}

/** Names written upright, as one identifier: functions and operators of the slides. */
const FUNCTIONS = new Set(['sin', 'cos', 'arccos', 'slerp', 'lerp', 'nlerp', 'Tr', 'det', 'Rot', 'exp', 'fBm', 'clamp', 'AGM']);

/** Combining accents a formula may put on a letter (`θ̇`, `θ̈`: time derivatives), and the spacing mark each is drawn with. */
const ACCENTS: Readonly<Record<string, string>> = { '\u0307': '˙', '\u0308': '¨', '\u0302': 'ˆ', '\u0303': '˜', '\u0304': '¯' };

/** One letter of a formula, italic, under its combining accents (`θ̈` → `<mover accent>θ ¨</mover>`). */
function letter(cluster: string): M {
  const [base = '', ...marks] = [...cluster];
  let e = mi(base);
  for (const mark of marks) {
    const accent = mo(ACCENTS[mark] ?? mark);
    accent.setAttribute('stretchy', 'false');
    e = el('mover', e, accent);
    e.setAttribute('accent', 'true');
  }
  return e;
}

/**
 * A formula written in a compact linear notation, as MathML: single letters are variables (italic), known
 * names (`sin`, `cos`, `arccos`, `slerp`, `Tr`) upright, a letter with combining accents (`θ̇`, `θ̈`) under
 * them, digits numbers, `x_i` / `x_{ij}` subscripts,
 * `x^2` / `(…)^{−1}` superscripts (on the thing just before), everything else an operator (`+ − · = ( ) ‖ ∘`).
 * Pieces of MathML can be spliced in with `{0}`, `{1}`, … from `parts` (numbers, matrices); a piece used twice
 * appears twice (a copy). Text only: nothing becomes markup.
 */
export function formula(src: string, ...parts: M[]): M {
  const out: M[] = [];
  const used = new Set<number>();
  // An element can be in one place only: a second `{i}` gets a copy instead of moving the first away.
  const piece = (i: number): M => {
    const p = parts[i];
    if (!p) return mo('?');
    if (!used.has(i)) { used.add(i); return p; }
    return p.cloneNode(true) as M;
  };
  const TOKEN = /(\s{2,})|\s|\{(\d+)\}|((?:\p{L}\p{M}*)+)|(\d+(?:[.,]\d+)?)|([_^])(\{[^}]*\}|[\p{L}\p{N}−*-]+)|(.)/gu;
  for (const m of src.matchAll(TOKEN)) {
    const [, gap, part, word, number, script, scriptBody, op] = m;
    if (gap !== undefined) out.push(mspace(1));
    else if (part !== undefined) out.push(piece(Number(part)));
    else if (word !== undefined) {
      // Decomposed, so that a letter with a precomposed accent (ė, U+0117) is drawn as e under ˙ like θ̇.
      const w = word.normalize('NFD');
      const letters = w.match(/\p{L}\p{M}*/gu) ?? [];
      if (FUNCTIONS.has(w) || [...w].length === 1) out.push(mi(w));
      else for (const l of letters) out.push(letter(l));
    } else if (number !== undefined) out.push(mn(number));
    else if (script !== undefined) {
      const base = out.pop() ?? mi('');
      const body = scriptBody!.replace(/^\{|\}$/g, '');
      const inner = /^\p{N}+$/u.test(body) ? mn(body) : row(...[...body].map((c) => (/\p{L}/u.test(c) ? mi(c) : /\p{N}/u.test(c) ? mn(c) : mo(c))));
      // A superscript on a subscripted letter (q_0^2) is one msubsup, so the two stack over each other.
      if (script === '^' && base.tagName === 'msub') out.push(el('msubsup', base.children[0]!, base.children[1]!, inner));
      else out.push(script === '_' ? el('msub', base, inner) : el('msup', base, inner));
    } else if (op !== undefined) out.push('(){}'.includes(op) ? bracket(op) : mo(op));
  }
  return row(...out);
}
