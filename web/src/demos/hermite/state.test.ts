import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('hermite', state, { p0: 1, v0: -4, p1: 3.5, u0: 0.25, u1: 2.75, u: 2, x0: 1, gv0: -3, gv1: 2.5, x1: 0, gu: 0.25 }, [
  ['ease=1,2,3', 'ease'],
  ['ease=0,1,2,3,3,1', 'ease'],
  ['gen=1,2', 'gen'],
  ['gu=half', 'gu'],
]);

test('hermite: an empty interval (u1 <= u0) is refused as a whole', () => {
  const invalid: string[] = [];
  expect(state.readState(new URLSearchParams('ease=0,1,2,3,2,1'), invalid)).toEqual(state.DEFAULT_STATE);
  expect(invalid).toEqual(['ease']);
});

test('hermite: the URL keeps the slide\'s order, p0, v0, p1, u0, u1, u and x0, v0, v1, x1', () => {
  const s = state.readState(new URLSearchParams('ease=1,2,3,0.5,2.5,1&gen=4,5,6,7'), []);
  expect(s).toMatchObject({ p0: 1, v0: 2, p1: 3, u0: 0.5, u1: 2.5, u: 1, x0: 4, gv0: 5, gv1: 6, x1: 7 });
  expect(state.writeState(s)).toMatchObject({ ease: '1,2,3,0.5,2.5,1', gen: '4,5,6,7' });
});
