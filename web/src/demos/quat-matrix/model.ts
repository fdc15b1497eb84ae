// Slide 17's relations between a rotation matrix M_R and its quaternion q, both sides from their own data:
// the left side from the entries of M (1-based m_{r,c}, as the slide writes them), the right side from q.
// They hold for every rotation; the page shows them with the current numbers so a student can check them.

/** m_{r,c} of a row-major 3×3 matrix, r and c in 1…3 as on the slide. */
export const entry = (M: ArrayLike<number>, r: number, c: number): number => M[3 * (r - 1) + (c - 1)]!;

export interface Relation {
  /** The slide's left side, e.g. `m_{2,1} + m_{1,2}`, and its value from M. */
  left: string;
  leftValue: number;
  /** The right side, e.g. `4q_1q_2`, and its value from q. */
  right: string;
  rightValue: number;
}

/** The six sum/difference relations of the off-diagonal entries (slide 17), in the slide's order. */
export function offDiagonalRelations(M: ArrayLike<number>, q: ArrayLike<number>): Relation[] {
  const [q0, q1, q2, q3] = [q[0]!, q[1]!, q[2]!, q[3]!];
  const m = (r: number, c: number) => entry(M, r, c);
  return [
    { left: 'm_{2,1} + m_{1,2}', leftValue: m(2, 1) + m(1, 2), right: '4q_1 q_2', rightValue: 4 * q1 * q2 },
    { left: 'm_{1,3} + m_{3,1}', leftValue: m(1, 3) + m(3, 1), right: '4q_1 q_3', rightValue: 4 * q1 * q3 },
    { left: 'm_{3,2} + m_{2,3}', leftValue: m(3, 2) + m(2, 3), right: '4q_2 q_3', rightValue: 4 * q2 * q3 },
    { left: 'm_{2,1} − m_{1,2}', leftValue: m(2, 1) - m(1, 2), right: '4q_3 q_0', rightValue: 4 * q3 * q0 },
    { left: 'm_{1,3} − m_{3,1}', leftValue: m(1, 3) - m(3, 1), right: '4q_2 q_0', rightValue: 4 * q2 * q0 },
    { left: 'm_{3,2} − m_{2,3}', leftValue: m(3, 2) - m(2, 3), right: '4q_1 q_0', rightValue: 4 * q1 * q0 },
  ];
}

/**
 * The diagonal relations, corrected: `Tr M = 4q_0² − 1` (the slide prints `2m_{0,0} − Tr M`, but a 3×3
 * matrix has no m_{0,0}), and `2m_{i,i} − Tr M = 4q_i² − 1` for i = 1, 2, 3.
 */
export function diagonalRelations(M: ArrayLike<number>, q: ArrayLike<number>): Relation[] {
  const tr = entry(M, 1, 1) + entry(M, 2, 2) + entry(M, 3, 3);
  const sq = (i: number) => 4 * q[i]! * q[i]! - 1;
  return [
    { left: 'Tr M', leftValue: tr, right: '4q_0^2 − 1', rightValue: sq(0) },
    ...[1, 2, 3].map((i) => ({ left: `2m_{${i},${i}} − Tr M`, leftValue: 2 * entry(M, i, i) - tr, right: `4q_${i}^2 − 1`, rightValue: sq(i) })),
  ];
}
