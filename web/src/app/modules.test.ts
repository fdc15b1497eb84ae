// The four wasm builds export what app/runtime.ts expects of them: the render modules every page loads leave
// out the classes of bodies (their weight is those demos' alone) and the batch paths (no page calls them),
// the bodies module has those classes and nothing of the math API, and the math-only module has everything.

import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';

function exportsOf(file: string): Set<string> {
  const dts = readFileSync(new URL(`../wasm/${file}`, import.meta.url), 'utf8');
  return new Set([...dts.matchAll(/^export (?:function (\w+)\(|class (\w+) |enum (\w+) )/gm)].map((m) => (m[1] ?? m[2] ?? m[3])!));
}

const BODIES = ['Skeleton', 'Bvh', 'RigidBody', 'PlanarArm', 'MassSpring', 'ParticleSystem', 'Fluid', 'Flock', 'Sky', 'Skin', 'Retarget'];
const BATCH = ['slerpBatch', 'nlerpBatch', 'quatMulBatch', 'quatToMat3Batch', 'QuatBuffer'];
const math = exportsOf('math/anim_math.d.ts');
const bodies = exportsOf('bodies/anim_bodies.d.ts');

test('the render modules leave out the classes of bodies and the batch paths, and have the rest of the math API', () => {
  for (const file of ['webgpu/anim_render_webgpu.d.ts', 'webgl/anim_render_webgl.d.ts']) {
    const render = exportsOf(file);
    expect(BODIES.filter((n) => render.has(n)), file).toEqual([]);
    expect(BATCH.filter((n) => render.has(n)), file).toEqual([]);
    expect([...math].filter((n) => !BODIES.includes(n) && !BATCH.includes(n) && !render.has(n)), file).toEqual([]);
    expect(render.has('CanvasRenderer'), file).toBe(true);
  }
});

test('the bodies module has Skeleton, Bvh, RigidBody, PlanarArm, MassSpring, the particle systems and the Sky, the panic report, and none of the math API', () => {
  expect(BODIES.filter((n) => !bodies.has(n))).toEqual([]);
  expect(bodies.has('lastPanic')).toBe(true);
  expect([...bodies].filter((n) => !BODIES.includes(n) && !['lastPanic', 'start', '__panicForTests', 'initSync'].includes(n))).toEqual([]);
});

test('the math-only module has the classes of bodies and the batch paths too (course authors import it alone)', () => {
  expect(BODIES.filter((n) => !math.has(n))).toEqual([]);
  expect(BATCH.filter((n) => !math.has(n))).toEqual([]);
  expect(math.size).toBeGreaterThan(60);
});

/** Whether a build links Rust's float printers (their panic locations name `core/src/num/flt2dec`). */
function formatsFloats(file: string): boolean {
  return readFileSync(new URL(`../wasm/${file}`, import.meta.url)).includes('num/flt2dec/');
}

test('the WebGPU render module has no Rust float formatting (messages print numbers through JavaScript)', () => {
  // The control: the bodies module writes BVH files, so it has the printers, and the check can see them.
  expect(formatsFloats('bodies/anim_bodies_bg.wasm')).toBe(true);
  expect(formatsFloats('webgpu/anim_render_webgpu_bg.wasm')).toBe(false);
});
