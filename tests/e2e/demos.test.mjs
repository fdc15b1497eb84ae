// Every demo on WebGPU and on WebGL2: it becomes ready, draws a non-blank canvas, a control changes the
// picture and the numbers, and nothing is logged as an error. Then the URL round trip, embed=1, the
// language switch, hostile URLs, and the lecture's numbers where the lecture puts them.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasShot, framesDrawn, nextFrame, settled, usePlayground } from './lib/app.mjs';
import { colourCount, differentFraction, screenshotPath } from './lib/browser.mjs';
import { DEMOS, move, readouts } from './lib/demos.mjs';
import { PLAYING } from './lib/sessions.mjs';

const app = usePlayground();

for (const backend of ['webgpu', 'webgl2']) {
  describe(`every demo on ${backend}`, () => {
    for (const [demo, [control, value]] of Object.entries(DEMOS)) {
      test(`${demo}: ready, drawn, and ${control} changes the picture and the numbers`, async () => {
        const { page } = await app.open(`demo=${demo}&backend=${backend}&lang=en`);
        assert.equal(await page.locator('canvas.view3d').getAttribute('data-backend'), backend);
        const before = await canvasShot(page, `${demo}-${backend}-before`);
        assert.ok(colourCount(before) > 20, `${demo}: the canvas looks blank`);
        const numbers = await readouts(page);
        const frames = await framesDrawn(page);
        await move(page, control, value);
        await page.waitForFunction((b) => [...document.querySelectorAll('.readout')].map((e) => e.textContent).join('|') !== b, numbers, { timeout: 5000 });
        await nextFrame(page, frames);
        const afterShot = await canvasShot(page, `${demo}-${backend}-after`);
        const changed = differentFraction(before, afterShot, `${demo}-${backend}`);
        assert.ok(changed > 0.003, `${demo}: moving ${control} changed only ${(changed * 100).toFixed(2)}% of the pixels`);
        // A demo with a player has its frame loop played (play.test.mjs) and its long sessions measured (the soak tier).
        const hasPlayer = (await page.locator('button.play').count()) > 0;
        assert.equal(hasPlayer, demo in PLAYING, `${demo}: ${hasPlayer ? 'has a player but is not' : 'is'} in PLAYING (tests/e2e/lib/sessions.mjs)`);
      });
    }
  });
}

describe('the page around the demos', () => {
  test('the index lists every demo', async () => {
    const { page } = await app.page();
    await page.goto(`${app.url}?lang=en`);
    await page.waitForSelector('main.index[data-ready="true"]');
    const ids = await page.$$eval('.cards a[data-demo]', (as) => as.map((a) => a.dataset.demo));
    assert.deepEqual(ids.sort(), Object.keys(DEMOS).sort());
    // The lecture's map: every technique of slides 1–3 links to its demos or says it has none yet.
    const techniques = await page.$$eval('.outline li[data-technique]', (lis) =>
      lis.map((li) => ({ name: li.dataset.technique, links: li.querySelectorAll('a').length, none: li.querySelectorAll('.none-yet').length })));
    assert.equal(techniques.length, 13);
    for (const t of techniques) assert.ok((t.links > 0) !== (t.none > 0), `${t.name}: needs demo links or "no demo yet"`);
    assert.ok(techniques.find((t) => t.name === 'Motion capture').links >= 1);
    assert.ok(techniques.find((t) => t.name === 'Inverse kinematics').links >= 1);
    assert.ok(techniques.find((t) => t.name === 'Keyframing').links >= 1);
    // Every technique of the outline has a demo now; the articulated body links all three of its demos.
    assert.deepEqual(techniques.filter((t) => t.none > 0).map((t) => t.name), []);
    assert.equal(techniques.find((t) => t.name === 'Articulated rigid body').links, 3);
    assert.equal(techniques.find((t) => t.name === 'Others: lighting, clouds, etc.').links, 1);
    // Every card has its picture: an SVG with something drawn in it, not an empty box.
    const bare = await page.$$eval('.cards a[data-demo]', (as) =>
      as.filter((a) => {
        const svg = a.querySelector('svg.picture');
        return !svg || svg.childElementCount === 0 || svg.getBBox().width < 20;
      }).map((a) => a.dataset.demo));
    assert.deepEqual(bare, [], 'cards without a picture');
    await page.screenshot({ path: screenshotPath('index'), fullPage: true });
  });

  test('URL round trip: the link reproduces the state', async () => {
    const { page } = await app.open('demo=ypr&lang=en&backend=webgl2');
    await move(page, 'ypr-pitch', '-33');
    await move(page, 'ypr-roll', '71');
    await page.waitForFunction(() => /ypr=40,-33,71/.test(location.search));
    const numbers = await readouts(page);
    const again = await app.open(page.url().split('?')[1]);
    assert.equal(await readouts(again.page), numbers);
  });

  test('embed=1 shows only the demo', async () => {
    const { page } = await app.open('demo=slerp&embed=1&lang=en&backend=webgl2');
    assert.equal(await page.locator('header.site').count(), 0);
    assert.equal(await page.locator('body.embed').count(), 1);
    await page.screenshot({ path: screenshotPath('embed-slerp'), fullPage: true });
  });

  test('the language switch changes the words, <html lang> and keeps the state', async () => {
    const { page } = await app.open('demo=slerp&lang=pl&backend=webgl2&t=0.25');
    assert.equal(await page.getAttribute('html', 'lang'), 'pl');
    assert.match(await page.locator('h1').textContent(), /interpolacja orientacji/);
    await page.locator('a.lang').click();
    await page.waitForSelector('html[lang="en"] main.demo[data-ready="true"]');
    assert.match(await page.locator('h1').textContent(), /interpolating orientations/);
    assert.match(page.url(), /t=0\.25/);
  });

  test('a hostile or malformed URL falls back to defaults with a notice and injects nothing', async () => {
    const { page } = await app.page();
    await page.goto(`${app.url}?demo=slerp&lang=xx&q0=1,2,x&t=<img src=x onerror=alert(1)>&backend=webgl2`);
    await page.waitForSelector('main.demo[data-ready="true"]');
    assert.match(await page.locator('.notice').textContent(), /q0/);
    assert.equal(await page.locator('img').count(), 0);
    assert.equal(await page.inputValue('input[name="a-yaw"]'), '-30');
    await page.goto(`${app.url}?demo=%3Cscript%3Ealert(1)%3C/script%3E`);
    await page.waitForSelector('.notice');
    assert.equal(await page.locator('script:not([type])').count(), 0);
  });

  test('a Rust panic inside a demo shows its message in the page, not "unreachable"', async () => {
    // The trap is thrown from an event handler, as a demo's would be; the page reports it itself.
    const { page } = await app.open('demo=slerp&lang=en&backend=webgl2', { allow: [/uncaught: unreachable/] });
    await page.evaluate(() => setTimeout(() => globalThis.playground.math.__panicForTests('deliberate panic for the test')));
    const box = page.locator('.gpu-message.fatal[role="alert"]');
    await box.waitFor({ timeout: 5000 });
    const text = await box.textContent();
    assert.match(text, /internal error/);
    assert.match(text, /deliberate panic for the test/);
    assert.doesNotMatch(text, /unreachable/);
  });

  test('slide 9: the averaged matrix shows determinant 1/4 and is not a rotation', async () => {
    const { page } = await app.open('demo=orientation&part=avg&lang=en&backend=webgl2');
    assert.equal(await page.locator('[data-value="det"]').textContent(), '0.250000');
    assert.equal(await page.locator('[data-value="lengths"]').textContent(), '[0.7071, 0.7071, 0.7071]');
    assert.equal(await page.locator('[data-value="is-rotation"]').textContent(), 'no');
  });

  test('slide 15: the exercise q_α·q_β checks a typed answer', async () => {
    const { page } = await app.open('demo=quaternions&ex=4&lang=en&backend=webgl2');
    assert.match(await page.locator('[data-value="task"]').textContent(), /qα · qβ/);
    await page.fill('input[name="answer"]', '1/2, 1/2, 1/2, 1/2');
    await page.click('[data-action="check"]');
    assert.equal(await page.locator('[data-value="verdict"]').textContent(), 'Correct!');
    await page.fill('input[name="answer"]', '1/2, -1/2, 1/2, 1/2');
    await page.click('[data-action="check"]');
    assert.match(await page.locator('[data-value="verdict"]').textContent(), /Not yet/);
    // The decimals, and the exact value beside them as the slide writes it.
    assert.equal(await page.locator('[data-value="ba"]').textContent().then((t) => t.replace(/\s/g, '')), '0.5000−0.5000i+0.5000j+0.5000k=1/2−1/2i+1/2j+1/2k');
  });

  test('slide 12: the gimbal-lock midpoints are 33.68° apart', async () => {
    const { page } = await app.open('demo=euler-troubles&part=lock&lang=en&backend=webgl2');
    assert.equal(await page.locator('[data-value="euler-mid"]').textContent(), '45.00°, −45.00°, −45.00°');
    assert.equal(await page.locator('[data-value="between"]').textContent(), '33.6842°');
  });

  test('keyframes: add and delete keys, export and import JSON', async () => {
    const { page } = await app.open('demo=keyframes&lang=en&backend=webgl2&time=1');
    const count = async () => (await page.locator('[data-value="selected"]').textContent()).split('/ ')[1];
    assert.equal(await count(), '4');
    await page.click('[data-action="add-key"]');
    assert.equal(await count(), '5');
    const json = await page.inputValue('textarea[readonly]');
    await page.click('[data-action="remove-key"]');
    assert.equal(await count(), '4');
    await page.fill('textarea:not([readonly])', json);
    await page.click('[data-action="import"]');
    assert.equal(await count(), '5');
    await page.fill('textarea:not([readonly])', '{"format": "nope"}');
    await page.click('[data-action="import"]');
    assert.match(await page.locator('p.note[role="status"]').textContent(), /Not loaded: format/);
    assert.equal(await count(), '5');
  });

  test('keyframes: the segment formula substitutes the current time and the keys around it', async () => {
    const { page } = await app.open('demo=keyframes&lang=en&backend=webgl2&time=2.6');
    const text = (await page.locator('[data-value="segment-formulas"]').textContent()).replace(/\s+/g, '');
    assert.match(text, /u=\(t−t2\)\/\(t3−t2\)=\(2\.600−2\.000\)\/\(4\.000−2\.000\)=0\.300/);
    assert.match(text, /Δt=t3−t2=2\.000/);
    await move(page, 'time', '6');
    await settled(page);
    assert.match(await page.locator('[data-value="segment-formulas"]').textContent(), /holds the last key/);
  });

  test('slide 5: dragging the general curve’s handles sets v0 (through p1), v1 and x1, and the handles follow', async () => {
    const { page } = await app.open('demo=hermite&lang=en&backend=webgl2');
    const plot = page.locator('canvas[data-handles*=\'"x1"\']');
    await plot.scrollIntoViewIfNeeded();
    const handles = async () => JSON.parse(await plot.getAttribute('data-handles'));
    const gen = () => page.evaluate(() => new URL(location.href).searchParams.get('gen')?.split(',').map(Number));
    const drag = async (id, dy) => {
      const box = await plot.boundingBox();
      const [x, y] = (await handles())[id];
      await page.mouse.move(box.x + x, box.y + y);
      await page.mouse.down();
      await page.mouse.move(box.x + x, box.y + y + dy / 2);
      await page.mouse.move(box.x + x, box.y + y + dy);
      await page.mouse.up();
      await settled(page);
    };
    const start = await handles();
    const [x0, v0, v1, x1] = (await gen()) ?? [0, 4, -2, 1];
    await drag('p1', -30);
    const a = await gen();
    assert.ok(a[1] > v0 + 0.1, `dragging p1 up did not raise v0 = 3(p1 − p0): ${v0} → ${a[1]}`);
    assert.deepEqual([a[0], a[2], a[3]], [x0, v1, x1], 'dragging p1 changed more than v0');
    assert.ok(Math.abs((await handles()).p1[1] - (start.p1[1] - 30)) <= 2, 'the p1 handle did not follow the pointer');
    await drag('v1', 25);
    const b = await gen();
    assert.ok(b[2] !== a[2] && b[1] === a[1] && b[3] === a[3], `dragging v1's arrow set ${JSON.stringify(a)} → ${JSON.stringify(b)}`);
    await drag('x1', -20);
    const c = await gen();
    assert.ok(c[3] > b[3] && c[2] === b[2], `dragging x1 up set ${JSON.stringify(b)} → ${JSON.stringify(c)}`);
    assert.match(await page.locator('[data-value="general-formulas"]').textContent(), /H/);
  });
});
