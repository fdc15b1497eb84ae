// The dynamics demo in the browser, on both backends: the forward run swings (the arm moves as time plays)
// and its energy change equals the torques' work to RK4's error; the inverse run's torques replay the eased
// motion to a fraction of a degree, and a 10% model error throws it off by degrees; a pendulum has no second
// joint's controls; the state is kept in the link.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { differentFraction } from './lib/browser.mjs';
import { shownNumber } from './lib/demos.mjs';

const app = usePlayground();
const value = async (page, key) => shownNumber(await page.locator(`[data-value="${key}"]`).textContent());

for (const backend of ['webgpu', 'webgl2']) {
  describe(`dynamics on ${backend}`, () => {
    test('forward: the arm swings as time plays; E − E₀ equals the torques\u2019 work', async () => {
      const { page } = await app.open(`demo=dynamics&backend=${backend}&lang=en&tau=4,-1`);
      const before = await canvasShot(page, `dynamics-${backend}-before`);
      const frames = await framesDrawn(page);
      await page.click('button.play');
      await page.waitForFunction(() => Number(document.querySelector('[name="t"]').value) > 1);
      await page.click('button.play');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `dynamics-${backend}-after`);
      assert.ok(differentFraction(before, after, `dynamics-${backend}`) > 0.003, 'playing did not move the arm');
      const [energy, work, balance] = [await value(page, 'energy'), await value(page, 'work'), await value(page, 'balance')];
      assert.ok(Math.abs(energy) > 0.01, `the torques did no work: ${energy} J`);
      assert.ok(Math.abs(balance) < 1e-6 * (1 + Math.abs(work)), `E − E₀ − work = ${balance} J`);
    });
  });
}

describe('dynamics: inverse, and the controls', () => {
  test('the torques of an eased motion replay it; a wrong model does not', async () => {
    const { page } = await app.open('demo=dynamics&backend=webgl2&lang=pl&mode=inverse');
    assert.ok((await value(page, 'max-error')) < 1e-4, 'the replay is off by more than 1e-4°');
    await page.locator('[name="err"]').first().fill('10');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('err') === '10');
    const open = await value(page, 'max-error');
    assert.ok(open > 1, 'a 10% mass error should throw the open-loop replay off by degrees');
    // Feedback closes the drift: PD and computed torque each bring it under a tenth.
    for (const kind of ['pd', 'computed-torque']) {
      await page.selectOption('select[name="fb"]', kind);
      await page.waitForFunction((k) => new URLSearchParams(location.search).get('fb') === k, kind);
      const closed = await value(page, 'max-error');
      assert.ok(closed < open / 10, `${kind}: ${closed}° off against ${open}° open loop`);
    }
  });

  test('a free pendulum shows its small-oscillation, exact and simulated periods, which agree as the theory says', async () => {
    // Let go horizontally (θ₀ = 90° from hanging): T/T₀ = 2K(1/√2)/π = 1.18034.
    const { page } = await app.open('demo=dynamics&backend=webgl2&lang=pl&links=1&s=0,0');
    const [small, exact, simulated] = [await value(page, 'period-small'), await value(page, 'period-exact'), await value(page, 'period-simulated')];
    assert.ok(Math.abs(exact / small - 1.18034) < 1e-4, `T/T₀ = ${exact / small}`);
    assert.ok(Math.abs(simulated / exact - 1) < 1e-3, `simulated ${simulated} s against ${exact} s`);
    assert.match(await page.locator('[data-value="amplitude"]').textContent(), /90,0°/);
    // A torque makes it no free pendulum: the periods go.
    await page.locator('[name="tau-1"]').first().fill('2');
    await page.waitForFunction(() => !document.querySelector('[data-value="period-small"]'));
  });

  test('a pendulum has no second joint to set; the choice is kept in the link', async () => {
    const { page } = await app.open('demo=dynamics&backend=webgl2&lang=en');
    await page.selectOption('select[name="links"]', 'pendulum');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('links') === '1');
    assert.equal(await page.locator('[name="s-2"]').first().isVisible(), false);
    assert.equal(await page.locator('[name="tau-2"]').first().isVisible(), false);
    assert.match(await page.locator('[data-value="angles"]').textContent(), /^\[[^,;]+\]$/, 'one angle for one joint');
  });
});
