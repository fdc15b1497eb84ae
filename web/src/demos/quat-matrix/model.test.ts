import { expect, test } from 'vitest';
import { diagonalRelations, entry, offDiagonalRelations } from './model';

// q = (cos 60°, sin 60°·(0, 0.6, 0.8)): a 120° turn; M_R written out by the slide's matrix.
const h = Math.sqrt(3) / 2;
const q = [0.5, 0, 0.6 * h, 0.8 * h];
const [q0, q1, q2, q3] = q as [number, number, number, number];
const M = [
  q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * q1 * q2 - 2 * q3 * q0, 2 * q1 * q3 + 2 * q2 * q0,
  2 * q1 * q2 + 2 * q3 * q0, q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * q2 * q3 - 2 * q1 * q0,
  2 * q1 * q3 - 2 * q2 * q0, 2 * q2 * q3 + 2 * q1 * q0, q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
];

test('entries are 1-based, row first, as on the slide', () => {
  expect(entry([1, 2, 3, 4, 5, 6, 7, 8, 9], 2, 1)).toBe(4);
  expect(entry([1, 2, 3, 4, 5, 6, 7, 8, 9], 1, 3)).toBe(3);
});

test('slide 17: the six off-diagonal relations hold', () => {
  const r = offDiagonalRelations(M, q);
  expect(r).toHaveLength(6);
  for (const x of r) expect(x.leftValue).toBeCloseTo(x.rightValue, 14);
});

test('slide 17: the diagonal relations hold as corrected (Tr M = 4q₀² − 1)', () => {
  for (const x of diagonalRelations(M, q)) expect(x.leftValue).toBeCloseTo(x.rightValue, 14);
  // The slide's misprint, 2m₀,₀ − Tr M, has no m₀,₀; read as 2m₁,₁ − Tr M it is 4q₁² − 1, not 4q₀² − 1.
  const d = diagonalRelations(M, q);
  expect(d[1]!.leftValue).not.toBeCloseTo(d[0]!.rightValue, 3);
});
