// Long sessions of the demos that play, shared by the test (2,000 frames, tests/e2e/sessions.test.mjs) and
// the benchmark (10,000 frames, `npm run bench -- sessions`): each frame, the demo's time control is moved as
// its player moves it (or a live simulation's one-step button pressed), its model, math, plots and scene run,
// and the scene is drawn at once; a yield to the event loop after each burst of frames. Wasm memory (every
// module's) and the JS heap are read after a forced garbage collection.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { warmUp } from './warm-up.mjs';

/** The init script that counts the GPU objects a page holds (`__gpuObjects()`, lib/gpu-objects.js). */
export const GPU_OBJECTS = readFileSync(join(import.meta.dirname, 'gpu-objects.js'), 'utf8');

/**
 * How many more GPU objects of one kind a page may hold after a run than before it: the frames a backend
 * keeps in flight (a burst), not one a frame.
 */
export const GPU_OBJECT_SLACK = 32;

/**
 * What a page holds after one forced garbage collection: the JS heap's used bytes, and (a task later, when
 * the finalizers of the objects just collected have run) its GPU objects, `__gpuObjects()` of GPU_OBJECTS.
 */
export async function heldAfterGc(page, cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await page.evaluate(() => new Promise((r) => setTimeout(r, 0)));
  return { heap: usedSize, gpu: await page.evaluate(() => globalThis.__gpuObjects()) };
}

/** The kinds of GPU object whose live count grew by more than the slack from `before` to `after`. */
export function gpuObjectGrowth(before, after) {
  return Object.keys(after)
    .filter((k) => after[k] - (before[k] ?? 0) > GPU_OBJECT_SLACK)
    .map((k) => `${k} ${before[k] ?? 0} → ${after[k]}`);
}

export const MB = 1e6;
/**
 * The most wasm memory or JS heap a long run may gain a frame, bytes: 1 MB over the 2,000 frames of a soak
 * run, 0.5 MB over the 1,000 of the default tier's (the same power: a leak of 500 bytes a frame fails
 * either; the growth measured over 2,000 frames here is 0.03–0.18 MB of JS heap, no wasm memory).
 */
export const LEAK_BYTES_PER_FRAME = 500;
/** Warm-up in chunks until wasm memory stood still for two chunks (WebGL2's fence backlog settles; see memory.test.mjs). */
export const WARM_UP = { chunk: 100, min: 300, max: 3000, still: 2 };
/**
 * The 3D view's size while playing, CSS px: small, so that the software rasteriser of a CI machine
 * (SwiftShader) is not what the test waits for; every other part of a frame (the demo's model, math,
 * plots and scene, the renderer's encoding and presenting) is the same at any size.
 */
export const VIEW = { width: 160, height: 120 };

/**
 * Frames drawn between two yields to the event loop. A page's animation loop yields after every frame;
 * here the page's compositing of each yield (software, on a CI machine, about 25 ms) would be most of the
 * test's time, so frames come in bursts. After each burst the driver yields until the GPU has finished
 * every frame submitted (`gpuIdleForTests`, for at most `SETTLE_MS`): wgpu's GL backend frees a
 * frame's staging memory when it sees the frame's fence signalled, which it can only see from the event
 * loop, so without waiting, a driver faster than the software GPU keeps a drifting number of frames in
 * flight (2 to 15 MB over 2,000 frames of the keyframes demo on WebGL2); with it, at most a burst.
 * A display-paced page is in the same place: one frame per refresh never gets ahead of the GPU.
 */
export const BURST = 8;
/** The longest a driver waits for the GPU after a burst, ms (a GPU that never finishes is then driven on). */
export const SETTLE_MS = 2000;

/**
 * The demos with a player, and the control the player moves; `step` for a live simulation, whose frame is
 * its one-frame step button (the same model, scene and drawing as a played frame).
 */
export const PLAYING = { slerp: 't', 'quaternion-sphere': 't', keyframes: 'time', follow: 'time', 'euler-troubles': 't', hermite: 'u', mocap: 't', 'rigid-body': 't', dynamics: 't', elastic: 'step', particles: 'step', sky: 'hour' };
/**
 * The default tier's long session on each backend (tests/e2e/sessions.test.mjs): the two cheapest to play
 * here (frames of 3–7 ms), one demo on each so that two demos' frame paths are played long. Every other
 * (demo, backend) plays in the soak tier (tests/soak/sessions.test.mjs).
 */
export const DEFAULT_TIER_SESSIONS = { webgpu: 'euler-troubles', webgl2: 'follow' };

/**
 * Extra parameters per demo: the particles' fountain of 1,000 sparks (every frame's path is the same as the
 * smoke's of 100,000 — births, deaths, the update, the instances' view handed to the renderer — but
 * SwiftShader blends each particle's pixels on the CPU: 10,000 smoke particles cost 0.25 s a frame here, a
 * spark is a pixel or two).
 */
export const QUERY = { particles: '&preset=fountain&count=1000' };

/** Installs `window.__play(n)`: n frames as the player would make them; returns memory and frame times. */
export function installDriver(page, control) {
  return page.evaluate(([name, size, BURST, SETTLE_MS]) => {
    const host = document.querySelector('.view-host');
    host.style.width = `${size.width}px`;
    host.style.height = `${size.height}px`;
    host.style.flex = 'none';
    const stepButton = name === 'step' ? document.querySelector('[data-action="step"]') : null;
    const input = stepButton ? null : document.querySelector(`input[type="range"][name="${name}"]`);
    const view = globalThis.playground.views[0];
    const [min, max] = input ? [Number(input.min), Number(input.max)] : [0, 0];
    const channel = new MessageChannel();
    const yieldNow = () => new Promise((r) => {
      channel.port1.onmessage = () => r();
      channel.port2.postMessage(0);
    });
    let frame = 0;
    window.__play = async (n) => {
      const times = [];
      const first = view.drawNowForTests();
      for (let k = 0; k < n; k++, frame++) {
        const t0 = performance.now();
        if (stepButton) stepButton.click();
        else {
          // 300 frames a loop through the control's range, as a player at 60 Hz over 5 s.
          input.value = String(min + ((frame % 300) / 300) * (max - min));
          input.dispatchEvent(new Event('input', { bubbles: true }));
        }
        view.drawNowForTests();
        times.push(performance.now() - t0);
        if (k % BURST === BURST - 1) {
          await yieldNow();
          const until = performance.now() + SETTLE_MS;
          while (!view.gpuIdleForTests() && performance.now() < until) await new Promise((r) => setTimeout(r, 0));
        }
      }
      const presented = view.drawNowForTests() - first;
      const mean = (xs) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
      return { wasmBytes: globalThis.playground.wasmBytes(), presented, firstMs: mean(times.slice(0, 250)), lastMs: mean(times.slice(-250)), canvas: document.querySelector('canvas.view3d').width };
    };
  }, [control, VIEW, BURST, SETTLE_MS]);
}

/**
 * Plays `demo` on `backend` for `frames` frames after a warm-up, in a page of `app` (lib/app.mjs), and
 * asserts what the long-session tests assert: nearly every frame presented, wasm memory and the JS heap
 * grown by at most LEAK_BYTES_PER_FRAME a frame, the GPU objects held by at most a burst's; prints the numbers.
 */
export async function assertFlatSession(app, demo, backend, frames) {
  const { page } = await app.page();
  const r = await playSession(page, app.url, demo, backend, frames);
  const mb = (x) => (x / MB).toFixed(2);
  const where = `${demo} on ${backend}`;
  const limit = LEAK_BYTES_PER_FRAME * frames;
  if (r.presented < frames * 0.9) throw new Error(`${where}: only ${r.presented} of ${frames} frames were presented`);
  if (r.wasmAfter - r.wasmBefore > limit) throw new Error(`${where}: wasm memory ${mb(r.wasmBefore)} → ${mb(r.wasmAfter)} MB over ${frames} frames (at most ${limit / MB} MB)`);
  if (r.heapAfter - r.heapBefore > limit) throw new Error(`${where}: JS heap ${mb(r.heapBefore)} → ${mb(r.heapAfter)} MB over ${frames} frames (at most ${limit / MB} MB)`);
  const grown = gpuObjectGrowth(r.gpuBefore, r.gpuAfter);
  if (grown.length) throw new Error(`${where}: GPU objects held grew over ${frames} frames: ${grown.join(', ')}`);
  process.stdout.write(`# ${backend} ${demo}: warm-up ${r.warmFrames} frames; wasm ${mb(r.wasmBefore)} → ${mb(r.wasmAfter)} MB, JS heap ${mb(r.heapBefore)} → ${mb(r.heapAfter)} MB over ${frames} frames; GPU objects ${JSON.stringify(r.gpuBefore)} → ${JSON.stringify(r.gpuAfter)}; frame ${r.firstMs.toFixed(2)} ms (first 250) → ${r.lastMs.toFixed(2)} ms (last 250)\n`);
}

/**
 * Opens `demo` on `backend` in `page` (served at `url`), warms it up until wasm memory stands still, then plays
 * `frames` frames; resolves to memory before and after (wasm bytes, JS heap after a forced GC), the frames
 * presented and the mean frame time of the first and last 250.
 */
export async function playSession(page, url, demo, backend, frames) {
  // A small window: the page's own painting each frame (the software compositor of a CI machine) is
  // cheaper, and the demo's work per frame is the same.
  await page.setViewportSize({ width: 480, height: 360 });
  await page.addInitScript(GPU_OBJECTS);
  await page.goto(`${url}?demo=${demo}&lang=en&backend=${backend}${QUERY[demo] ?? ''}`);
  await page.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
  await installDriver(page, PLAYING[demo]);
  const cdp = await page.context().newCDPSession(page);
  const { last: warm, frames: warmFrames } = await warmUp((k) => page.evaluate((n) => window.__play(n), k), WARM_UP);
  const before = await heldAfterGc(page, cdp);
  const run = await page.evaluate((n) => window.__play(n), frames);
  const after = await heldAfterGc(page, cdp);
  return { warmFrames, wasmBefore: warm.wasmBytes, wasmAfter: run.wasmBytes, heapBefore: before.heap, heapAfter: after.heap, gpuBefore: before.gpu, gpuAfter: after.gpu, presented: run.presented, firstMs: run.firstMs, lastMs: run.lastMs };
}
