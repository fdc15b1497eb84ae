import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('follow', state, { path: 'drawn', alpha: 0.2, fps: 30, tau: true, time: 5.5, drawn: [[0, 0], [1.5, -2], [3, 1]] }, [
  ['path=square', 'path'],
  ['alpha=x', 'alpha'],
  ['tau=maybe', 'tau'],
]);

test('follow: fps only takes the rates the select offers (fps=50 used to run at 50 and show 15)', () => {
  const invalid: string[] = [];
  expect(state.readState(new URLSearchParams('fps=50'), invalid).fps).toBe(60);
  expect(invalid).toEqual(['fps']);
  for (const r of state.FRAME_RATES) expect(state.readState(new URLSearchParams(`fps=${r}`), []).fps).toBe(r);
});

test('follow: a drawn path needs two points, in range, else the circle', () => {
  const invalid: string[] = [];
  expect(state.readState(new URLSearchParams('path=drawn&pts=1,2'), invalid).path).toBe('circle');
  expect(state.readState(new URLSearchParams('path=drawn&pts=1,2,99,0'), invalid).path).toBe('circle');
  expect(invalid).toEqual(['pts']);
  expect(state.writeState({ ...state.DEFAULT_STATE, drawn: [[1, 2]] }).pts).toBeUndefined();
});
