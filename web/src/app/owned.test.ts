import { expect, test } from 'vitest';
import { freeOnThrow, withOwned } from './owned';

const tracked = () => {
  const o = { freed: 0, free() { this.freed++; } };
  return o;
};

test('withOwned frees after a return and after a throw', () => {
  const a = tracked();
  expect(withOwned(a, () => 7)).toBe(7);
  expect(a.freed).toBe(1);
  const b = tracked();
  expect(() => withOwned(b, () => { throw new Error('bad'); })).toThrow('bad');
  expect(b.freed).toBe(1);
});

test('freeOnThrow frees only when the build throws, and rethrows', () => {
  const a = tracked();
  expect(freeOnThrow(a, (o) => o)).toBe(a);
  expect(a.freed).toBe(0);
  const b = tracked();
  expect(() => freeOnThrow(b, () => { throw new Error('refused'); })).toThrow('refused');
  expect(b.freed).toBe(1);
});
