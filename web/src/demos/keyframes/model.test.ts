import { describe, expect, test } from 'vitest';
import { DEFAULT_ANIMATION, fromJson, toJson } from './model';

describe('keyframe JSON', () => {
  test('export then import gives the same animation', () => {
    expect(fromJson(toJson(DEFAULT_ANIMATION))).toEqual(DEFAULT_ANIMATION);
  });
  test('bad input names what is wrong', () => {
    const good = JSON.parse(toJson(DEFAULT_ANIMATION));
    const cases: [unknown, RegExp][] = [
      ['{', /not JSON/],
      [{ ...good, format: 'x' }, /format/],
      [{ ...good, position: 'cubic' }, /position must be one of/],
      [{ ...good, keys: [] }, /keys must be an array of 1 to 100/],
      [{ ...good, keys: [{ ...good.keys[0], ypr: [1, 2] }] }, /keys\[0\]\.ypr must be an array of 3/],
      [{ ...good, keys: [good.keys[0], { ...good.keys[1], time: 0 }] }, /key times must all differ/],
      [{ ...good, duration: -1 }, /duration/],
    ];
    for (const [input, message] of cases) {
      expect(() => fromJson(typeof input === 'string' ? input : JSON.stringify(input))).toThrow(message);
    }
  });
});
