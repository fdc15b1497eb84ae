import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { FONT_OUT, italic, makeMathFont } from './math-font.mjs';

test('the committed math font is the subset that scripts/lib/math-font.mjs makes (run npm run font)', async () => {
  const made = await makeMathFont();
  assert.ok(made.length > 4000 && made.length < 20_000, `subset is ${made.length} bytes`);
  assert.ok(Buffer.from(made).equals(readFileSync(FONT_OUT)), 'web/src/fonts/math.woff2 is stale: run npm run font');
});

test('italic maps Latin and Greek letters to the mathematical italic block, and h to U+210E', () => {
  assert.equal(italic('q'), '𝑞');
  assert.equal(italic('M'), '𝑀');
  assert.equal(italic('α'), '𝛼');
  assert.equal(italic('h'), 'ℎ');
  assert.equal(italic('2'), '');
});
