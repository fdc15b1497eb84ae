import { expect, test } from 'vitest';
import { exactForm, parseAnswer, quaternionExact } from './model';

test('answers the Polish way: semicolons and decimal commas', () => {
  expect(parseAnswer('0,5; 0,5; 0,5; 0,5')).toEqual([0.5, 0.5, 0.5, 0.5]);
  expect(parseAnswer('√2/2; 0; −√2/2;0')).toEqual([Math.SQRT1_2, 0, -Math.SQRT1_2, 0]);
});

test('answers the English way: commas with spaces, or spaces', () => {
  expect(parseAnswer('1/2, 1/2, 1/2, 1/2')).toEqual([0.5, 0.5, 0.5, 0.5]);
  expect(parseAnswer(' sqrt(2)/2 0 0 sqrt(2)/2 ')).toEqual([Math.SQRT1_2, 0, 0, Math.SQRT1_2]);
  expect(parseAnswer('2')).toEqual([2]);
});

test('an unreadable part is named', () => {
  expect(() => parseAnswer('1; x; 0; 0')).toThrow(/x/);
});

test('exact forms of slide 15\'s values', () => {
  expect(exactForm(Math.SQRT1_2)).toBe('√2/2');
  expect(exactForm(-0.5)).toBe('−1/2');
  expect(exactForm(Math.SQRT2)).toBe('√2');
  expect(exactForm(0)).toBe('0');
  expect(exactForm(0.3)).toBeNull();
});

test('a quaternion written exactly, when it can be', () => {
  expect(quaternionExact([0.5, 0.5, 0.5, 0.5])).toBe('1/2 + 1/2i + 1/2j + 1/2k');
  expect(quaternionExact([Math.SQRT1_2, 0, -Math.SQRT1_2, 0])).toBe('√2/2 − √2/2j');
  expect(quaternionExact([1, 0, 0, 0])).toBeNull();
  expect(quaternionExact([0.3, 0, 0, 0])).toBeNull();
});
