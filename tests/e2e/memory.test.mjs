// The renderer's memory on both backends, 1,000 frames after a warm-up (lib/memory.mjs says how and why): wasm
// memory and the JS heap grow by at most 500 bytes a frame (0.5 MB), the GPU objects held not at all beyond a
// burst's. The soak tier runs the same for 2,000 frames (tests/soak/memory.test.mjs).
import { test } from 'node:test';
import { usePlayground } from './lib/app.mjs';
import { assertFlatRenderer } from './lib/memory.mjs';

const app = usePlayground();
const FRAMES = 1000;

for (const backend of ['webgpu', 'webgl2']) {
  test(`${backend}: ${FRAMES} frames of 100 moving bodies after a warm-up hold wasm memory, the JS heap and the GPU objects flat`, () => assertFlatRenderer(app, backend, FRAMES));
}
