// The page's own security: the built site ships a Content-Security-Policy (scripts from itself plus
// 'wasm-unsafe-eval', no inline script or style, no other origin), and it is in force. Every page of every
// browser test runs under it: a violation is a console error, and a request to another origin a problem
// (lib/browser.mjs), either of which fails the test that caused it. A demo embedded from another origin:
// embed.test.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DIST, usePlayground } from './lib/app.mjs';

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
  // Course sites embed the demos from their own origin (embed.test.mjs embeds one): nothing in the
  // page may forbid being framed.
  assert.equal(directives['frame-ancestors'], undefined, 'frame-ancestors would stop course sites embedding a demo');
  assert.doesNotMatch(html, /x-frame-options/i, 'X-Frame-Options would stop course sites embedding a demo');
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
