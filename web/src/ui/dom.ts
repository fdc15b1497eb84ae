// Building DOM without markup strings: text always goes through textContent, so nothing from the URL
// or from a user can become HTML.

import { typeset } from './typography';

type Attrs = Record<string, string | number | boolean | undefined>;
type Child = Node | string | null | undefined | false;

/** `<tag attrs…>children…</tag>`; `class` and `data-*` are plain attributes, strings become text nodes. */
export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    el.setAttribute(k, v === true ? '' : String(v));
  }
  append(el, ...children);
  return el;
}

export function append(el: Element, ...children: Child[]): void {
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    if (typeof c === 'string') el.append(...withSubscripts(c));
    else el.append(c);
  }
}

/** `x_i`, `M_R`, `q_α`, `R_{θy,j}`: the lecture's subscripts, written TeX-style in the string tables. */
const SUBSCRIPT = /(?<=[\p{L}\p{N}′'])_(\{[^}]*\}|[\p{L}\p{N}]+)/gu;

/**
 * Text as nodes, typeset (`ui/typography.ts`: non-breaking spaces after one-letter words, before units and in
 * digit groups), with each TeX-style subscript (`M_R`) as a real `<sub>` (so no underscore reaches the page).
 * Still text only: nothing becomes markup.
 */
export function withSubscripts(raw: string): Node[] {
  const text = typeset(raw);
  const out: Node[] = [];
  let last = 0;
  for (const m of text.matchAll(SUBSCRIPT)) {
    if (m.index > last) out.push(document.createTextNode(text.slice(last, m.index)));
    const s = document.createElement('sub');
    s.textContent = m[1]!.replace(/^\{|\}$/g, '');
    out.push(s);
    last = m.index + m[0].length;
  }
  if (last < text.length || out.length === 0) out.push(document.createTextNode(text.slice(last)));
  return out;
}

/** Replaces all children of `el`. */
export function replaceChildren(el: Element, ...children: Child[]): void {
  el.replaceChildren();
  append(el, ...children);
}

/** Sets `el`'s text, typeset as `h()` sets it (`ui/typography.ts`): the one way a demo replaces a text. */
export function setText(el: Node, text: string): void {
  el.textContent = typeset(text);
}
