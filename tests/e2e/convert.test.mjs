// The rotation converter in headless Chromium, on WebGPU and on WebGL2: a w-last quaternion pasted gives the
// rotation of its w-first twin; every copy button's text, pasted back in its notation, gives the same rotation;
// a gimbal-locked triple is flagged with the other one; bad text keeps the last rotation and says why.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { colourCount, differentFraction } from './lib/browser.mjs';

const app = usePlayground();
const parse = (s) => JSON.parse((s.includes(';') ? s.replaceAll(',', '.').replaceAll(';', ',') : s).replaceAll('−', '-'));
const shown = async (page) => parse(await page.locator('[data-value="wxyz"]').textContent());
/** How far apart two rotations shown with 6 decimals are: the larger of |p − q| and |p + q| (q ≡ −q), componentwise. */
const apart = (p, q) => Math.min(Math.max(...p.map((v, i) => Math.abs(v - q[i]))), Math.max(...p.map((v, i) => Math.abs(v + q[i]))));

/** Types `text` as a value of `format` and waits until the readout has followed. */
async function enter(page, format, text) {
  const before = await page.locator('[data-value="wxyz"]').textContent();
  await page.locator('select[name="from"]').selectOption(format);
  await page.locator('textarea[name="text"]').fill(text);
  await page.waitForFunction((b) => document.querySelector('[data-value="wxyz"]')?.textContent !== b, before, { timeout: 2000 }).catch(() => undefined);
  return shown(page);
}

const AS = { gltf: 'xyzw', 'three-quat': 'xyzw', 'three-euler': 'three-euler', 'gl-matrix': 'xyzw', 'gl-matrix-euler': 'gl-matrix-euler', 'unity-quat': 'unity-quat', 'unity-euler': 'unity-euler' };

for (const backend of ['webgpu', 'webgl2']) {
  describe(`convert on ${backend}`, () => {
    test('w-last pasted is its w-first twin’s rotation, and the airplane turns with the value', async () => {
      const { page } = await app.open(`demo=convert&backend=${backend}&lang=en`);
      assert.equal(await page.locator('canvas.view3d').getAttribute('data-backend'), backend);
      const start = await canvasShot(page, `convert-${backend}-start`);
      assert.ok(colourCount(start) > 20, 'canvas looks blank');
      const frames = await framesDrawn(page);
      const last = await enter(page, 'xyzw', 'new THREE.Quaternion(0.1830127, 0.5, 0.1830127, 0.8268354)');
      await nextFrame(page, frames);
      assert.ok(differentFraction(start, await canvasShot(page, `convert-${backend}-pasted`), `convert-${backend}-paste`) > 0.01, 'the airplane did not turn');
      const first = await enter(page, 'wxyz', '0.8268354, 0.1830127, 0.5, 0.1830127');
      assert.ok(apart(last, first) < 2e-6, `${last} vs ${first}`);
      // Read as w-first, the same four numbers are another rotation.
      const misread = await enter(page, 'wxyz', '0.1830127, 0.5, 0.1830127, 0.8268354');
      assert.ok(apart(misread, first) > 0.1, 'w-first and w-last should differ here');
    });

    test('every copy button’s text, pasted back in its notation, is the same rotation (Polish page)', async () => {
      const { page } = await app.open(`demo=convert&backend=${backend}&lang=pl&from=ypr&in=${encodeURIComponent('-35, 25, 70')}&order=ZXY&kind=extrinsic`);
      const want = await shown(page);
      const snippets = await page.$$eval('[data-copy]', (els) => els.map((e) => [e.dataset.copy, e.textContent]));
      assert.equal(snippets.length, 7);
      for (const [id, text] of snippets) {
        await enter(page, 'ypr', '-35, 25, 70');
        const got = await enter(page, AS[id], text);
        assert.ok(apart(got, want) < 2e-6, `${id}: ${text} → ${got}, not ${want}`);
      }
      // The button itself puts that text on the clipboard.
      await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
      await page.locator('.snippet button').first().click();
      const copied = await page.evaluate(() => navigator.clipboard.readText());
      assert.equal(copied, snippets[0][1]);
    });

    test('gimbal lock is flagged with the other triple; unreadable text keeps the last rotation and says why', async () => {
      const { page } = await app.open(`demo=convert&backend=${backend}&lang=en&from=ypr&in=${encodeURIComponent('40, 90, 25')}`);
      assert.match(await page.locator('[data-value="lock-ypr"]').textContent(), /gimbal lock/);
      const other = parse(await page.locator('[data-value="ypr-other"]').textContent().then((t) => `[${t.replaceAll('°', '')}]`));
      const q = await shown(page);
      const fromOther = await page.evaluate((o) => [...globalThis.playground.math.yprToQuat(...o.map((d) => (d * Math.PI) / 180))], other);
      assert.ok(apart(q, fromOther) < 2e-6, `the other triple ${other} is the same rotation: ${fromOther} vs ${q}`);
      await page.locator('textarea[name="text"]').fill('40, 90');
      await page.waitForFunction(() => /takes 3 numbers, 2 were typed/.test(document.querySelector('[data-value="read-note"]')?.textContent ?? ''));
      assert.deepEqual(await shown(page), q);
    });
  });
}
