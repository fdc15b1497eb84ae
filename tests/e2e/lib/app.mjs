// The setup every browser test file shares: the production build served on a free loopback port, one
// Chromium with the GPU flags for the whole file, a way to open a demo and wait for its first frame, and
// a screenshot of its 3D canvas.
import { after, before } from 'node:test';
import { join } from 'node:path';
import { serve } from './server.mjs';
import { GPU_FLAGS, decodePng, launch, openPage, screenshotPath } from './browser.mjs';

export const DIST = join(import.meta.dirname, '..', '..', '..', 'web', 'dist');

/** Registers the file's before/after hooks; the returned object's fields are set once `before` has run. */
export function usePlayground() {
  const app = {
    server: null,
    context: null,
    get url() {
      return app.server.url;
    },
    /** Opens `?query`, waits for `data-ready` (and `settleMs` more); fails the test on console errors later. */
    async open(query, settleMs = 0) {
      const { page, problems } = await openPage(app.context);
      await page.goto(`${app.server.url}?${query}`);
      await page.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
      if (settleMs) await page.waitForTimeout(settleMs);
      return { page, problems };
    },
  };
  before(async () => {
    app.server = await serve(DIST);
    app.context = await launch(GPU_FLAGS);
  });
  after(async () => {
    await app.context?.close();
    await app.server?.close();
  });
  return app;
}

/** The 3D canvas as decoded RGBA, also written to test-output/e2e/<name>.png. */
export async function canvasShot(page, name) {
  return decodePng(await page.locator('canvas.view3d').screenshot({ path: screenshotPath(name) }));
}
