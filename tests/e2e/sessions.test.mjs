// Long sessions: every demo that plays is played on WebGPU and on WebGL2 for 2,000 frames after a warm-up, driven as
// fast as the page can draw: each frame, the demo's time control is moved as its player moves it, its
// model, math, plots and scene run, and the scene is drawn at once; a yield to the event loop after each
// burst of frames. Wasm memory (every module's) and the JS heap, measured after a forced garbage collection,
// may not grow by more than 1 MB. Frame times are printed, not asserted (speed is the benchmarks' business).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground } from './lib/app.mjs';
import { MB, PLAYING, playSession } from './lib/sessions.mjs';

const app = usePlayground();
const FRAMES = 2000;

// Both backends. On WebGL2, wgpu's GL backend keeps each frame's staging memory until it sees the frame's
// fence signalled, which it can only see from the event loop: the driver yields after each burst until the
// GPU has finished the burst (lib/sessions.mjs), as a display-paced page never gets ahead of the GPU. Without
// that wait, memory drifted with the software rasteriser's pace (2 to 15 MB over 2,000 frames of the keyframes
// demo); with it, it stands still from the first chunk of the warm-up.
for (const backend of ['webgpu', 'webgl2']) {
  describe(`long sessions on ${backend}`, () => {
    for (const demo of Object.keys(PLAYING)) {
      test(`${demo}: ${FRAMES} frames after a warm-up grow wasm memory and the JS heap by at most 1 MB`, async () => {
        const { page } = await app.page();
        const r = await playSession(page, app.url, demo, backend, FRAMES);
        const mb = (x) => (x / MB).toFixed(2);
        assert.ok(r.presented >= FRAMES * 0.9, `only ${r.presented} of ${FRAMES} frames were presented`);
        assert.ok(r.wasmAfter - r.wasmBefore <= MB, `wasm memory ${mb(r.wasmBefore)} → ${mb(r.wasmAfter)} MB`);
        assert.ok(r.heapAfter - r.heapBefore <= MB, `JS heap ${mb(r.heapBefore)} → ${mb(r.heapAfter)} MB`);
        process.stdout.write(`# ${backend} ${demo}: warm-up ${r.warmFrames} frames; wasm ${mb(r.wasmBefore)} → ${mb(r.wasmAfter)} MB, JS heap ${mb(r.heapBefore)} → ${mb(r.heapAfter)} MB over ${FRAMES} frames; frame ${r.firstMs.toFixed(2)} ms (first 250) → ${r.lastMs.toFixed(2)} ms (last 250)\n`);
      });
    }
  });
}
