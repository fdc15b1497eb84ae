// Math throughput in the browser: ours (the JS API, batch and single calls) against gl-matrix and three.js
// doing the same work on the same data. Medians of RUNS timed runs after WARMUP untimed ones.
import { mat3, quat } from 'gl-matrix';
import { Matrix4, Quaternion } from 'three';
import init, * as ours from '../../web/src/wasm/math/anim_math.js';

const N = 1_000_000;
const SINGLE_N = 100_000;
const WARMUP = 2;
const RUNS = 7;

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

function time(fn) {
  for (let i = 0; i < WARMUP; i++) fn();
  const ts = [];
  for (let i = 0; i < RUNS; i++) {
    const t0 = performance.now();
    fn();
    ts.push(performance.now() - t0);
  }
  return median(ts);
}

function randomUnit(n, seed) {
  let s = seed >>> 0 || 1;
  const next = () => { s ^= s << 13; s ^= s >>> 17; s ^= s << 5; return ((s >>> 0) / 4294967296) * 2 - 1; };
  const a = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    let w, x, y, z, l;
    do { w = next(); x = next(); y = next(); z = next(); l = Math.hypot(w, x, y, z); } while (l < 0.1 || l > 1);
    a.set([w / l, x / l, y / l, z / l], 4 * i);
  }
  return a;
}

await init();
const A = randomUnit(N, 1), B = randomUnit(N, 2), OUT = new Float32Array(4 * N), OUT9 = new Float32Array(9 * N);
// Peers get their own natural data structures: gl-matrix quats (x, y, z, w) and three.js Quaternions.
const ga = [], gb = [], go = [], gm = [], ta = [], tb = [], tout = [], tm = [];
for (let i = 0; i < N; i++) {
  const [w, x, y, z] = A.subarray(4 * i, 4 * i + 4), [w2, x2, y2, z2] = B.subarray(4 * i, 4 * i + 4);
  ga.push(quat.fromValues(x, y, z, w)); gb.push(quat.fromValues(x2, y2, z2, w2)); go.push(quat.create()); gm.push(mat3.create());
  ta.push(new Quaternion(x, y, z, w)); tb.push(new Quaternion(x2, y2, z2, w2)); tout.push(new Quaternion()); tm.push(new Matrix4());
}
const T = 0.3;
const rows = [];
const row = (op, lib, ms, n) => rows.push({ op, lib, ms, n, melemPerS: n / ms / 1000 });

row('slerp', 'ours slerpBatch', time(() => ours.slerpBatch(A, B, T, OUT)), N);
// The zero-copy path: the quaternions already live in wasm memory (QuatBuffer), nothing is copied.
const QA = new ours.QuatBuffer(N), QB = new ours.QuatBuffer(N), QO = new ours.QuatBuffer(N);
QA.view.set(A);
QB.view.set(B);
row('slerp', 'ours QuatBuffer.slerpInto', time(() => QO.slerpInto(QA, QB, T)), N);
row('slerp', 'gl-matrix quat.slerp', time(() => { for (let i = 0; i < N; i++) quat.slerp(go[i], ga[i], gb[i], T); }), N);
row('slerp', 'three Quaternion.slerpQuaternions', time(() => { for (let i = 0; i < N; i++) tout[i].slerpQuaternions(ta[i], tb[i], T); }), N);
row('nlerp', 'ours nlerpBatch', time(() => ours.nlerpBatch(A, B, T, OUT)), N);
row('nlerp', 'gl-matrix quat.lerp + normalize', time(() => {
  for (let i = 0; i < N; i++) {
    const a = ga[i], b = gb[i], o = go[i];
    const s = quat.dot(a, b) < 0 ? -T : T;
    o[0] = a[0] * (1 - T) + b[0] * s; o[1] = a[1] * (1 - T) + b[1] * s; o[2] = a[2] * (1 - T) + b[2] * s; o[3] = a[3] * (1 - T) + b[3] * s;
    quat.normalize(o, o);
  }
}), N);
row('mul', 'ours quatMulBatch', time(() => ours.quatMulBatch(A, B, OUT)), N);
row('mul', 'gl-matrix quat.multiply', time(() => { for (let i = 0; i < N; i++) quat.multiply(go[i], ga[i], gb[i]); }), N);
row('mul', 'three Quaternion.multiplyQuaternions', time(() => { for (let i = 0; i < N; i++) tout[i].multiplyQuaternions(ta[i], tb[i]); }), N);
row('to_mat3', 'ours quatToMat3Batch', time(() => ours.quatToMat3Batch(A, OUT9)), N);
row('to_mat3', 'gl-matrix mat3.fromQuat', time(() => { for (let i = 0; i < N; i++) mat3.fromQuat(gm[i], ga[i]); }), N);
row('to_mat3', 'three Matrix4.makeRotationFromQuaternion', time(() => { for (let i = 0; i < N; i++) tm[i].makeRotationFromQuaternion(ta[i]); }), N);
// Single calls: every element crosses the JS ↔ wasm boundary (arguments checked, a Float64Array returned).
const qa = [], qb = [];
for (let i = 0; i < SINGLE_N; i++) { qa.push(Array.from(A.subarray(4 * i, 4 * i + 4))); qb.push(Array.from(B.subarray(4 * i, 4 * i + 4))); }
row('slerp single', 'ours slerpShortest per call', time(() => { for (let i = 0; i < SINGLE_N; i++) ours.slerpShortest(qa[i], qb[i], T); }), SINGLE_N);
row('slerp single', 'gl-matrix quat.slerp', time(() => { for (let i = 0; i < SINGLE_N; i++) quat.slerp(go[i], ga[i], gb[i], T); }), SINGLE_N);
row('mul single', 'ours quatMul per call', time(() => { for (let i = 0; i < SINGLE_N; i++) ours.quatMul(qa[i], qb[i]); }), SINGLE_N);
row('mul single', 'gl-matrix quat.multiply', time(() => { for (let i = 0; i < SINGLE_N; i++) quat.multiply(go[i], ga[i], gb[i]); }), SINGLE_N);

window.__results = { rows, runs: RUNS, warmup: WARMUP, n: N, singleN: SINGLE_N };
document.getElementById('out').textContent = JSON.stringify(window.__results, null, 1);
document.body.dataset.ready = 'true';
