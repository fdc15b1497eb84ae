// Frame time inside wasm (setBodies + render, CPU side; the GPU works asynchronously) for 1, 100 and
// 10,000 bodies, and wasm memory and the JS heap after a warm-up and after 10,000 animated frames (they
// must not grow).
import { movingBodies, yieldNow } from '../../tests/e2e/lib/moving-bodies.js';

const params = new URLSearchParams(location.search);
const backend = params.get('backend') === 'webgl2' ? 'webgl2' : 'webgpu';
const FRAMES = Number(params.get('frames') ?? 10_000);
const mod = backend === 'webgpu' ? await import('../../web/src/wasm/webgpu/anim_render_webgpu.js') : await import('../../web/src/wasm/webgl/anim_render_webgl.js');
const wasm = await mod.default();
const renderer = await mod.CanvasRenderer.create(document.getElementById('c'));

/** `n` airplanes on a grid of 100 a row, turned by an angle that moves with `t`. */
const bodies = (n, t) => movingBodies(mod, n, t, { columns: 100, spacing: 0.12, scale: n > 1 ? 0.05 : 1 });

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

const frame = {};
for (const n of [1, 100, 10_000]) {
  const data = [bodies(n, 0), bodies(n, 1)];
  for (let i = 0; i < 10; i++) { renderer.setBodies(data[i & 1]); renderer.render(); }
  const ts = [];
  for (let i = 0; i < 60; i++) {
    const t0 = performance.now();
    renderer.setBodies(data[i & 1]);
    renderer.render();
    ts.push(performance.now() - t0);
    await yieldNow();
  }
  frame[n] = median(ts);
}
const anim = [];
for (let i = 0; i < 200; i++) anim.push(bodies(100, i));
const memory = {};
// A small canvas for the long run: the software GPU must draw every frame, and memory does not depend
// on the picture's size. The loop yields after every frame, as a page's animation loop does: WebGL2 can
// only report a frame's fence done (and wgpu free its staging memory) once the page has returned to the
// event loop, so a loop that draws hundreds of frames between yields measures that backlog, not a leak.
// Memory is read after a forced garbage collection (the bench starts Chromium with --expose-gc).
const canvas = document.getElementById('c');
canvas.width = 64;
canvas.height = 64;
renderer.resize(64, 64);
const WARM_UP = 1_500;
const sample = () => {
  globalThis.gc?.();
  return { wasm: wasm.memory.buffer.byteLength, heap: performance.memory?.usedJSHeapSize ?? NaN };
};
const t0 = performance.now();
for (let f = 1; f <= FRAMES; f++) {
  renderer.setBodies(anim[f % 200]);
  renderer.render();
  await yieldNow();
  if (f === WARM_UP) memory.first = sample();
  if (f === FRAMES) memory.last = sample();
}
window.__results = { backend, frameMs: frame, memory, warmUp: WARM_UP, frames: FRAMES, loopMs: performance.now() - t0 };
document.getElementById('out').textContent = JSON.stringify(window.__results, null, 1);
document.body.dataset.ready = 'true';
