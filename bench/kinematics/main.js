// Articulated bodies in the browser: ours (anim-core in wasm, through the JS API) against three.js on the
// same BVH text — reading a 30-joint, 10,000-frame capture (three's BVHLoader), and forward kinematics of
// every joint at 60 Hz over the whole clip (three's AnimationMixer + updateMatrixWorld, reading every
// bone's world position) — and the four IK solvers on one 8-joint chain and the same targets.
// Medians of RUNS timed runs after WARMUP untimed ones.
import { AnimationMixer, BufferGeometry, Float32BufferAttribute, SkinnedMesh, Uint16BufferAttribute, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import init, * as ours from '../../web/src/wasm/math/anim_math.js';
import { makeBvh, rng } from '../../web/src/app/bvh.testkit.ts';

const WARMUP = 1;
const RUNS = 5;
const JOINTS = 30;
const FRAMES = 10_000;

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

function time(fn, runs = RUNS, warmup = WARMUP) {
  for (let i = 0; i < warmup; i++) fn();
  const ts = [];
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    fn();
    ts.push(performance.now() - t0);
  }
  return median(ts);
}

async function run() {
  await init();
  const text = makeBvh(JOINTS, FRAMES, 11);
  const rows = [];
  const parseOurs = time(() => ours.Bvh.parse(text).free());
  const parseThree = time(() => new BVHLoader().parse(text));
  rows.push({ op: 'parse', ours: parseOurs, three: parseThree });

  const clip = ours.Bvh.parse(text);
  const times = Array.from({ length: Math.floor(clip.duration * 60) + 1 }, (_, k) => k / 60);
  const fkOurs = time(() => clip.samplePositions(times, 'slerp'));
  const { skeleton, clip: anim } = new BVHLoader().parse(text);
  const root = skeleton.bones[0];
  const mixer = new AnimationMixer(root);
  mixer.clipAction(anim).play();
  const out = new Float32Array(3 * skeleton.bones.length * times.length);
  const v = new Vector3();
  const fkThree = time(() => {
    let o = 0;
    for (const t of times) {
      mixer.setTime(t);
      root.updateMatrixWorld(true);
      for (const b of skeleton.bones) {
        b.getWorldPosition(v);
        out[o++] = v.x;
        out[o++] = v.y;
        out[o++] = v.z;
      }
    }
  });
  rows.push({ op: 'fk', ours: fkOurs, three: fkThree, samples: times.length, joints: clip.jointCount });

  // Skinning: the same procedural skin (about 10,000 vertices, 4 influence slots each) posed a frame at a
  // time over 60 frames of the clip — ours: Bvh's pose, Skin.pose and the vertices read out; three's: the
  // mixer, updateMatrixWorld and SkinnedMesh.getVertexPosition (applyBoneTransform) per vertex.
  const skin = ours.Skin.around(clip.parents(), clip.restPositions(), { rings: 20, sides: 17, capRings: 0 });
  const frames = times.slice(0, 60);
  const skinFrame = (method) => () => {
    for (const t of frames) {
      skin.pose(method, clip.worldRotations(t, 'slerp'), clip.worldPositions(t, 'slerp'), null);
      skin.positions();
    }
  };
  const lbsOurs = time(skinFrame('linear')) / frames.length;
  const dqsOurs = time(skinFrame('dual-quaternion')) / frames.length;
  const { skeleton: sk2, clip: anim2 } = new BVHLoader().parse(text);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(skin.positions(), 3));
  const inf = skin.influences();
  geometry.setAttribute('skinIndex', new Uint16BufferAttribute(Uint16Array.from(inf.joints), 4));
  geometry.setAttribute('skinWeight', new Float32BufferAttribute(inf.weights, 4));
  const mesh = new SkinnedMesh(geometry);
  mesh.add(sk2.bones[0]);
  mesh.bind(sk2);
  const mixer2 = new AnimationMixer(sk2.bones[0]);
  mixer2.clipAction(anim2).play();
  const skinned = new Float32Array(3 * skin.vertexCount);
  const lbsThree = time(() => {
    for (const t of frames) {
      mixer2.setTime(t);
      mesh.updateMatrixWorld(true);
      for (let i = 0; i < skin.vertexCount; i++) {
        mesh.getVertexPosition(i, v);
        skinned[3 * i] = v.x;
        skinned[3 * i + 1] = v.y;
        skinned[3 * i + 2] = v.z;
      }
    }
  }) / frames.length;
  rows.push({ op: 'skin', ours: lbsOurs, dual: dqsOurs, three: lbsThree, vertices: skin.vertexCount });
  skin.free();

  // IK: an 8-joint chain (7 bones of 1), 50 reachable targets from a seeded generator, from the same bent start.
  const r = rng(5);
  const targets = Array.from({ length: 50 }, () => {
    let p;
    do p = [r() * 12 - 6, r() * 12 - 6, r() * 12 - 6]; while (Math.hypot(...p) > 6.5 || Math.hypot(...p) < 1);
    return p;
  });
  const parents = [-1, 0, 1, 2, 3, 4, 5, 6];
  const offsets = [0, 0, 0, ...Array.from({ length: 7 }, () => [0, 1, 0]).flat()];
  const bend = [Math.cos(0.1), 0, 0, Math.sin(0.1)];
  const ik = [];
  for (const method of ['ccd', 'fabrik', 'jacobian-transpose', 'dls']) {
    let iterations = 0;
    let reached = 0;
    const ms = time(() => {
      iterations = 0;
      reached = 0;
      for (const t of targets) {
        const s = new ours.Skeleton(parents, offsets);
        for (let j = 0; j < 7; j++) s.setLocalRotation(j, bend);
        const rep = s.solveIk(method, 7, t, { maxIterations: 1000, tolerance: 1e-4, damping: 0.1 });
        iterations += rep.iterations;
        if (rep.reached) reached++;
        s.free();
      }
    }, 3, 1);
    ik.push({ method, meanIterations: iterations / targets.length, reached, targets: targets.length, msPerSolve: ms / targets.length });
  }
  return { rows, ik, joints: JOINTS, frames: FRAMES, textBytes: text.length };
}

run().then(
  (r) => {
    window.__results = r;
    document.getElementById('out').textContent = JSON.stringify(r, null, 2);
    document.body.dataset.ready = 'true';
  },
  (e) => {
    window.__results = { error: String(e?.stack ?? e) };
    document.getElementById('out').textContent = String(e?.stack ?? e);
    document.body.dataset.ready = 'true';
  },
);
