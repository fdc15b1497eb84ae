// The slerp demo in headless Chromium, on WebGPU and on WebGL2, against the production build.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { NO_GPU_FLAGS, colourCount, differentFraction, launch, screenshotPath } from './lib/browser.mjs';

const app = usePlayground();
const openDemo = (query) => app.open(query);

for (const backend of ['webgpu', 'webgl2']) {
  describe(`slerp demo on ${backend}`, () => {
    test('draws with the backend asked for, not blank, and t moves the body', async () => {
      const { page } = await openDemo(`demo=slerp&backend=${backend}&lang=en&t=0`);
      assert.equal(await page.locator('canvas.view3d').getAttribute('data-backend'), backend);
      const at0 = await canvasShot(page, `slerp-${backend}-t0`);
      assert.ok(colourCount(at0) > 20, `canvas looks blank (${colourCount(at0)} colours)`);
      const before = await page.locator('[data-value="qt"]').textContent();
      const frames = await framesDrawn(page);
      await page.locator('input[type="range"][name="t"]').fill('1');
      await page.waitForFunction((b) => document.querySelector('[data-value="qt"]')?.textContent !== b, before);
      await nextFrame(page, frames);
      const at1 = await canvasShot(page, `slerp-${backend}-t1`);
      const changed = differentFraction(at0, at1, `slerp-${backend}-t0-t1`);
      assert.ok(changed > 0.01, `pixels at t=0 and t=1 differ in only ${(changed * 100).toFixed(2)}%`);
      await page.screenshot({ path: screenshotPath(`slerp-${backend}-page`), fullPage: true });
    });

    test('dragging orbits the camera, the wheel zooms, double-click resets', async () => {
      const { page } = await openDemo(`demo=slerp&backend=${backend}&lang=en`);
      const canvas = page.locator('canvas.view3d');
      const start = await canvasShot(page, `orbit-${backend}-start`);
      const box = await canvas.boundingBox();
      let frames = await framesDrawn(page);
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width / 2 + 160, box.y + box.height / 2 + 40, { steps: 8 });
      await page.mouse.up();
      await nextFrame(page, frames);
      const orbited = await canvasShot(page, `orbit-${backend}-orbited`);
      assert.ok(differentFraction(start, orbited, `orbit-${backend}-drag`) > 0.02, 'dragging did not change the picture');
      frames = await framesDrawn(page);
      await page.mouse.wheel(0, 400);
      await nextFrame(page, frames);
      const zoomed = await canvasShot(page, `orbit-${backend}-zoomed`);
      assert.ok(differentFraction(orbited, zoomed, `orbit-${backend}-wheel`) > 0.02, 'the wheel did not change the picture');
      frames = await framesDrawn(page);
      await canvas.dblclick();
      await nextFrame(page, frames);
      const reset = await canvasShot(page, `orbit-${backend}-reset`);
      assert.ok(differentFraction(start, reset, `orbit-${backend}-reset`) < 0.01, 'double-click did not return to the start view');
    });

    test('numbers at t=1 equal q1 (the shortest-arc end), shown as a rotation of q1', async () => {
      const { page } = await openDemo(`demo=slerp&backend=${backend}&lang=en&t=1`);
      const q1 = await page.locator('[data-value="q1"]').textContent();
      const qt = await page.locator('[data-value="qt"]').textContent();
      // The page writes a real minus sign (U+2212); JSON wants a hyphen.
      const parse = (s) => JSON.parse(s.replaceAll('−', '-'));
      const a = parse(q1), b = parse(qt);
      const dot = a.reduce((s, v, i) => s + v * b[i], 0);
      assert.ok(Math.abs(Math.abs(dot) - 1) < 1e-3, `q(1) = ${qt} is not the rotation q1 = ${q1}`);
    });
  });
}

describe('slerp demo without any GPU access', () => {
  test('shows a readable message instead of a blank canvas, with no uncaught exception', async () => {
    const noGpu = await launch(NO_GPU_FLAGS);
    try {
      const { page } = await app.page({ context: noGpu });
      await page.goto(`${app.url}?demo=slerp&lang=en`);
      const msg = page.locator('.gpu-message');
      await msg.waitFor({ timeout: 30_000 });
      assert.match(await msg.textContent(), /No access to 3D graphics/);
      assert.equal(await page.locator('canvas.view3d').count(), 0);
      // The numbers still work without a GPU.
      assert.match(await page.locator('[data-value="qt"]').textContent(), /^\[/);
      await page.screenshot({ path: screenshotPath('slerp-no-gpu-page'), fullPage: true });
    } finally {
      await noGpu.close();
    }
  });
});
