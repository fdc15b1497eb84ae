// project / unproject against a perspective matrix written out by hand, and the inverse against the identity.

import { expect, test } from 'vitest';
import { invert4, project, unproject } from './project';

/** A camera at (0, 0, 5) looking down −z, fov 90°, aspect 2, near 1, far 100 (wgpu depth 0..1), column-major. */
function camera(): number[] {
  const f = 1; // 1 / tan(45°)
  const [n, fa] = [1, 100];
  const proj = [f / 2, 0, 0, 0, 0, f, 0, 0, 0, 0, fa / (n - fa), -1, 0, 0, (n * fa) / (n - fa), 0];
  const view = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1];
  const out = new Array<number>(16).fill(0);
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) for (let k = 0; k < 4; k++) out[4 * c + r]! += proj[4 * k + r]! * view[4 * c + k]!;
  return out;
}

test('the origin lands in the middle; a point up and right lands up and right', () => {
  const vp = camera();
  const o = project(vp, [0, 0, 0], 200, 100);
  expect(o.x).toBeCloseTo(100, 12);
  expect(o.y).toBeCloseTo(50, 12);
  // At distance 5 with fov 90° the half-height is 5: y = 2.5 is a quarter of the height above the middle.
  const p = project(vp, [5, 2.5, 0], 200, 100);
  expect(p.x).toBeCloseTo(150, 10);
  expect(p.y).toBeCloseTo(25, 10);
});

test('unproject undoes project at the same depth', () => {
  const vp = camera();
  for (const pt of [[0.3, -1.2, 0.7], [4, 2, -3], [-2, 0.5, 2]]) {
    const s = project(vp, pt, 640, 480);
    const back = unproject(vp, s.x, s.y, s.z, 640, 480)!;
    back.forEach((v, i) => {
      expect(v).toBeCloseTo(pt[i]!, 9);
    });
  }
});

test('invert4 gives the identity and refuses a singular matrix', () => {
  const vp = camera();
  const inv = invert4(vp)!;
  for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
    let v = 0;
    for (let k = 0; k < 4; k++) v += vp[4 * k + r]! * inv[4 * c + k]!;
    expect(v).toBeCloseTo(c === r ? 1 : 0, 12);
  }
  expect(invert4(new Array(16).fill(0))).toBe(null);
});
