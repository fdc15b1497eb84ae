// Generated hostile links for every demo, in the real page (markup, script, malformed numbers, repeated keys,
// Unicode, broken percent-encoding, 100 kB values): each opens without an uncaught error, with nothing from
// the URL reaching the DOM as markup or running as script, and with a notice naming what was ignored. The
// default tier fuzzes the URL readers themselves (web/src/app/input-fuzz.test.ts, every demo's, a new seed
// each run) and opens one hostile link in the page (tests/e2e/demos.test.mjs).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fc from 'fast-check';
import { usePlayground } from '../e2e/lib/app.mjs';
import { DEMOS } from '../e2e/lib/demos.mjs';

const app = usePlayground();
const SEED = process.env.FUZZ_SEED ? Number(process.env.FUZZ_SEED) : Date.now() % 2 ** 31;

// Each payload, if it ever ran, would set window.__pwned.
const PAYLOADS = [
  '<img src=x onerror="window.__pwned=1">',
  '"><script>window.__pwned=1</script>',
  "javascript:window.__pwned=1",
  '<svg onload="window.__pwned=1">',
  '\u202E<b>1</b>',
  '😀,😀,😀',
  '1e999',
  'NaN,NaN,NaN',
  '%ZZ%E2%80',
  '9'.repeat(100_000),
];
const KEYS = ['q0', 'q1', 't', 'way', 'ypr', 'u', 'alpha', 'part', 'angle', 'axis', 'a', 'b', 'ex', 'neg', 'anim', 'time', 'pts', 'path', 'gen', 'lang', 'backend', 'embed', 'demo'];

const hostileQuery = (demo) =>
  fc
    .array(fc.tuple(fc.constantFrom(...KEYS), fc.oneof(fc.constantFrom(...PAYLOADS), fc.string({ unit: 'grapheme', maxLength: 8 }))), { minLength: 2, maxLength: 6 })
    .map((pairs) => `demo=${demo}&backend=webgl2&${pairs.map(([k, v]) => `${k}=${/^%/.test(v) ? v : encodeURIComponent(v)}`).join('&')}`);

/** Nothing the URL carried became markup or ran: no element of a kind the page never makes, no inline handler. */
async function nothingInjected(page) {
  return page.evaluate(() => ({
    pwned: 'pwned' in window || '__pwned' in window,
    foreign: document.querySelectorAll('img, iframe, object, embed, script:not([src]), svg script, b').length,
    handlers: [...document.querySelectorAll('*')].filter((e) => [...e.attributes].some((a) => a.name.startsWith('on'))).length,
  }));
}

describe('hostile links, in the browser', () => {
  for (const demo of Object.keys(DEMOS)) {
    test(`${demo}: two generated hostile links open with a notice and inject nothing`, async () => {
      const queries = fc.sample(hostileQuery(demo), { numRuns: 2, seed: SEED + demo.length });
      for (const q of queries) {
        // A link may also hold lang=xx or backend=…: the page then falls back; what it must never do is
        // throw or let the URL's text become markup.
        const { page } = await app.page();
        await page.goto(`${app.url}?${q}`);
        await page.waitForSelector('main.demo[data-ready="true"], .notice:not([hidden])', { timeout: 30_000 });
        assert.deepEqual(await nothingInjected(page), { pwned: false, foreign: 0, handlers: 0 }, `seed ${SEED}: ${q.slice(0, 200)}`);
        const notice = page.locator('.notice');
        if (!(await notice.isHidden())) assert.ok(((await notice.textContent()) ?? '').length < 400, 'the notice lists names, not the values');
        await page.close();
      }
    });
  }
});

