// The four wasm builds export what app/runtime.ts expects of them: the render modules every page loads leave
// out the articulated-body classes (their weight is the kinematics and mocap demos' alone), the articulated
// module has those classes and nothing of the math API, and the math-only module has everything.

import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';

function exportsOf(file: string): Set<string> {
  const dts = readFileSync(new URL(`../wasm/${file}`, import.meta.url), 'utf8');
  return new Set([...dts.matchAll(/^export (?:function (\w+)\(|class (\w+) |enum (\w+) )/gm)].map((m) => (m[1] ?? m[2] ?? m[3])!));
}

const ARTICULATED = ['Skeleton', 'Bvh'];
const math = exportsOf('math/anim_math.d.ts');
const articulated = exportsOf('articulated/anim_articulated.d.ts');

test('the render modules leave out Skeleton and Bvh and have the rest of the math API', () => {
  for (const file of ['webgpu/anim_render_webgpu.d.ts', 'webgl/anim_render_webgl.d.ts']) {
    const render = exportsOf(file);
    expect(ARTICULATED.filter((n) => render.has(n)), file).toEqual([]);
    expect([...math].filter((n) => !ARTICULATED.includes(n) && !render.has(n)), file).toEqual([]);
    expect(render.has('CanvasRenderer'), file).toBe(true);
  }
});

test('the articulated module has Skeleton and Bvh, the panic report, and none of the math API', () => {
  expect(ARTICULATED.filter((n) => !articulated.has(n))).toEqual([]);
  expect(articulated.has('lastPanic')).toBe(true);
  expect([...articulated].filter((n) => !ARTICULATED.includes(n) && !['lastPanic', 'start', '__panicForTests', 'initSync'].includes(n))).toEqual([]);
});

test('the math-only module has the articulated classes too (course authors import it alone)', () => {
  expect(ARTICULATED.filter((n) => !math.has(n))).toEqual([]);
  expect(math.size).toBeGreaterThan(60);
});
