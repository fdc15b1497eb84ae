// A demo embedded in an iframe of a course page on another origin (another port): it loads, draws and
// obeys the Content-Security-Policy. Three seconds: the 86–113 s it used to take were the course page's
// server waiting, at close, for the sockets the open page kept alive (lib/server.mjs closes them).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { usePlayground } from './lib/app.mjs';
import { serve } from './lib/server.mjs';

const app = usePlayground();

/** Records CSP violations in the page (they are events, and also console errors, which fail any test). */
const WATCH = () => {
  window.__violations = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
};

test('embedded in an iframe on another origin, a demo loads, draws and obeys the policy', async () => {
  // The course site: another port is another origin.
  const site = mkdtempSync(join(tmpdir(), 'course-site-'));
  writeFileSync(join(site, 'index.html'), `<!doctype html><html lang="en"><head><link rel="icon" href="data:,"></head><body><iframe title="slerp" width="900" height="560" src="${app.url}?demo=slerp&embed=1&lang=pl"></iframe></body></html>`);
  const course = await serve(site);
  try {
    const { page } = await app.page({ origins: [new URL(course.url).origin] });
    await page.addInitScript(WATCH);
    await page.goto(`${course.url}index.html`);
    const frame = page.frameLocator('iframe');
    await frame.locator('main.demo[data-ready="true"]').waitFor({ timeout: 30_000 });
    const inner = page.frames().find((f) => f.url().startsWith(app.url));
    assert.ok(inner, 'no frame from the playground');
    assert.notEqual(new URL(inner.url()).origin, new URL(course.url).origin);
    await inner.waitForFunction(() => Number(document.querySelector('canvas.view3d')?.dataset.frames ?? 0) > 0, null, { timeout: 10_000 });
    assert.deepEqual(await inner.evaluate(() => window.__violations), []);
  } finally {
    await course.close();
  }
});
