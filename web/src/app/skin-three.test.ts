// Our linear blend skinning against three.js's (an independent implementation: SkinnedMesh.getVertexPosition,
// which blends bone.matrixWorld · boneInverse per vertex): the same procedural skin on the bundled walk, its
// bones driven by three's BVHLoader and AnimationMixer, ours by Bvh and Skin.pose, at 20 times across the clip.
// Every vertex agrees to 1e-5 of the figure's size (both sides skin in f32).

import { readFileSync } from 'node:fs';
import { AnimationMixer, BufferGeometry, Float32BufferAttribute, SkinnedMesh, Uint16BufferAttribute, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import WALK from '../demos/mocap/walk.bvh?raw';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('linear blend skinning of the walk agrees with three.js’s SkinnedMesh at 20 times, every vertex', () => {
  const bvh = m.Bvh.parse(WALK);
  const skin = m.Skin.around(bvh.parents(), bvh.restPositions(), {});
  const { skeleton, clip } = new BVHLoader().parse(WALK);
  // The same joints in the same order (end sites included).
  expect(skeleton.bones.length).toBe(bvh.jointCount);
  const names = bvh.jointNames();
  skeleton.bones.forEach((b, i) => { if (names[i] !== 'End Site') expect(b.name).toBe(names[i]); });

  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(skin.positions(), 3));
  const { joints, weights } = skin.influences();
  geometry.setAttribute('skinIndex', new Uint16BufferAttribute(Uint16Array.from(joints), 4));
  geometry.setAttribute('skinWeight', new Float32BufferAttribute(weights, 4));
  const mesh = new SkinnedMesh(geometry);
  const root = skeleton.bones[0]!;
  mesh.add(root);
  mesh.bind(skeleton);
  const mixer = new AnimationMixer(root);
  mixer.clipAction(clip).play();

  const rest = bvh.restPositions();
  let size = 0;
  for (let i = 1; i < rest.length; i += 3) size = Math.max(size, Math.abs(rest[i]! - rest[1]!));
  const v = new Vector3();
  let worst = 0;
  for (let k = 0; k < 20; k++) {
    // Between frames as well as on them (three interpolates quaternions by slerp, as our "slerp").
    const t = ((k + 0.37) / 20) * bvh.duration;
    mixer.setTime(t);
    mesh.updateMatrixWorld(true);
    skin.pose('linear', bvh.worldRotations(t, 'slerp'), bvh.worldPositions(t, 'slerp'), null);
    const ours = skin.positions();
    for (let i = 0; i < skin.vertexCount; i++) {
      mesh.getVertexPosition(i, v);
      worst = Math.max(worst, Math.abs(v.x - ours[3 * i]!), Math.abs(v.y - ours[3 * i + 1]!), Math.abs(v.z - ours[3 * i + 2]!));
    }
  }
  expect(size).toBeGreaterThan(0);
  expect(worst / size, `worst ${worst} of a figure ${size} tall`).toBeLessThan(1e-5);
  skin.free();
  bvh.free();
});
