// The look of a few formulas, guarded by reference screenshots (that every formula is set in the math font,
// which has each of its characters, is the audit's: lib/audit.mjs): brackets at the text's height, scripts in
// place, nothing overlapping. Taken with the fonts of a fresh Debian machine (DejaVu only), where CI runs
// too. A missing reference fails; UPDATE_REFERENCES=1 writes the current picture as the reference, to be
// looked at before committing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ready, usePlayground } from './lib/app.mjs';
import { decodePng, differentFraction, screenshotPath } from './lib/browser.mjs';

const app = usePlayground();
const REFERENCE = join(import.meta.dirname, 'reference');

/** Demo, the formula's element, and the reference's name. */
const CASES = [
  ['slerp', '[data-value="slerp-formula"] .formula:first-child math', 'formula-slerp'],
  ['hermite', '[data-value="hermite-table"] + .formula math', 'formula-hermite-basis'],
  ['quaternions', '[data-value="unit-formulas"] .formula:nth-child(3) math', 'formula-quaternion-axis'],
  ['quat-matrix', '.formula math mtable.matrix', 'formula-quat-matrix'],
];

for (const [demo, selector, name] of CASES) {
  test(`${name}: looks as its reference`, async () => {
    const { page } = await app.page();
    await page.setViewportSize({ width: 1200, height: 900 });
    await page.goto(`${app.url}?demo=${demo}&lang=pl&backend=webgl2`);
    await ready(page);
    await page.evaluate(() => document.fonts.ready);
    const shot = await page.locator(selector).first().screenshot({ path: screenshotPath(`${name}-actual`) });
    const file = join(REFERENCE, `${name}.png`);
    if (process.env.UPDATE_REFERENCES) {
      writeFileSync(file, shot);
      return;
    }
    assert.ok(existsSync(file), `missing reference ${file}: look at test-output/e2e/${name}-actual.png and, if it is right, run the e2e tests with UPDATE_REFERENCES=1`);
    const want = decodePng(readFileSync(file));
    const got = decodePng(shot);
    assert.deepEqual([got.width, got.height], [want.width, want.height], `${name}: ${got.width}×${got.height} px, the reference is ${want.width}×${want.height}`);
    const off = differentFraction(want, got, name);
    assert.ok(off < 0.01, `${name}: ${(off * 100).toFixed(2)}% of the pixels differ from the reference (see test-output/e2e/${name}-difference.png)`);
  });
}
