// Long sessions, one per backend (lib/sessions.mjs, DEFAULT_TIER_SESSIONS): the demo is played for 1,000
// frames after a warm-up, driven as fast as the page can draw (each frame, its time control moved as its
// player moves it, its model, math, plots and scene run, the scene drawn at once; after each burst of frames
// the driver waits for the GPU, as a display-paced page never gets ahead of it). Wasm memory (every
// module's) and the JS heap, after a forced garbage collection, may not grow by more than 1 MB. Frame times
// are printed, not asserted (speed is the benchmarks' business). Every other demo's long session, on both
// backends: tests/soak/sessions.test.mjs; every demo's own player, for a few frames on each backend, in
// tests/e2e/play.test.mjs; the renderer's own run on both backends: memory.test.mjs.
import { test } from 'node:test';
import { usePlayground } from './lib/app.mjs';
import { DEFAULT_TIER_SESSIONS, assertFlatSession } from './lib/sessions.mjs';

const app = usePlayground();
const FRAMES = 1000;

for (const [backend, demo] of Object.entries(DEFAULT_TIER_SESSIONS)) {
  test(`${demo} on ${backend}: ${FRAMES} frames after a warm-up hold wasm memory, the JS heap and the GPU objects flat`, () =>
    assertFlatSession(app, demo, backend, FRAMES));
}
