// The quaternion-sphere demo in headless Chromium, on WebGPU and on WebGL2: α moves slerp's, lerp's and
// nlerp's points to where the math API puts them; q₁ → −q₁ sends its point to the antipode and leaves the
// airplanes as they were; left and right products land apart.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { colourCount, decodePng, differentFraction, screenshotPath } from './lib/browser.mjs';

const app = usePlayground();
// A list as the page writes it: `[a, b]` in English, `[a; b]` with decimal commas in Polish.
const parse = (s) => JSON.parse((s.includes(';') ? s.replaceAll(',', '.').replaceAll(';', ',') : s).replaceAll('−', '-'));
const value = async (page, key) => parse(await page.locator(`[data-value="${key}"]`).textContent());
const close = (a, b, tol, what) => a.forEach((v, i) => { assert.ok(Math.abs(v - b[i]) <= tol, `${what}: ${a} vs ${b}`); });

/** The page around world point `p` (a square of `r` client pixels each way), decoded. */
async function around(page, p, r, name) {
  const c = await page.evaluate((q) => window.playground.views[0].clientPointForTests(q), p);
  return decodePng(await page.screenshot({ path: screenshotPath(name), clip: { x: c.x - r, y: c.y - r, width: 2 * r, height: 2 * r } }));
}

for (const backend of ['webgpu', 'webgl2']) {
  describe(`quaternion-sphere on ${backend}`, () => {
    test('dragging α moves slerp, lerp and nlerp to the math API’s points, and the picture with them', async () => {
      const { page } = await app.open(`demo=quaternion-sphere&backend=${backend}&lang=en&t=0.1`);
      assert.equal(await page.locator('canvas.view3d').getAttribute('data-backend'), backend);
      const before = await canvasShot(page, `sphere-${backend}-t01`);
      assert.ok(colourCount(before) > 20, `canvas looks blank (${colourCount(before)} colours)`);
      const frames = await framesDrawn(page);
      const old = await page.locator('[data-value="slerp"]').textContent();
      await page.locator('input[type="range"][name="t"]').fill('0.8');
      await page.waitForFunction((b) => document.querySelector('[data-value="slerp"]')?.textContent !== b, old);
      await nextFrame(page, frames);
      const after = await canvasShot(page, `sphere-${backend}-t08`);
      assert.ok(differentFraction(before, after, `sphere-${backend}-alpha`) > 0.001, 'α did not move anything drawn');
      const want = await page.evaluate(() => {
        const m = globalThis.playground.math;
        const s = m.slerp([1, 0, 0, 0], [0, 1, 0, 0], 0.8);
        return { slerp: [...s], lerp: [...m.lerp([1, 0, 0, 0], [0, 1, 0, 0], 0.8)], nlerp: [...m.nlerp([1, 0, 0, 0], [0, 1, 0, 0], 0.8)], image: [...m.stereographic(s, [0, 0, 0, -1])] };
      });
      for (const key of ['slerp', 'lerp', 'nlerp', 'image']) close(await value(page, key), want[key], 5e-5, key);
      // Slide 18's numbers at α = 0.8: slerp = (cos 72°, sin 72°), lerp = (0.2, 0.8).
      close(await value(page, 'slerp'), [Math.cos((72 * Math.PI) / 180), Math.sin((72 * Math.PI) / 180), 0, 0], 5e-5, 'slerp(0.8)');
      close(await value(page, 'lerp'), [0.2, 0.8, 0, 0], 5e-5, 'lerp(0.8)');
    });

    test('q₁ → −q₁ moves its point to the antipode and leaves the airplanes as they were', async () => {
      const { page } = await app.open(`demo=quaternion-sphere&backend=${backend}&lang=en&q1=0.9,0.1,0.3,0.2&q2=0.3,0.5,0.1,0.8&t=0.4`);
      const image = await value(page, 'image-q1'), antipode = await value(page, 'image-minus-q1');
      const q1 = await value(page, 'q1');
      // The airplanes stand at [RADIUS + 0.5, 1.6 − 0.8k, 0]: q₁'s first, then q(α)'s.
      const planes = [[2.9, 1.6, 0], [2.9, 0.8, 0]];
      const shots = [];
      for (const [k, p] of planes.entries()) shots.push(await around(page, p, 36, `sphere-${backend}-plane${k}-before`));
      const frames = await framesDrawn(page);
      await page.locator('button[name="negate-q1"]').click();
      await page.waitForFunction((b) => document.querySelector('[data-value="q1"]')?.textContent !== b, JSON.stringify(q1).replaceAll('-', '−'));
      await nextFrame(page, frames);
      close(await value(page, 'q1'), q1.map((v) => -v), 1e-4, 'q1 negated');
      close(await value(page, 'image-q1'), antipode, 1e-4, 'the point went to the antipode’s image');
      close(await value(page, 'image-minus-q1'), image, 1e-4, 'and −q₁ to where q₁ was');
      for (const [k, p] of planes.entries()) {
        const after = await around(page, p, 36, `sphere-${backend}-plane${k}-after`);
        // Only the thin line to the point may change there, not the airplane.
        const changed = differentFraction(shots[k], after, `sphere-${backend}-plane${k}`);
        assert.ok(changed < 0.03, `airplane ${k} changed in ${(changed * 100).toFixed(1)}% of its pixels`);
      }
    });

    test('p·q(α) and q(α)·p land apart: the products the page shows are the math API’s', async () => {
      const { page } = await app.open(`demo=quaternion-sphere&backend=${backend}&lang=pl&side=left`);
      const q = await value(page, 'slerp'), p = await value(page, 'p');
      const [pq, qp] = await page.evaluate(([a, b]) => [[...globalThis.playground.math.quatMul(a, b)], [...globalThis.playground.math.quatMul(b, a)]], [p, q]);
      close(await value(page, 'pq'), pq, 1e-4, 'p·q');
      close(await value(page, 'qp'), qp, 1e-4, 'q·p');
      assert.ok(Math.hypot(...pq.map((v, i) => v - qp[i])) > 0.5, 'p·q and q·p should differ here');
      assert.match(await page.locator('[data-value="commute"]').textContent(), /nie jest przemienne/);
    });
  });
}
