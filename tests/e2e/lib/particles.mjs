// The particles demo's page, for its tests in both tiers: a readout's text, and playing until a count.
import { framesDrawn, nextFrame } from './app.mjs';

/** The text of the readout `key`. */
export const value = (page, key) => page.locator(`[data-value="${key}"]`).first().textContent();

/** Plays until `count` shows at least `n`, then pauses and waits for the frame that shows it. */
export async function playUntil(page, n) {
  const frames = await framesDrawn(page);
  await page.click('button.play');
  await page.waitForFunction((least) => Number.parseFloat(document.querySelector('[data-value="count"]').textContent.replace(/\s/g, '')) >= least, n, { timeout: 60_000 });
  await page.click('button.play');
  await nextFrame(page, frames);
}

