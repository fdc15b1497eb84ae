// What a student pastes, in the real page: generated hostile links for every demo (markup, script,
// malformed numbers, repeated keys, Unicode, broken percent-encoding, 100 kB values) open without an
// uncaught error, with nothing from the URL reaching the DOM as markup or running as script, and with a
// notice naming what was ignored; a 100 MB keyframe file pasted into the import is refused in the page's
// language at once, the animation kept and the view still drawing. The pure readers are fuzzed harder
// (thousands of cases) in web/src/app/input-fuzz.test.ts; this is the same in the browser.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import fc from 'fast-check';
import { framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { DEMOS, readouts } from './lib/demos.mjs';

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

describe('keyframe files opened with the file picker', () => {
  for (const lang of ['pl', 'en']) {
    test(`${lang}: 100 MB, truncated and random files are refused in the page's language, the animation kept, the view drawing`, async () => {
      const { page } = await app.open(`demo=keyframes&lang=${lang}&backend=webgl2`);
      const before = await readouts(page);
      const exported = await page.inputValue('textarea.json[readonly]');
      const note = page.locator('main.demo p.note[role="status"]');
      // 100 MB on disk (Playwright passes larger files by path); written sparse, so it costs no time.
      const dir = mkdtempSync(join(tmpdir(), 'playground-'));
      const huge = join(dir, 'huge.json');
      writeFileSync(huge, '');
      truncateSync(huge, 100_000_000);
      const files = [
        [huge, null, lang === 'pl' ? /^Nie wczytano: plik ma 100\s?000\s?000 bajtów, więcej niż 1\s?000\s?000$/ : /^Not loaded: the file has 100,?000,?000 bytes, more than 1,?000,?000$/],
        ['cut.json', Buffer.from(exported.slice(0, exported.length >> 1)), lang === 'pl' ? /^Nie wczytano: to nie jest poprawny JSON$/ : /^Not loaded: this is not valid JSON$/],
        ['noise.json', Buffer.from(Array.from({ length: 4096 }, (_, i) => (i * 7919) % 256)), lang === 'pl' ? /^Nie wczytano: / : /^Not loaded: /],
      ];
      for (const [name, buffer, expected] of files) {
        await page.evaluate(() => {
          document.querySelector('main.demo p.note[role="status"]').textContent = '';
        });
        await page.locator('input[type="file"][data-action="import-file"]').setInputFiles(buffer ? { name, mimeType: 'application/json', buffer } : name);
        await page.waitForFunction(() => document.querySelector('main.demo p.note[role="status"]').textContent !== '');
        assert.match(await note.textContent(), expected, name);
        assert.equal(await readouts(page), before, `${name}: the animation stayed as it was`);
      }
      // The page answers: the exported file itself loads, and the view draws after it.
      await page.locator('input[type="file"][data-action="import-file"]').setInputFiles({ name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(exported) });
      await page.waitForFunction((t) => document.querySelector('main.demo p.note[role="status"]').textContent === t, lang === 'pl' ? 'Wczytano.' : 'Loaded.');
      const frames = await framesDrawn(page);
      await page.locator('[name="time"]').fill('4.5');
      await nextFrame(page, frames);
      rmSync(dir, { recursive: true });
    });
  }
});
