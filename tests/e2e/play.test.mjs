// Every demo's own player, as a student presses it: Play runs the demo's animation loop (its model, math,
// plots and scene every frame), the picture moves, Pause stops it and nothing draws afterwards. A console
// error or an exception in any demo's frame loop fails here, in the default tier; the long sessions of every
// demo (memory over 2,000 frames) are the soak tier's (tests/soak/sessions.test.mjs). The demos take the two
// backends by turns: the loop is the page's, the same on either; the pictures on both are demos.test.mjs's.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, ready, settled, usePlayground } from './lib/app.mjs';
import { differentFraction } from './lib/browser.mjs';
import { PLAYING } from './lib/sessions.mjs';

const app = usePlayground();
/** Frames the loop must draw before Pause: every per-frame path runs in each (a real loop in a software-composited page costs 0.15–0.6 s a frame here). */
const FRAMES = 8;

Object.keys(PLAYING).forEach((demo, i) => {
  const backend = i % 2 ? 'webgl2' : 'webgpu';
  test(`${demo} on ${backend}: Play draws frame after frame and moves the picture; Pause stops it`, async () => {
    // A small window: the page's compositing, in software here, is most of a real frame's time.
    const { page } = await app.page();
    await page.setViewportSize({ width: 480, height: 360 });
    await page.goto(`${app.url}?demo=${demo}&backend=${backend}&lang=en`);
    await ready(page);
    const play = page.locator('button.play').first();
    const before = await canvasShot(page, `play-${demo}-${backend}-before`);
    const start = await framesDrawn(page);
    await play.click();
    assert.equal(await play.getAttribute('aria-pressed'), 'true');
    await page.waitForFunction((n) => Number(document.querySelector('canvas.view3d').dataset.frames) >= n, start + FRAMES, { timeout: 30_000 });
    await play.click();
    assert.equal(await play.getAttribute('aria-pressed'), 'false');
    await settled(page);
    const after = await canvasShot(page, `play-${demo}-${backend}-after`);
    // A few frames move little (the smoke has just begun); a frozen loop changes no pixel at all.
    assert.ok(differentFraction(before, after, `play-${demo}-${backend}`) > 1e-4, `${demo}: playing did not change the picture`);
    const paused = await framesDrawn(page);
    await page.waitForTimeout(300);
    assert.equal(await framesDrawn(page), paused, `${demo}: frames are still drawn after Pause`);
  });
});
