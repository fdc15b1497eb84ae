// Reading a value typed or pasted by a student or a lecturer: a list of numbers as any tool writes it.

import { parseExpression } from './expr';

/** A value that could not be read: why, and (for a wrong count) how many numbers were found. */
export class ReadError extends Error {
  constructor(readonly code: 'unreadable' | 'count' | 'zero', readonly found = 0, readonly wanted = 0) {
    super(code === 'count' ? `expected ${wanted} numbers, found ${found}` : code);
  }
}

/** Drops the parentheses a token has without their partner (a list's own, split from it). */
function balance(token: string): string {
  let t = token;
  const depth = (s: string) => [...s].reduce((d, c) => d + (c === '(' ? 1 : c === ')' ? -1 : 0), 0);
  while (depth(t) > 0 && t.startsWith('(')) t = t.slice(1);
  while (depth(t) < 0 && t.endsWith(')')) t = t.slice(0, -1);
  return t;
}

/**
 * The numbers of a value as another tool writes it: a list (`[x, y, z, w]`, `0,5; 0,5`, one number a line), a
 * call (`new THREE.Quaternion(…)`, `quat.fromValues(…)`, `new Quaternion(0.1f, …)` from C#), labelled
 * fields (`x: 0.1`, `"rotation": […]`), with a decimal point or a decimal comma, fractions and √ as the
 * calculator reads them. Quoted words (an order such as `'YXZ'`) are returned apart. Throws `ReadError`.
 */
export function readValue(text: string, count: number): { numbers: number[]; quoted: string[] } {
  const quoted = [...text.matchAll(/'([^']*)'|"([^"]*)"/g)].map((m) => m[1] ?? m[2] ?? '');
  const bare = text
    .replace(/["']?[A-Za-z_][\w]*["']?\s*[:=](?!=)/g, ' ')
    .replace(/'[^']*'|"[^"]*"/g, ' ')
    .replace(/(?:\bnew\s+)?\b(?!sqrt\b)[A-Za-z_$][\w$.]*\s*\(/g, '(')
    .replace(/(\d)[fFdD]\b/g, '$1')
    .replace(/[[\]{}°]/g, ' ')
    // Spaces inside an expression (`1 / 2`, `1 + 2`) are not separators; a lone sign before a number is.
    .replace(/\s*([*/])\s*/g, '$1')
    .replace(/\s+([+\-−])\s+/g, '$1');
  const strategies = [/[,;\s]+/, /,\s+|;\s*|\s+/];
  let found = 0;
  for (const sep of strategies) {
    // A token with no digit is what a call left behind (`quat.create()` as fromEuler's out).
    const tokens = bare.split(sep).map(balance).filter((t) => /\d/.test(t));
    if (tokens.length !== count) { found = found || tokens.length; continue; }
    try {
      return { numbers: tokens.map(parseExpression), quoted };
    } catch { /* the next way of splitting */ }
  }
  if (found !== count && found !== 0) throw new ReadError('count', found, count);
  throw new ReadError('unreadable');
}
