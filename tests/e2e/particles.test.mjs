// The particles demo in the browser, on both backends: nothing moves until Play; playing, the smoke fills
// (particles counted, none lost) and the picture changes; the fluid's drops and the crowd's airplanes draw;
// the seed is in the link and the same link gives the same run. 100,000 particles: tests/soak/particles.test.mjs.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, usePlayground } from './lib/app.mjs';
import { playUntil, value } from './lib/particles.mjs';
import { differentFraction } from './lib/browser.mjs';
import { shownNumber } from './lib/demos.mjs';

const app = usePlayground();
for (const backend of ['webgpu', 'webgl2']) {
  describe(`particles on ${backend}`, () => {
    test('smoke: nothing plays until asked; playing, it fills, loses nothing, and the picture changes', async () => {
      const { page } = await app.open(`demo=particles&backend=${backend}&lang=en`);
      assert.equal(shownNumber(await value(page, 'count')), 0, 'nothing is born until Play');
      const before = await canvasShot(page, `particles-${backend}-before`);
      await playUntil(page, 3000);
      const after = await canvasShot(page, `particles-${backend}-after`);
      assert.ok(differentFraction(before, after, `particles-${backend}`) > 0.003, 'no smoke was drawn');
      assert.equal(shownNumber(await value(page, 'lost')), 0);
      assert.ok(shownNumber(await value(page, 'sim-time')) > 0.2);
      // The view's text alternative follows the particles (throttled), not the emitter's marker sphere.
      await page.waitForFunction(() => /^Smoke: \d+ particles moving/.test(document.querySelector('[data-value="view-summary"]').textContent));
    });

    test('the fluid draws its drops and the crowd its airplanes', async () => {
      for (const preset of ['fluid', 'crowd']) {
        const { page } = await app.open(`demo=particles&backend=${backend}&lang=en&preset=${preset}`);
        const shot = await canvasShot(page, `particles-${backend}-${preset}`);
        const empty = await (async () => {
          const p = await app.open(`demo=particles&backend=${backend}&lang=en&preset=smoke`);
          return canvasShot(p.page, `particles-${backend}-empty`);
        })();
        assert.ok(differentFraction(empty, shot, `particles-${backend}-${preset}`) > 0.01, `${preset}: nothing drawn beyond the empty smoke scene`);
        // Only the controls of the chosen system show: the emitter's count and the crowd's agents each in their own.
        assert.equal(await page.locator('select[name="count"]').isVisible(), false, `${preset}: the particle count shows`);
        assert.equal(await page.locator('select[name="agents"]').isVisible(), preset === 'crowd');
        assert.equal(await page.locator('input[name="viscosity"]').isVisible(), preset === 'fluid');
      }
    });
  });
}

describe('particles: the link and the seed', () => {
  test('the seed is in the link, and the same link gives the same run', async () => {
    const run = async () => {
      const { page } = await app.open('demo=particles&backend=webgl2&lang=en&preset=fountain&seed=77');
      for (let i = 0; i < 30; i++) await page.click('[data-action="step"]');
      return { count: await value(page, 'count'), born: await value(page, 'born'), url: page.url() };
    };
    const a = await run();
    const b = await run();
    assert.equal(new URL(a.url).searchParams.get('seed'), '77');
    assert.equal(a.count, b.count);
    assert.ok(shownNumber(a.count) > 0);
    const { page } = await app.open('demo=particles&backend=webgl2&lang=en&preset=fountain&seed=77');
    await page.click('[data-action="seed"]');
    assert.notEqual(new URL(page.url()).searchParams.get('seed'), '77', 'another seed is written to the link');
  });
});
