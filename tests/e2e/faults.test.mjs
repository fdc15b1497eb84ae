// GPU faults, injected on both backends: the device lost (WebGPU: device.destroy() through the renderer's
// test hook; WebGL2: WEBGL_lose_context) shows the message with Retry, and Retry draws again; lost while
// the page is hidden, it starts again by itself when shown; a hidden page draws nothing; a 0 × 0 canvas, a
// canvas far larger than the device's largest texture and a demo in a hidden iframe neither panic nor log
// an error, and drawing resumes. Every page fails its test on any console error (lib/app.mjs).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';

const app = usePlayground();

/** Makes the page report itself hidden or shown (document.hidden, visibilityState) and fires visibilitychange. */
function setHidden(page, hidden) {
  return page.evaluate((h) => {
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => h });
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => (h ? 'hidden' : 'visible') });
    document.dispatchEvent(new Event('visibilitychange'));
  }, hidden);
}

/** The browser's own notes about a context it was told to lose are not the page's errors. */
const LOSS_NOTES = [/CONTEXT_LOST_WEBGL/, /WebGL context was lost/i, /Device was destroyed|device.*lost/i];

for (const backend of ['webgpu', 'webgl2']) {
  describe(`GPU faults on ${backend}`, () => {
    test('device lost: the message with Retry, and Retry draws again', async () => {
      const { page } = await app.open(`demo=slerp&lang=en&backend=${backend}`, { allow: LOSS_NOTES });
      // The worst order: a frame drawn at once after the loss, before the device-lost callback has run;
      // nothing else asks for a frame, so only the view's once-a-second check can notice.
      await page.evaluate(() => {
        const view = globalThis.playground.views[0];
        view.loseForTests();
        view.drawNowForTests();
      });
      const box = page.locator('.gpu-message[role="alert"]');
      // Under load the device-lost callback can take seconds to arrive (a clean-clone run under a busy machine took over 10).
      await box.waitFor({ timeout: 30_000 });
      assert.match(await box.textContent(), /The graphics device stopped drawing/);
      await box.locator('button', { hasText: 'Try again' }).click();
      await page.waitForSelector('canvas.view3d[data-backend]', { timeout: 30_000 });
      const frames = await framesDrawn(page);
      await page.locator('[name="t"]').fill('0.8');
      await nextFrame(page, frames);
      assert.equal(await page.locator('.gpu-message').count(), 0);
      assert.equal(await page.locator('canvas.view3d').getAttribute('data-backend'), backend);
    });

    test('lost while hidden: no message, and drawing starts again when the page is shown', async () => {
      const { page } = await app.open(`demo=ypr&lang=pl&backend=${backend}`, { allow: LOSS_NOTES });
      // The lost canvas is marked: what draws afterwards must be a new one, on a new device.
      await page.locator('canvas.view3d').evaluate((c) => {
        c.dataset.lost = '1';
      });
      await setHidden(page, true);
      await page.evaluate(() => globalThis.playground.views[0].loseForTests());
      await page.waitForTimeout(300);
      assert.equal(await page.locator('.gpu-message').count(), 0, 'no message while nobody looks');
      await setHidden(page, false);
      await page.waitForFunction(() => {
        const c = document.querySelector('canvas.view3d');
        return c && !c.dataset.lost && c.dataset.backend && !document.querySelector('.gpu-message');
      }, null, { timeout: 30_000 });
      const frames = await framesDrawn(page);
      await page.locator('[name="ypr-yaw"]').fill('100');
      await nextFrame(page, frames);
    });

    test('a hidden page draws nothing, and draws again when shown', async () => {
      const { page } = await app.open(`demo=slerp&lang=en&backend=${backend}`);
      await setHidden(page, true);
      const frames = await framesDrawn(page);
      await page.locator('[name="t"]').fill('0.9');
      await page.waitForTimeout(300);
      assert.equal(await framesDrawn(page), frames, 'drew while hidden');
      await setHidden(page, false);
      await nextFrame(page, frames);
    });

    test('a 0 × 0 canvas and a canvas wider than the largest texture: no error, drawing resumes', async () => {
      const { page } = await app.open(`demo=quaternions&lang=en&backend=${backend}`);
      const host = page.locator('.view-host').first();
      await host.evaluate((el) => {
        el.style.width = '0px';
        el.style.height = '0px';
      });
      await page.locator('[name="angle"]').fill('120');
      await page.waitForTimeout(300);
      await host.evaluate((el) => {
        el.style.width = '';
        el.style.height = '';
      });
      let frames = await framesDrawn(page);
      await page.locator('[name="angle"]').fill('130');
      await nextFrame(page, frames);
      // 40,000 CSS px wide: beyond any device's maxTextureDimension2D (8,192 to 16,384 here).
      await host.evaluate((el) => {
        el.style.width = '40000px';
      });
      await page.waitForTimeout(200);
      const width = await page.locator('canvas.view3d').evaluate((c) => c.width);
      assert.ok(width > 0 && width <= 16_384, `drawing buffer ${width} px wide`);
      frames = await framesDrawn(page);
      await page.locator('[name="angle"]').fill('140');
      await nextFrame(page, frames);
    });
  });
}

test('a demo in a hidden iframe: no error while hidden, ready once shown', async () => {
  const { page } = await app.page();
  await page.goto(`${app.url}?lang=en`);
  await page.evaluate((src) => {
    const f = document.createElement('iframe');
    f.src = src;
    f.style.display = 'none';
    f.width = '900';
    f.height = '560';
    document.body.append(f);
  }, `${app.url}?demo=slerp&embed=1&lang=en&backend=webgl2`);
  await page.waitForTimeout(1500);
  await page.evaluate(() => {
    document.querySelector('iframe').style.display = '';
  });
  const frame = page.frames().find((f) => f.url().includes('demo=slerp'));
  assert.ok(frame, 'the iframe loaded');
  await frame.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
});
