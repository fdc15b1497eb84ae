import { expect, test } from 'vitest';
import { typeset } from './typography';

const nb = (s: string) => s.replace(/~/g, '\u00a0');

test('a one-letter word keeps to the word after it', () => {
  expect(typeset('punkty w przestrzeni i ich ruch')).toBe(nb('punkty w~przestrzeni i~ich ruch'));
  expect(typeset('W domu, a potem z kolei')).toBe(nb('W~domu, a~potem z~kolei'));
  expect(typeset('a i b')).toBe(nb('a~i~b'));
  expect(typeset('(w sumie)')).toBe(nb('(w~sumie)'));
  // Not a word of one letter: left alone.
  expect(typeset('ala ma kota')).toBe('ala ma kota');
});

test('a number keeps to its unit, and digit groups stay together', () => {
  expect(typeset('krok 1,00 ms, 9,81 m/s², 2 kg')).toBe(nb('krok 1,00~ms, 9,81~m/s², 2~kg'));
  expect(typeset('do 100 000 cząstek')).toBe(nb('do 100~000 cząstek'));
  expect(typeset('1 000 000')).toBe(nb('1~000~000'));
  expect(typeset('0,5 s i 3 J')).toBe(nb('0,5~s i~3~J'));
  // A letter after the unit makes it a word, not a unit; two numbers are not a digit group unless three digits follow.
  expect(typeset('2 mosty, 12 34')).toBe('2 mosty, 12 34');
  expect(typeset('bez spacji')).toBe('bez spacji');
});
