// The kinematics demo in the browser, on both backends: the IK target dragged in 3D follows the pointer
// (in the plane facing the camera) and the solvers answer; a drag away from it orbits the camera; an
// unreachable target is said to be so; forward mode moves the tip with a joint's slider.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { framesDrawn, nextFrame, settled, usePlayground } from './lib/app.mjs';
import { move } from './lib/demos.mjs';

const app = usePlayground();
const target = (page) => page.evaluate(() => new URLSearchParams(location.search).get('t1').split(',').map(Number));
const screenOf = (page, p) => page.evaluate((q) => window.playground.views[0].clientPointForTests(q), p);

for (const backend of ['webgpu', 'webgl2']) {
  describe(`kinematics on ${backend}`, () => {
    test('dragging the target moves it under the pointer, and every solver answers', async () => {
      const { page } = await app.open(`demo=kinematics&backend=${backend}&lang=en`);
      const start = await target(page);
      const from = await screenOf(page, start);
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++) await page.mouse.move(from.x - 10 * k, from.y + 5 * k);
      await page.mouse.up();
      await page.waitForFunction((s) => new URLSearchParams(location.search).get('t1') !== s, start.join(','));
      const moved = await target(page);
      const now = await screenOf(page, moved);
      // The target is where the pointer let go (the sliders' 0.001 rounding aside), the camera unmoved.
      assert.ok(Math.hypot(now.x - (from.x - 80), now.y - (from.y + 40)) < 2, `target at ${now.x},${now.y}`);
      assert.equal(await page.locator('[data-testid="ik-report"] tbody tr').count(), 4);
      assert.equal(await page.inputValue('input[name="t1-x"]'), String(moved[0]));
    });

    test('a drag away from the target orbits the camera and leaves the target', async () => {
      const { page } = await app.open(`demo=kinematics&backend=${backend}&lang=en`);
      const before = await target(page);
      const box = await page.locator('canvas.view3d').boundingBox();
      const frames = await framesDrawn(page);
      const pointBefore = await screenOf(page, before);
      await page.mouse.move(box.x + 30, box.y + box.height - 60);
      await page.mouse.down();
      await page.mouse.move(box.x + 130, box.y + box.height - 60, { steps: 5 });
      await page.mouse.up();
      await nextFrame(page, frames);
      assert.deepEqual(await target(page), before);
      const pointAfter = await screenOf(page, before);
      assert.ok(Math.hypot(pointAfter.x - pointBefore.x, pointAfter.y - pointBefore.y) > 10, 'the camera did not orbit');
    });
  });
}

describe('kinematics: what the solvers say', () => {
  test('an unreachable target is named so, and each method stretches toward it', async () => {
    const { page } = await app.open('demo=kinematics&backend=webgl2&lang=en&t1=9,0,0');
    assert.match(await page.locator('[data-value="unreachable"]').textContent(), /beyond the chain’s reach/);
    const reached = await page.$$eval('[data-value$="-reached"]', (els) => els.map((e) => e.textContent));
    assert.deepEqual(reached, ['no', 'no', 'no', 'no']);
  });

  test('the planar arm: the exact solution\u2019s two elbows, and every method at one of them', async () => {
    const { page } = await app.open('demo=kinematics&backend=webgl2&lang=pl&rig=planar&iterations=500');
    // Bones 2 and 1.6 reaching (2.2, 2.4): cos θ₂ = (d² − l₁² − l₂²) / (2 l₁ l₂), θ₂ = ±51.35°.
    const bend = (Math.acos((2.2 ** 2 + 2.4 ** 2 - 4 - 2.56) / (2 * 2 * 1.6)) * 180) / Math.PI;
    const down = await page.locator('[data-value="exact-down"]').textContent();
    assert.ok(down.includes(bend.toFixed(2).replace('.', ',')), `θ₂ = ${bend.toFixed(2)}° expected in ${down}`);
    const distances = await page.$$eval('[data-value$="-from-exact"]', (els) => els.map((e) => Number.parseFloat(e.textContent.replace(',', '.'))));
    assert.equal(distances.length, 4);
    for (const d of distances) assert.ok(d < 1e-3, `an elbow ${d} from the exact one`);
    assert.equal(await page.locator('[name="t1-z"]').count(), 0, 'the planar arm\u2019s target has no z');
  });

  test('forward mode: a joint slider moves the tip; the Polish page speaks Polish', async () => {
    const { page } = await app.open('demo=kinematics&backend=webgl2&lang=pl&mode=fk');
    const tip = await page.locator('[data-value="effector"]').textContent();
    await move(page, 'a1', '-90');
    await page.waitForFunction((t) => document.querySelector('[data-value="effector"]').textContent !== t, tip);
    await settled(page);
    assert.match(await page.locator('h1').textContent(), /Kinematyka prosta\si\sodwrotna/); // a non-breaking space after "i"
    assert.match(page.url(), /a=30,-90,/);
  });

  test('the skin on a straight arm: twisted 180°, the linear blend collapses at the joint, the dual quaternions keep it round', async () => {
    const { page } = await app.open('demo=kinematics&mode=fk&rig=arm&a=0,0,0,0,0,0,0,0&skin=both&lang=pl&backend=webgpu');
    const pct = async (id) => Number((await page.locator(`[data-value="${id}"]`).textContent()).replace(/[^\d,]/g, '').replace(',', '.'));
    assert.equal(await pct('narrowest-linear'), 100);
    await page.locator('input[type="range"][name="twist"]').fill('180');
    await page.waitForFunction(() => /^\d,\d %$|^\d{1,2},\d %$/.test(document.querySelector('[data-value="narrowest-linear"]').textContent));
    const linear = await pct('narrowest-linear');
    const dual = await pct('narrowest-dual');
    // About the bone itself, both joints' turns keep its axis: the blend of 0° and 180° leaves nothing of the ring.
    assert.ok(linear < 2, `linear ${linear} %`);
    assert.ok(dual > 99.5, `dual ${dual} %`);
    assert.match(await page.locator('[data-value="screw"]').textContent(), /θ = 180,0°/);
  });
});
