import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import { EXERCISES } from './model';
import * as state from './state';

stateTests('quaternions', state, { a: [2, 0, 0, 0], b: [0, 1, 0, 0], axis: [1, 0, 0], angle: -45, negate: true, exercise: 9 }, [
  ['a=1,2,3', 'a'],
  ['neg=2', 'neg'],
  ['ex=last', 'ex'],
]);

test('quaternions: the exercise index stays within slide 15\'s list', () => {
  expect(state.readState(new URLSearchParams('ex=99'), []).exercise).toBe(EXERCISES.length - 1);
});
