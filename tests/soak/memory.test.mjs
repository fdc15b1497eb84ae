// The renderer's memory on both backends over 2,000 frames after a warm-up (lib/memory.mjs); the default tier
// runs 1,000 with the same limit a frame (tests/e2e/memory.test.mjs).
import { test } from 'node:test';
import { usePlayground } from '../e2e/lib/app.mjs';
import { assertFlatRenderer } from '../e2e/lib/memory.mjs';

const app = usePlayground();
const FRAMES = 2000;

for (const backend of ['webgpu', 'webgl2']) {
  test(`${backend}: ${FRAMES} frames of 100 moving bodies after a warm-up hold wasm memory, the JS heap and the GPU objects flat`, () => assertFlatRenderer(app, backend, FRAMES));
}
