// The README's table of the JS math API lists every function and class the module exports, and nothing else:
// the generated .d.ts is the truth, the table is checked against it.

import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';

const dts = readFileSync(new URL('../wasm/math/anim_math.d.ts', import.meta.url), 'utf8');
const readme = readFileSync(new URL('../../../README.md', import.meta.url), 'utf8');

/**
 * Exported functions of the module, less the loader's own (`initSync`), the start function that installs
 * the panic hook when the module loads (`start`, run by wasm-bindgen itself), the test-only hook and the
 * single-call fast path's scratch area (used by app/fast-math.ts, documented in the README's text).
 */
const NOT_API = ['initSync', 'start', '__panicForTests', '__scratch', '__scratchCall'];
const exported = [...dts.matchAll(/^export (?:function (\w+)\(|class (\w+) )/gm)].map((m) => (m[1] ?? m[2])!).filter((n) => !NOT_API.includes(n));

/** Names in backticks at the start of the API table's rows (`name(…)` or `name`). */
function documented(): Set<string> {
  const start = readme.indexOf('## The JS math API');
  const end = readme.indexOf('\n## ', start + 1);
  const section = readme.slice(start, end);
  const names = new Set<string>();
  for (const row of section.split('\n').filter((l) => l.startsWith('| `'))) {
    const firstCell = row.split('|')[1] ?? '';
    for (const m of firstCell.matchAll(/`(\w+)/g)) names.add(m[1]!);
  }
  return names;
}

test('every export is in the README table', () => {
  expect(exported.length).toBeGreaterThan(60);
  const docs = documented();
  expect(exported.filter((n) => !docs.has(n))).toEqual([]);
});

test('the README table lists nothing the module does not export', () => {
  const all = new Set(exported);
  expect([...documented()].filter((n) => !all.has(n))).toEqual([]);
});

test('every row of the API table has its two cells (a | inside a formula is written \\|)', () => {
  const start = readme.indexOf('## The JS math API');
  const end = readme.indexOf('\n## ', start + 1);
  const rows = readme.slice(start, end).split('\n').filter((l) => l.startsWith('| `'));
  expect(rows.length).toBeGreaterThan(40);
  // Cells split at the pipes that are not escaped: `| name | text |` is four pieces.
  const broken = rows.filter((r) => r.split(/(?<!\\)\|/).length !== 4).map((r) => r.slice(0, 60));
  expect(broken).toEqual([]);
});
