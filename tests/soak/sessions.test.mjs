// Every long session the default tier does not play (tests/e2e/sessions.test.mjs plays one per backend):
// each demo that plays, on WebGPU and on WebGL2, 2,000 frames after a warm-up, wasm memory and the JS heap
// flat within 1 MB, the GPU objects held within a burst's (lib/sessions.mjs says how a session is driven and
// measured). The two the default tier plays for 1,000 frames are played here for 2,000 as well.
import { describe, test } from 'node:test';
import { usePlayground } from '../e2e/lib/app.mjs';
import { PLAYING, assertFlatSession } from '../e2e/lib/sessions.mjs';

const app = usePlayground();
const FRAMES = 2000;

for (const backend of ['webgpu', 'webgl2']) {
  describe(`long sessions on ${backend}`, () => {
    for (const demo of Object.keys(PLAYING)) {
      test(`${demo}: ${FRAMES} frames after a warm-up hold wasm memory, the JS heap and the GPU objects flat`, () => assertFlatSession(app, demo, backend, FRAMES));
    }
  });
}
