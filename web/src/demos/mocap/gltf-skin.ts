// A recording with its procedural skin as a skinned glTF 2.0 binary (.glb): a node per joint (its rest offset
// as translation), the mesh in the bind pose with JOINTS_0 / WEIGHTS_0, the skin's inverse bind matrices, and an
// animation sampled at every frame — each joint's local rotation, the position channels' nodes' translation —
// LINEAR (glTF's slerp for rotations, ours between frames too) or STEP. Every number from the math API; this
// file only lays them out as the specification's accessors. No DOM here.

import type { BodiesApi } from '../../app/runtime';

type Bvh = ReturnType<BodiesApi['Bvh']['parse']>;
type Skin = ReturnType<BodiesApi['Skin']['around']>;

const FLOAT = 5126;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;

export type SkinSampling = 'LINEAR' | 'STEP';

/** Component-wise min and max of `xs` taken `n` at a time (glTF requires them of POSITION and of the times). */
function bounds(xs: ArrayLike<number>, n: number): { min: number[]; max: number[] } {
  const min = Array.from({ length: n }, () => Infinity);
  const max = Array.from({ length: n }, () => -Infinity);
  for (let i = 0; i < xs.length; i++) {
    const k = i % n;
    min[k] = Math.min(min[k]!, xs[i]!);
    max[k] = Math.max(max[k]!, xs[i]!);
  }
  return { min, max };
}

/** The clip `bvh` with `skin` (made around its rest pose) as a `.glb`, its animation sampled at every frame. */
export function exportSkinnedGlb(bvh: Bvh, skin: Skin, sampling: SkinSampling = 'LINEAR'): Uint8Array<ArrayBuffer> {
  const n = bvh.jointCount;
  const parents = bvh.parents();
  const names = bvh.jointNames();
  const offsets = bvh.offsets();
  const times = Array.from({ length: Math.max(1, bvh.frameCount) }, (_, k) => k * bvh.frameTime);
  const local = bvh.sampleLocal(times, sampling === 'STEP' ? 'step' : 'slerp');
  const bind = skin.bindPose();
  const { joints, weights } = skin.influences();
  const tris = skin.triangles();
  const channels = bvh.channels();
  // The parts of the binary chunk, each a bufferView (4-byte aligned: every part is 4-byte elements).
  const parts: { bytes: Uint8Array; target?: number }[] = [];
  const accessors: Record<string, unknown>[] = [];
  const add = (data: ArrayBufferView, acc: Record<string, unknown>, target?: number): number => {
    parts.push({ bytes: new Uint8Array(data.buffer, data.byteOffset, data.byteLength), ...(target ? { target } : {}) });
    accessors.push({ bufferView: parts.length - 1, ...acc });
    return accessors.length - 1;
  };
  const vertices = bind.positions.length / 3;
  const position = add(bind.positions, { componentType: FLOAT, count: vertices, type: 'VEC3', ...bounds(bind.positions, 3) }, ARRAY_BUFFER);
  const normal = add(bind.normals, { componentType: FLOAT, count: vertices, type: 'VEC3' }, ARRAY_BUFFER);
  const joint = add(Uint16Array.from(joints), { componentType: UNSIGNED_SHORT, count: vertices, type: 'VEC4' }, ARRAY_BUFFER);
  const weight = add(weights, { componentType: FLOAT, count: vertices, type: 'VEC4' }, ARRAY_BUFFER);
  const index = add(Uint32Array.from(tris), { componentType: UNSIGNED_INT, count: tris.length, type: 'SCALAR' }, ELEMENT_ARRAY_BUFFER);
  const ibm = add(skin.inverseBindMatrices(), { componentType: FLOAT, count: n, type: 'MAT4' });
  const input = add(Float32Array.from(times), { componentType: FLOAT, count: times.length, type: 'SCALAR', ...bounds(times, 1) });
  const samplers: Record<string, unknown>[] = [];
  const animChannels: Record<string, unknown>[] = [];
  for (let j = 0; j < n; j++) {
    // glTF writes a quaternion x, y, z, w: ours, reordered.
    const q = new Float32Array(4 * times.length);
    for (let k = 0; k < times.length; k++) {
      const at = 4 * (k * n + j);
      q.set([local.rotations[at + 1]!, local.rotations[at + 2]!, local.rotations[at + 3]!, local.rotations[at]!], 4 * k);
    }
    samplers.push({ input, output: add(q, { componentType: FLOAT, count: times.length, type: 'VEC4' }), interpolation: sampling });
    animChannels.push({ sampler: samplers.length - 1, target: { node: j, path: 'rotation' } });
    if (/position/.test(channels[j] ?? '')) {
      const t = new Float32Array(3 * times.length);
      for (let k = 0; k < times.length; k++) t.set(local.translations.subarray(3 * (k * n + j), 3 * (k * n + j) + 3), 3 * k);
      samplers.push({ input, output: add(t, { componentType: FLOAT, count: times.length, type: 'VEC3' }), interpolation: sampling });
      animChannels.push({ sampler: samplers.length - 1, target: { node: j, path: 'translation' } });
    }
  }
  const nodes: Record<string, unknown>[] = Array.from({ length: n }, (_, j) => {
    const children = Array.from({ length: n }, (_, c) => c).filter((c) => parents[c] === j);
    return { name: names[j] === 'End Site' ? `${names[parents[j]!] ?? 'joint'}_end` : names[j], translation: Array.from(offsets.subarray(3 * j, 3 * j + 3)), ...(children.length ? { children } : {}) };
  });
  const roots = Array.from({ length: n }, (_, j) => j).filter((j) => parents[j]! < 0);
  nodes.push({ name: 'skin', mesh: 0, skin: 0 });
  let offset = 0;
  const bufferViews = parts.map((p) => {
    const v = { buffer: 0, byteOffset: offset, byteLength: p.bytes.byteLength, ...(p.target ? { target: p.target } : {}) };
    offset += p.bytes.byteLength;
    return v;
  });
  const doc = {
    asset: { version: '2.0', generator: 'Animation Basics Playground (mocap demo)' },
    scene: 0,
    scenes: [{ nodes: [...roots, n] }],
    nodes,
    meshes: [{ name: 'skin', primitives: [{ attributes: { POSITION: position, NORMAL: normal, JOINTS_0: joint, WEIGHTS_0: weight }, indices: index, mode: 4 }] }],
    skins: [{ joints: Array.from({ length: n }, (_, j) => j), inverseBindMatrices: ibm, skeleton: roots[0] }],
    animations: [{ name: 'recording', samplers, channels: animChannels }],
    accessors,
    bufferViews,
    buffers: [{ byteLength: offset }],
  };
  // The container: header, the JSON chunk padded with spaces, the binary chunk (4-byte aligned already).
  const json = new TextEncoder().encode(JSON.stringify(doc));
  const jsonLength = (json.length + 3) & ~3;
  const total = 12 + 8 + jsonLength + 8 + offset;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, 0x46546c67, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, 0x4e4f534a, true);
  out.set(json, 20);
  out.fill(0x20, 20 + json.length, 20 + jsonLength);
  view.setUint32(20 + jsonLength, offset, true);
  view.setUint32(24 + jsonLength, 0x004e4942, true);
  let at = 28 + jsonLength;
  for (const p of parts) {
    out.set(p.bytes, at);
    at += p.bytes.byteLength;
  }
  return out;
}
