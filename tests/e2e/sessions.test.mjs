// Long sessions: every demo that plays is played on WebGPU for 2,000 frames after a warm-up, driven as
// fast as the page can draw: each frame, the demo's time control is moved as its player moves it, its
// model, math, plots and scene run, and the scene is drawn at once; a yield to the event loop after each
// burst of frames. Wasm memory (every module's) and the JS heap, measured after a forced garbage collection,
// may not grow by more than 1 MB. Frame times are printed, not asserted (speed is the benchmarks' business).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { usePlayground } from './lib/app.mjs';
import { warmUp } from './lib/warm-up.mjs';

const app = usePlayground();
const MB = 1e6;
const FRAMES = 2000;
/** Warm-up in chunks until wasm memory stood still for two chunks (WebGL2's fence backlog settles; see memory.test.mjs). */
const WARM_UP = { chunk: 100, min: 300, max: 3000, still: 2 };
/**
 * The 3D view's size while playing, CSS px: small, so that the software rasteriser of a CI machine
 * (SwiftShader) is not what the test waits for; every other part of a frame (the demo's model, math,
 * plots and scene, the renderer's encoding and presenting) is the same at any size.
 */
const VIEW = { width: 160, height: 120 };

/**
 * Frames drawn between two yields to the event loop. A page's animation loop yields after every frame;
 * here the page's compositing of each yield (software, on a CI machine, about 25 ms) would be most of the
 * test's time, so frames come in bursts. The bursts keep what matters for memory: wgpu's GL backend frees
 * a frame's staging memory when it sees the frame's fence signalled, which it can only see from the event
 * loop, so at most a burst of frames is ever in flight.
 */
const BURST = 8;

/**
 * The demos with a player, and the control the player moves; `step` for a live simulation, whose frame is
 * its one-frame step button (the same model, scene and drawing as a played frame).
 */
export const PLAYING = { slerp: 't', keyframes: 'time', follow: 'time', 'euler-troubles': 't', hermite: 'u', mocap: 't', 'rigid-body': 't', dynamics: 't', elastic: 'step', particles: 'step' };
/**
 * Extra parameters per demo: the smoke of 1,000 particles, not 10,000 (every frame's path is the same —
 * births, the update, the instances' view handed to the renderer — but SwiftShader blends each particle's
 * pixels on the CPU: 10,000 cost 0.25 s a frame here).
 */
const QUERY = { particles: '&count=1000' };

/** Installs `window.__play(n)`: n frames as the player would make them; returns memory and frame times. */
function installDriver(page, control) {
  return page.evaluate(([name, size, BURST]) => {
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
        if (k % BURST === BURST - 1) await yieldNow();
      }
      const presented = view.drawNowForTests() - first;
      const mean = (xs) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
      return { wasmBytes: globalThis.playground.wasmBytes(), presented, firstMs: mean(times.slice(0, 250)), lastMs: mean(times.slice(-250)), canvas: document.querySelector('canvas.view3d').width };
    };
  }, [control, VIEW, BURST]);
}

// WebGL2 is not played here. Driven faster than the display (bursts of frames between yields), wgpu's GL
// backend keeps as many frames' staging memory as are in flight, and on a software rasteriser that number
// drifts with the pace (2 to 15 MB over 2,000 frames of the keyframes demo in bursts of 8); yielding after
// every frame keeps it flat, but costs the page's compositing per frame (about 35 ms here: 80 s per demo).
// memory.test.mjs guards WebGL2 that way, on the renderer with 100 moving bodies.
for (const backend of ['webgpu']) {
  describe(`long sessions on ${backend}`, () => {
    for (const [demo, control] of Object.entries(PLAYING)) {
      test(`${demo}: ${FRAMES} frames after a warm-up grow wasm memory and the JS heap by at most 1 MB`, async () => {
        const { page } = await app.page();
        // A small window: the page's own painting each frame (the software compositor of a CI machine)
        // is cheaper, and the demo's work per frame is the same.
        await page.setViewportSize({ width: 480, height: 360 });
        await page.goto(`${app.url}?demo=${demo}&lang=en&backend=${backend}${QUERY[demo] ?? ''}`);
        await page.waitForSelector('main.demo[data-ready="true"]', { timeout: 30_000 });
        await installDriver(page, control);
        const cdp = await page.context().newCDPSession(page);
        const heap = async () => {
          await cdp.send('HeapProfiler.collectGarbage');
          return (await cdp.send('Runtime.getHeapUsage')).usedSize;
        };
        const { last: warm, frames } = await warmUp((k) => page.evaluate((n) => window.__play(n), k), WARM_UP);
        const heapBefore = await heap();
        const run = await page.evaluate((n) => window.__play(n), FRAMES);
        const heapAfter = await heap();
        const mb = (x) => (x / MB).toFixed(2);
        assert.ok(run.presented >= FRAMES * 0.9, `only ${run.presented} of ${FRAMES} frames were presented`);
        assert.ok(run.wasmBytes - warm.wasmBytes <= MB, `wasm memory ${mb(warm.wasmBytes)} → ${mb(run.wasmBytes)} MB`);
        assert.ok(heapAfter - heapBefore <= MB, `JS heap ${mb(heapBefore)} → ${mb(heapAfter)} MB`);
        process.stdout.write(`# ${backend} ${demo}: warm-up ${frames} frames; wasm ${mb(warm.wasmBytes)} → ${mb(run.wasmBytes)} MB, JS heap ${mb(heapBefore)} → ${mb(heapAfter)} MB over ${FRAMES} frames; frame ${run.firstMs.toFixed(2)} ms (first 250) → ${run.lastMs.toFixed(2)} ms (last 250)\n`);
      });
    }
  });
}
