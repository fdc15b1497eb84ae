// The rigid-body demo in the browser, on both backends: four boxes drawn and moving as time plays; the
// table's numbers follow the moment shown (the exponential map's det R and ‖q‖ stay 1, the matrix's det R
// grows); the default start reports the methods that diverge and when; the closed-form period and the
// measured one agree; the start and the step are kept in the link.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { differentFraction } from './lib/browser.mjs';
import { shownNumber } from './lib/demos.mjs';

const app = usePlayground();
const cell = (page, integrator, key) => page.locator(`tr[data-integrator="${integrator}"] [data-value="${key}"]`).textContent();

for (const backend of ['webgpu', 'webgl2']) {
  describe(`rigid-body on ${backend}`, () => {
    test('four boxes tumble as time plays; the table follows the moment shown', async () => {
      const { page } = await app.open(`demo=rigid-body&backend=${backend}&lang=en`);
      assert.equal(await page.locator('tbody tr').count(), 4);
      assert.equal(shownNumber(await cell(page, 'matrix-euler', 'det')), 1);
      const before = await canvasShot(page, `rigid-${backend}-before`);
      const frames = await framesDrawn(page);
      await page.click('button.play');
      await page.waitForFunction(() => Number(document.querySelector('[name="t"]').value) > 1.5);
      await page.click('button.play');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `rigid-${backend}-after`);
      assert.ok(differentFraction(before, after, `rigid-${backend}`) > 0.003, 'playing did not move the boxes');
      assert.ok(shownNumber(await cell(page, 'matrix-euler', 'det')) > 1.001, 'explicit Euler on the matrix kept det R = 1');
      assert.equal(shownNumber(await cell(page, 'exponential-map', 'det')), 1);
      assert.equal(shownNumber(await cell(page, 'exponential-map', 'norm')), 1);
    });
  });
}

describe('rigid-body: the numbers the page states', () => {
  test('the default start: two methods diverge, named with their times; the periods agree', async () => {
    const { page } = await app.open('demo=rigid-body&backend=webgl2&lang=pl&t=12');
    const notice = await page.locator('[data-value="rigid-notice"]').textContent();
    assert.match(notice, /jawna\smetoda\sEulera\sdla\smacierzy\sobrotu:\srozbiegła\ssię\sw\st\s=\s\d+,\d\d\ss/);
    assert.match(notice, /metoda\sEulera\sdla\skwaternionu,\sbez\snormalizacji:\srozbiegła\ssię\sw\st\s=\s\d+,\d\d\ss/);
    assert.doesNotMatch(notice, /odwzorowanie wykładnicze/);
    assert.match(await cell(page, 'quaternion-euler-unnormalized', 'status'), /rozbiegła się/);
    const period = shownNumber((await page.locator('[data-value="period"]').textContent()));
    const measured = shownNumber((await page.locator('[data-value="measured-period"]').textContent()));
    assert.ok(Math.abs(measured / period - 1) < 0.01, `period ${period} s, measured ${measured} s`);
    // Past its divergence the matrix rule has no step to grow by.
    assert.match(await page.locator('[data-value="det-growth"]').textContent(), /rozbiegła się/);
  });

  test('a spin about the largest axis has no flips; a smaller step is kept in the link', async () => {
    const { page } = await app.open('demo=rigid-body&backend=webgl2&lang=en');
    await page.selectOption('select[name="axis"]', 'largest');
    await page.selectOption('select[name="dt"]', '1');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('dt') === '1');
    assert.equal(new URL(page.url()).searchParams.get('axis'), 'largest');
    assert.equal(await page.locator('[data-value="measured-period"]').textContent(), '—');
    assert.equal(await page.locator('[data-value="rigid-notice"]').isHidden(), true, 'nothing diverges at 1 ms');
    // The matrix rule's det growth this step: 1 + |ω|²Δt², above 1 while the body spins, tiny at 1 ms.
    const growth = shownNumber(await page.locator('[data-value="det-growth"]').textContent());
    assert.ok(growth > 1 && growth < 1.01, `det(I + Δt[ω]×) = ${growth}`);
  });
});
