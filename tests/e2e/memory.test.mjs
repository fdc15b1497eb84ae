// Memory over a long run: the production build's renderer draws 100 moving bodies frame after frame,
// yielding to the event loop after each as a page's animation loop does, on WebGPU and on WebGL2. After
// a warm-up, 2,000 more frames may grow neither wasm memory nor the JS heap (measured after a forced
// garbage collection) by more than 1 MB.
//
// Why a warm-up: on WebGL2, wgpu keeps each frame's staging memory (in wasm memory) until it sees the
// frame's fence signalled, which WebGL2 can only report once the page has returned to the event loop; the
// number of frames in flight settles after some hundreds of frames, and memory with it (a harness that
// drew 500 frames between yields grew by 6 MB per 1,000 frames for that reason alone).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { DIST, usePlayground } from './lib/app.mjs';
import { warmUp } from './lib/warm-up.mjs';

const app = usePlayground();
const MB = 1e6;
const FRAMES = 2000;
/**
 * The warm-up: frames in chunks of 250 until wasm memory has not grown for two chunks in a row (measured
 * here: WebGPU from the start, WebGL2 after about 1,500 frames), at least 500 and at most 4,000 frames. A
 * real leak never settles, and then the 2,000 frames after the cap grow memory past the limit.
 */
const WARM_UP = { chunk: 250, min: 500, max: 4000, still: 2 };
const SCENE = readFileSync(join(import.meta.dirname, 'lib', 'moving-bodies.js'), 'utf8');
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
    await yieldNow();
  }
  return { wasmBytes: wasm.memory.buffer.byteLength, presented };
};
document.body.dataset.ready = 'true';
</script>`;
}

for (const backend of ['webgpu', 'webgl2']) {
  test(`${backend}: ${FRAMES} frames of 100 moving bodies after a warm-up grow wasm memory and the JS heap by at most 1 MB`, async () => {
    const file = readdirSync(join(DIST, 'assets')).find((f) => MODULE[backend].test(f));
    assert.ok(file, `no ${backend} render module in web/dist/assets: run the build first`);
    const { page } = await app.page();
    await page.route('**/memory-harness.html', (route) => route.fulfill({ contentType: 'text/html', body: harness(file) }));
    await page.route('**/moving-bodies.js', (route) => route.fulfill({ contentType: 'text/javascript', body: SCENE }));
    await page.goto(`${app.url}memory-harness.html`);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 30_000 });
    const cdp = await page.context().newCDPSession(page);
    const measure = async (n) => {
      const r = await page.evaluate((k) => window.runFrames(k), n);
      await cdp.send('HeapProfiler.collectGarbage');
      const { usedSize } = await cdp.send('Runtime.getHeapUsage');
      return { ...r, heap: usedSize };
    };
    const { frames } = await warmUp((k) => page.evaluate((n) => window.runFrames(n), k), WARM_UP);
    const before = await measure(0);
    const after = await measure(FRAMES);
    const drawn = after.presented - before.presented;
    assert.ok(drawn > FRAMES * 0.9, `only ${drawn} of ${FRAMES} frames were presented`);
    const grew = (a, b) => `${(a / MB).toFixed(2)} → ${(b / MB).toFixed(2)} MB`;
    assert.ok(after.wasmBytes - before.wasmBytes <= MB, `wasm memory ${grew(before.wasmBytes, after.wasmBytes)} over ${FRAMES} frames`);
    assert.ok(after.heap - before.heap <= MB, `JS heap ${grew(before.heap, after.heap)} over ${FRAMES} frames`);
    process.stdout.write(`# ${backend}: after ${frames} frames of warm-up, wasm memory ${grew(before.wasmBytes, after.wasmBytes)}, JS heap ${grew(before.heap, after.heap)}, ${drawn} frames presented\n`);
  });
}
