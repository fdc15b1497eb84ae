// What a student opens, in the real page: a 100 MB, a truncated and a random keyframe file are refused in
// the page's language at once, the animation kept and the view still drawing. Generated hostile links in the
// page: tests/soak/links.test.mjs; the URL readers themselves are fuzzed (every demo's, every run) in
// web/src/app/input-fuzz.test.ts, and demos.test.mjs opens one hostile link.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { readouts } from './lib/demos.mjs';

const app = usePlayground();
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
        [huge, null, lang === 'pl' ? /^Nie wczytano: plik ma 100\s?000\s?000 bajtów, więcej niż 1\s?000\s?000$/ : /^Not loaded: the file has 100[,\s]?000[,\s]?000 bytes, more than 1[,\s]?000[,\s]?000$/],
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
