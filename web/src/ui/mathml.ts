// MathML built with DOM calls (browsers render MathML Core natively: no font or script to download).
// Text only ever goes through textContent.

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

/** A number, with a real minus sign, to `digits` decimals (trailing zeros kept for alignment). */
export function num(v: number, digits = 4): string {
  const s = (Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits);
  return s.replace('-', '−');
}

export const mi = (t: string) => leaf('mi', t);
export const mo = (t: string) => leaf('mo', t);
export function mn(v: string | number): M {
  return leaf('mn', typeof v === 'number' ? num(v) : v);
}
export const row = (...c: Arg[]) => el('mrow', ...c);
export const frac = (a: Arg, b: Arg) => el('mfrac', a, b);
export const sub = (a: Arg, b: Arg) => el('msub', typeof a === 'string' ? mi(a) : a, typeof b === 'string' ? mn(b) : b);
export const sup = (a: Arg, b: Arg) => el('msup', typeof a === 'string' ? mi(a) : a, typeof b === 'string' ? mn(b) : b);
export const sqrt = (a: Arg) => el('msqrt', a);
export const paren = (...c: Arg[]) => row(mo('('), ...c, mo(')'));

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

/** A quaternion w + x·i + y·j + z·k, terms with zero omitted. */
export function quaternion(q: ArrayLike<number>, digits = 4): M {
  const parts: Arg[] = [];
  const units = ['', 'i', 'j', 'k'];
  for (let k = 0; k < 4; k++) {
    const v = q[k] ?? 0;
    if (Math.abs(v) < 0.5 * 10 ** -digits && !(k === 3 && parts.length === 0)) continue;
    const sign = v < 0 ? '−' : '+';
    if (parts.length) parts.push(mo(sign));
    else if (v < 0) parts.push(mo('−'));
    parts.push(mn(num(Math.abs(v), digits)));
    if (units[k]) parts.push(mi(units[k]!));
  }
  return row(...parts);
}

/** `<math display="block">`. */
export function math(...c: Arg[]): M {
  const m = el('math', ...c);
  m.setAttribute('display', 'block');
  return m;
}

/** Inline `<math>`. */
export function mathInline(...c: Arg[]): M {
  return el('math', ...c);
}
