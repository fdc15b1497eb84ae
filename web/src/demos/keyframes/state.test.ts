import { expect, test } from 'vitest';
import { stateTests } from '../../app/state.testkit';
import { DEFAULT_ANIMATION } from './model';
import * as state from './state';

const sample: state.KeyframesState = {
  anim: { ...structuredClone(DEFAULT_ANIMATION), position: 'hermite', orientation: 'euler', duration: 8 },
  time: 7.5,
};

stateTests('keyframes', { ...state, DEFAULT_STATE: { anim: DEFAULT_ANIMATION, time: 1 } }, sample, [
  ['anim={"format":"nope"}', 'anim'],
  ['time=late', 'time'],
]);

test('keyframes: the time is clamped to the animation\'s duration', () => {
  expect(state.readState(new URLSearchParams('time=99'), []).time).toBe(DEFAULT_ANIMATION.duration);
});
