// The demos call the math API for every formula (ARCHITECTURE.md, "One place for the mathematics"): no
// trigonometry, square roots or norms of their own. Drawing code that only maps numbers to pixels may
// use them on a line marked `// pixels only`.

import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test } from 'vitest';

const DEMOS = new URL('.', import.meta.url).pathname;
const FORBIDDEN = /\bMath\.(sin|cos|tan|asin|acos|atan|atan2|hypot|sqrt|cbrt|exp|expm1|log|log1p|pow)\b/;

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return e.name.endsWith('.ts') && !e.name.endsWith('.test.ts') ? [p] : [];
  });
}

test('no demo computes a formula of its own', () => {
  const files = sources(DEMOS);
  expect(files.length).toBeGreaterThan(9);
  const found = files.flatMap((f) =>
    readFileSync(f, 'utf8')
      .split('\n')
      .map((line, i) => ({ line, at: `${f.slice(DEMOS.length)}:${i + 1}` }))
      .filter(({ line }) => FORBIDDEN.test(line) && !line.includes('// pixels only'))
      .map(({ line, at }) => `${at}: ${line.trim()}`),
  );
  expect(found).toEqual([]);
});

test('the rule catches a formula', () => {
  expect(FORBIDDEN.test('const phi = 2 * Math.atan2(a, b);')).toBe(true);
  expect(FORBIDDEN.test('const n = Math.round(x);')).toBe(false);
});
