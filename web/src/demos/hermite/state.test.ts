import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('hermite', state, { ease: [1, -4, 3.5, 0.25, 2.75, 2], gen: [1, -3, 2.5, 0], gu: 0.25 }, [
  ['ease=1,2,3', 'ease'],
  ['ease=0,1,2,3,3,1', 'ease'],
  ['gen=1,2', 'gen'],
  ['gu=half', 'gu'],
]);

test('hermite: an empty interval (u1 <= u0) is refused as a whole', () => {
  const invalid: string[] = [];
  expect(state.readState(new URLSearchParams('ease=0,1,2,3,2,1'), invalid).ease).toEqual(state.DEFAULT_STATE.ease);
  expect(invalid).toEqual(['ease']);
});
