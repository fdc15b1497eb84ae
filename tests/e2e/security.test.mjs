// The page's own security: the built site ships a Content-Security-Policy (scripts from itself plus
// 'wasm-unsafe-eval', no inline script or style, no other origin), every demo runs under it with no
// violation and no request outside the served origin, and it still works embedded in an iframe on
// another origin.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { DIST, ready, usePlayground } from './lib/app.mjs';
import { DEMOS } from './lib/demos.mjs';
import { serve } from './lib/server.mjs';

const app = usePlayground();

/** Records CSP violations in the page (they are events, and also console errors, which fail any test). */
const WATCH = () => {
  window.__violations = [];
  document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
};

test('the built index.html carries the policy', () => {
  const html = readFileSync(join(DIST, 'index.html'), 'utf8');
  const csp = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1];
  assert.ok(csp, 'no Content-Security-Policy meta tag in web/dist/index.html');
  const directives = Object.fromEntries(csp.split(';').map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
  assert.deepEqual(directives['script-src'], ["'self'", "'wasm-unsafe-eval'"]);
  assert.deepEqual(directives['style-src'], ["'self'"]);
  assert.deepEqual(directives['default-src'], ["'self'"]);
  assert.ok(!csp.includes('unsafe-inline') && !csp.includes("'unsafe-eval'"), csp);
});

test('the policy is in force: an inline style and an inline script are refused', async () => {
  const { page } = await app.page({ allow: [/(Applying inline style|Executing inline script) violates the following Content Security Policy/] });
  await page.addInitScript(WATCH);
  await page.goto(`${app.url}?lang=en`);
  await page.waitForSelector('main.index[data-ready="true"]');
  const ran = await page.evaluate(async () => {
    window.__inline = false;
    const style = document.createElement('style');
    style.textContent = 'body { margin-left: 77px; }';
    document.head.append(style);
    const script = document.createElement('script');
    script.textContent = 'window.__inline = true;';
    document.head.append(script);
    await new Promise((r) => setTimeout(r, 50));
    return { inline: window.__inline, styled: getComputedStyle(document.body).marginLeft === '77px' };
  });
  assert.deepEqual(ran, { inline: false, styled: false });
  const v = await page.evaluate(() => window.__violations);
  assert.ok(v.some((x) => x.startsWith('style-src')) && v.some((x) => x.startsWith('script-src')), `violations seen: ${v.join(', ')}`);
});

for (const backend of ['webgpu', 'webgl2']) {
  test(`${backend}: the index and every demo run under the policy, with no request to another origin`, async () => {
    const { page } = await app.page();
    await page.addInitScript(WATCH);
    const foreign = [];
    const origin = new URL(app.url).origin;
    page.on('request', (r) => {
      const u = new URL(r.url());
      if (u.origin !== origin && u.protocol !== 'data:') foreign.push(r.url());
    });
    await page.goto(`${app.url}?lang=pl`);
    await page.waitForSelector('main.index[data-ready="true"]');
    for (const demo of Object.keys(DEMOS)) {
      await page.goto(`${app.url}?demo=${demo}&backend=${backend}`);
      await ready(page);
      assert.deepEqual(await page.evaluate(() => window.__violations), [], `${demo}: policy violations`);
    }
    assert.deepEqual(foreign, [], 'requests outside the served origin');
  });
}

test('embedded in an iframe on another origin, a demo loads, draws and obeys the policy', async () => {
  // The course site: another port is another origin.
  const site = mkdtempSync(join(tmpdir(), 'course-site-'));
  writeFileSync(join(site, 'index.html'), `<!doctype html><html lang="en"><head><link rel="icon" href="data:,"></head><body><iframe title="slerp" width="900" height="560" src="${app.url}?demo=slerp&embed=1&lang=pl"></iframe></body></html>`);
  const course = await serve(site);
  try {
    const { page } = await app.page();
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
