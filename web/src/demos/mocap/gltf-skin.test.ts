// The skinned .glb export read by an independent implementation: three.js's GLTFLoader builds the scene, its
// AnimationMixer plays the file's animation, its SkinnedMesh skins the vertices (linear blend,
// getVertexPosition); at 20 times across the clip every vertex agrees with ours (Skin.pose of the recording)
// to 1e-5 of the figure's size — with LINEAR samplers against our slerp between frames, and with STEP against our
// stepped frames (held, not interpolated).

import { readFileSync } from 'node:fs';
import { AnimationMixer, type Object3D, type SkinnedMesh, Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { SKIN_OPTIONS } from '../skin-view';
import { exportSkinnedGlb, type SkinSampling } from './gltf-skin';
import WALK from './walk.bvh?raw';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function load(glb: Uint8Array): Promise<{ scene: Object3D; animations: import('three').AnimationClip[] }> {
  const bytes = glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(bytes as ArrayBuffer, '', (g) => resolve(g), reject));
}

for (const sampling of ['LINEAR', 'STEP'] as SkinSampling[]) {
  test(`the skinned .glb (${sampling}) skins as three.js skins it: every vertex, 20 times`, async () => {
    const bvh = m.Bvh.parse(WALK);
    const skin = m.Skin.around(bvh.parents(), bvh.restPositions(), SKIN_OPTIONS);
    const gltf = await load(exportSkinnedGlb(bvh as never, skin as never, sampling));
    let mesh: SkinnedMesh | null = null;
    gltf.scene.traverse((o) => { if ((o as SkinnedMesh).isSkinnedMesh) mesh = o as SkinnedMesh; });
    expect(mesh).not.toBeNull();
    const sm = mesh as unknown as SkinnedMesh;
    expect(sm.geometry.attributes.position!.count).toBe(skin.vertexCount);
    expect(sm.skeleton.bones.length).toBe(bvh.jointCount);
    const mixer = new AnimationMixer(gltf.scene);
    mixer.clipAction(gltf.animations[0]!).play();
    const rest = bvh.restPositions();
    let size = 0;
    for (let i = 1; i < rest.length; i += 3) size = Math.max(size, Math.abs(rest[i]! - rest[1]!));
    const v = new Vector3();
    let worst = 0, moved = 0;
    const interp = sampling === 'STEP' ? 'step' : 'slerp';
    for (let k = 0; k < 20; k++) {
      // Between frames (STEP holds the earlier one there).
      const t = ((k + 0.41) / 20) * (bvh.duration - bvh.frameTime);
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      skin.pose('linear', bvh.worldRotations(t, interp), bvh.worldPositions(t, interp), null);
      const ours = skin.positions();
      for (let i = 0; i < skin.vertexCount; i++) {
        sm.getVertexPosition(i, v);
        worst = Math.max(worst, Math.abs(v.x - ours[3 * i]!), Math.abs(v.y - ours[3 * i + 1]!), Math.abs(v.z - ours[3 * i + 2]!));
      }
      moved = Math.max(moved, Math.abs(ours[1]! - skin.bindPose().positions[1]!));
    }
    expect(moved, 'the figure moved').toBeGreaterThan(10);
    expect(worst / size, `worst ${worst} of a figure ${size} tall`).toBeLessThan(1e-5);
    skin.free();
    bvh.free();
  });
}

test('the .glb is well formed: its header, the JSON chunk and the binary chunk', () => {
  const bvh = m.Bvh.parse(WALK);
  const skin = m.Skin.around(bvh.parents(), bvh.restPositions(), SKIN_OPTIONS);
  const glb = exportSkinnedGlb(bvh as never, skin as never);
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  expect(view.getUint32(0, true)).toBe(0x46546c67);
  expect(view.getUint32(8, true)).toBe(glb.byteLength);
  const jsonLength = view.getUint32(12, true);
  expect(jsonLength % 4).toBe(0);
  const doc = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  expect(doc.skins[0].joints.length).toBe(bvh.jointCount);
  expect(doc.accessors[doc.skins[0].inverseBindMatrices].type).toBe('MAT4');
  expect(view.getUint32(20 + jsonLength, true)).toBe(doc.buffers[0].byteLength);
  skin.free();
  bvh.free();
});
