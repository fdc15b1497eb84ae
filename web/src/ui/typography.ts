// Typography the page controls, applied where text enters the DOM (ui/dom.ts): a non-breaking space after a
// one-letter word (Polish typesetting keeps "w domu", "i potem" together; in English "a cloth" alike), between a
// number and its unit, and between groups of three digits ("100 000"). Pure text in, text out.

const NBSP = '\u00a0';

/** Units a number is written with on the pages. */
const UNITS = ['m/s²', 'm/s', 'rad/s²', 'rad/s', 'J/kg', 'N·m', 'N·s/m', 'N/m', 'kg·m²', 'kg', 'ms', 'Hz', 'rad', 'kB', 'MB', 'px', 'fps', 'J', 'N', 'm', 's', 'g'];
// Longer units first, so that `ms` is not read as `m` and `m/s²` not as `m/s` (none has a regex metacharacter).
const UNIT = new RegExp(`(\\d) (${UNITS.join('|')})(?![\\p{L}\\p{N}/²])`, 'gu');
/** A one-letter word: after a space, an opening bracket or quote, or the start. */
const ONE_LETTER = /(^|[\s(„“"'[])([aiouwzAIOUWZ]) /g;
/** Groups of three digits written with a space: "100 000", "1 000 000". */
const DIGIT_GROUP = /(\d) (?=\d{3}(?!\d))/g;

/** `text` with the non-breaking spaces Polish (and English) typesetting puts in. */
export function typeset(text: string): string {
  if (!text.includes(' ')) return text;
  // Twice for one-letter words in a row ("a i b"): each match consumes the space before the next.
  return text.replace(DIGIT_GROUP, `$1${NBSP}`).replace(UNIT, `$1${NBSP}$2`).replace(ONE_LETTER, `$1$2${NBSP}`).replace(ONE_LETTER, `$1$2${NBSP}`);
}
