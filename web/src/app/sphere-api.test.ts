// The unit 3-sphere through the JS API (anim-core's `sphere`): stereographic projection against its closed
// form v/(1 + w) from −1, the round trip from any pole, slide 18's circle of 1 and i as the x axis with the
// α = 1/3 point at tan 15°, the slices' images, and errors that name their argument.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function thrown(f: () => unknown): Error & { argument: string; code: string } {
  try {
    f();
  } catch (e) {
    return e as Error & { argument: string; code: string };
  }
  throw new Error('expected an error');
}

/** A seeded unit quaternion (xorshift), independent of the module. */
function rng(seed: number): () => number[] {
  let s = seed >>> 0 || 1;
  const next = () => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return s / 2 ** 32 - 0.5; };
  return () => { const q = [next(), next(), next(), next()]; const n = Math.hypot(...q); return q.map((c) => c / n); };
}

test('from −1 the image is [x, y, z] / (1 + w); 1 is the origin and i, j, k the unit axes', () => {
  const random = rng(7);
  for (let i = 0; i < 500; i++) {
    const q = random();
    if (q[0]! < -0.9) continue;
    const x = m.stereographic(q)!;
    for (let k = 0; k < 3; k++) expect(x[k]).toBeCloseTo(q[k + 1]! / (1 + q[0]!), 10);
  }
  expect(Array.from(m.stereographic([1, 0, 0, 0])!)).toEqual([0, 0, 0]);
  expect(Array.from(m.stereographic([0, 0, 1, 0])!)).toEqual([0, 1, 0]);
  expect(m.stereographic([-1, 0, 0, 0])).toBeUndefined();
});

test('the inverse brings every image back, from any pole; the pole\u2019s antipode is the origin', () => {
  const random = rng(11);
  for (let i = 0; i < 200; i++) {
    const [pole, q] = [random(), random()];
    if (Math.hypot(...q.map((c, k) => c - pole[k]!)) < 0.1) continue;
    const back = m.stereographicInverse(m.stereographic(q, pole)!, pole);
    for (let k = 0; k < 4; k++) expect(back[k]).toBeCloseTo(q[k]!, 11);
    const origin = m.stereographic(pole.map((c) => -c), pole)!;
    expect(Math.hypot(...origin)).toBeLessThan(1e-12);
  }
});

test('slide 18: the great circle of 1 and i is the x axis from −1, and slerp(1, i, 1/3) lands at tan 15°', () => {
  const circle = m.greatCircle([1, 0, 0, 0], [0, 1, 0, 0], 24);
  expect(circle.length).toBe(4 * 24);
  for (let k = 0; k < 24; k++) {
    const x = m.stereographic(circle.subarray(4 * k, 4 * k + 4));
    if (x) expect(Math.abs(x[1]!) + Math.abs(x[2]!)).toBeLessThan(1e-15);
  }
  const third = m.stereographic(m.slerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3))!;
  expect(third[0]).toBeCloseTo(Math.tan(Math.PI / 12), 15);
});

test('the slices: i, j, k on the unit sphere, 1, i, j on the plane z = 0; from another pole, a sphere', () => {
  const pure = m.sphereSlice([1, 0, 0, 0]);
  expect(pure.kind).toBe('sphere');
  if (pure.kind === 'sphere') {
    expect(Math.hypot(...pure.center)).toBeLessThan(1e-15);
    expect(pure.radius).toBeCloseTo(1, 15);
  }
  const flat = m.sphereSlice([0, 0, 0, 1]);
  expect(flat.kind).toBe('plane');
  if (flat.kind === 'plane') expect(Math.abs(flat.normal[2]!)).toBeCloseTo(1, 15);
  // From the pole (cos 60°, sin 60° i), the slice of 1, i, j (through that pole) stays a plane, the slice of
  // i, j, k becomes the sphere of centre m_v / m_w and radius √(1 + |c|²).
  const pole = [Math.cos(Math.PI / 3), Math.sin(Math.PI / 3), 0, 0];
  expect(m.sphereSlice([0, 0, 0, 1], pole).kind).toBe('plane');
  const tilted = m.sphereSlice([1, 0, 0, 0], pole);
  expect(tilted.kind).toBe('sphere');
  if (tilted.kind === 'sphere') expect(tilted.radius ** 2).toBeCloseTo(1 + tilted.center.reduce((a, c) => a + c * c, 0), 12);
});

test('central projection: any point of ℝ⁴ to [x, y, z] / (1 + w) from −1, lerp’s chord onto a straight line', () => {
  const x = [0.5, 0.2, -0.4, 0.6];
  const img = m.centralProjection(x)!;
  [0.2, -0.4, 0.6].forEach((v, i) => { expect(img[i]).toBeCloseTo(v / 1.5, 15); });
  expect(m.centralProjection([-1, 0, 0, 0])).toBeUndefined();
  // On the sphere it is the stereographic projection, from any pole.
  const random = rng(19);
  for (let k = 0; k < 100; k++) {
    const [q, pole] = [random(), random()];
    const [a, b] = [m.centralProjection(q, pole), m.stereographic(q, pole)];
    if (!a || !b || Math.hypot(...b) > 1e6) continue;
    for (let c = 0; c < 3; c++) expect(Math.abs(a[c]! - b[c]!)).toBeLessThan(1e-9 * (1 + Math.hypot(...b)));
  }
  // Slide 18's chord from 1 to i lies on the x axis, lerp(1/3) at 1/5.
  const third = m.centralProjection(m.lerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3))!;
  expect(Array.from(third)).toEqual([expect.closeTo(0.2, 15), 0, 0]);
});

test('segments: a path through the pole is cut at the radius, one far from it kept whole', () => {
  const circle = m.greatCircle([1, 0, 0, 0], [0, 1, 0, 0], 360);
  const closed = new Float64Array([...circle, ...circle.subarray(0, 4)]);
  const cut = m.stereographicSegments(closed, null, 2);
  // tan(θ/2) ≤ 2 keeps |θ| ≤ 2·atan 2 of the 360 samples: one run of segments, on the x axis.
  const kept = Math.floor((360 * 2 * Math.atan(2)) / Math.PI);
  expect(Math.abs(cut.length / 6 - kept)).toBeLessThanOrEqual(2);
  for (let k = 0; k < cut.length; k += 3) {
    expect(Math.abs(cut[k]!)).toBeLessThanOrEqual(2);
    expect([cut[k + 1], cut[k + 2]]).toEqual([0, 0]);
  }
  // From −j the same circle misses the pole: it becomes the unit circle of the yz plane (1 at −y, i at z).
  const whole = m.stereographicSegments(closed, [0, 0, -1, 0]);
  expect(whole.length).toBe(6 * 360);
  for (let k = 0; k < whole.length; k += 3) {
    expect(Math.hypot(whole[k]!, whole[k + 1]!, whole[k + 2]!)).toBeCloseTo(1, 12);
    expect(Math.abs(whole[k]!)).toBeLessThan(1e-15);
  }
  expect(Array.from(whole.subarray(0, 3))).toEqual([0, expect.closeTo(-1, 15), 0]);
});

test('bad input: an Error naming the argument', () => {
  expect(thrown(() => m.stereographicSegments([1, 0, 0], null)).argument).toBe('points');
  expect(thrown(() => m.stereographicSegments([1, 0, 0, 0, 0, 1, 0, 0], null, 0)).argument).toBe('radius');
  expect(thrown(() => m.centralProjection([1, 0, 0, 0], [0, 0, 0, 0])).argument).toBe('pole');
  expect(thrown(() => m.stereographic([0, 0, 0, 0])).argument).toBe('q');
  expect(thrown(() => m.stereographic([1, 0, 0, 0], [0, 0, 0])).argument).toBe('pole');
  expect(thrown(() => m.stereographicInverse([1, Number.NaN, 0])).argument).toBe('x[1]');
  const same = thrown(() => m.greatCircle([1, 0, 0, 0], [-2, 0, 0, 0], 8));
  expect([same.argument, same.code]).toEqual(['b', 'no-great-circle']);
  expect(thrown(() => m.greatCircle([1, 0, 0, 0], [0, 1, 0, 0], 2)).argument).toBe('samples');
  expect(thrown(() => m.sphereSlice([0, 0, 0, 0])).argument).toBe('n');
});
