// The elastic demo in the browser, on both backends: nothing moves until Play; playing, the cloths fall
// and hang (the picture changes), explicit Euler's run blows up and starts over with a notice while the
// symplectic two keep going; a cloth's free corner can be dragged and stays; the jelly lands.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { differentFraction } from './lib/browser.mjs';

const app = usePlayground();
const cell = (page, integrator, key) => page.locator(`tr[data-integrator="${integrator}"] [data-value="${key}"]`).textContent();
const seconds = (text) => Number.parseFloat(text.replace(',', '.'));

for (const backend of ['webgpu', 'webgl2']) {
  describe(`elastic on ${backend}`, () => {
    test('playing: the cloths fall; explicit Euler blows up and starts over, the others keep going', async () => {
      const { page } = await app.open(`demo=elastic&backend=${backend}&lang=en`);
      assert.equal(seconds(await cell(page, 'verlet', 'time')), 0, 'nothing plays until asked');
      const before = await canvasShot(page, `elastic-${backend}-before`);
      const frames = await framesDrawn(page);
      await page.click('button.play');
      await page.waitForFunction(() => Number.parseFloat(document.querySelector('tr[data-integrator="verlet"] [data-value="time"]').textContent) > 0.4);
      await page.click('button.play');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `elastic-${backend}-after`);
      assert.ok(differentFraction(before, after, `elastic-${backend}`) > 0.003, 'the cloths did not move');
      assert.match(await cell(page, 'explicit-euler', 'blow-ups'), /^\d+ \(blew up at t = /);
      assert.equal(await cell(page, 'verlet', 'blow-ups'), 'none');
      assert.equal(await cell(page, 'semi-implicit-euler', 'blow-ups'), 'none');
      assert.equal(await page.locator('[data-value="elastic-notice"]').isVisible(), true);
    });
  });
}

describe('elastic: dragging, the jelly, the link', () => {
  test('held (hold=1), a dragged corner stays where it was put until let go', async () => {
    const { page } = await app.open('demo=elastic&backend=webgl2&lang=pl&hold=1');
    // The Verlet cloth's free corner (handle 5), dragged upwards on the screen.
    const handle = () => page.evaluate(() => {
      const v = globalThis.playground.views[0];
      return v.clientPointForTests(v.handlePointsForTests()[5]);
    });
    const at = await handle();
    assert.ok(at, 'the handle is on screen');
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x, at.y - 80, { steps: 5 });
    await page.mouse.up();
    const moved = await handle();
    assert.ok(moved.y < at.y - 40, `the corner stayed at ${JSON.stringify(moved)} (from ${JSON.stringify(at)})`);
    await page.click('[data-action="step"]');
    const still = await handle();
    assert.ok(Math.abs(still.y - moved.y) < 2, 'a dragged point stays put while the cloth steps');
  });

  test('the jelly lands (the ground takes energy from it); the body and stiffness are kept in the link', async () => {
    const { page } = await app.open('demo=elastic&backend=webgl2&lang=en&body=jelly&k=800');
    assert.equal(new URL(page.url()).searchParams.get('body'), 'jelly');
    const joules = (text) => Number.parseFloat(text.replace(',', '.'));
    const start = joules(await cell(page, 'verlet', 'energy'));
    await page.click('button.play');
    // Dropped from 0.8 m it touches the ground after √(2 · 0.8 / g) ≈ 0.4 s; free fall keeps the total
    // energy, the inelastic contact does not.
    await page.waitForFunction(() => Number.parseFloat(document.querySelector('tr[data-integrator="verlet"] [data-value="time"]').textContent) > 1);
    await page.click('button.play');
    const after = joules(await cell(page, 'verlet', 'energy'));
    assert.ok(after < start - 0.1 * Math.abs(start), `the jelly's energy went from ${start} J to ${after} J: it did not land`);
    assert.equal(await cell(page, 'verlet', 'blow-ups'), 'none');
    assert.equal(new URL(page.url()).searchParams.get('k'), '800');
    // Explicit Euler's growth a step is |1 ± iωΔt| = √(1 + (ωΔt)²) of the shown ω·Δt.
    const omegaDt = joules(await page.locator('[data-value="omega-dt"]').textContent());
    const growth = joules(await page.locator('[data-value="euler-growth"]').textContent());
    assert.ok(Math.abs(growth - Math.hypot(1, omegaDt)) < 2e-3 * omegaDt + 1e-6, `|1 ± iωΔt| shown ${growth}, ωΔt ${omegaDt}`);
  });
});
