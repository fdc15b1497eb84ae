// The sky demo in the browser, on both backends: the renderer draws with the animated light (a blue sky
// at one o'clock, a dark one at two at night, the sun 58° up at its 13:00 key); playing moves the hour and
// the clouds; the prediction of Catmull-Rom's overshoot is checked against the readout; the demo embedded at
// 900 × 560.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, settled, usePlayground } from './lib/app.mjs';
import { differentFraction, screenshotPath } from './lib/browser.mjs';
import { move, shownNumber } from './lib/demos.mjs';

const app = usePlayground();
const value = (page, key) => page.locator(`[data-value="${key}"]`).first().textContent();
/** The mean colour of the canvas's top rows (the sky, above the scene). */
function skyColor(rgba, width) {
  const sum = [0, 0, 0];
  const n = width * 6;
  for (let i = 0; i < n; i++) for (let k = 0; k < 3; k++) sum[k] += rgba.data[4 * i + k];
  return sum.map((v) => v / n);
}

for (const backend of ['webgpu', 'webgl2']) {
  describe(`sky on ${backend}`, () => {
    test('the light is the hour\'s: a blue sky at 13:00 with the sun at its key, a dark one at night', async () => {
      const { page } = await app.open(`demo=sky&backend=${backend}&lang=pl&hour=13`);
      assert.equal(shownNumber(await value(page, 'elevation')), 58, 'the 13:00 key puts the sun 58° up');
      assert.equal(shownNumber(await value(page, 'intensity')), 1);
      const noon = await canvasShot(page, `sky-${backend}-13h`);
      const [r, g, b] = skyColor(noon, noon.width);
      assert.ok(b > r + 40 && b > 150, `the noon sky is not blue: ${[r, g, b].map(Math.round)}`);
      const frames = await framesDrawn(page);
      await move(page, 'hour', '2');
      await nextFrame(page, frames);
      const night = await canvasShot(page, `sky-${backend}-2h`);
      const dark = skyColor(night, night.width);
      assert.ok(dark.every((c) => c < 40), `the night sky is not dark: ${dark.map(Math.round)}`);
      assert.ok(shownNumber(await value(page, 'elevation')) < 0, 'the sun is below the horizon at 2:00');
      assert.equal(shownNumber(await value(page, 'intensity')), 0);
    });

    test('playing moves the hour and the clouds', async () => {
      const { page } = await app.open(`demo=sky&backend=${backend}&lang=en`);
      const before = await canvasShot(page, `sky-${backend}-before`);
      const hour = await value(page, 'hour');
      const frames = await framesDrawn(page);
      await page.click('button.play');
      await page.waitForFunction(() => Number.parseFloat(document.querySelector('[data-value="cloud-time"]').textContent) > 1);
      await page.click('button.play');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `sky-${backend}-after`);
      assert.notEqual(await value(page, 'hour'), hour);
      assert.ok(differentFraction(before, after, `sky-${backend}`) > 0.01, 'the picture did not change');
    });
  });
}

describe('sky: the prediction, the clouds, the embed', () => {
  test('predicting Catmull-Rom\'s overshoot: the readout shows the curve below zero at 3:00', async () => {
    const { page } = await app.open('demo=sky&backend=webgl2&lang=pl&interp=linear');
    await page.click('[data-answer="predictZero"]');
    await settled(page);
    assert.equal(await page.locator('[data-value="predict-verdict"]').isVisible(), true);
    assert.match(await value(page, 'predict-verdict'), /^Nie\./);
    assert.equal(await page.locator('select[name="interp"]').inputValue(), 'catmull-rom');
    assert.equal(await value(page, 'hour'), '3:00');
    assert.ok(shownNumber(await value(page, 'raw-intensity')) < -0.01, 'the curve is below zero at 3:00');
    assert.equal(shownNumber(await value(page, 'intensity')), 0, 'the light is kept at zero');
    await page.click('[data-answer="predictBelow"]');
    assert.match(await value(page, 'predict-verdict'), /^Tak\./);
    await page.waitForFunction(() => /interp=catmull-rom/.test(location.search) && /hour=3\b/.test(location.search));
  });

  test('a higher threshold, fewer clouds and more sunshine; the seed changes the clouds', async () => {
    const { page } = await app.open('demo=sky&backend=webgl2&lang=en&hour=12');
    const cover = async () => shownNumber(await value(page, 'cover'));
    const sunshine = async () => shownNumber(await value(page, 'sunshine'));
    const [c0, s0] = [await cover(), await sunshine()];
    await move(page, 'threshold', '0.4');
    assert.ok((await cover()) < c0 && (await sunshine()) > s0, 'the threshold did not thin the clouds');
    await move(page, 'threshold', '-0.4');
    assert.ok((await cover()) > c0 && (await sunshine()) < s0, 'the threshold did not thicken the clouds');
    await move(page, 'threshold', '0.05');
    assert.equal(await cover(), c0);
    await move(page, 'seed', '7');
    assert.notEqual(await cover(), c0, 'another seed, the same clouds');
  });

  test('embedded at 900 × 560 it draws and fits its controls', async () => {
    const { page } = await app.page();
    await page.setViewportSize({ width: 900, height: 560 });
    await page.goto(`${app.url}?demo=sky&embed=1&lang=pl&backend=webgl2`);
    await page.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
    await settled(page);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(overflow <= 0, `the page is ${overflow} px wider than the frame`);
    await page.screenshot({ path: screenshotPath('embed-sky') });
  });
});
