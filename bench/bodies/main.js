// Elastic bodies in the browser: the step of a 64 × 64 cloth (4,096 points, 23,938 springs) for each of
// anim-core's three integrators in wasm, and the same semi-implicit step written in plain JavaScript on
// Float64Arrays (the peer: what a course author would write). A soft material (k = 1 N/m) so that no
// integrator blows up within a run: the work per step does not depend on the stiffness.
// Medians of RUNS timed runs of STEPS steps after WARMUP untimed ones.
import init, * as ours from '../../web/src/wasm/bodies/anim_bodies.js';

const N = 64;
const STEPS = 50;
const WARMUP = 2;
const RUNS = 7;
const DT = 2.5e-4;
const OPTIONS = { stiffness: 1, damping: 0.01, drag: 0.002, gravity: 9.81, ground: -2 };

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

function time(make, step) {
  const ts = [];
  for (let i = 0; i < WARMUP + RUNS; i++) {
    const sys = make();
    const t0 = performance.now();
    const taken = step(sys);
    const ms = performance.now() - t0;
    if (taken !== STEPS) throw new Error(`only ${taken} of ${STEPS} steps were taken`);
    if (i >= WARMUP) ts.push(ms / STEPS);
    sys.free?.();
  }
  return median(ts);
}

/** The same cloth as plain arrays: positions, velocities, springs and kinds from ours, at its start. */
function jsCloth() {
  const c = ours.MassSpring.cloth(N, 2, 1, 1, 'semi-implicit-euler', OPTIONS);
  const x = Float64Array.from(c.positions());
  const springs = c.springs();
  const kinds = c.springKinds();
  const rest = new Float64Array(kinds.length);
  for (let s = 0; s < kinds.length; s++) {
    const a = 3 * springs[2 * s], b = 3 * springs[2 * s + 1];
    rest[s] = Math.hypot(x[a] - x[b], x[a + 1] - x[b + 1], x[a + 2] - x[b + 2]);
  }
  const pinned = new Uint8Array(N * N);
  for (let i = 0; i < N * N; i++) pinned[i] = c.isPinned(i) ? 1 : 0;
  const mass = c.pointMass();
  c.free();
  return { x, v: new Float64Array(x.length), f: new Float64Array(x.length), springs, kinds, rest, pinned, mass };
}

/** One semi-implicit Euler step of `c`, the same forces as anim-core's (gravity, drag, damped springs, ground). */
function jsStep(c) {
  const { x, v, f, springs, kinds, rest, pinned, mass } = c;
  const k = [OPTIONS.stiffness, 0.5 * OPTIONS.stiffness, 0.1 * OPTIONS.stiffness];
  for (let i = 0; i < x.length; i += 3) {
    f[i] = -OPTIONS.drag * v[i];
    f[i + 1] = -OPTIONS.gravity * mass - OPTIONS.drag * v[i + 1];
    f[i + 2] = -OPTIONS.drag * v[i + 2];
  }
  for (let s = 0; s < kinds.length; s++) {
    const a = 3 * springs[2 * s], b = 3 * springs[2 * s + 1];
    const dx = x[a] - x[b], dy = x[a + 1] - x[b + 1], dz = x[a + 2] - x[b + 2];
    const len = Math.hypot(dx, dy, dz);
    if (len <= 1e-12) continue;
    const ux = dx / len, uy = dy / len, uz = dz / len;
    const m = k[kinds[s]] * (len - rest[s]) + OPTIONS.damping * ((v[a] - v[b]) * ux + (v[a + 1] - v[b + 1]) * uy + (v[a + 2] - v[b + 2]) * uz);
    f[a] -= m * ux; f[a + 1] -= m * uy; f[a + 2] -= m * uz;
    f[b] += m * ux; f[b + 1] += m * uy; f[b + 2] += m * uz;
  }
  const inv = 1 / mass;
  for (let i = 0, p = 0; i < x.length; i += 3, p++) {
    if (pinned[p]) continue;
    v[i] += f[i] * inv * DT; v[i + 1] += f[i + 1] * inv * DT; v[i + 2] += f[i + 2] * inv * DT;
    x[i] += v[i] * DT; x[i + 1] += v[i + 1] * DT; x[i + 2] += v[i + 2] * DT;
    if (x[i + 1] < OPTIONS.ground) { x[i + 1] = OPTIONS.ground; v[i] *= 0.5; v[i + 1] = Math.max(v[i + 1], 0); v[i + 2] *= 0.5; }
  }
}

async function run() {
  await init();
  const rows = [];
  for (const integrator of ['explicit-euler', 'semi-implicit-euler', 'verlet']) {
    const ms = time(() => ours.MassSpring.cloth(N, 2, 1, 1, integrator, OPTIONS), (c) => c.step(DT, STEPS));
    rows.push({ integrator, msPerStep: ms });
  }
  const js = time(jsCloth, (c) => {
    for (let s = 0; s < STEPS; s++) jsStep(c);
    return STEPS;
  });
  // The two semi-implicit runs agree (the same model): a check that the peer does the same work.
  const a = ours.MassSpring.cloth(N, 2, 1, 1, 'semi-implicit-euler', OPTIONS);
  a.step(DT, STEPS);
  const b = jsCloth();
  for (let s = 0; s < STEPS; s++) jsStep(b);
  const pa = a.positions();
  let worst = 0;
  for (let i = 0; i < pa.length; i++) worst = Math.max(worst, Math.abs(pa[i] - b.x[i]));
  a.free();
  const c = ours.MassSpring.cloth(N, 2, 1, 1, 'verlet', OPTIONS);
  window.__results = { n: N, points: c.pointCount, springs: c.springs().length / 2, steps: STEPS, rows, js, agreement: worst };
  c.free();
}

run().then(
  () => { document.getElementById('out').textContent = JSON.stringify(window.__results, null, 2); document.body.dataset.ready = 'true'; },
  (e) => { window.__results = { error: String(e) }; document.body.dataset.ready = 'true'; },
);
