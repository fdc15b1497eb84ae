// How numbers are written on the page: in Polish with a decimal comma (0,7071) and lists separated by
// semicolons ([0,7071; 0; 0,7071; 0]), as Polish texts write them; in English with a point and commas. The
// URL and the JSON export always keep the point (app/params.ts, keyframes/model.ts): only what is shown
// changes. The page sets the language once, at start.

import type { Lang } from '../app/lang';

let lang: Lang = 'en';

/** The language numbers are shown in from now on. */
export function setNumberLanguage(l: Lang): void {
  lang = l;
}

/** Integer parts of at least this many digits are written in groups of three ("100 000", not "100000"); a
 * four-digit one stays whole ("1000"), as Polish typesetting (and the SI's) has it. */
const GROUPED_DIGITS = 5;
const NBSP = '\u00a0';

/** `digits`' groups of three from the right, joined by a non-breaking space. */
function group(digits: string): string {
  if (digits.length < GROUPED_DIGITS) return digits;
  return digits.replace(/\B(?=(\d{3})+$)/g, NBSP);
}

/** A number's text with the page's decimal separator (a comma in Polish) and its integer part grouped. */
const localize = (s: string): string => {
  const grouped = s.replace(/\d+/, group);
  return lang === 'pl' ? grouped.replace('.', ',') : grouped;
};

/** The separator between the numbers of a list. */
export const listSeparator = (): string => (lang === 'pl' ? '; ' : ', ');

/**
 * `v` to `digits` decimals, trailing zeros kept (for alignment), −0 shown as 0, with a real minus sign
 * (U+2212, as printed mathematics has it), in the page's language.
 */
export function fmt(v: number, digits = 4): string {
  return localize((Math.abs(v) < 0.5 * 10 ** -digits ? 0 : v).toFixed(digits).replace('-', '−'));
}

/** The plural categories whose forms a count's text lists, in order: Polish one, few, many (1 cząstka,
 * 2 cząstki, 5 cząstek; a fraction, `other`, takes the few form: 2,5 cząstki); English one, other. */
const PLURAL_ORDER: Readonly<Record<Lang, readonly Intl.LDMLPluralRule[]>> = { pl: ['one', 'few', 'many'], en: ['one', 'other'] };
const rules: Partial<Record<Lang, Intl.PluralRules>> = {};

/** The form of a noun for `count` in language `l`, from its forms in PLURAL_ORDER's order (a missing one: the last). */
export function pluralFormIn(l: Lang, count: number, forms: readonly string[]): string {
  const rule = rules[l] ?? new Intl.PluralRules(l);
  rules[l] = rule;
  const k = PLURAL_ORDER[l].indexOf(rule.select(count));
  return forms[k >= 0 ? k : Math.min(1, forms.length - 1)] ?? forms[forms.length - 1] ?? '';
}

/** The form of a noun for `count` in the page's language ([`pluralFormIn`]). */
export function pluralForm(count: number, forms: readonly string[]): string {
  return pluralFormIn(lang, count, forms);
}

/** `count` (a whole number, grouped) and its noun's form for it: `fmtCount(5, ['cząstka', 'cząstki', 'cząstek'])` is "5 cząstek". */
export function fmtCount(count: number, forms: readonly string[]): string {
  return `${fmt(count, 0)} ${pluralForm(count, forms)}`;
}

/** `[a, b, c, …]` (Polish: `[a; b; c; …]`) to `digits` decimals. */
export function fmtList(q: ArrayLike<number>, digits = 4): string {
  return `[${Array.from(q, (v) => fmt(v, digits)).join(listSeparator())}]`;
}

/** `v` to at most `digits` decimals, no trailing zeros (tick labels, slider values in text). */
export function fmtShort(v: number, digits = 3): string {
  return localize(String(+v.toFixed(digits)).replace('-', '−'));
}

const SUPERSCRIPT: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };

/** `v` in scientific notation with `digits` decimals, written as on paper: `2,92 · 10⁻¹⁴` (0 as `0`). */
export function fmtExp(v: number, digits = 2): string {
  if (v === 0) return '0';
  if (!Number.isFinite(v)) return String(v);
  const [mantissa, exponent] = v.toExponential(digits).split('e') as [string, string];
  const e = String(Number(exponent)).replace(/./g, (c) => SUPERSCRIPT[c] ?? c);
  return `${localize(mantissa)} · 10${e}`;
}

const EXACT: [number, string][] = [
  [0, '0'], [1, '1'], [2, '2'], [0.5, '1/2'], [0.25, '1/4'], [Math.SQRT1_2, '√2/2'], [Math.SQRT2, '√2'], [Math.SQRT1_2 / 2, '√2/4'],
];

/** The exact form of `v` when it is one of the values the slides write exactly (±½, ±√2/2, …), else null. */
export function exactForm(v: number): string | null {
  for (const [x, text] of EXACT) {
    if (Math.abs(Math.abs(v) - x) < 1e-12) return x === 0 ? '0' : `${v < 0 ? '−' : ''}${text}`;
  }
  return null;
}
