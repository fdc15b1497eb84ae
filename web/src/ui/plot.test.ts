import { expect, test } from 'vitest';
import { fmtShort } from './numbers';
import { tickDigits, ticks } from './plot';

const near = (got: number[], want: number[]) => {
  expect(got.length).toBe(want.length);
  got.forEach((v, i) => {
    expect(v).toBeCloseTo(want[i]!, 12);
  });
};

test('ticks: nice steps covering the range', () => {
  near(ticks(0, 1), [0, 0.2, 0.4, 0.6, 0.8, 1]);
  near(ticks(-0.15, 1.15), [0, 0.5, 1]);
  expect(ticks(0, 4)).toEqual([0, 1, 2, 3, 4]);
  expect(ticks(-200, 200)).toEqual([-200, -100, 0, 100, 200]);
  expect(ticks(0, 8)).toEqual([0, 2, 4, 6, 8]);
});

test('ticks: a tick at zero is exactly 0, not a rounding residue', () => {
  expect(ticks(-0.15, 1.15)).toContain(0);
  expect(ticks(-0.15, 1.15).every((v) => v === 0 || Math.abs(v) > 1e-9)).toBe(true);
});

test('ticks: an empty or reversed range gives its start alone', () => {
  expect(ticks(3, 3)).toEqual([3]);
  expect(ticks(5, 1)).toEqual([5]);
  expect(ticks(Number.NaN, 1)).toEqual([Number.NaN]);
});

test('tick labels have the decimals that tell them apart: 0.00025 steps are not all 0.000', () => {
  const small = ticks(0, 0.00115);
  const digits = tickDigits(small);
  expect(digits).toBe(5);
  const labels = small.map((v) => fmtShort(v, digits));
  expect(new Set(labels).size).toBe(labels.length);
  // Ordinary ranges keep the three decimals the labels always had (fmtShort drops trailing zeros).
  expect(tickDigits(ticks(0, 1))).toBe(3);
  expect(tickDigits(ticks(-200, 200))).toBe(3);
  expect(tickDigits([1])).toBe(3);
});
