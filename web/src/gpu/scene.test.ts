// The page's copy of the body record (scene.ts) is anim-render's `Body`: same size, offsets, kinds and
// axis colours as the render module reports them (loaded here under Node; nothing touches a GPU).

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as render from '../wasm/webgpu/anim_render_webgpu.js';
import { BODY_LAYOUT, Colors, Kind, SceneBuilder, poseBodies } from './scene';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/webgpu/anim_render_webgpu_bg.wasm', import.meta.url)) });
});

test('the record layout is the renderer\'s', () => {
  const l = render.bodyLayout();
  const fields = ['floats', 'lineVertexFloats', 'surfaceVertexFloats', 'particleFloats', 'poseFloats', 'lightingFloats', 'position', 'scale', 'rotation', 'tint', 'tintAmount', 'kind', 'opacity', 'axes', 'up'] as const;
  expect(Object.fromEntries(fields.map((f) => [f, l[f]]))).toEqual(BODY_LAYOUT);
  l.free();
});

test('the kinds are the renderer\'s', () => {
  expect(Kind).toEqual({
    airplane: render.BodyKind.Airplane, camera: render.BodyKind.Camera, ring: render.BodyKind.Ring,
    sphere: render.BodyKind.Sphere, arrow: render.BodyKind.Arrow, bone: render.BodyKind.Bone, brick: render.BodyKind.Brick,
  });
});

test('the axis colours are the renderer\'s', () => {
  const c = Array.from(render.axisColors());
  [Colors.x, Colors.y, Colors.z].forEach((rgb, k) => {
    rgb.forEach((v, i) => {
      expect(v).toBeCloseTo(c[3 * k + i]!, 6);
    });
  });
});

test('SceneBuilder writes each field where the renderer reads it', () => {
  const { bodies } = new SceneBuilder()
    .body({ kind: 'ring', position: [1, 2, 3], scale: 4, rotation: [5, 6, 7, 8], tint: [9, 10, 11], tintAmount: 0.5, opacity: 0.25, axes: 14, up: 15 })
    .build();
  const L = BODY_LAYOUT;
  expect(bodies.length).toBe(L.floats);
  expect(Array.from(bodies.subarray(L.position, L.position + 3))).toEqual([1, 2, 3]);
  expect(bodies[L.scale]).toBe(4);
  expect(Array.from(bodies.subarray(L.rotation, L.rotation + 4))).toEqual([5, 6, 7, 8]);
  expect(Array.from(bodies.subarray(L.tint, L.tint + 3))).toEqual([9, 10, 11]);
  expect([bodies[L.tintAmount], bodies[L.kind], bodies[L.opacity], bodies[L.axes], bodies[L.up]]).toEqual([0.5, Kind.ring, 0.25, 14, 15]);
});

test('a pose becomes the body SceneBuilder makes of the same position, rotation, kind and scale', () => {
  const poses = new Float32Array([1, 2, 3, 0.5, 0.5, 0.5, 0.5, -1, 0, 4, 1, 0, 0, 0]);
  const out = new Float32Array(2 * BODY_LAYOUT.floats).fill(99);
  expect(poseBodies(out, 0, poses, 'airplane', 0.25)).toBe(2);
  const want = new SceneBuilder()
    .body({ kind: 'airplane', position: [1, 2, 3], scale: 0.25, rotation: [0.5, 0.5, 0.5, 0.5] })
    .body({ kind: 'airplane', position: [-1, 0, 4], scale: 0.25, rotation: [1, 0, 0, 0] })
    .build().bodies;
  expect(Array.from(out)).toEqual(Array.from(want));
});
