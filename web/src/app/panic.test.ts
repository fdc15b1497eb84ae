// A Rust panic inside wasm reaches the page as its own message, not as "RuntimeError: unreachable".
// A file of its own: the panic leaves this file's module instance marked as having panicked.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { describeError } from './errors';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('a panic traps, keeps its message for lastPanic(), and describeError shows that message', () => {
  expect(m.lastPanic()).toBeUndefined();
  let caught: unknown;
  try {
    m.__panicForTests('deliberate panic for the test');
  } catch (e) {
    caught = e;
  }
  expect(caught).toBeInstanceOf(WebAssembly.RuntimeError);
  expect(m.lastPanic()).toMatch(/deliberate panic for the test/);
  const shown = describeError(caught, 'en', m.lastPanic());
  expect(shown).toMatch(/internal error/);
  expect(shown).toMatch(/deliberate panic for the test/);
  expect(shown).not.toMatch(/unreachable/);
  expect(describeError(caught, 'pl', m.lastPanic())).toMatch(/błąd wewnętrzny/);
});

test('an ordinary Error is shown as its message', () => {
  expect(describeError(new Error('q must be a non-zero quaternion'), 'en', undefined)).toBe('q must be a non-zero quaternion');
});
