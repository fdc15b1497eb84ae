// Layouts that do not depend on font metrics: every demo, in both languages, fits a 390 px phone and a
// 640 px embed frame without sideways scrolling — with the fonts the machine has (a fresh Debian machine
// has DejaVu only, wider than most) and again with a much wider stand-in font forced on every element.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { ready, settled, usePlayground } from './lib/app.mjs';
import { screenshotPath } from './lib/browser.mjs';
import { DEMOS } from './lib/demos.mjs';

const app = usePlayground();

/**
 * A font wider than any a student's machine will pick: DejaVu Sans Mono (on every machine that has
 * DejaVu, monospace elsewhere) with extra letter spacing, on every element, MathML included.
 */
const WIDE_FONT_CSS = `*, *::before, *::after { font-family: 'DejaVu Sans Mono', monospace !important; letter-spacing: 0.08em !important; }`;

/** How far the page is wider than its viewport, and the widest elements that stick out (for the message). */
function overflow(page) {
  return page.evaluate(() => {
    const width = document.documentElement.clientWidth;
    const over = document.documentElement.scrollWidth - width;
    const culprits = [];
    if (over > 1) {
      for (const el of document.body.querySelectorAll('*')) {
        const r = el.getBoundingClientRect();
        if (r.right > width + 1 && r.width > 0) {
          // Report the innermost element that sticks out, not each of its ancestors.
          const inner = [...el.children].some((c) => c.getBoundingClientRect().right > width + 1);
          if (!inner) culprits.push(`<${el.tagName.toLowerCase()} class="${el.getAttribute('class') ?? ''}">${(el.textContent ?? '').trim().slice(0, 40)} (${Math.round(r.right - width)} px)`);
        }
      }
    }
    return { over, culprits: culprits.slice(0, 5) };
  });
}

const FRAMES = [
  { name: 'phone', width: 390, height: 844, query: '' },
  { name: 'embed', width: 640, height: 480, query: '&embed=1' },
];

for (const frame of FRAMES) {
  describe(`${frame.name} (${frame.width} px)`, () => {
    for (const lang of ['pl', 'en']) {
      for (const demo of Object.keys(DEMOS)) {
        test(`${demo} (${lang}) fits ${frame.width} px with the machine's fonts and with a wide font`, async () => {
          const { page } = await app.page();
          await page.setViewportSize({ width: frame.width, height: frame.height });
          await page.goto(`${app.url}?demo=${demo}&lang=${lang}&backend=webgl2${frame.query}`);
          await ready(page);
          const plain = await overflow(page);
          await page.screenshot({ path: screenshotPath(`${frame.name}-${demo}-${lang}`), fullPage: true });
          assert.ok(plain.over <= 1, `${demo} (${lang}): ${plain.over} px wider than ${frame.width} px: ${plain.culprits.join('; ')}`);
          // A constructed style sheet: the page's Content-Security-Policy refuses inline <style> (which
          // addStyleTag would add), and the test must not switch the policy off to run.
          await page.evaluate((css) => {
            const sheet = new CSSStyleSheet();
            sheet.replaceSync(css);
            document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
          }, WIDE_FONT_CSS);
          const applied = await page.evaluate(() => getComputedStyle(document.body).fontFamily);
          assert.match(applied, /DejaVu Sans Mono/, 'the wide font was not applied');
          await settled(page);
          const wide = await overflow(page);
          if (wide.over > 1) await page.screenshot({ path: screenshotPath(`${frame.name}-${demo}-${lang}-wide-font`), fullPage: true });
          assert.ok(wide.over <= 1, `${demo} (${lang}), wide font: ${wide.over} px wider than ${frame.width} px: ${wide.culprits.join('; ')}`);
        });
      }
    }
  });
}

describe('embedded at the README\'s own size (900×560)', () => {
  for (const demo of Object.keys(DEMOS)) {
    test(`${demo}: the main view (3D, or the first plot) and the first controls are in the frame`, async () => {
      const { page } = await app.page();
      await page.setViewportSize({ width: 900, height: 560 });
      await page.goto(`${app.url}?demo=${demo}&lang=pl&backend=webgl2&embed=1`);
      await ready(page);
      const box = await page.evaluate(() => {
        const r = (sel) => document.querySelector(sel)?.getBoundingClientRect();
        // The demo's main view: the first canvas of the right-hand column (the 3D view, or hermite's curve).
        const view = document.querySelector('.main canvas')?.getBoundingClientRect(), controls = r('.controls fieldset');
        return { view: view && { top: view.top, bottom: view.bottom, left: view.left, right: view.right }, controls: controls && { top: controls.top } };
      });
      await page.screenshot({ path: screenshotPath(`embed-900-${demo}`) });
      assert.ok(box.view, `${demo}: no view`);
      assert.ok(box.view.top >= 0 && box.view.bottom <= 560 + 1, `${demo}: the view spans ${box.view.top}–${box.view.bottom} px of a 560 px frame`);
      assert.ok(box.view.right <= 900 + 1, `${demo}: the view is cut at the right (${box.view.right} px)`);
      assert.ok(box.controls.top < 560 / 2, `${demo}: the controls start at ${box.controls.top} px`);
    });
  }
});
