// The keyframes demo's glTF 2.0 export and import in the browser (the numbers only, so on one backend: the
// same bodies module and page code run on either, and demos.test.mjs shows the picture on both): the download is
// valid glTF whose animation reads back into the same readouts; a STEP export reads back with its note; a
// file that is not glTF is refused in the page's language and the animation stays.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { usePlayground } from './lib/app.mjs';
import { move, readouts } from './lib/demos.mjs';

const app = usePlayground();

async function download(page) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="gltf-export"]')]);
  return readFileSync(await file.path());
}

describe('keyframes glTF', () => {
  test('export, change the animation, import: the same numbers as before', async () => {
    const { page } = await app.open('demo=keyframes&backend=webgpu&lang=en');
    await move(page, 'position-mode', 'hermite');
    await move(page, 'orientation-mode', 'slerp');
    await move(page, 'time', '2.7');
    await page.waitForFunction(() => /time=2\.7/.test(location.search) && /%22orientation%22%3A%22slerp%22|"orientation":"slerp"/.test(decodeURIComponent(location.search)));
    const before = await readouts(page);
    const bytes = await download(page);
    const doc = JSON.parse(bytes.toString('utf8'));
    assert.equal(doc.asset.version, '2.0');
    assert.deepEqual(doc.animations[0].samplers.map((s) => s.interpolation), ['CUBICSPLINE', 'LINEAR']);
    // Change the animation, then read the file back.
    await move(page, 'position-mode', 'linear');
    await page.waitForFunction((b) => [...document.querySelectorAll('.readout')].map((e) => e.textContent).join('|') !== b, before);
    await page.setInputFiles('[data-action="gltf-import"]', { name: 'keyframes.gltf', mimeType: 'model/gltf+json', buffer: bytes });
    await page.waitForFunction(() => document.querySelector('[data-value="gltf-message"]').textContent.startsWith('Loaded.'));
    await page.waitForFunction((b) => [...document.querySelectorAll('.readout')].map((e) => e.textContent).join('|') === b, before, { timeout: 5000 });
  });
});

describe('keyframes glTF: STEP and bad files', () => {
  test('a STEP export says STEP, and reads back with a note', async () => {
    const { page } = await app.open('demo=keyframes&backend=webgl2&lang=pl');
    await page.selectOption('[name="gltf-sampling"]', 'step');
    const bytes = await download(page);
    assert.deepEqual(JSON.parse(bytes.toString('utf8')).animations[0].samplers.map((s) => s.interpolation), ['STEP', 'STEP']);
    await page.setInputFiles('[data-action="gltf-import"]', { name: 'k.gltf', mimeType: 'model/gltf+json', buffer: bytes });
    await page.waitForFunction(() => /Próbnik STEP wczytano/.test(document.querySelector('[data-value="gltf-message"]').textContent));
  });

  test('a file that is not glTF is refused in Polish, and the animation stays', async () => {
    const { page } = await app.open('demo=keyframes&backend=webgl2&lang=pl');
    const before = await readouts(page);
    await page.setInputFiles('[data-action="gltf-import"]', { name: 'x.gltf', mimeType: 'model/gltf+json', buffer: Buffer.from('{"asset":{"version":"1.0"}}') });
    await page.waitForFunction(() => /glTF 2\.0/.test(document.querySelector('[data-value="gltf-message"]').textContent));
    assert.match(await page.locator('[data-value="gltf-message"]').textContent(), /czytany jest tylko glTF 2\.0/);
    assert.equal(await readouts(page), before);
  });
});
