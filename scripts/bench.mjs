// npm run bench: ours against the peers, in one run on this machine, as ratios (> 1: we are better).
//   - math throughput in headless Chromium: the JS API's batch and single calls vs gl-matrix and three.js;
//   - native: criterion, anim-core's batch paths vs glam's per-element calls; and wasm vs native;
//   - page weight (gzip -9 of every file the browser fetched) of ?demo=slerp on WebGPU and WebGL2 vs a
//     three.js page with one lit airplane and axes; time to the first drawn frame, same pages;
//   - frame time inside wasm for 1, 100, 10,000 bodies; wasm memory and JS heap after a warm-up and after
//     10,000 frames, on both backends.
//   - articulated bodies: BVH parsing and forward kinematics over a 30-joint, 10,000-frame capture vs
//     three.js (BVHLoader, AnimationMixer + updateMatrixWorld), and the IK solvers side by side.
// Writes target/bench/results.json and the tables between the bench markers in README.md.
//   - elastic bodies: a 64 × 64 cloth's step per integrator, and against the same step in plain JavaScript.
//   - long sessions: every demo that plays, 10,000 frames on each backend, memory before and after
//     (`npm run bench -- sessions [demo…] [backend]` plays only the sessions named).
//   - particles: 100,000 particles' update in wasm vs plain JS and vs native (criterion), the frame time
//     inside wasm for 100,000 on both backends, memory over 10,000 frames of a live 1,000-particle smoke.
// `npm run bench -- kinematics` (or `bodies`, `particles`, `sessions`, or `core`) measures one group only and rewrites only its table;
// `npm run bench -- page` measures page weight and first frame alone, with each page's files, and prints them
// (target/bench/page.json) without touching README.md.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { setupTest } from './lib/setup.mjs';
import { buildSite } from './build.mjs';
import { BIN, ROOT, log, main, run } from './lib/run.mjs';
import { serve } from '../tests/e2e/lib/server.mjs';
import { GPU_FLAGS, launch } from '../tests/e2e/lib/browser.mjs';

const FIRST_FRAME_RUNS = 5;

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** criterion's median estimate, ns per element (the group measures 100,000 elements per iteration). */
function criterion(bench, id) {
  const f = join(ROOT, 'target', 'criterion', 'batch', bench, id, 'new', 'estimates.json');
  if (!existsSync(f)) throw new Error(`criterion wrote no ${f}`);
  return JSON.parse(readFileSync(f, 'utf8')).median.point_estimate / 100_000;
}

async function pageLoad(context, url, distRoot, server, readySelector) {
  const page = await context.newPage();
  const start = server.requests.length;
  await page.goto(url);
  await page.waitForSelector(readySelector, { timeout: 60_000 });
  await page.waitForTimeout(300);
  const firstFrame = await page.evaluate(() => performance.getEntriesByName('first-frame')[0]?.startTime ?? NaN);
  const files = [...new Set(server.requests.slice(start).map((r) => r.path))];
  let bytes = 0;
  for (const p of files) {
    const rel = decodeURIComponent(p.replace(/^\//, '')) || 'index.html';
    const file = join(distRoot, rel.endsWith('/') ? `${rel}index.html` : rel);
    if (existsSync(file)) bytes += gzipSync(readFileSync(file), { level: 9 }).length;
  }
  await page.close();
  return { firstFrame, bytes, files };
}

/** Replaces the text between `<!-- name:start -->` and `<!-- name:end -->` in README.md. */
function writeSection(name, body) {
  const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
  const marked = new RegExp(`<!-- ${name}:start -->[\\s\\S]*<!-- ${name}:end -->`);
  if (!marked.test(readme)) throw new Error(`README.md has no <!-- ${name}:start --> … <!-- ${name}:end --> markers`);
  writeFileSync(join(ROOT, 'README.md'), readme.replace(marked, `<!-- ${name}:start -->\n${body}\n<!-- ${name}:end -->`));
}

const fmtValue = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(2) : v.toPrecision(3));

/** The articulated-bodies group: one page in Chromium, two tables (against three.js, and the IK solvers). */
async function kinematicsGroup(context, benchSite) {
  log('Measuring BVH, forward and inverse kinematics in Chromium (30 joints, 10,000 frames)…');
  const page = await context.newPage();
  await page.goto(`${benchSite.url}kinematics/index.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 900_000 });
  const k = await page.evaluate(() => window.__results);
  await page.close();
  if (k.error) throw new Error(`the kinematics bench page failed: ${k.error}`);
  const parse = k.rows.find((r) => r.op === 'parse');
  const fk = k.rows.find((r) => r.op === 'fk');
  const skin = k.rows.find((r) => r.op === 'skin');
  const rows = [
    { name: `BVH parse, ${k.joints} joints × ${k.frames.toLocaleString('en')} frames (${(k.textBytes / 1e6).toFixed(1)} MB of text)`, ours: 'Bvh.parse (wasm)', peer: 'three BVHLoader.parse', ours_value: parse.ours, peer_value: parse.three, unit: 'ms', ratio: parse.three / parse.ours },
    { name: `FK of all ${fk.joints} joints at 60 Hz over the clip (${fk.samples.toLocaleString('en')} poses, slerp)`, ours: 'Bvh.samplePositions (wasm)', peer: 'three AnimationMixer + updateMatrixWorld', ours_value: fk.ours, peer_value: fk.three, unit: 'ms', ratio: fk.three / fk.ours },
    ...(skin ? [
      { name: `linear blend skinning of ${skin.vertices.toLocaleString('en')} vertices × 4 influences, a frame (pose, skin, read out; budget ≥ 3)`, ours: 'Skin.pose "linear" (wasm)', peer: 'three SkinnedMesh.getVertexPosition per vertex', ours_value: skin.ours, peer_value: skin.three, unit: 'ms', ratio: skin.three / skin.ours },
      { name: `dual-quaternion skinning of the same, a frame`, ours: 'Skin.pose "dual-quaternion" (wasm)', peer: 'three SkinnedMesh (linear blend: it has no DQS)', ours_value: skin.dual, peer_value: skin.three, unit: 'ms', ratio: skin.three / skin.dual },
    ] : []),
  ];
  const table = [
    '| measurement | ours | peer | ours | peer | unit | ratio (> 1: ours better) |',
    '|---|---|---|---:|---:|---|---:|',
    ...rows.map((r) => `| ${r.name} | ${r.ours} | ${r.peer} | ${fmtValue(r.ours_value)} | ${fmtValue(r.peer_value)} | ${r.unit} | ${r.ratio.toFixed(2)} |`),
    '',
    `IK on one 8-joint chain (7 bones of 1), ${k.ik[0].targets} reachable targets, from the same bent start, at most 1,000 iterations, tolerance 1e-4:`,
    '',
    '| solver | mean iterations | reached | time per solve |',
    '|---|---:|---:|---:|',
    ...k.ik.map((r) => `| ${r.method} | ${r.meanIterations.toFixed(1)} | ${r.reached} / ${r.targets} | ${(r.msPerSolve * 1000).toFixed(0)} µs |`),
  ].join('\n');
  const header = `Measured ${new Date().toISOString().slice(0, 10)} by \`npm run bench\` on this machine (${process.arch}, headless Chromium): medians of 5 timed runs after a warm-up (IK: 3 after 1).`;
  writeSection('bench-kinematics', `${header}\n\n${table}`);
  process.stdout.write(`\n${header}\n\n${table}\n\n`);
  return { rows, ik: k.ik };
}

/** Page weight (gzip -9) and first frame of a few pages, each file listed: the quick loop for page weight. */
async function pageGroup() {
  const site = await serve(join(ROOT, 'web', 'dist'));
  const context = await launch([...GPU_FLAGS, '--js-flags=--expose-gc']);
  const out = [];
  try {
    for (const demo of ['slerp', 'kinematics', 'mocap']) {
      for (const b of ['webgpu', 'webgl2']) {
        const runs = [];
        for (let i = 0; i < FIRST_FRAME_RUNS; i++) runs.push(await pageLoad(context, `${site.url}?demo=${demo}&backend=${b}&lang=en`, join(ROOT, 'web', 'dist'), site, 'main.demo[data-ready="true"]'));
        const r = { demo, backend: b, kB: runs[0].bytes / 1000, firstFrameMs: median(runs.map((x) => x.firstFrame)), files: runs[0].files };
        out.push(r);
        process.stdout.write(`${demo} on ${b}: ${r.kB.toFixed(1)} kB gzip, first frame ${r.firstFrameMs.toFixed(0)} ms (median of ${FIRST_FRAME_RUNS})\n`);
        for (const f of r.files) process.stdout.write(`    ${f}\n`);
      }
    }
  } finally {
    await context.close();
    await site.close();
  }
  mkdirSync(join(ROOT, 'target', 'bench'), { recursive: true });
  writeFileSync(join(ROOT, 'target', 'bench', 'page.json'), JSON.stringify(out, null, 2));
}

/** The elastic-bodies group: a 64 × 64 cloth's step per integrator in wasm, against the same step in plain JS. */
async function bodiesGroup(context, benchSite) {
  log('Measuring the 64 × 64 cloth step in Chromium…');
  const page = await context.newPage();
  await page.goto(`${benchSite.url}bodies/index.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 600_000 });
  const b = await page.evaluate(() => window.__results);
  await page.close();
  if (b.error) throw new Error(`the bodies bench page failed: ${b.error}`);
  // ours reports positions as f32 (what the GPU draws): agreement to f32's resolution of a 1 m coordinate.
  if (!(b.agreement < 1e-6)) throw new Error(`the JS peer does not compute the same cloth (${b.agreement} m apart)`);
  const semi = b.rows.find((r) => r.integrator === 'semi-implicit-euler');
  const table = [
    `A ${b.n} × ${b.n} cloth (${b.points.toLocaleString('en')} points, ${b.springs.toLocaleString('en')} springs), time per step, median of 7 runs of ${b.steps} steps; the peer is the same semi-implicit step in plain JavaScript on Float64Arrays (its positions agree with ours to ${b.agreement.toExponential(0)} m after the run, our positions read as f32):`,
    '',
    '| integrator | ours (wasm) | plain JS | ratio (> 1: ours better) |',
    '|---|---:|---:|---:|',
    ...b.rows.map((r) => `| ${r.integrator} | ${(r.msPerStep * 1000).toFixed(0)} µs | ${r === semi ? `${(b.js * 1000).toFixed(0)} µs` : '—'} | ${r === semi ? (b.js / r.msPerStep).toFixed(2) : '—'} |`),
  ].join('\n');
  const header = `Measured ${new Date().toISOString().slice(0, 10)} by \`npm run bench\` on this machine (${process.arch}, headless Chromium).`;
  writeSection('bench-bodies', `${header}\n\n${table}`);
  process.stdout.write(`\n${header}\n\n${table}\n\n`);
  return b;
}

/** criterion's median for the particle step (100,000 particles an iteration), ns per particle. */
function criterionParticles() {
  const f = join(ROOT, 'target', 'criterion', 'particles', 'smoke step 100k', 'new', 'estimates.json');
  if (!existsSync(f)) throw new Error(`criterion wrote no ${f}`);
  return JSON.parse(readFileSync(f, 'utf8')).median.point_estimate / 100_000;
}

/**
 * The particles group: the update of 100,000 particles in wasm against plain JS and against the same code
 * natively (criterion), the frame time inside wasm for 100,000 on both backends, and memory over a long
 * live run on both.
 */
async function particlesGroup(context, benchSite) {
  await run('Running the native particle benchmark (criterion)', 'cargo', ['bench', '-p', 'anim-oracles', '--bench', 'particles', '--', '--warm-up-time', '1', '--measurement-time', '3']);
  const nativeNs = criterionParticles();
  const out = {};
  for (const b of ['webgpu', 'webgl2']) {
    log(`Measuring 100,000 particles in Chromium (${b})…`);
    const page = await context.newPage();
    await page.goto(`${benchSite.url}particles/index.html?backend=${b}&frames=10000`);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 900_000 });
    const r = await page.evaluate(() => window.__results);
    await page.close();
    if (r.error) throw new Error(`the particles bench page failed on ${b}: ${r.error}`);
    if (!(r.agreement < 1e-4)) throw new Error(`the JS peer does not compute the same particles (${r.agreement} m apart)`);
    out[b] = r;
  }
  const g = out.webgpu;
  const ns = (ms) => (ms * 1e6) / g.n;
  const mb = (x) => (x / 1e6).toFixed(2);
  const rows = [
    `| update of ${g.n.toLocaleString('en')} particles a step (median of 7 runs of ${g.steps}) | wasm, simd128 | plain JS (Float32Array) | ${ns(g.wasmMsPerStep).toFixed(2)} ns | ${ns(g.jsMsPerStep).toFixed(2)} ns | ${(g.jsMsPerStep / g.wasmMsPerStep).toFixed(2)} | ≥ 3 |`,
    `| the same update, wasm vs native | wasm, simd128 | the same code native (criterion) | ${ns(g.wasmMsPerStep).toFixed(2)} ns | ${nativeNs.toFixed(2)} ns | ${(nativeNs / ns(g.wasmMsPerStep)).toFixed(2)} | ≥ 0.5 (wasm within 2×) |`,
    ...['webgpu', 'webgl2'].map((b) => `| frame in wasm, ${g.n.toLocaleString('en')} particles: step + setParticles + render (${b}, median of 30) | ours | one 60 Hz frame | ${out[b].frameMs.toFixed(2)} ms | 16.67 ms | ${(16.667 / out[b].frameMs).toFixed(2)} | ≥ 1 on a GPU |`),
    ...['webgpu', 'webgl2'].map((b) => `| memory, a live 1,000-particle smoke, frames ${out[b].warmUp.toLocaleString('en')} → ${out[b].frames.toLocaleString('en')} (${b}) | wasm ${mb(out[b].memory.first.wasm)} → ${mb(out[b].memory.last.wasm)} MB | JS heap ${mb(out[b].memory.first.heap)} → ${mb(out[b].memory.last.heap)} MB | | | | flat |`),
  ];
  const table = [
    `The peer is the same model in plain JavaScript on Float32Arrays — the same swirls with the same sine approximation, forces, ground and ageing — from the same state (positions agree with ours to ${g.agreement.toExponential(0)} m after 10 steps). Frame times are the CPU side inside wasm on the software adapters here (SwiftShader); a real GPU draws 100,000 soft particles well within a 60 Hz frame.`,
    '',
    '| measurement | ours | peer | ours | peer | ratio (> 1: ours better) | budget |',
    '|---|---|---|---:|---:|---:|---|',
    ...rows,
  ].join('\n');
  const header = `Measured ${new Date().toISOString().slice(0, 10)} by \`npm run bench\` on this machine (${process.arch}, headless Chromium).`;
  writeSection('bench-particles', `${header}\n\n${table}`);
  process.stdout.write(`\n${header}\n\n${table}\n\n`);
  return { nativeNsPerParticle: nativeNs, ...out };
}

/**
 * The long-sessions group: every demo that plays, 10,000 frames after its warm-up on each backend (the test
 * plays 2,000), driven as the test drives it (tests/e2e/lib/sessions.mjs); wasm memory and the JS heap before
 * and after, and the frame time of the first and last 250 frames. `filters` (demo or backend names, e.g.
 * `npm run bench -- sessions webgl2 mocap`) limit the run to the sessions they name; the table keeps the rows
 * of earlier runs that this one did not play (target/bench/sessions.json), each with its date.
 */
async function sessionsGroup(context, filters) {
  const { PLAYING, playSession } = await import('../tests/e2e/lib/sessions.mjs');
  const BACKENDS = ['webgpu', 'webgl2'];
  const DEMOS = Object.keys(PLAYING);
  const demos = DEMOS.filter((d) => !filters.some((f) => f in PLAYING) || filters.includes(d));
  const backends = BACKENDS.filter((b) => !filters.some((f) => BACKENDS.includes(f)) || filters.includes(b));
  const site = await serve(join(ROOT, 'web', 'dist'));
  const FRAMES = 10_000;
  const saved = join(ROOT, 'target', 'bench', 'sessions.json');
  const key = (r) => `${r.backend} ${r.demo}`;
  const earlier = existsSync(saved) ? JSON.parse(readFileSync(saved, 'utf8')).filter((r) => r.backend && r.date) : [];
  const rows = new Map(earlier.map((r) => [key(r), r]));
  const mb = (x) => (x / 1e6).toFixed(2);
  const order = (a, b) => BACKENDS.indexOf(a.backend) - BACKENDS.indexOf(b.backend) || DEMOS.indexOf(a.demo) - DEMOS.indexOf(b.demo);
  const header = `Measured by \`npm run bench\` on this machine (${process.arch}, headless Chromium, SwiftShader), each row on its date.`;
  /** The table of the sessions played so far (rewritten after each, so that a stopped run keeps what it measured). */
  const write = () => {
    const all = [...rows.values()].sort(order);
    const total = BACKENDS.length * DEMOS.length;
    const table = [
      `Every demo that plays, ${FRAMES.toLocaleString('en')} frames on each backend after its warm-up (frames as fast as the page draws, in bursts of 8, after each burst a yield until the GPU has finished them; the live simulations through their one-step button; the particles as a 1,000-spark fountain), memory after a forced garbage collection${all.length === total ? '' : ` (so far: ${all.length} of ${total} sessions)`}:`,
      '',
      '| backend | demo | date | warm-up frames | wasm memory (MB) | JS heap (MB) | frame, first 250 → last 250 (ms) | presented |',
      '|---|---|---|---:|---|---|---|---:|',
      ...all.map((r) => `| ${r.backend} | ${r.demo} | ${r.date} | ${r.warmFrames.toLocaleString('en')} | ${mb(r.wasmBefore)} → ${mb(r.wasmAfter)} | ${mb(r.heapBefore)} → ${mb(r.heapAfter)} | ${r.firstMs.toFixed(2)} → ${r.lastMs.toFixed(2)} | ${r.presented.toLocaleString('en')} |`),
    ].join('\n');
    writeSection('bench-sessions', `${header}\n\n${table}`);
    mkdirSync(join(ROOT, 'target', 'bench'), { recursive: true });
    writeFileSync(saved, JSON.stringify(all, null, 2));
    return table;
  };
  try {
    for (const backend of backends) {
      for (const demo of demos) {
        log(`Playing ${demo} for ${FRAMES.toLocaleString('en')} frames (${backend})…`);
        const page = await context.newPage();
        const r = await playSession(page, site.url, demo, backend, FRAMES);
        await page.close();
        const row = { backend, demo, date: new Date().toISOString().slice(0, 10), ...r };
        rows.set(key(row), row);
        write();
      }
    }
  } finally {
    await site.close();
  }
  process.stdout.write(`\n${header}\n\n${write()}\n\n`);
  return [...rows.values()].sort(order);
}

main(async () => {
  const only = process.argv.slice(2);
  const want = (g) => only.length === 0 || only.includes(g);
  await setupTest();
  await buildSite();
  await run('Building the benchmark pages (bench/)', join(BIN, 'vite'), ['build', '--config', 'bench/vite.config.ts', '--logLevel', 'warn']);
  if (only.length === 1 && only[0] === 'page') {
    await pageGroup();
    return;
  }
  if (!want('core')) {
    const benchSite = await serve(join(ROOT, 'bench', 'dist'));
    const context = await launch([...GPU_FLAGS, '--js-flags=--expose-gc']);
    try {
      mkdirSync(join(ROOT, 'target', 'bench'), { recursive: true });
      if (want('kinematics')) {
        const k = await kinematicsGroup(context, benchSite);
        writeFileSync(join(ROOT, 'target', 'bench', 'kinematics.json'), JSON.stringify(k, null, 2));
      }
      if (want('bodies')) writeFileSync(join(ROOT, 'target', 'bench', 'bodies.json'), JSON.stringify(await bodiesGroup(context, benchSite), null, 2));
      if (want('particles')) writeFileSync(join(ROOT, 'target', 'bench', 'particles.json'), JSON.stringify(await particlesGroup(context, benchSite), null, 2));
      if (want('sessions')) await sessionsGroup(context, only.filter((a) => a !== 'sessions'));
    } finally {
      await context.close();
      await benchSite.close();
    }
    log('wrote target/bench/{kinematics,bodies,particles,sessions}.json and their tables in README.md');
    return;
  }
  await run('Running the native benchmarks (criterion)', 'cargo', ['bench', '-p', 'anim-oracles', '--bench', 'batch', '--', '--warm-up-time', '1', '--measurement-time', '3']);
  const native = {
    slerp: criterion('slerp', 'anim-core batch'), glamSlerp: criterion('slerp', 'glam Quat__slerp'),
    nlerp: criterion('nlerp', 'anim-core batch'), glamNlerp: criterion('nlerp', 'glam Quat__lerp'),
    mul: criterion('mul', 'anim-core batch'), glamMul: criterion('mul', 'glam Quat _ Quat'),
    mat: criterion('to_mat3', 'anim-core batch'), glamMat: criterion('to_mat3', 'glam Mat3__from_quat'),
  };

  const site = await serve(join(ROOT, 'web', 'dist'));
  const benchSite = await serve(join(ROOT, 'bench', 'dist'));
  const context = await launch([...GPU_FLAGS, '--js-flags=--expose-gc']);
  const rows = [];
  const add = (name, ours, peer, oursValue, peerValue, unit, higherIsBetter) =>
    rows.push({ name, ours, peer, peer_value: peerValue, ours_value: oursValue, unit, ratio: higherIsBetter ? oursValue / peerValue : peerValue / oursValue });
  try {
    log('Measuring math throughput in Chromium (1,000,000 elements)…');
    const mp = await context.newPage();
    await mp.goto(`${benchSite.url}math/index.html`);
    await mp.waitForSelector('body[data-ready="true"]', { timeout: 600_000 });
    const math = await mp.evaluate(() => window.__results);
    mkdirSync(join(ROOT, 'target', 'bench'), { recursive: true });
    writeFileSync(join(ROOT, 'target', 'bench', 'math-rows.json'), JSON.stringify(math.rows, null, 2));
    await mp.close();
    const m = (op, lib) => math.rows.find((r) => r.op === op && r.lib.startsWith(lib));
    for (const op of [...new Set(math.rows.map((r) => r.op))]) {
      const oursRows = math.rows.filter((r) => r.op === op && r.lib.startsWith('ours'));
      const peerRows = math.rows.filter((r) => r.op === op && !r.lib.startsWith('ours'));
      for (const o of oursRows) {
        // Single calls: the documented export against gl-matrix only; the fast path (with `out` where the
        // function returns an array, as a loop calls it) against every peer. Skipped: fast without `out`
        // where there is an out variant (in results.json all the same).
        if (op.endsWith('single') && o.lib.endsWith(' fast') && oursRows.some((r) => r.lib.endsWith('fast, out'))) continue;
        const peers = op.endsWith('single') && o.lib.endsWith('documented') ? peerRows.slice(0, 1) : peerRows;
        for (const p of peers) {
          add(`${op} (wasm in Chromium${op.includes('single') ? `, ${math.singleN.toLocaleString('en')} calls` : `, ${math.n.toLocaleString('en')} elements`})`, o.lib, p.lib, o.melemPerS, p.melemPerS, 'Melem/s', true);
        }
      }
    }
    // The same kernel on both sides: in wasm through QuatBuffer (no copies), natively through criterion.
    const wasmSlerpNs = 1000 / m('slerp', 'ours QuatBuffer').melemPerS;
    add('batch slerp, wasm vs native', 'anim-core batch in wasm (QuatBuffer)', 'anim-core batch native', wasmSlerpNs, native.slerp, 'ns/elem', false);
    for (const [op, a, b] of [['slerp', 'slerp', 'glamSlerp'], ['nlerp', 'nlerp', 'glamNlerp'], ['mul', 'mul', 'glamMul'], ['to_mat3', 'mat', 'glamMat']]) {
      add(`${op} (native, criterion)`, 'anim-core batch', `glam per element`, native[a], native[b], 'ns/elem', false);
    }

    log('Measuring page weight and first frame…');
    const three = [], ours = { webgpu: [], webgl2: [] };
    for (let i = 0; i < FIRST_FRAME_RUNS; i++) {
      three.push(await pageLoad(context, `${benchSite.url}three/index.html`, join(ROOT, 'bench', 'dist'), benchSite, 'body[data-ready="true"]'));
      for (const b of ['webgpu', 'webgl2']) {
        ours[b].push(await pageLoad(context, `${site.url}?demo=slerp&backend=${b}&lang=en`, join(ROOT, 'web', 'dist'), site, 'main.demo[data-ready="true"]'));
      }
    }
    const threeBytes = three[0].bytes, threeMs = median(three.map((r) => r.firstFrame));
    for (const b of ['webgpu', 'webgl2']) {
      add(`page weight, ?demo=slerp on ${b} (gzip -9)`, `playground ${b}`, 'three.js page', ours[b][0].bytes / 1000, threeBytes / 1000, 'kB', false);
    }
    for (const b of ['webgpu', 'webgl2']) {
      add(`first frame, ?demo=slerp on ${b} (median of ${FIRST_FRAME_RUNS})`, `playground ${b}`, 'three.js page', median(ours[b].map((r) => r.firstFrame)), threeMs, 'ms', false);
    }

    log('Measuring frame time and memory inside wasm…');
    for (const b of ['webgpu', 'webgl2']) {
      const fp = await context.newPage();
      // 10,000 frames on each backend, yielding after each (about 3 minutes each on the software adapters).
      await fp.goto(`${benchSite.url}frame/index.html?backend=${b}&frames=10000`);
      await fp.waitForSelector('body[data-ready="true"]', { timeout: 900_000 });
      const f = await fp.evaluate(() => window.__results);
      await fp.close();
      for (const n of ['1', '100', '10000']) add(`frame time in wasm, ${Number(n).toLocaleString('en')} bodies (${b}, median of 60)`, `setBodies + render`, 'one 60 Hz frame', f.frameMs[n], 1000 / 60, 'ms', false);
      const span = `frames ${f.warmUp.toLocaleString('en')} → ${f.frames.toLocaleString('en')}`;
      add(`wasm memory, 100 moving bodies, ${span} (${b})`, `after ${f.frames.toLocaleString('en')} frames`, `after ${f.warmUp.toLocaleString('en')} frames`, f.memory.last.wasm / 1e6, f.memory.first.wasm / 1e6, 'MB', false);
      add(`JS heap after GC, 100 moving bodies, ${span} (${b})`, `after ${f.frames.toLocaleString('en')} frames`, `after ${f.warmUp.toLocaleString('en')} frames`, f.memory.last.heap / 1e6, f.memory.first.heap / 1e6, 'MB', false);
    }
    if (want('kinematics')) {
      const k = await kinematicsGroup(context, benchSite);
      writeFileSync(join(ROOT, 'target', 'bench', 'kinematics.json'), JSON.stringify(k, null, 2));
    }
    if (want('bodies')) writeFileSync(join(ROOT, 'target', 'bench', 'bodies.json'), JSON.stringify(await bodiesGroup(context, benchSite), null, 2));
    if (want('particles')) writeFileSync(join(ROOT, 'target', 'bench', 'particles.json'), JSON.stringify(await particlesGroup(context, benchSite), null, 2));
    if (want('sessions')) await sessionsGroup(context, only.filter((a) => a !== 'sessions'));
  } finally {
    await context.close();
    await site.close();
    await benchSite.close();
  }

  const fmt = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(2) : v.toPrecision(3));
  const table = [
    '| measurement | ours | peer | ours | peer | unit | ratio (> 1: ours better) |',
    '|---|---|---|---:|---:|---|---:|',
    ...rows.map((r) => `| ${r.name} | ${r.ours} | ${r.peer} | ${fmt(r.ours_value)} | ${fmt(r.peer_value)} | ${r.unit} | ${r.ratio.toFixed(2)} |`),
  ].join('\n');
  const header = `Measured ${new Date().toISOString().slice(0, 10)} by \`npm run bench\` on this machine (${process.arch}, headless Chromium on SwiftShader/lavapipe, no GPU): browser math rows are medians of 7 timed runs after 2 warm-ups; criterion medians natively.`;
  mkdirSync(join(ROOT, 'target', 'bench'), { recursive: true });
  writeFileSync(join(ROOT, 'target', 'bench', 'results.json'), JSON.stringify(rows, null, 2));
  const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
  const marked = /<!-- bench:start -->[\s\S]*<!-- bench:end -->/;
  if (marked.test(readme)) writeFileSync(join(ROOT, 'README.md'), readme.replace(marked, `<!-- bench:start -->\n${header}\n\n${table}\n<!-- bench:end -->`));
  process.stdout.write(`\n${header}\n\n${table}\n\n`);
  log('wrote target/bench/results.json and the table in README.md');
});
