// Headless Chromium for the end-to-end tests, with the flags that make WebGPU and WebGL2 draw
// (chrome-flags.mjs), pages that collect every console error and uncaught exception, and screenshots
// decoded and compared with pngjs and pixelmatch.
import { chromium } from 'playwright-core';
import { existsSync, mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { BASE_FLAGS, GPU_FLAGS } from './chrome-flags.mjs';

export const OUTPUT = join(import.meta.dirname, '..', '..', '..', 'test-output', 'e2e');

export { GPU_FLAGS, NO_GPU_FLAGS } from './chrome-flags.mjs';

export function chromePath() {
  const p = process.env.CHROME_PATH || '/usr/bin/chromium';
  if (!existsSync(p)) {
    throw new Error(`no Chromium at ${p}: apt-get install -y chromium chromium-driver, or set CHROME_PATH`);
  }
  return p;
}

export async function launch(flags = GPU_FLAGS) {
  const userDataDir = mkdtempSync(join(tmpdir(), 'playground-chrome-'));
  return chromium.launchPersistentContext(userDataDir, {
    executablePath: chromePath(),
    headless: true,
    args: [...BASE_FLAGS, ...flags],
    viewport: { width: 1200, height: 800 },
    deviceScaleFactor: 1,
  });
}

/**
 * A new page whose console errors, uncaught exceptions and requests to any origin but `origins` (the
 * servers the test started; data:, blob: and about: URLs are the page's own) are collected in `problems`.
 * The playground is one static folder: a font, a script or a beacon from anywhere else is a fault, which
 * this makes every page of every test check. With no `origins`, requests are not checked.
 */
export async function openPage(context, { origins = null } = {}) {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
  if (origins) {
    page.on('request', (r) => {
      const u = new URL(r.url());
      if (['data:', 'blob:', 'about:'].includes(u.protocol)) return;
      if (!origins.includes(u.origin)) problems.push(`a request to another origin: ${r.url()} (only ${origins.join(', ')} is served)`);
    });
  }
  return { page, problems };
}

export function screenshotPath(name) {
  mkdirSync(OUTPUT, { recursive: true });
  return join(OUTPUT, `${name}.png`);
}

/** A Chromium screenshot (PNG bytes) as `{ width, height, data }` with RGBA `data`. */
export function decodePng(buf) {
  return PNG.sync.read(buf);
}

/** How many distinct colours (quantised to 4 bits a channel) an image has: 1–2 means blank. */
export function colourCount(img) {
  const seen = new Set();
  for (let i = 0; i < img.data.length; i += 4) {
    seen.add(((img.data[i] >> 4) << 8) | ((img.data[i + 1] >> 4) << 4) | (img.data[i + 2] >> 4));
  }
  return seen.size;
}

/**
 * The fraction of pixels that differ between two images of one size, by pixelmatch (perceptual YIQ
 * distance over `threshold`, anti-aliased edge pixels not counted). With `name`, writes
 * `test-output/e2e/<name>-difference.png` (differences red, the rest faded).
 */
export function differentFraction(a, b, name = null) {
  if (a.width !== b.width || a.height !== b.height) return 1;
  const diff = name ? new PNG({ width: a.width, height: a.height }) : null;
  const n = pixelmatch(a.data, b.data, diff?.data ?? null, a.width, a.height, { threshold: 0.1 });
  if (diff) writeFileSync(screenshotPath(`${name}-difference`), PNG.sync.write(diff));
  return n / (a.width * a.height);
}
