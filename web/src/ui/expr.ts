// A tiny, safe arithmetic parser for typed answers: numbers, + − * /, parentheses, sqrt(…) or √…, and
// unary minus. No identifiers, no eval: anything else is a parse error.

export function parseExpression(text: string): number {
  const src = text.replace(/\s+/g, '').replace(/,/g, '.').replace(/−/g, '-').replace(/√/g, 'sqrt');
  let i = 0;
  const fail = (): never => {
    throw Object.assign(new Error(`cannot read “${text}”`), { code: 'unreadable', params: { text } });
  };
  const peek = () => src[i];
  function primary(): number {
    if (src.startsWith('sqrt', i)) {
      i += 4;
      return Math.sqrt(peek() === '(' ? group() : primary());
    }
    if (peek() === '(') return group();
    const m = /^\d*\.?\d+(e[+-]?\d+)?/i.exec(src.slice(i));
    if (!m) return fail();
    i += m[0].length;
    return Number(m[0]);
  }
  function group(): number {
    i++;
    const v = sum();
    if (peek() !== ')') fail();
    i++;
    return v;
  }
  function unary(): number {
    if (peek() === '-') { i++; return -unary(); }
    if (peek() === '+') { i++; return unary(); }
    return primary();
  }
  function product(): number {
    let v = unary();
    while (peek() === '*' || peek() === '/') {
      const op = src[i++];
      const r = unary();
      v = op === '*' ? v * r : v / r;
    }
    return v;
  }
  function sum(): number {
    let v = product();
    while (peek() === '+' || peek() === '-') {
      const op = src[i++];
      const r = product();
      v = op === '+' ? v + r : v - r;
    }
    return v;
  }
  if (src === '') fail();
  const v = sum();
  if (i !== src.length || !Number.isFinite(v)) fail();
  return v;
}
