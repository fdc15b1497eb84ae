// Math throughput in the browser: ours (the JS API, batch and single calls) against gl-matrix and three.js
// doing the same work on the same data. Medians of RUNS timed runs after WARMUP untimed ones.
import { mat3, quat, vec3 } from 'gl-matrix';
import { Matrix4, Quaternion } from 'three';
import init, * as ours from '../../web/src/wasm/math/anim_math.js';
import { withFastCalls } from '../../web/src/app/fast-math.ts';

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

const { memory } = await init();
// The API as the playground hands it out (playground.math): the hot single calls through the scratch area.
const fast = withFastCalls(ours, memory);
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
// Single calls: every element crosses the JS ↔ wasm boundary. "documented" is the wasm-bindgen export
// (arguments converted inside wasm, a Float64Array returned); "fast" the same function through the scratch
// area (app/fast-math.ts); "fast, out" with a reused result array, as a loop would call it.
const qa = [], qb = [], va = [], ts = [];
for (let i = 0; i < SINGLE_N; i++) {
  qa.push(Array.from(A.subarray(4 * i, 4 * i + 4))); qb.push(Array.from(B.subarray(4 * i, 4 * i + 4)));
  va.push([qa[i][1], qa[i][2], qa[i][3] + 0.5]); ts.push((i % 100) / 100);
}
const gv = va.map((v) => vec3.fromValues(...v)), gvo = vec3.create(), gmo = mat3.create(), o4 = new Float64Array(4), o3 = new Float64Array(3), o9 = new Float64Array(9);
const tv = va.map(([x, y, z]) => ({ x, y, z })), tq = new Quaternion();
const singles = [
  ['mul', (f, i, o) => f.quatMul(qa[i], qb[i], o), o4, [['gl-matrix quat.multiply', (i) => quat.multiply(go[0], ga[i], gb[i])], ['three multiplyQuaternions', (i) => tq.multiplyQuaternions(ta[i], tb[i])]]],
  ['add', (f, i, o) => f.quatAdd(qa[i], qb[i], o), o4, [['gl-matrix quat.add', (i) => quat.add(go[0], ga[i], gb[i])]]],
  ['conj', (f, i, o) => f.quatConj(qa[i], o), o4, [['gl-matrix quat.conjugate', (i) => quat.conjugate(go[0], ga[i])], ['three conjugate', (i) => tq.copy(ta[i]).conjugate()]]],
  ['inv', (f, i, o) => f.quatInv(qa[i], o), o4, [['gl-matrix quat.invert', (i) => quat.invert(go[0], ga[i])], ['three invert', (i) => tq.copy(ta[i]).invert()]]],
  ['norm', (f, i) => f.quatNorm(qa[i]), null, [['gl-matrix quat.length', (i) => quat.length(ga[i])], ['three length', (i) => ta[i].length()]]],
  ['dot', (f, i) => f.quatDot(qa[i], qb[i]), null, [['gl-matrix quat.dot', (i) => quat.dot(ga[i], gb[i])], ['three dot', (i) => ta[i].dot(tb[i])]]],
  ['rotate', (f, i, o) => f.quatRotate(qa[i], va[i], o), o3, [['gl-matrix vec3.transformQuat', (i) => vec3.transformQuat(gvo, gv[i], ga[i])]]],
  ['lerp', (f, i, o) => f.lerp(qa[i], qb[i], ts[i], o), o4, [['gl-matrix quat.lerp', (i) => quat.lerp(go[0], ga[i], gb[i], ts[i])]]],
  ['slerp', (f, i, o) => f.slerpShortest(qa[i], qb[i], ts[i], o), o4, [['gl-matrix quat.slerp', (i) => quat.slerp(go[0], ga[i], gb[i], ts[i])], ['three slerpQuaternions', (i) => tq.slerpQuaternions(ta[i], tb[i], ts[i])]]],
  ['to_mat3', (f, i, o) => f.quatToMat3(qa[i], o), o9, [['gl-matrix mat3.fromQuat', (i) => mat3.fromQuat(gmo, ga[i])], ['three makeRotationFromQuaternion', (i) => tm[0].makeRotationFromQuaternion(ta[i])]]],
  ['ypr_to_quat', (f, i, o) => f.yprToQuat(va[i][0], va[i][1], va[i][2], o), o4, [['gl-matrix quat.fromEuler', (i) => quat.fromEuler(go[0], va[i][0], va[i][1], va[i][2])]]],
  ['axis_angle', (f, i, o) => f.quatFromAxisAngle(va[i], ts[i], o), o4, [['gl-matrix quat.setAxisAngle', (i) => quat.setAxisAngle(go[0], gv[i], ts[i])], ['three setFromAxisAngle', (i) => tq.setFromAxisAngle(tv[i], ts[i])]]],
];
for (const [op, ourCall, out, peers] of singles) {
  const name = `${op} single`;
  row(name, `ours ${op} documented`, time(() => { for (let i = 0; i < SINGLE_N; i++) ourCall(ours, i); }), SINGLE_N);
  row(name, `ours ${op} fast`, time(() => { for (let i = 0; i < SINGLE_N; i++) ourCall(fast, i); }), SINGLE_N);
  if (out) row(name, `ours ${op} fast, out`, time(() => { for (let i = 0; i < SINGLE_N; i++) ourCall(fast, i, out); }), SINGLE_N);
  for (const [lib, f] of peers) row(name, lib, time(() => { for (let i = 0; i < SINGLE_N; i++) f(i); }), SINGLE_N);
}

window.__results = { rows, runs: RUNS, warmup: WARMUP, n: N, singleN: SINGLE_N };
document.getElementById('out').textContent = JSON.stringify(window.__results, null, 1);
document.body.dataset.ready = 'true';
