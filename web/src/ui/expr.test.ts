import { expect, test } from 'vitest';
import { parseExpression } from './expr';

test('numbers, roots, fractions and signs', () => {
  expect(parseExpression('0.5')).toBe(0.5);
  expect(parseExpression('sqrt(2)/2')).toBeCloseTo(Math.SQRT1_2, 15);
  expect(parseExpression('√2/2')).toBeCloseTo(Math.SQRT1_2, 15);
  expect(parseExpression('−1/2')).toBe(-0.5);
  expect(parseExpression('2*(1+3)')).toBe(8);
  expect(parseExpression('0,25')).toBe(0.25);
  expect(parseExpression('-sqrt(2)')).toBeCloseTo(-Math.SQRT2, 15);
});

test('anything else is refused', () => {
  for (const bad of ['', 'alert(1)', '1+', '(1', '1/0', '2**3', 'x', '1..2']) {
    expect(() => parseExpression(bad), bad).toThrow(/cannot read/);
  }
});
