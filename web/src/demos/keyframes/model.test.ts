import { describe, expect, test } from 'vitest';
import { DEFAULT_ANIMATION, fromJson, segmentAt, toJson } from './model';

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

describe('segmentAt', () => {
  const keys = [0, 1, 3].map((time) => ({ ...DEFAULT_ANIMATION.keys[0]!, time }));
  test('inside a segment: its index, length and u', () => {
    expect(segmentAt(keys, 2.5)).toEqual({ kind: 'between', i: 1, u: 0.75, dt: 2 });
    expect(segmentAt(keys, 0.25)).toEqual({ kind: 'between', i: 0, u: 0.25, dt: 1 });
  });
  test('exactly at an inner key: the segment that starts there, u = 0', () => {
    expect(segmentAt(keys, 1)).toEqual({ kind: 'between', i: 1, u: 0, dt: 2 });
  });
  test('at or outside the ends, and with one key: the key held', () => {
    expect(segmentAt(keys, 0)).toEqual({ kind: 'before', key: 0 });
    expect(segmentAt(keys, -1)).toEqual({ kind: 'before', key: 0 });
    expect(segmentAt(keys, 3)).toEqual({ kind: 'after', key: 2 });
    expect(segmentAt(keys.slice(0, 1), 0.5)).toEqual({ kind: 'before', key: 0 });
  });
});
