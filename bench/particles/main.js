// Particles in the browser. (1) The update of 100,000 smoke particles a step in wasm (anim-core's kernel,
// simd128) against the same model written in plain JavaScript on Float32Arrays (the peer: what a course
// author would write; the same swirls with the same sine approximation, the same forces, the same ground
// and ageing), both from the same state, checked to agree. (2) Frame time inside wasm for 100,000
// particles — step, instances handed to the renderer, render — on the backend in `?backend=` (the CPU
// side; the GPU draws asynchronously). (3) Wasm memory and the JS heap after a warm-up and after
// `?frames=` frames of a live 1,000-particle smoke on a small canvas, yielding after each frame as a page
// does. Medians of RUNS timed runs of STEPS steps after WARMUP untimed ones.
import initBodies, * as bodies from '../../web/src/wasm/bodies/anim_bodies.js';
import { yieldNow } from '../../tests/e2e/lib/moving-bodies.js';

const params = new URLSearchParams(location.search);
const backend = params.get('backend') === 'webgl2' ? 'webgl2' : 'webgpu';
const FRAMES = Number(params.get('frames') ?? 10_000);
const N = 100_000;
const DT = 1 / 120;
const STEPS = 20;
const WARMUP = 2;
const RUNS = 7;

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** The smoke preset with all N particles born in the first step, living 1,000 s: the same population each step. */
function filled() {
  const p = new bodies.ParticleSystem('smoke', N, 1, N / DT, DT);
  p.setEmitter({ lifetime: [1000, 1000], radius: 1 });
  p.step(1);
  p.setEmitter({ rate: 0 });
  if (p.count !== N) throw new Error(`filled with ${p.count}`);
  return p;
}

// The smoke preset's forces (anim-core's particles::smoke), as the peer reads them.
const F = { buoyancy: 1.2, drag: 1.2, wind: [0.5, 0, 0], turbulence: 0.55, swirl: 0.4, ground: 0, restitution: 0, friction: 0.5 };
const INV_TAU = 0.15915494, HALF_PI = Math.PI / 2, PHASE = 37, MAX = 1e6;

/** The peer's state: struct-of-arrays Float32Arrays, from ours. */
function jsState(p) {
  const s = p.state();
  const n = s.length / 8;
  const a = () => new Float32Array(n);
  const st = { n, x: a(), y: a(), z: a(), vx: a(), vy: a(), vz: a(), age: a(), inv: a(), time: p.time };
  for (let i = 0; i < n; i++) {
    st.x[i] = s[8 * i]; st.y[i] = s[8 * i + 1]; st.z[i] = s[8 * i + 2];
    st.vx[i] = s[8 * i + 3]; st.vy[i] = s[8 * i + 4]; st.vz[i] = s[8 * i + 5];
    st.age[i] = s[8 * i + 6]; st.inv[i] = 1 / s[8 * i + 7];
  }
  return st;
}

function sin(x) {
  const turns = x * INV_TAU;
  const r = turns - Math.round(turns);
  const y = 16 * r * (0.5 - Math.abs(r));
  return 0.225 * (y * Math.abs(y) - y) + y;
}

/** One step of the peer: the same forces and rules as anim-core's kernel (no gusts: the smoke's gust is a
 * factor on the wind that the peer takes as 1; checked by the agreement below with gust 0 on ours). */
function jsStep(s) {
  const { n, x, y, z, vx, vy, vz, age, inv } = s;
  const k = 1 / F.swirl, t = s.time;
  const [wx, wy, wz] = F.wind;
  const sx = -wx * k * t, sy = -wy * k * t, sz = -wz * k * t;
  const keep = 1 - F.friction;
  for (let i = 0; i < n; i++) {
    const px = x[i], py = y[i], pz = z[i];
    let ux = vx[i], uy = vy[i], uz = vz[i];
    const phase = inv[i] * PHASE;
    const ax_ = k * px + sx + phase, ay_ = k * py + sy + phase, az_ = k * pz + sz + phase;
    const airx = wx + F.turbulence * (sin(az_) + sin(ay_ + HALF_PI));
    const airy = wy + F.turbulence * (sin(ax_) + sin(az_ + HALF_PI));
    const airz = wz + F.turbulence * (sin(ay_) + sin(ax_ + HALF_PI));
    const fresh = 1 - age[i] * inv[i];
    ux += (F.drag * (airx - ux)) * DT;
    uy += (F.buoyancy * fresh + F.drag * (airy - uy)) * DT;
    uz += (F.drag * (airz - uz)) * DT;
    const nx = px + ux * DT, nz = pz + uz * DT;
    let ny = py + uy * DT;
    if (ny < F.ground) { ny = F.ground; if (uy < 0) uy = -F.restitution * uy; ux *= keep; uz *= keep; }
    x[i] = nx; y[i] = ny; z[i] = nz; vx[i] = ux; vy[i] = uy; vz[i] = uz;
    age[i] += DT;
  }
  // Retire: none is due in this population, but the peer pays the same scan.
  let due = 0;
  for (let i = 0; i < n; i++) {
    const out = !(Math.abs(x[i]) <= MAX && Math.abs(y[i]) <= MAX && Math.abs(z[i]) <= MAX && Number.isFinite(vx[i] + vy[i] + vz[i]));
    if (out || age[i] * inv[i] >= 1) due++;
  }
  s.time += DT;
  return due;
}

function time(fn) {
  const ts = [];
  for (let r = 0; r < WARMUP + RUNS; r++) {
    const t0 = performance.now();
    fn();
    const ms = (performance.now() - t0) / STEPS;
    if (r >= WARMUP) ts.push(ms);
  }
  return median(ts);
}

async function run() {
  const bodiesWasm = await initBodies();
  // (1) The update, without gusts so the two models coincide exactly (a gust only scales the wind).
  const ours = filled();
  ours.setForces({ gust: 0 });
  const peer = jsState(ours);
  const wasmMs = time(() => ours.step(STEPS));
  const jsMs = time(() => { for (let k = 0; k < STEPS; k++) jsStep(peer); });
  // Agreement: a fresh pair from the same state, 10 steps each.
  const a = filled();
  a.setForces({ gust: 0 });
  const b = jsState(a);
  a.step(10);
  for (let k = 0; k < 10; k++) jsStep(b);
  const sa = a.state();
  let worst = 0;
  for (let i = 0; i < a.count; i++) worst = Math.max(worst, Math.abs(sa[8 * i] - b.x[i]), Math.abs(sa[8 * i + 1] - b.y[i]), Math.abs(sa[8 * i + 2] - b.z[i]));
  a.free();

  // (2) Frame time inside wasm: step, instances to the renderer, render.
  const mod = backend === 'webgpu' ? await import('../../web/src/wasm/webgpu/anim_render_webgpu.js') : await import('../../web/src/wasm/webgl/anim_render_webgl.js');
  const renderWasm = await mod.default();
  const canvas = document.getElementById('c');
  const renderer = await mod.CanvasRenderer.create(canvas);
  renderer.setCamera(0, 1.5, 0, 0.4, 0.2, 8);
  const frame = [];
  for (let f = 0; f < 40; f++) {
    const t0 = performance.now();
    ours.step(1);
    renderer.setParticles(ours.instances(), 'soft');
    renderer.render();
    if (f >= 10) frame.push(performance.now() - t0);
    await yieldNow();
  }
  ours.free();

  // (3) Memory over a long live run: a 1,000-particle smoke (births and deaths every step) on a small canvas
  // (the same path as any count; SwiftShader's blending on the CPU would make 10,000 frames of more slow).
  canvas.width = 64;
  canvas.height = 64;
  renderer.resize(64, 64);
  const live = new bodies.ParticleSystem('smoke', 1_000, 2);
  const WARM_UP = 1_500;
  const sample = () => {
    globalThis.gc?.();
    return { wasm: renderWasm.memory.buffer.byteLength + bodiesWasm.memory.buffer.byteLength, heap: performance.memory?.usedJSHeapSize ?? Number.NaN };
  };
  const memory = {};
  for (let f = 1; f <= FRAMES; f++) {
    live.advance(1 / 60);
    renderer.setParticles(live.instances(), 'soft');
    renderer.render();
    await yieldNow();
    if (f === WARM_UP) memory.first = sample();
    if (f === FRAMES) memory.last = sample();
  }
  const alive = live.count;
  live.free();
  window.__results = { n: N, steps: STEPS, backend, wasmMsPerStep: wasmMs, jsMsPerStep: jsMs, agreement: worst, frameMs: median(frame), memory, warmUp: WARM_UP, frames: FRAMES, alive };
}

run().then(
  () => { document.getElementById('out').textContent = JSON.stringify(window.__results, null, 2); document.body.dataset.ready = 'true'; },
  (e) => { window.__results = { error: String(e?.stack ?? e) }; document.body.dataset.ready = 'true'; },
);
