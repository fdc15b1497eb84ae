// The look of a few formulas, guarded by reference screenshots: brackets at the text's height, scripts in
// place, nothing overlapping. Taken with the fonts of a fresh Debian machine (DejaVu only), where CI runs
// too. A missing reference fails; UPDATE_REFERENCES=1 writes the current picture as the reference, to be
// looked at before committing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ready, usePlayground } from './lib/app.mjs';
import { decodePng, differentFraction, screenshotPath } from './lib/browser.mjs';
import { DEMOS } from './lib/demos.mjs';
import { MATH_TEXT } from '../../scripts/lib/math-font.mjs';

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

for (const demo of Object.keys(DEMOS)) {
  test(`${demo}: every formula is set in the math font, which has each of its characters`, async () => {
    const { page } = await app.page();
    for (const lang of ['pl', 'en']) {
      await page.goto(`${app.url}?demo=${demo}&lang=${lang}&backend=webgl2`);
      await ready(page);
      const { text, loaded, family } = await page.evaluate(async () => {
        await document.fonts.ready;
        const face = [...document.fonts].find((f) => f.family.replaceAll('"', '') === 'Playground Math');
        const m = document.querySelector('math');
        return {
          text: [...document.querySelectorAll('math')].map((e) => e.textContent).join(''),
          loaded: face?.status,
          family: m ? getComputedStyle(m).fontFamily : '',
        };
      });
      assert.ok(text.length > 0, `${demo} (${lang}) shows no formula`);
      assert.match(family, /^"?Playground Math"?,/, `${demo} (${lang}): formulas are set in ${family}`);
      assert.equal(loaded, 'loaded', `${demo} (${lang}): the math font is ${loaded ?? 'not declared'}`);
      const missing = [...new Set(text)].filter((c) => !MATH_TEXT.includes(c));
      assert.deepEqual(missing, [], `${demo} (${lang}): characters missing from the math font: add them to MATH_TEXT in scripts/lib/math-font.mjs and run npm run font`);
    }
  });
}
