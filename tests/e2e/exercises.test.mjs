// Exercises in headless Chromium: every demo's first exercise answered wrong and then right (the right answer the
// page revealed, and for the slides' own numbers also computed here with the math API); a problem set of three
// exercises from three demos worked through to its summary; embedded on another origin, the README's course-page
// snippet receives the versioned messages; keyboard only; Polish and axe.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { ready, usePlayground } from './lib/app.mjs';
import { axeViolations, pageText, polishFaults } from './lib/audit.mjs';
import { DEMOS } from './lib/demos.mjs';
import { serve } from './lib/server.mjs';

const app = usePlayground();
const README = readFileSync(join(import.meta.dirname, '..', '..', 'README.md'), 'utf8');

/** A set as its link carries it (base64url of its JSON). */
const encodeSet = (set) => Buffer.from(JSON.stringify(set), 'utf8').toString('base64url');

/** Every demo's exercise ids, as the set builder lists them. */
async function catalogue() {
  const { page } = await app.page();
  await page.goto(`${app.url}?page=sets&lang=en`);
  await page.waitForSelector('main.builder[data-ready="true"]');
  const out = {};
  for (const demo of await page.$$eval('select[name="set-demo"] option', (os) => os.map((o) => o.value))) {
    await page.locator('select[name="set-demo"]').selectOption(demo);
    out[demo] = await page.$$eval('select[name="set-exercise"] option', (os) => os.map((o) => o.value));
  }
  return out;
}

/** Answers the open exercise: `text` typed, or the option labelled `text` picked; returns the score shown. */
async function answer(page, text) {
  const radios = page.locator('input[name="exercise-choice"]');
  if ((await radios.count()) > 0) {
    const labels = await page.$$eval('fieldset.choices label', (ls) => ls.map((l) => l.textContent.trim()));
    const i = text === null ? 0 : labels.indexOf(text);
    assert.ok(i >= 0, `no option “${text}” in ${labels}`);
    await radios.nth(i).check();
  } else {
    // A wrong answer of the right count: the hint starts with the count, or says one number.
    const n = Number((await page.locator('#exercise-hint').textContent()).match(/^\d+/)?.[0] ?? 1);
    await page.locator('input[name="exercise-answer"]').fill(text ?? Array(n).fill('99999').join(' '));
  }
  await page.locator('button[name="exercise-check"]').click();
  await page.waitForSelector('[data-score]', { timeout: 5000 }).catch(async (e) => { throw new Error(`${e.message}\n${await page.locator('section.exercise').innerHTML()}`); });
  return {
    score: Number(await page.locator('[data-score]').getAttribute('data-score')),
    truth: (await page.locator('[data-value="exercise-truth"]').textContent()).trim(),
    yours: (await page.locator('[data-value="exercise-answer"]').textContent()).trim(),
  };
}

describe('exercises', () => {
  test('every demo: an exercise hides the numbers, scores a wrong answer 0 and the revealed truth 1', async () => {
    const all = await catalogue();
    assert.deepEqual(Object.keys(all).sort(), Object.keys(DEMOS).sort(), 'every demo has exercises');
    for (const [demo, ids] of Object.entries(all)) {
      assert.ok(ids.length >= 2, `${demo} has ${ids.length} exercises`);
      const link = `demo=${demo}&exercise=${ids[0]}&seed=4242&lang=en&backend=webgl2`;
      const { page } = await app.open(link);
      assert.ok(await page.locator('[data-value="exercise-prompt"]').isVisible());
      assert.equal(await page.locator('.demo-body .main .readout').first().isVisible().catch(() => false), false, `${demo}: a readout shows before the answer`);
      assert.equal(await page.locator('.demo-body .controls').getAttribute('inert'), '', `${demo}: controls not locked`);
      const wrong = await answer(page, null);
      assert.equal(wrong.score, wrong.yours === wrong.truth ? 1 : 0, `${demo}: ${wrong.yours} against ${wrong.truth}`);
      assert.equal(await page.locator('.demo-body .controls').getAttribute('inert'), null, `${demo}: controls still locked after the check`);
      const again = await app.open(link);
      const right = await answer(again.page, wrong.truth);
      assert.equal(right.score, 1, `${demo}/${ids[0]}: the revealed truth ${wrong.truth} scored ${right.score}`);
      await again.page.close();
      await page.close();
    }
  });

  test('the slides’ own numbers: the truths the page reveals are the math API’s', async () => {
    const cases = [
      ['slerp', 'third', (m) => [...m.slerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3)]],
      ['quaternions', 'product', (m) => [...m.quatMul([Math.SQRT1_2, 0, Math.SQRT1_2, 0], [Math.SQRT1_2, 0, 0, Math.SQRT1_2])]],
      ['hermite', 'basis', (m) => [...m.hermiteBasis(0.25)]],
    ];
    for (const [demo, id] of cases) {
      const { page } = await app.open(`demo=${demo}&exercise=${id}&lang=en&backend=webgl2`);
      const { truth } = await answer(page, null);
      const shown = JSON.parse(truth.replaceAll('−', '-'));
      const f = cases.find((c) => c[0] === demo)[2];
      const want = await page.evaluate(`(${f.toString()})(globalThis.playground.math)`);
      shown.forEach((v, i) => { assert.ok(Math.abs(v - want[i]) < 1e-6, `${demo}/${id}: ${shown} vs ${want}`); });
      await page.close();
    }
  });

  test('a problem set of three exercises from three demos, worked through to the summary (Polish, axe)', async () => {
    const items = [{ demo: 'slerp', exercise: 'third', seed: 0 }, { demo: 'ypr', exercise: 'entry', seed: 0 }, { demo: 'follow', exercise: 'filter', seed: 0, note: 'bez kalkulatora' }];
    // The truths, from each exercise alone with the slide's numbers (a set item of seed 0 is the same question).
    const truths = [];
    for (const it of items) {
      const { page } = await app.open(`demo=${it.demo}&exercise=${it.exercise}&lang=pl&backend=webgl2`);
      truths.push((await answer(page, null)).truth);
      await page.close();
    }
    const { page } = await app.page();
    await page.goto(`${app.url}?set=${encodeSet({ v: 1, title: 'Kartkówka', items })}&lang=pl&backend=webgl2`);
    for (let i = 0; i < items.length; i++) {
      await ready(page);
      assert.match(await page.locator('.exercise-progress').textContent(), new RegExp(`Zadanie ${i + 1}\\sz\\s3`));
      if (i === 0) {
        assert.deepEqual(await axeViolations(page), []);
        polishFaults(await pageText(page), 'an exercise of a set (pl)');
      }
      if (i === 2) assert.match(await page.locator('.exercise-note').textContent(), /bez kalkulatora/);
      const r = await answer(page, i < 2 ? truths[i] : '12345');
      assert.equal(r.score, i < 2 ? 1 : 0);
      await page.locator('a[data-next]').click();
    }
    await page.waitForSelector('main.summary[data-ready="true"]');
    assert.match(await page.locator('[data-value="set-score"]').textContent(), /Wynik: 2\sz\s3/);
    assert.equal(await page.locator('tr[data-score="1"]').count(), 2);
    assert.deepEqual(await axeViolations(page), []);
    await page.close();
  });

  test('the summary draws each item’s picture: a point on its plot, an orientation’s airplanes, the demo in its state', async () => {
    const items = [{ demo: 'hermite', exercise: 'point', seed: 0 }, { demo: 'quaternions', exercise: 'turn', seed: 0 }, { demo: 'slerp', exercise: 'third', seed: 0 }];
    // The answers as the set's link carries them: a point off the curve, the true turn, a quaternion.
    const ans = Buffer.from(JSON.stringify([{ a: [0.3, -1], ms: 1000 }, { a: [Math.SQRT1_2, 0, Math.SQRT1_2, 0], ms: 2000 }, { a: [0.5, 0.5, 0, 0], ms: 3000 }])).toString('base64url');
    const { page } = await app.page();
    await page.goto(`${app.url}?set=${encodeSet({ v: 1, items })}&item=3&ans=${ans}&seed=7&lang=en&backend=webgl2`);
    await page.waitForSelector('main.summary[data-ready="true"]');
    const figure = page.locator('[data-value="summary-picture"]');
    await page.waitForFunction(() => document.querySelector('[data-value="summary-picture"]')?.dataset.item === '0');
    // The plot holds both markers: the yellow answer and the orange truth.
    const colours = () => page.evaluate(() => {
      const c = document.querySelector('[data-value="summary-picture"] canvas.plot');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let yellow = 0, orange = 0;
      for (let i = 0; i < d.length; i += 4) {
        const near = (r, g, b) => Math.abs(d[i] - r) + Math.abs(d[i + 1] - g) + Math.abs(d[i + 2] - b) < 30;
        if (near(255, 210, 122)) yellow++;
        if (near(240, 140, 26)) orange++;
      }
      return { yellow, orange };
    });
    await page.waitForFunction(() => (document.querySelector('[data-value="summary-picture"] canvas.plot')?.width ?? 0) > 0);
    const dots = await colours();
    assert.ok(dots.yellow > 20 && dots.orange > 20, `the plot's markers: ${JSON.stringify(dots)}`);
    assert.match(await figure.locator('figcaption').textContent(), /^1\. /);
    // The orientation: a 3D view that draws.
    await page.locator('button[data-picture="1"]').click();
    await page.waitForFunction(() => Number(document.querySelector('[data-value="summary-picture"] canvas.view3d')?.dataset.frames ?? 0) > 0);
    assert.equal(await page.locator('button[data-picture="1"]').getAttribute('aria-pressed'), 'true');
    // Any other item: its demo in the item's state, embedded.
    await page.locator('button[data-picture="2"]').click();
    const src = await figure.locator('iframe').getAttribute('src');
    assert.match(src, /demo=slerp/);
    assert.match(src, /embed=1/);
    await page.frameLocator('[data-value="summary-picture"] iframe').locator('main[data-ready="true"]').waitFor({ timeout: 15000 });
    assert.deepEqual(await axeViolations(page), []);
    await page.close();
  });

  test('the builder: five exercises from three demos, one narrowed and noted, give a link that opens the set', async () => {
    const { page } = await app.page();
    await page.goto(`${app.url}?page=sets&lang=pl`);
    await page.waitForSelector('main.builder[data-ready="true"]');
    await page.locator('input[name="set-title"]').fill('Zestaw 1');
    const add = async (demo, exercise, extra = async () => undefined) => {
      await page.locator('select[name="set-demo"]').selectOption(demo);
      await page.locator('select[name="set-exercise"]').selectOption(exercise);
      await extra();
      await page.locator('button[name="set-add"]').click();
    };
    await add('slerp', 'third');
    await add('slerp', 'way', async () => { await page.locator('select[name="set-variant"]').selectOption('slide'); });
    await add('ypr', 'entry', async () => { await page.locator('input[name="set-note"]').fill('bez kalkulatora'); });
    await add('follow', 'filter', async () => {
      await page.locator('input[name="set-range-n-lo"]').fill('2');
      await page.locator('input[name="set-range-n-hi"]').fill('4');
    });
    await add('follow', 'tau', async () => { await page.locator('input[name="set-tolerance"]').fill('0,001'); });
    assert.equal(await page.locator('[data-value="set-items"] li').count(), 5);
    assert.deepEqual(await axeViolations(page), []);
    const link = await page.locator('input[name="set-link"]').inputValue();
    const set = JSON.parse(Buffer.from(new URL(link).searchParams.get('set'), 'base64url').toString('utf8'));
    assert.equal(set.title, 'Zestaw 1');
    assert.deepEqual(set.items.map((i) => `${i.demo}/${i.exercise}`), ['slerp/third', 'slerp/way', 'ypr/entry', 'follow/filter', 'follow/tau']);
    assert.equal(set.items[1].seed, 0);
    assert.equal(set.items[2].note, 'bez kalkulatora');
    assert.deepEqual(set.items[3].ranges, { n: [2, 4] });
    assert.equal(set.items[4].tolerance, 0.001);
    // A student opens it on a phone: the first exercise, one of five.
    await page.setViewportSize({ width: 390, height: 800 });
    await page.goto(`${app.url}${new URL(link).search}&backend=webgl2`);
    await ready(page);
    assert.match(await page.locator('.exercise-progress').textContent(), /Zadanie 1\sz\s5/);
    assert.ok(await page.locator('[data-value="exercise-prompt"]').isVisible());
    // The student's own seed went into the link, so a reload asks the same question.
    const seeded = page.url();
    assert.match(seeded, /[?&]seed=\d+/);
    const prompt = await page.locator('[data-value="exercise-prompt"]').textContent();
    await page.reload();
    await ready(page);
    assert.equal(await page.locator('[data-value="exercise-prompt"]').textContent(), prompt);
    await page.close();
  });

  test('embedded on another origin, the README’s snippet receives version 1 messages', async () => {
    const snippet = README.match(/<!-- course-page-snippet -->\s*```html\n([\s\S]*?)```/)[1];
    const src = `${app.url}?demo=slerp&exercise=way&seed=11&embed=1&lang=en&backend=webgl2`;
    const site = mkdtempSync(join(tmpdir(), 'course-scores-'));
    writeFileSync(join(site, 'index.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>Course</title></head><body>${snippet.replace(/src="[^"]*"/, `src="${src}"`)}<script>addEventListener('message', (e) => { (window.__messages ??= []).push({ origin: e.origin, data: e.data }); });</script></body></html>`);
    const course = await serve(site);
    try {
      const { page } = await app.page({ origins: [new URL(course.url).origin] });
      await page.goto(`${course.url}index.html`);
      const frame = page.frameLocator('iframe');
      await frame.locator('main.demo[data-ready="true"]').waitFor({ timeout: 30_000 });
      await frame.locator('input[name="exercise-choice"]').first().check();
      await frame.locator('button[name="exercise-check"]').click();
      await page.waitForFunction(() => document.querySelectorAll('#scores li').length === 1);
      const [msg] = await page.evaluate(() => window.__messages);
      assert.equal(msg.origin, new URL(app.url).origin);
      assert.equal(msg.data.type, 'animation-basics-playground');
      assert.equal(msg.data.version, 1);
      assert.equal(msg.data.event, 'result');
      assert.equal(msg.data.exercise, 'slerp/way');
      assert.equal(msg.data.seed, 11);
      assert.ok([0, 1].includes(msg.data.score) && msg.data.time >= 0);
      assert.match(await page.locator('#scores li').textContent(), /^slerp\/way \(variant 11\): (right|wrong), \d+ s$/);
    } finally {
      await course.close();
    }
  });

  test('an orientation: the ghost airplane turned by the sliders, scored by the angle between the rotations', async () => {
    for (const [yaw, want] of [[90, 1], [45, 0]]) {
      // quaternions/turn with the slide's numbers: q = (cos 45°, 0, sin 45°, 0), a 90° turn about y, the lecture's yaw.
      const { page } = await app.open('demo=quaternions&exercise=turn&lang=en&backend=webgl2');
      const ghost = page.locator('.exercise-view canvas.view3d');
      await page.waitForFunction(() => Number(document.querySelector('.exercise-view canvas.view3d')?.dataset.frames ?? 0) > 0);
      assert.ok(await ghost.isVisible());
      await page.locator('input[type="range"][name="exercise-yaw"]').fill(String(yaw));
      await page.locator('button[name="exercise-check"]').click();
      await page.waitForSelector('[data-score]');
      assert.equal(Number(await page.locator('[data-score]').getAttribute('data-score')), want);
      const error = Number((await page.locator('[data-value="exercise-error"]').textContent()).match(/[\d.]+/)[0]);
      assert.ok(Math.abs(error - Math.abs(90 - yaw)) < 0.2, `error ${error}° for yaw ${yaw}°`);
      await page.close();
    }
  });

  test('a point: the marker moved on the plot by the arrow keys, scored per coordinate', async () => {
    // hermite/point with the slide's numbers: q(½) = 3·H₁(½) − 2·H₂(½) + H₃(½) = 0.375 + 0.25 + 0.5 = 1.125.
    const { page } = await app.open('demo=hermite&exercise=point&lang=en&backend=webgl2');
    const plot = page.locator('canvas[data-value="exercise-plot"]');
    await plot.focus();
    // One press moves the point by a hundredth of the y range (4.5): 25 presses from 0 reach 1.125.
    for (let k = 0; k < 25; k++) await page.keyboard.press('ArrowUp');
    assert.match(await page.locator('[data-value="exercise-point"]').textContent(), /\(0\.5; 1\.125\)/);
    await page.locator('button[name="exercise-check"]').click();
    await page.waitForSelector('[data-score]');
    assert.equal(await page.locator('[data-score]').getAttribute('data-score'), '1');
    assert.match(await page.locator('[data-value="exercise-truth"]').textContent(), /0\.500000, 1\.125000/);
    await page.close();
  });

  test('keyboard only: Tab to the answer, type, Enter checks it', async () => {
    const { page } = await app.open('demo=ypr&exercise=entry&lang=en&backend=webgl2');
    for (let k = 0; k < 40 && !(await page.evaluate(() => document.activeElement?.getAttribute('name') === 'exercise-answer')); k++) await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement?.getAttribute('name')), 'exercise-answer');
    await page.keyboard.type('0,5');
    await page.keyboard.press('Enter');
    await page.waitForSelector('[data-score]');
    assert.ok(await page.locator('[data-value="exercise-truth"]').isVisible());
    await page.close();
  });
});
