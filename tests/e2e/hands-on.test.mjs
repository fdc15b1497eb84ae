// Hands on (issue 29's item 5): a pole target flips the planar arm's elbow to its side under every solver,
// by a slider (the keyboard's way) and by a drag; a box grabbed with the floor on is thrown at the pointer's
// velocity over its last 80 ms (within 10 %), and the keyboard's sliders throw it too; a cloth's free corner
// likewise (or held where it is let go, with "hold" ticked).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground } from './lib/app.mjs';

const app = usePlayground();
const screenOf = (page, p) => page.evaluate((q) => window.playground.views[0].clientPointForTests(q), p);
const elbows = (page) => page.$$eval('[data-value$="-elbow"]', (els) => els.map((e) => e.textContent));
const param = (page, key) => page.evaluate((k) => new URLSearchParams(location.search).get(k)?.split(',').map(Number), key);

describe('hands on', () => {
  test('the pole target flips the two-link arm’s elbow to the pole’s side, for every solver', async () => {
    // The target (2.2, 2.4): the line from the shoulder to it splits the plane; one pole on each side.
    const { page } = await app.open('demo=kinematics&rig=planar&mode=ik&bend=1&pole=3,0.5,0&lang=en&backend=webgl2');
    const first = await elbows(page);
    assert.equal(first.length, 4);
    assert.equal(new Set(first).size, 1, `the solvers disagree: ${first}`);
    await page.locator('input[type="range"][name="pole-x"]').fill('-0.5');
    await page.locator('input[type="range"][name="pole-y"]').fill('3');
    await page.waitForFunction((f) => [...document.querySelectorAll('[data-value$="-elbow"]')].every((e) => e.textContent !== f), first[0]);
    const second = await elbows(page);
    assert.equal(new Set(second).size, 1, `the solvers disagree: ${second}`);
    assert.notEqual(second[0], first[0]);
    // Dragged back across the line, the pole flips the elbow back; the hand stays on the target. (The sliders
    // scrolled the page: the view first.)
    await page.locator('canvas.view3d').scrollIntoViewIfNeeded();
    const from = await screenOf(page, await param(page, 'pole'));
    const to = await screenOf(page, [3, 0.5, 0]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) await page.mouse.move(from.x + ((to.x - from.x) * k) / 10, from.y + ((to.y - from.y) * k) / 10);
    await page.mouse.up();
    await page.waitForFunction((f) => [...document.querySelectorAll('[data-value$="-elbow"]')].every((e) => e.textContent === f), first[0], { timeout: 5000 })
      .catch(async () => assert.fail(`after the drag: ${await elbows(page)}, pole ${await param(page, 'pole')}, from ${JSON.stringify(from)} to ${JSON.stringify(to)}`));
    assert.ok(Number((await page.locator('[data-value="error"]').textContent()).replace('−', '-')) < 1e-3);
  });

  test('a box thrown with the floor on leaves with the pointer’s velocity (within 10 %)', async () => {
    const { page } = await app.open('demo=rigid-body&ground=1&t=0&lang=en&backend=webgl2');
    // The pointer's own moves, as the page received them.
    await page.evaluate(() => {
      window.__moves = [];
      document.querySelector('canvas.view3d').addEventListener('pointermove', (e) => window.__moves.push({ t: e.timeStamp, x: e.clientX, y: e.clientY }));
    });
    // Box 0 (matrix Euler) stands at x = −1.5 · 2.3 at t = 0.
    const grab = [-3.45, 0, 0];
    const c = await screenOf(page, grab);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) {
      await page.mouse.move(c.x + 24 * k, c.y - 18 * k);
      await page.waitForTimeout(16);
    }
    await page.mouse.up();
    await page.waitForFunction(() => new URLSearchParams(location.search).get('throw')?.split(',').some((v) => Number(v) !== 0));
    const launch = await param(page, 'throw');
    const moves = await page.evaluate(() => window.__moves);
    const last = moves[moves.length - 1];
    // The page's window: the last 80 ms, or the last two moves where the pointer reported less often.
    const first = moves[Math.min(moves.findIndex((mv) => mv.t >= last.t - 80), moves.length - 2)];
    // World per client pixel along the drag (a straight line on screen): the release point against the grab.
    const release = [launch[0] + grab[0], launch[1], launch[2]];
    const world = release.map((v, k) => v - grab[k]);
    const pixels = Math.hypot(last.x - c.x, last.y - c.y);
    const speed = Math.hypot(last.x - first.x, last.y - first.y) / ((last.t - first.t) / 1000);
    const want = world.map((d) => (d / pixels) * speed);
    const got = launch.slice(3);
    const miss = Math.hypot(...got.map((v, k) => v - want[k])) / Math.hypot(...want);
    assert.ok(miss < 0.1, `thrown at ${got}, the pointer moved at ${want} (${(miss * 100).toFixed(1)} % off)`);
    // The pointer's speed is what the machine delivered (a loaded one sends the moves further apart): large
    // steps keep it well above what the launch's numbers resolve.
    assert.ok(Math.hypot(...want) > 0.2, `a throw of ${want} m/s is too slow to tell`);
    // The keyboard's way: the sliders set the throw too.
    await page.locator('input[type="range"][name="throw-vy"]').fill('5');
    await page.waitForFunction(() => new URLSearchParams(location.search).get('throw')?.split(',')[4] === '5');
    assert.equal(await page.locator('input[type="range"][name="t"]').inputValue(), '0');
  });

  test('a cloth corner thrown leaves with the pointer’s velocity (within 10 %); held, it stays; the keyboard throws too', async () => {
    const { page } = await app.open('demo=elastic&body=cloth&lang=en&backend=webgl2');
    await page.evaluate(() => {
      window.__moves = [];
      document.querySelector('canvas.view3d').addEventListener('pointermove', (e) => window.__moves.push({ t: e.timeStamp, x: e.clientX, y: e.clientY }));
    });
    const handles = () => page.evaluate(() => window.playground.views[0].handlePointsForTests());
    const thrown = async () => (await page.locator('[data-value="thrown"]').textContent()).replace(/−/g, '-');
    // The Verlet cloth's second free corner (handles: two per body, left to right).
    const grab = (await handles())[5];
    const c = await screenOf(page, grab);
    const before = await thrown();
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) {
      await page.mouse.move(c.x - 30 * k, c.y - 20 * k);
      await page.waitForTimeout(16);
    }
    await page.mouse.up();
    await page.waitForFunction((b) => document.querySelector('[data-value="thrown"]').textContent !== b, before);
    const got = (await thrown()).match(/\[(.*)\]/)[1].split(/[;,]\s*/).map(Number);
    const moves = await page.evaluate(() => window.__moves);
    const last = moves[moves.length - 1];
    const first = moves[Math.min(moves.findIndex((mv) => mv.t >= last.t - 80), moves.length - 2)];
    // World per client pixel along the drag: where the corner was let go against where it was grabbed.
    const release = (await handles())[5];
    const world = release.map((v, k) => v - grab[k]);
    const pixels = Math.hypot(last.x - c.x, last.y - c.y);
    const speed = Math.hypot(last.x - first.x, last.y - first.y) / ((last.t - first.t) / 1000);
    const want = world.map((d) => (d / pixels) * speed);
    const miss = Math.hypot(...got.map((v, k) => v - want[k])) / Math.hypot(...want);
    // The readout has two decimals: 10 % of a throw of at least 0.2 m/s is above them (large steps keep the
    // speed up on a loaded machine, which sends the moves further apart).
    assert.ok(Math.hypot(...want) > 0.2, `a throw of ${want} m/s is too slow to tell`);
    assert.ok(miss < 0.1, `thrown at ${got}, the pointer moved at ${want} (${(miss * 100).toFixed(1)} % off)`);
    // Held: let go, the corner stays where it is and nothing is thrown.
    await page.locator('input[name="hold"]').check();
    const now = await thrown();
    // (Ticking the box scrolled the page: the view back first.)
    await page.locator('canvas.view3d').scrollIntoViewIfNeeded();
    const c2 = await screenOf(page, (await handles())[1]);
    await page.mouse.move(c2.x, c2.y);
    await page.mouse.down();
    for (let k = 1; k <= 6; k++) await page.mouse.move(c2.x + 6 * k, c2.y + 3 * k);
    await page.mouse.up();
    const held = (await handles())[1];
    await page.locator('[data-action="step"]').click();
    const after = (await handles())[1];
    assert.ok(Math.hypot(...after.map((v, k) => v - held[k])) < 1e-6, `a held corner moved: ${held} → ${after}`);
    assert.equal(await thrown(), now);
    // The keyboard's way: the velocity on sliders, then the button.
    await page.locator('input[type="range"][name="fling-y"]').fill('5');
    await page.locator('[data-action="fling"]').click();
    assert.match(await thrown(), /\[0(\.00)?[;,] 5(\.00)?[;,] 3(\.00)?\]/);
  });
});
