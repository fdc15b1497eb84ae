import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('ypr', state, { ypr: [-90, 45.5, 179], step: 1, order: 'fixed', aviation: true }, [
  ['ypr=1,2', 'ypr'],
  ['order=random', 'order'],
  ['aviation=yes', 'aviation'],
  ['step=x', 'step'],
]);

test('ypr: step is rounded and clamped to 0–3', () => {
  expect(state.readState(new URLSearchParams('step=1.6'), []).step).toBe(2);
  expect(state.readState(new URLSearchParams('step=9'), []).step).toBe(3);
});
