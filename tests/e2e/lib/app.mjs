// The setup every browser test file shares: the production build served on a free loopback port, one
// Chromium with the GPU flags for the whole file, pages that fail their test by themselves on any
// console error or uncaught exception (checked after each test, for every page the test opened), and
// waits on the frames the page reports drawing instead of on time.
import { after, afterEach, before } from 'node:test';
import { join } from 'node:path';
import { serve } from './server.mjs';
import { GPU_FLAGS, decodePng, launch, openPage, screenshotPath } from './browser.mjs';

export const DIST = join(import.meta.dirname, '..', '..', '..', 'web', 'dist');

/**
 * Registers the file's hooks; the returned object's fields are set once `before` has run. After each
 * test, every page it opened through `app.page` / `app.open` is closed, and the test fails when any of
 * them logged a console error, threw or asked another origin for anything, except for messages matching
 * that page's `allow` patterns.
 */
export function usePlayground() {
  const pages = [];
  const app = {
    server: null,
    context: null,
    get url() {
      return app.server.url;
    },
    /**
     * A new tracked page in `context` (default: the file's browser); requests may go to the playground's
     * server and to the `origins` given (another server the test started).
     */
    async page({ context = app.context, allow = [], origins = [] } = {}) {
      const p = await openPage(context, { origins: [new URL(app.server.url).origin, ...origins] });
      pages.push({ ...p, allow });
      return p;
    },
    /** Opens `?query` in a tracked page and waits until the demo is ready and has settled. */
    async open(query, opts = {}) {
      const p = await app.page(opts);
      await p.page.goto(`${app.server.url}?${query}`);
      await ready(p.page);
      return p;
    },
  };
  before(async () => {
    app.server = await serve(DIST);
    app.context = await launch(GPU_FLAGS);
  });
  afterEach(async () => {
    const found = [];
    for (const { page, problems, allow } of pages.splice(0)) {
      const url = page.url();
      await page.close().catch(() => undefined);
      for (const p of problems) if (!allow.some((re) => re.test(p))) found.push(`${url}: ${p}`);
    }
    if (found.length) throw new Error(`the page reported problems:\n  ${found.join('\n  ')}`);
  });
  after(async () => {
    await app.context?.close();
    await app.server?.close();
  });
  return app;
}

/** Waits for `data-ready` (the first frame is on screen), then for the page to settle. */
export async function ready(page) {
  await page.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
  await settled(page);
}

/**
 * Waits two animation frames: a 3D frame requested before the call is drawn in the first (the view
 * draws on requestAnimationFrame), and presented by the second. No fixed sleep.
 */
export function settled(page) {
  return page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
}

/** How many frames the page's first 3D view has presented (`data-frames` on its canvas). */
export async function framesDrawn(page) {
  return Number((await page.locator('canvas.view3d').first().getAttribute('data-frames')) ?? 0);
}

/** Waits until the 3D view has presented a frame after the `since`-th, then for the page to settle. */
export async function nextFrame(page, since) {
  await page.waitForFunction((n) => Number(document.querySelector('canvas.view3d')?.dataset.frames ?? 0) > n, since, { timeout: 10_000 });
  await settled(page);
}

/** The 3D canvas as decoded RGBA, also written to test-output/e2e/<name>.png. */
export async function canvasShot(page, name) {
  return decodePng(await page.locator('canvas.view3d').screenshot({ path: screenshotPath(name) }));
}
