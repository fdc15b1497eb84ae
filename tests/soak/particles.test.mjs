// A hundred thousand particles in the page. The default tier plays the smoke to 3,000 particles on both
// backends (tests/e2e/particles.test.mjs): the same births, update, deaths and drawing, at a count the
// software rasteriser draws in a few seconds.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground } from '../e2e/lib/app.mjs';
import { shownNumber } from '../e2e/lib/demos.mjs';
import { playUntil, value } from '../e2e/lib/particles.mjs';

const app = usePlayground();

test('a system of 100,000 particles plays on WebGPU with none lost', async () => {
  // Its rate fills 100,000 in 4 s; 5,000 alive is enough to show it plays (SwiftShader blends every
  // particle's pixels on the CPU: a full one would take seconds a frame here).
  const { page } = await app.open('demo=particles&backend=webgpu&lang=en&count=100000');
  await playUntil(page, 5000);
  assert.equal(shownNumber(await value(page, 'lost')), 0);
});
