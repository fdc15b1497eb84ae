// The renderer's memory run, for tests/e2e/memory.test.mjs (1,000 frames) and tests/soak/memory.test.mjs
// (2,000). Memory over a long run: the production build's renderer draws 100 moving bodies frame after frame on
// WebGPU and on WebGL2, in bursts of eight with a yield after each until the GPU has finished them (as the
// long sessions are driven, lib/sessions.mjs: a display-paced page never gets ahead of the GPU). After a
// warm-up, the frames measured may grow neither wasm memory nor the JS heap (after a forced garbage
// collection) by more than 500 bytes a frame, nor the GPU objects the page holds (buffers, textures, …,
// counted by lib/gpu-objects.js) by more than a burst's.
//
// Why the wait for the GPU: on WebGL2, wgpu keeps each frame's staging memory (in wasm memory) and its fence
// until it sees the fence signalled, which WebGL2 reports only between tasks. Yielding after every frame
// without waiting, this harness once held a backlog of about a thousand frames (1,076 fences, 28 MB of wasm
// memory), which settled only after some 1,750 frames of warm-up; the run took 96 s here, 72 s on WebGPU.
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { DIST } from './app.mjs';
import { warmUp } from './warm-up.mjs';
import { BURST, GPU_OBJECTS, LEAK_BYTES_PER_FRAME, SETTLE_MS, gpuObjectGrowth, heldAfterGc } from './sessions.mjs';

const MB = 1e6;
/**
 * The warm-up: frames in chunks of 100 until wasm memory has not grown for two chunks in a row, at least 200
 * and at most 4,000 frames (with the wait for the GPU, both backends stand still from the first chunk). A
 * real leak never settles, and then the frames after the cap grow memory past the limit.
 */
const WARM_UP = { chunk: 100, min: 200, max: 4000, still: 2 };
const SCENE = readFileSync(join(import.meta.dirname, 'moving-bodies.js'), 'utf8');
const MODULE = { webgpu: /^anim_render_webgpu-.*\.js$/, webgl2: /^anim_render_webgl-.*\.js$/ };

/** The harness page: the built render module, 200 precomputed scenes (lib/moving-bodies.js), `runFrames(n)`. */
function harness(moduleFile) {
  return `<!doctype html><meta charset="utf-8"><canvas id="c" width="64" height="64"></canvas>
<script type="module">
const mod = await import('./assets/${moduleFile}');
const wasm = await mod.default();
const renderer = await mod.CanvasRenderer.create(document.getElementById('c'));
const { movingBodies, yieldNow } = await import('./moving-bodies.js');
const scenes = Array.from({ length: 200 }, (_, t) => movingBodies(mod, 100, t, { columns: 10, spacing: 0.5, scale: 0.2 }));
let frame = 0, presented = 0;
window.runFrames = async (n) => {
  for (let k = 0; k < n; k++, frame++) {
    renderer.setBodies(scenes[frame % 200]);
    if (renderer.render()) presented++;
    if (k % ${BURST} === ${BURST - 1}) {
      await yieldNow();
      const until = performance.now() + ${SETTLE_MS};
      while (!renderer.__gpuIdleForTests() && performance.now() < until) await new Promise((r) => setTimeout(r, 0));
    }
  }
  return { wasmBytes: wasm.memory.buffer.byteLength, presented };
};
document.body.dataset.ready = 'true';
</script>`;
}

/**
 * Draws `frames` frames of 100 moving bodies after a warm-up on `backend`, in a page of `app` (lib/app.mjs),
 * and asserts that wasm memory and the JS heap grew by at most LEAK_BYTES_PER_FRAME a frame, the GPU objects
 * held by at most a burst's; prints the numbers.
 */
export async function assertFlatRenderer(app, backend, frames) {
  const limit = LEAK_BYTES_PER_FRAME * frames;
  const file = readdirSync(join(DIST, 'assets')).find((f) => MODULE[backend].test(f));
  assert.ok(file, `no ${backend} render module in web/dist/assets: run the build first`);
  const { page } = await app.page();
  await page.route('**/memory-harness.html', (route) => route.fulfill({ contentType: 'text/html', body: harness(file) }));
  await page.route('**/moving-bodies.js', (route) => route.fulfill({ contentType: 'text/javascript', body: SCENE }));
  await page.addInitScript(GPU_OBJECTS);
  await page.goto(`${app.url}memory-harness.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
  const cdp = await page.context().newCDPSession(page);
  const measure = async (n) => ({ ...(await page.evaluate((k) => window.runFrames(k), n)), ...(await heldAfterGc(page, cdp)) });
  const { frames: warmFrames } = await warmUp((k) => page.evaluate((n) => window.runFrames(n), k), WARM_UP);
  const before = await measure(0);
  const after = await measure(frames);
  const drawn = after.presented - before.presented;
  assert.ok(drawn > frames * 0.9, `only ${drawn} of ${frames} frames were presented`);
  const grew = (a, b) => `${(a / MB).toFixed(2)} → ${(b / MB).toFixed(2)} MB`;
  assert.ok(after.wasmBytes - before.wasmBytes <= limit, `wasm memory ${grew(before.wasmBytes, after.wasmBytes)} over ${frames} frames (at most ${limit / MB} MB)`);
  assert.ok(after.heap - before.heap <= limit, `JS heap ${grew(before.heap, after.heap)} over ${frames} frames (at most ${limit / MB} MB)`);
  assert.deepEqual(gpuObjectGrowth(before.gpu, after.gpu), [], `GPU objects held grew over ${frames} frames`);
  process.stdout.write(`# ${backend}: after ${warmFrames} frames of warm-up, wasm memory ${grew(before.wasmBytes, after.wasmBytes)}, JS heap ${grew(before.heap, after.heap)}, GPU objects ${JSON.stringify(before.gpu)} → ${JSON.stringify(after.gpu)}, ${drawn} frames presented\n`);
}
