// Every table of words: the Polish and the English one have the same keys, and no Polish string is left
// equal to its English one, except symbols, formulas and names, which both languages write alike.

import { expect, test } from 'vitest';
import { PAGE_TABLES } from './i18n';
import type { Strings } from './strings';
import { DEMOS } from '../demos/registry';
import { BUILDER, S as EXERCISE_WORDS } from '../exercises/strings';
import { englishWords } from '../../../tests/lib/polish-words.mjs';

const modules = import.meta.glob<{ S: Strings<string> }>('../demos/*/strings.ts', { eager: true });

const tables: [string, { pl: Record<string, string>; en: Record<string, string> }][] = [
  ['app/i18n.ts', PAGE_TABLES],
  ['exercises/strings.ts', EXERCISE_WORDS.tables],
  ['exercises/strings.ts (builder)', BUILDER.tables],
  ...Object.entries(modules).map(([path, m]) => [path, m.S.tables] as [string, { pl: Record<string, string>; en: Record<string, string> }]),
];

/** Names and terms written alike in both languages. */
const NAMES = new Set(['slerp', 'squad', 'Catmull-Rom', 'Hermite', 'lerp', 'nlerp']);

/** No word of four or more letters: a symbol, a formula or a number, the same in every language. */
const isSymbolic = (s: string) => !/\p{L}{4,}/u.test(s.replace(/\b(sin|cos|max|arccos|det)\b/g, ''));

test('every demo has its strings in a strings.ts', () => {
  expect(Object.keys(modules).length).toBe(DEMOS.length);
});

for (const [where, t] of tables) {
  test(`${where}: the same keys in Polish and English`, () => {
    expect(Object.keys(t.en).sort()).toEqual(Object.keys(t.pl).sort());
  });

  // Every Polish string, shown or not (an error, a note for one case): the browser audit reads only what
  // a page shows by default.
  test(`${where}: no English word in a Polish string`, () => {
    // `{name}` is a placeholder the page fills with a number or a word of the same language; `{name:a|b|c}`
    // a count and its noun's forms, which are read as words.
    const words = (v: string) => v.replace(/\{\w+(?::([^{}]*))?\}/g, (_w, forms: string | undefined) => ` ${(forms ?? '').replace(/\|/g, ' ')} `);
    const english = Object.entries(t.pl).flatMap(([k, v]) => englishWords(words(v)).map((w) => `${k}: “${w}” in ${v}`));
    expect(english).toEqual([]);
  });

  test(`${where}: Polish quotes with „…”, not with "`, () => {
    expect(Object.entries(t.pl).filter(([, v]) => v.includes('"')).map(([k, v]) => `${k}: ${v}`)).toEqual([]);
  });

  test(`${where}: no Polish string left in English`, () => {
    const same = Object.keys(t.pl).filter((k) => t.pl[k] === t.en[k] && !isSymbolic(t.pl[k]!) && !NAMES.has(t.pl[k]!));
    expect(same.map((k) => `${k}: ${t.pl[k]}`)).toEqual([]);
  });
}

/**
 * Calques and misused terms the Polish texts must not use (the review of the six demos of bodies), each with
 * the term the lecture's language uses instead.
 */
const BANNED: [RegExp, string][] = [
  [/wyporno/i, 'siła wyporu'],
  [/urodzin|urodzon/i, 'emisja'],
  [/zarod(ek|ka|kiem)/i, 'ziarno (losowania)'],
  [/współczynnik odbicia/i, 'współczynnik restytucji'],
  [/co do błędu/i, 'z dokładnością do'],
  [/opadanie po współrzędnych/i, 'cykliczny spadek po współrzędnych'],
  [/tłumione najmniejsze kwadraty/i, 'metoda najmniejszych kwadratów z tłumieniem'],
  [/eksplo[dz]/i, 'rozbieżność'],
  [/na prawdziwych danych/i, 'na danych BVH (przykład jest wygenerowany)'],
  [/Eulera na (macierzy|kwaternion)/i, 'metoda Eulera dla macierzy obrotu / dla kwaternionu'],
  [/macierz mas\b/i, 'macierz bezwładności'],
];
/** The articulated body's joint is a "przegub" in kinematics and dynamics ("staw" is the mocap skeleton's). */
const PRZEGUB = ['../demos/kinematics/strings.ts', '../demos/dynamics/strings.ts'];
/** In the demos of bodies a path is a "tor": "ślad" is the trace of a matrix (slide 17's quat-matrix demo uses it so). */
const TOR = ['mocap', 'kinematics', 'particles', 'rigid-body', 'elastic', 'dynamics'].map((d) => `../demos/${d}/strings.ts`);

for (const [where, t] of tables) {
  test(`${where}: the lecture's Polish terms, no calques`, () => {
    const found = Object.entries(t.pl).flatMap(([k, v]) => [
      ...BANNED.filter(([r]) => r.test(v)).map(([r, use]) => `${k}: ${r} in “${v}” — use ${use}`),
      ...(PRZEGUB.includes(where) && /\bstaw(u|y|ów|em|ie|om|ami|ach)?\b/iu.test(v) ? [`${k}: “staw” in ${v} — use przegub`] : []),
      ...(TOR.includes(where) && /(^|[^\p{L}])ślad(u|em|y|ów)?($|[^\p{L}])/iu.test(v) ? [`${k}: “ślad” in ${v} — use tor`] : []),
      ...(TOR.includes(where) && /odchyle/iu.test(v) ? [`${k}: “odchylenie” in ${v} — it is yaw only (wychylenie, kąt, zmiana)`] : []),
    ]);
    expect(found).toEqual([]);
  });
}

test('the banned-terms rule catches a calque and leaves the right term alone', () => {
  expect(BANNED.some(([r]) => r.test('unosi je wyporność'))).toBe(true);
  expect(BANNED.some(([r]) => r.test('unosi je siła wyporu'))).toBe(false);
  expect(BANNED.some(([r]) => r.test('z dokładnością do błędu'))).toBe(false);
  expect(BANNED.some(([r]) => r.test('co do błędu metody'))).toBe(true);
});
