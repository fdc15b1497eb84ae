// Accessibility beyond axe-core (whose WCAG 2.1 A/AA rules, and the 24 px touch targets, run in the audit,
// lib/audit.mjs): every demo operated by keyboard only, under prefers-reduced-motion (nothing draws by
// itself); the 3D view's words for screen readers; forced colours.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { ready, settled, usePlayground } from './lib/app.mjs';
import { DEMOS } from './lib/demos.mjs';

const app = usePlayground();
/**
 * Presses Tab until the focused element matches `selector` (at most 300 times): reachable by keyboard. The
 * presses go in runs as long as the tab stops the page has before the target (counted in document order,
 * which is the tab order of a page with no positive tabindex), each run then checked; the focus is what
 * decides, so a target the count misjudges is still found (or not) press by press.
 */
async function tabTo(page, selector) {
  for (let pressed = 0; pressed < 300; ) {
    const ahead = await page.evaluate((s) => {
      if (document.activeElement?.matches(s)) return 0;
      const stops = [...document.querySelectorAll('a[href], button, input, select, textarea, summary, [tabindex]')].filter(
        (e) => e.tabIndex >= 0 && !e.disabled && e.offsetParent !== null,
      );
      const from = stops.indexOf(document.activeElement);
      const to = stops.findIndex((e) => e.matches(s));
      return to > from ? to - from : 1;
    }, selector);
    if (ahead === 0) return;
    const run = Math.min(ahead, 300 - pressed);
    for (let k = 0; k < run; k++) await page.keyboard.press('Tab');
    pressed += run;
  }
  if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) return;
  throw new Error(`${selector} is not reachable with Tab`);
}

describe('every demo operated with the keyboard only, with reduced motion asked for', () => {
  for (const demo of Object.keys(DEMOS)) {
    test(`${demo}: nothing draws by itself; a control moved by keys changes the numbers, and the 3D view orbits by keys`, async () => {
      const { page } = await app.page();
      await page.emulateMedia({ reducedMotion: 'reduce' });
      await page.goto(`${app.url}?demo=${demo}&lang=en&backend=webgl2`);
      // Ready, fonts in, layout settled: a frame for a late resize (the math font swapping in) is not motion.
      await ready(page);
      await page.evaluate(() => document.fonts.ready);
      await settled(page);
      assert.equal(await page.evaluate(() => matchMedia('(prefers-reduced-motion: reduce)').matches), true);
      const still = await page.locator('canvas.view3d').first().getAttribute('data-frames');
      await page.waitForTimeout(600);
      assert.equal(await page.locator('canvas.view3d').first().getAttribute('data-frames'), still, `${demo} drew by itself`);
      const before = await page.$$eval('.readout', (els) => els.map((e) => e.textContent).join('|'));
      const url = page.url();
      if (demo === 'hermite') {
        // The general curve's handles: Enter picks the next one (x₁ after x₀), arrows move it.
        const label = await page.locator('canvas[role="application"]').nth(1).getAttribute('aria-label');
        await tabTo(page, `canvas[role="application"][aria-label="${label}"]`);
        await page.keyboard.press('Enter');
        for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowUp');
        await page.waitForFunction((u) => location.href !== u, url);
        // The live region is throttled: the latest position arrives within its interval.
        // (Each plot has its own, right after its canvas.)
        await page.waitForFunction(() => /^x₁ = p₃ \(handle 2\/6\): u = 1, q = /.test(document.activeElement.nextElementSibling?.textContent ?? ''));
      } else if (demo === 'keyframes') {
        await tabTo(page, 'canvas.timeline');
        await page.keyboard.press('Enter');
        await page.keyboard.press('ArrowRight');
        await page.waitForFunction(() => document.querySelector('[data-value="timeline-announcement"]')?.textContent === 'Key 2 of 4, at 2.05 s');
        await page.waitForFunction((u) => location.href !== u, url);
      } else if (demo === 'kinematics') {
        // The IK target, whose pointer drag in 3D has sliders as its keyboard equivalent.
        await tabTo(page, 'input[name="t1-x"]');
        for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
        await page.waitForFunction((b) => [...document.querySelectorAll('.readout')].map((e) => e.textContent).join('|') !== b, before);
      } else if (demo === 'follow') {
        // The drawn path needs a pointer; the preset paths are the keyboard's way.
        await tabTo(page, 'select[name="path"]');
        await page.keyboard.press('ArrowUp');
        await page.waitForFunction(() => /path=eight/.test(location.search));
      } else {
        // The first slider, or (orientation) the first select.
        await tabTo(page, 'input[type="range"], select');
        const key = (await page.evaluate(() => document.activeElement.tagName)) === 'SELECT' ? 'ArrowDown' : 'ArrowRight';
        for (let i = 0; i < 10; i++) await page.keyboard.press(key);
        await page.waitForFunction((b) => [...document.querySelectorAll('.readout')].map((e) => e.textContent).join('|') !== b, before);
      }
      // The orbit camera: arrows on the focused view draw new frames.
      await tabTo(page, 'canvas.view3d');
      const frames = Number(await page.locator('canvas.view3d').getAttribute('data-frames'));
      await page.keyboard.press('ArrowLeft');
      await page.waitForFunction((n) => Number(document.querySelector('canvas.view3d').dataset.frames) > n, frames);
      // Focus stays visible: the focused view has an outline.
      assert.notEqual(await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle), 'none');
    });
  }
});

describe('the 3D view in words, motion and colour preferences', () => {
  test('slerp: the view summary names the orientation and follows t, throttled', async () => {
    const { page } = await app.open('demo=slerp&lang=en&backend=webgl2');
    const region = page.locator('[data-value="view-summary"]');
    assert.equal(await region.getAttribute('aria-live'), 'polite');
    const first = await region.textContent();
    // Three airplanes (lerp, nlerp, slerp), numbered.
    assert.match(first, /^Airplane 1: yaw -?\d+°, pitch -?\d+°, roll -?\d+°; q = \(.*\. Airplane 3: /);
    await page.locator('[name="t"]').fill('0.9');
    await page.waitForFunction((f) => document.querySelector('[data-value="view-summary"]').textContent !== f, first, { timeout: 5000 });
  });

  test('Polish summary words', async () => {
    const { page } = await app.open('demo=ypr&lang=pl&backend=webgl2');
    assert.match(await page.locator('[data-value="view-summary"]').textContent(), /^Samolot: odchylenie 40°, pochylenie/);
  });

  test('forced colours: plots draw their words and lines in the system text colour, controls keep borders', async () => {
    const { page } = await app.page();
    await page.emulateMedia({ forcedColors: 'active' });
    await page.goto(`${app.url}?demo=hermite&lang=en&backend=webgl2`);
    await page.waitForSelector('main.demo[data-ready="true"]');
    // The pixels of the basis plot's tick labels and axes: the system text colour (CanvasText), which is
    // what forced colours make the canvas's own `color`, not the dark theme's greys.
    const { ink, found } = await page.evaluate(() => {
      const c = document.querySelector('canvas.plot');
      const m = getComputedStyle(c).color.match(/\d+/g).map(Number);
      const g = c.getContext('2d');
      const d = g.getImageData(0, 0, c.width, c.height).data;
      let found = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i + 3] === 255 && d[i] === m[0] && d[i + 1] === m[1] && d[i + 2] === m[2]) found++;
      return { ink: m, found };
    });
    assert.ok(found > 50, `only ${found} pixels in the system text colour ${ink}`);
    assert.notEqual(await page.evaluate(() => getComputedStyle(document.querySelector('button')).borderStyle), 'none');
  });
});
