// The mocap demo in the browser, on both backends: the bundled walk plays and scrubs; a BVH file picked
// or dropped replaces it (counts in the readouts); a bad file is refused with its line in the page's
// language and the clip shown stays; the jump to the largest slerp–Euler difference lands on the wrap; the
// skinned figure under both methods on both backends, and a forearm twisted 180° collapsing into the candy
// wrapper under the linear blend while the dual quaternions' cross-section stays.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { canvasShot, framesDrawn, nextFrame, usePlayground } from './lib/app.mjs';
import { differentFraction } from './lib/browser.mjs';

const app = usePlayground();
const count = (page, id) => page.locator(`[data-testid="${id}"]`).textContent();

/** A small clip: a root and a two-bone arm, `frames` frames of a swing. */
function arm(frames) {
  const rows = Array.from({ length: frames }, (_, k) => `0 90 0 0 0 ${k * 3} ${k * 2} 0 0`).join('\n');
  return `HIERARCHY\nROOT Base\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n\tJOINT Arm\n\t{\n\t\tOFFSET 0 40 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 30 0\n\t\t}\n\t}\n}\nMOTION\nFrames: ${frames}\nFrame Time: 0.04\n${rows}\n`;
}

for (const backend of ['webgpu', 'webgl2']) {
  describe(`mocap on ${backend}`, () => {
    test('the bundled walk: counts, play moves the figure, a picked file replaces it', async () => {
      const { page } = await app.open(`demo=mocap&backend=${backend}&lang=en`);
      assert.equal(await count(page, 'mocap-joints'), '26');
      assert.equal(await count(page, 'mocap-frames'), '120');
      const before = await canvasShot(page, `mocap-${backend}-before`);
      const frames = await framesDrawn(page);
      await page.click('button.play');
      await page.waitForFunction(() => Number(document.querySelector('[name="t"]').value) > 1.3);
      await page.click('button.play');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `mocap-${backend}-after`);
      assert.ok(differentFraction(before, after, `mocap-${backend}`) > 0.003, 'playing did not move the figure');
      await page.setInputFiles('input[name="bvh-file"]', { name: 'arm.bvh', mimeType: 'text/plain', buffer: Buffer.from(arm(50)) });
      await page.waitForFunction(() => document.querySelector('[data-testid="mocap-frames"]').textContent === '50');
      assert.equal(await count(page, 'mocap-joints'), '3');
      assert.match(await page.locator('[data-value="mocap-message"]').textContent(), /Loaded: arm\.bvh/);
    });

    test('the skin: both methods side by side; a twisted forearm changes the linear blend’s picture and not the dual quaternions’ cross-section', async () => {
      const { page } = await app.open(`demo=mocap&backend=${backend}&lang=en&skin=both&t=0.5`);
      const pct = async (id) => Number((await page.locator(`[data-value="${id}"]`).textContent()).replace('−', '-').replace(/[^\d.-]/g, ''));
      assert.ok(/fore|elbow|lowerarm/i.test(await page.locator('select[name="tj"] option:checked').textContent()), 'the twisted joint is a forearm');
      // Untwisted: the walk's bent elbow thins the linear blend a little (its own elbow collapse), the dual
      // quaternions hardly.
      const bent = await pct('narrowest-linear');
      assert.ok(bent > 80, `linear ${bent}`);
      assert.ok((await pct('narrowest-dual')) > 97, `dual ${await pct('narrowest-dual')}`);
      const frames = await framesDrawn(page);
      const before = await canvasShot(page, `mocap-skin-${backend}-before`);
      await page.locator('input[type="range"][name="twist"]').fill('180');
      await nextFrame(page, frames);
      const after = await canvasShot(page, `mocap-skin-${backend}-twisted`);
      assert.ok(differentFraction(before, after, `mocap-skin-${backend}`) > 0.0005, 'the twist did not change the picture');
      const linear = await pct('narrowest-linear');
      const dual = await pct('narrowest-dual');
      assert.ok(linear < 25 && linear < bent / 3, `the linear blend kept ${linear} % of the forearm's cross-section (${bent} % untwisted)`);
      // (A walk's elbow is bent, so the blend's two rotations are not exactly a half turn apart: not all of it goes.)
      assert.ok(dual > 97, `the dual quaternions kept ${dual} %`);
      // From the elbow's parent, the half turn the blend averages (a bend about an axis across the bone keeps it 180°).
      const theta = Number((await page.locator('[data-value="screw"]').textContent()).match(/θ = ([\d.]+)°/)[1]);
      assert.ok(Math.abs(theta - 180) < 3, `θ = ${theta}°`);
    });
  });
}

describe('mocap: files and the slide-12 argument', () => {
  test('a bad file is refused with its line, in Polish, and the walk stays', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=pl');
    const bad = arm(5).replace('Zrotation Xrotation Yrotation\n\t\tEnd', 'Zrotation Qrotation Yrotation\n\t\tEnd');
    await page.setInputFiles('input[name="bvh-file"]', { name: 'zly.bvh', mimeType: 'text/plain', buffer: Buffer.from(bad) });
    await page.waitForFunction(() => /zly\.bvh/.test(document.querySelector('[data-value="mocap-message"]').textContent));
    assert.equal(await page.locator('[data-value="mocap-message"]').textContent(), 'zly.bvh: wiersz 9, kolumna 24: nieznany kanał „Qrotation” (dozwolone: Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)');
    assert.equal(await count(page, 'mocap-frames'), '120');
    // A row too short is named too.
    const short = arm(3).replace('0 90 0 0 0 3 2 0 0', '0 90 0 0 0 3 2 0');
    await page.setInputFiles('input[name="bvh-file"]', { name: 'short.bvh', mimeType: 'text/plain', buffer: Buffer.from(short) });
    await page.waitForFunction(() => /short\.bvh/.test(document.querySelector('[data-value="mocap-message"]').textContent));
    assert.match(await page.locator('[data-value="mocap-message"]').textContent(), /wiersz\s20,\skolumna\s\d+:\sw\swierszu\sjest\s8\swartości,\sa\skanały\shierarchii\swymagają\s9/);
  });

  test('a file dropped on the 3D view is read', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=en');
    await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], 'dropped.bvh', { type: 'text/plain' }));
      document.querySelector('.view-host').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, arm(7));
    await page.waitForFunction(() => document.querySelector('[data-testid="mocap-frames"]').textContent === '7');
  });

  test('the jump to the largest difference lands between two frames, where slerp and the Euler channels differ by over 90°', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=en&interp=euler');
    await page.click('[data-action="to-peak"]');
    await page.waitForFunction(() => Number(new URLSearchParams(location.search).get('t')) > 2);
    const degrees = Number((await page.locator('[data-value="difference"]').textContent()).replace('°', ''));
    assert.ok(degrees > 90, `slerp and Euler differ by ${degrees}° at the peak`);
    // "frame + fraction": the peak is inside an interval, not on a frame (on a frame both agree exactly).
    const [, fraction] = (await page.locator('[data-value="frame"]').textContent()).split('+').map((x) => Number(x.trim()));
    assert.ok(fraction > 0 && fraction < 1, `the peak is on a frame (fraction ${fraction})`);
  });

  test('the camera behind the hips: slide 6’s filter with α = 1 − e^(−Δt/τ), lagging as it should, on the hips after a jump', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=en&cam=follow&tau=0.5&t=0');
    const text = async (id) => (await page.locator(`[data-value="${id}"]`).textContent()).replaceAll('−', '-');
    // Scrubbing in small steps (the keyboard's way): each is one filter step of Δt.
    const slider = page.locator('input[type="range"][name="t"]');
    for (let k = 1; k <= 10; k++) await slider.fill((0.1 * k).toFixed(1));
    const alpha = await text('alpha');
    const [, a, dt] = (alpha.match(/^([\d.]+)\s\(Δt\s=\s([\d.]+)\sms,\sτ\s=\s0\.50?\ss\)$/) ?? assert.fail(alpha)).map(Number);
    assert.ok(Math.abs(a - (1 - Math.exp(-dt / 1000 / 0.5))) < 1e-4, `α ${a} for Δt ${dt} ms`);
    // The hips walk about a metre a second: a camera with τ = 0.5 s trails them by a visible distance.
    const lag = Number(await text('lag'));
    assert.ok(lag > 0.05 && lag < 3, `lag ${lag}`);
    // A jump (more than half a second) puts the camera on the hips.
    await slider.fill('3');
    assert.equal(Number(await text('lag')), 0);
    assert.equal(await text('alpha'), '—');
    // Free again: no camera readout.
    await page.locator('select[name="cam"]').selectOption('free');
    assert.equal(await page.locator('[data-value="lag"]').count(), 0);
  });

  test('retargeted onto the Mixamo-named and the CMU-named figures: joints matched, the root scaled, in place', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=pl&t=1.2');
    const frames = await framesDrawn(page);
    const before = await canvasShot(page, 'mocap-retarget-before');
    await page.locator('select[name="figure"]').selectOption('mixamo');
    await nextFrame(page, frames);
    // 27 joints, the ends (5) following their parents, Spine1 sharing the spine's part.
    assert.match(await page.locator('[data-value="matched"]').textContent(), /^22 \/ 27$/);
    const tall = Number((await page.locator('[data-value="root-scale"]').textContent()).replace(/[^\d,]/g, '').replace(',', '.'));
    assert.ok(tall > 1.1 && tall < 1.5, `the tall figure's root motion ×${tall}`);
    const after = await canvasShot(page, 'mocap-retarget-mixamo');
    assert.ok(differentFraction(before, after, 'mocap-retarget') > 0.002, 'the figure did not change');
    await page.locator('select[name="figure"]').selectOption('cmu');
    const small = Number((await page.locator('[data-value="root-scale"]').textContent()).replace(/[^\d,]/g, '').replace(',', '.'));
    assert.ok(small > 0.5 && small < 0.9, `the small figure's root motion ×${small}`);
    assert.match(page.url(), /figure=cmu/);
    // In place, on the recording's own skeleton too: the camera's hips readout is not needed, the URL says so.
    await page.locator('select[name="figure"]').selectOption('clip');
    await page.locator('input[name="inplace"]').check();
    assert.match(page.url(), /inplace=1/);
    assert.match(await page.locator('[data-value="root-scale"]').textContent(), /1(,0+)?$/);
  });

  test('the recording with its skin exports as a skinned .glb (STEP when played stepped)', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=en&interp=step');
    const [file] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="glb-export"]')]);
    assert.equal(file.suggestedFilename(), 'recording.glb');
    const glb = readFileSync(await file.path());
    assert.equal(glb.readUInt32LE(0), 0x46546c67);
    const doc = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString('utf8'));
    assert.equal(doc.skins[0].joints.length, 26);
    assert.ok(doc.animations[0].samplers.every((s) => s.interpolation === 'STEP'));
    assert.deepEqual(Object.keys(doc.meshes[0].primitives[0].attributes).sort(), ['JOINTS_0', 'NORMAL', 'POSITION', 'WEIGHTS_0']);
    assert.match(await page.locator('[data-value="glb-note"]').textContent(), /recording\.glb/);
  });

  test('a second BVH file as the figure to move: its skeleton retargeted onto; one whose joints match nothing is refused', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=pl');
    const walk = readFileSync(new URL('../../web/src/demos/mocap/walk.bvh', import.meta.url));
    // No joint of this arm has a humanoid part's name: nothing to match, said in Polish; the figure stays.
    await page.setInputFiles('input[name="target-file"]', { name: 'ramie.bvh', mimeType: 'text/plain', buffer: Buffer.from(arm(5)) });
    await page.waitForFunction(() => /ramie\.bvh/.test(document.querySelector('[data-value="target-message"]').textContent));
    assert.match(await page.locator('[data-value="target-message"]').textContent(), /^ramie\.bvh: names: żaden staw/);
    assert.equal(await page.locator('select[name="figure"]').inputValue(), 'clip');
    // The walk's own file: its skeleton, every named joint matched, the root unscaled.
    await page.setInputFiles('input[name="target-file"]', { name: 'walk.bvh', mimeType: 'text/plain', buffer: walk });
    await page.waitForFunction(() => document.querySelector('select[name="figure"]').value === 'file');
    assert.match(await page.locator('[data-value="matched"]').textContent(), /^21 \/ 26$/);
    assert.match(await page.locator('[data-value="root-scale"]').textContent(), /× 1(,0+)?$/);
  });

  test('the hand-made map: a pair adds a match; a name the recording lacks is refused in Polish and the map stays', async () => {
    const { page } = await app.open('demo=mocap&backend=webgl2&lang=pl&figure=cmu');
    assert.match(await page.locator('[data-value="matched"]').textContent(), /^21 \/ 26$/);
    await page.locator('textarea[name="retarget-map"]').fill('headEnd = Head');
    await page.locator('textarea[name="retarget-map"]').blur();
    await page.waitForFunction(() => document.querySelector('[data-value="matched"]').textContent.startsWith('22'));
    assert.match(await page.locator('[data-value="map-message"]').textContent(), /Użyto 1/);
    await page.locator('textarea[name="retarget-map"]').fill('headEnd = Ogon');
    await page.locator('textarea[name="retarget-map"]').blur();
    await page.waitForFunction(() => /Ogon|headEnd/.test(document.querySelector('[data-value="map-message"]').textContent));
    assert.match(await page.locator('[data-value="map-message"]').textContent(), /^options\.map\.headEnd: nagranie\snie\sma\sstawu\so\stej\snazwie$/);
    assert.match(await page.locator('[data-value="matched"]').textContent(), /^22 \/ 26$/);
  });
});
