// How the page writes numbers and counts: digit groups from five digits on, the decimal comma and the
// Polish plural forms (Intl.PluralRules('pl'): one, few, many) where a count has a noun.
import { afterEach, expect, test } from 'vitest';
import { fill } from '../app/i18n';
import { fmt, fmtCount, fmtShort, pluralForm, pluralFormIn, setNumberLanguage } from './numbers';

const nb = (s: string) => s.replace(/~/g, '\u00a0');

afterEach(() => setNumberLanguage('en'));

test('an integer part of five digits or more is grouped by threes with a non-breaking space; four stay whole', () => {
  setNumberLanguage('pl');
  expect(fmt(100000, 0)).toBe(nb('100~000'));
  expect(fmt(1234567.25, 2)).toBe(nb('1~234~567,25'));
  expect(fmt(-12345.5, 1)).toBe(nb('−12~345,5'));
  expect(fmt(1000, 0)).toBe('1000');
  expect(fmt(0.123456, 6)).toBe('0,123456');
  expect(fmtShort(250000)).toBe(nb('250~000'));
  setNumberLanguage('en');
  expect(fmt(100000, 0)).toBe(nb('100~000'));
  expect(fmt(9999.5, 1)).toBe('9999.5');
});

test('Polish counts take the noun form their number asks for: 1 cząstka, 2–4 cząstki, 5–21 cząstek, 22 cząstki', () => {
  setNumberLanguage('pl');
  const forms = ['cząstka', 'cząstki', 'cząstek'];
  const cases: [number, string][] = [[1, 'cząstka'], [2, 'cząstki'], [4, 'cząstki'], [5, 'cząstek'], [12, 'cząstek'], [21, 'cząstek'], [22, 'cząstki'], [0, 'cząstek'], [112, 'cząstek'], [1024, 'cząstki']];
  for (const [n, form] of cases) expect(pluralForm(n, forms)).toBe(form);
  expect(fmtCount(100000, forms)).toBe(nb('100~000 cząstek'));
  setNumberLanguage('en');
  expect(fmtCount(1, ['particle', 'particles'])).toBe('1 particle');
  expect(fmtCount(3, ['particle', 'particles'])).toBe('3 particles');
  // A text in a language of its own (an error's) takes that language's forms whatever the page's.
  expect(pluralFormIn('pl', 3, forms)).toBe('cząstki');
  expect(pluralFormIn('en', 1, ['byte', 'bytes'])).toBe('byte');
});

test('fill puts a count and its noun form into a text, and leaves a name without a value as written', () => {
  setNumberLanguage('pl');
  expect(fill('Tłum: {n:agent|agenci|agentów}, {x}', { n: 3 })).toBe('Tłum: 3 agenci, {x}');
  expect(fill('Płyn: {n:cząstka|cząstki|cząstek}', { n: 25000 })).toBe(nb('Płyn: 25~000 cząstek'));
  expect(fill('{a} i {b}', { a: 'x', b: 12345 })).toBe(nb('x i 12~345'));
});
