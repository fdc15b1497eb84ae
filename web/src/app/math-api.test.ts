// The JS math API under Node, loaded from its wasm: the lecture's numbers and the shared vectors
// (tests/vectors/vectors.json, computed in plain Python), and every promised error.

import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';

const vectors = JSON.parse(readFileSync(new URL('../../../tests/vectors/vectors.json', import.meta.url), 'utf8'));
const DEG = Math.PI / 180;

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function close(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): void {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) {
    if (!(Math.abs((a[i] ?? NaN) - (b[i] ?? NaN)) <= tol)) {
      throw new Error(`component ${i}: expected ${Array.from(b)}, got ${Array.from(a)}`);
    }
  }
}

/** Same rotation: q ≡ −q. */
function sameRotation(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): void {
  const dot = Array.from(a).reduce((s, v, i) => s + v * (b[i] ?? 0), 0);
  close(dot < 0 ? Array.from(a, (v) => -v) : a, b, tol);
}

describe('the lecture through the JS API', () => {
  test('slide 5: Hermite table', () => {
    close(m.hermiteBasis(0), [1, 0, 0, 0], 0);
    close(m.hermiteBasis(1), [0, 0, 0, 1], 0);
    close(m.hermiteBasisDerivative(0), [0, 1, 0, 0], 0);
    close(m.hermiteBasisDerivative(1), [0, 0, 1, 0], 0);
    expect(m.hermite(0, 1, 1, 1, 0.5)).toBeCloseTo(0.5, 15);
    close(m.hermite([0, 0], [1, 0], [1, 0], [1, 2], 1) as Float64Array, [1, 2], 0);
  });

  test('slide 4: ease-in reaches p1 at u1 and stays', () => {
    expect(m.easeIn(0, 2, 5, 1, 3, 1)).toBe(0);
    expect(m.easeIn(0, 2, 5, 1, 3, 3)).toBeCloseTo(5, 14);
    expect(m.easeIn(0, 2, 5, 1, 3, 9)).toBeCloseTo(5, 14);
    expect(m.easeInVelocity(0, 2, 5, 1, 3, 1)).toBeCloseTo(2, 14);
    expect(m.easeInVelocity(0, 2, 5, 1, 3, 3)).toBeCloseTo(0, 14);
  });

  test('slide 5: Bézier through the Hermite form', () => {
    // At u = 1/2 a cubic Bézier is (p0 + 3p1 + 3p2 + p3)/8.
    close(m.bezierPoint([0, 0], [1, 2], [3, 3], [4, 0], 0.5) as Float64Array, [(0 + 3 + 9 + 4) / 8, (0 + 6 + 9 + 0) / 8], 1e-15);
  });

  test('slides 6 and 7: the camera filters', () => {
    close(m.followStep([0, 0, 0], [10, -4, 2], 0.25) as Float64Array, [2.5, -1, 0.5], 0);
    close(m.followStepPredictive([-1, 0, 0], [0, 0, 0], [10, -4, 2], 0.5) as Float64Array, [5.5, -2, 1], 0);
    expect(m.alphaFromTimeConstant(1, 1)).toBeCloseTo(1 - Math.exp(-1), 15);
  });

  test('slide 9: the average matrix, its determinant and its nearest rotation', () => {
    const s9 = vectors.slide9;
    close(m.yprToMat3(90 * DEG, 0, 0), s9.ry, 1e-15);
    close(m.yprToMat3(0, 0, 90 * DEG), s9.rz, 1e-15);
    const avg = s9.ry.map((v: number, i: number) => (v + s9.rz[i]) / 2);
    expect(m.mat3Determinant(avg)).toBeCloseTo(s9.determinant, 15);
    expect(m.isRotation(avg)).toBe(false);
    const { q } = m.nearestRotation(avg);
    sameRotation(q, m.slerpShortest(m.mat3ToQuat(s9.ry), m.mat3ToQuat(s9.rz), 0.5), 1e-12);
  });

  test('slide 12: wrap and the gimbal-lock example', () => {
    expect(m.lerpAngleNaive(170 * DEG, -170 * DEG, 0.5)).toBeCloseTo(0, 14);
    expect(m.lerpAngleShortest(170 * DEG, -170 * DEG, 0.5)).toBeCloseTo(Math.PI, 14);
    const g = vectors.slide12_gimbal;
    sameRotation(m.yprToQuat(90 * DEG, -90 * DEG, -90 * DEG), g.end, 1e-15);
    sameRotation(m.slerpShortest([1, 0, 0, 0], g.end, 0.5), g.slerp_mid, 1e-15);
    expect(m.isGimbalLocked(-90 * DEG)).toBe(true);
    const e = m.equivalentYpr(0.1, 0.2, 0.3);
    sameRotation(m.yprToQuat(e[0]!, e[1]!, e[2]!), m.yprToQuat(0.1, 0.2, 0.3), 1e-15);
  });

  test('slide 15: the exercises', () => {
    for (const e of vectors.slide15_exercises) {
      const a = vectors.named[e.a];
      const b = e.b ? vectors.named[e.b] : undefined;
      const got =
        e.op === 'add' ? m.quatAdd(a, b) : e.op === 'sub' ? m.quatSub(a, b) : e.op === 'mul' ? m.quatMul(a, b)
        : e.op === 'conj' ? m.quatConj(a) : e.op === 'inv' ? m.quatInv(a) : [m.quatNorm(a)];
      close(got, typeof e.expected === 'number' ? [e.expected] : e.expected, 1e-15);
    }
  });

  test('slides 13, 16, 17: axis-angle, rotation, matrix round trip with branch', () => {
    const q = m.quatFromAxisAngle([0, 0, 5], Math.PI / 2);
    close(m.quatRotate(q, [1, 0, 0]), [0, 1, 0], 1e-15);
    const aa = m.quatToAxisAngle(q);
    close(aa.axis, [0, 0, 1], 1e-15);
    expect(aa.angle).toBeCloseTo(Math.PI / 2, 15);
    const half = m.quatFromAxisAngle([1, 0, 0], Math.PI);
    const r = m.mat3ToQuatDetailed(m.quatToMat3(half));
    expect(r.branch).toBe('x');
    sameRotation(r.q, half, 1e-15);
    // The naive formula divides by q0 ≈ 6e-17 here: NaN or a wrong rotation.
    const naive = m.mat3ToQuatNaive(m.quatToMat3(half));
    const wrong = naive.some((c) => !Number.isFinite(c)) || m.rotationAngleBetween(naive, half) > 1e-3;
    expect(wrong).toBe(true);
  });

  test('slide 18: the α = 1/3 points of lerp and slerp from 1 to i', () => {
    close(m.slerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3), vectors.slide18.slerp_third, 1e-15);
    close(m.lerp([1, 0, 0, 0], [0, 1, 0, 0], 1 / 3), vectors.slide18.lerp_third, 2e-16);
  });

  test('1000 yaw/pitch/roll vectors and 1000 slerps computed in Python', () => {
    for (const v of vectors.ypr) {
      sameRotation(m.yprToQuat(v.ypr[0], v.ypr[1], v.ypr[2]), v.quat, 1e-15);
      close(m.yprToMat3(v.ypr[0], v.ypr[1], v.ypr[2]), v.mat, 1e-15);
      const back = m.mat3ToYpr(v.mat);
      sameRotation(m.yprToQuat(back[0]!, back[1]!, back[2]!), v.quat, 1e-13);
    }
    for (const v of vectors.slerp) close(m.slerp(v.a, v.b, v.t), v.slide_formula, 1e-12);
  });

  test('slerpBatch agrees with single slerpShortest calls', () => {
    const n = vectors.slerp.length;
    const a = new Float32Array(4 * n), b = new Float32Array(4 * n), t = new Float32Array(n), out = new Float32Array(4 * n);
    vectors.slerp.forEach((v: { a: number[]; b: number[]; t: number }, i: number) => {
      a.set(v.a, 4 * i);
      b.set(v.b, 4 * i);
      t[i] = v.t;
    });
    m.slerpBatch(a, b, t, out);
    for (let i = 0; i < n; i++) {
      const single = m.slerpShortest(a.subarray(4 * i, 4 * i + 4), b.subarray(4 * i, 4 * i + 4), t[i]!);
      close(out.subarray(4 * i, 4 * i + 4), single, 2e-6);
    }
    m.slerpBatch(a, b, 0.5, out);
    close(out.subarray(0, 4), m.slerpShortest(a.subarray(0, 4), b.subarray(0, 4), 0.5), 2e-6);
  });
});

/** What `f` threw, as the JS API's errors look (an Error with argument, code and params). */
function thrown(f: () => unknown): Error & { argument: string; code: string; params: Record<string, number | string> } {
  try {
    f();
  } catch (e) {
    return e as Error & { argument: string; code: string; params: Record<string, number | string> };
  }
  throw new Error('expected an error, none was thrown');
}

describe('what the demos compute, through the API', () => {
  test('slide 18: φ between 1 and i is 90°, their dot 0; the shortest end flips only for a negative dot', () => {
    expect(m.quatAngle4d([1, 0, 0, 0], [0, 1, 0, 0])).toBeCloseTo(Math.PI / 2, 15);
    expect(m.quatDot([1, 2, 3, 4], [5, 6, 7, 8])).toBe(70);
    close(m.shortestEnd([1, 0, 0, 0], [-0.6, 0.8, 0, 0]), [0.6, -0.8, 0, 0], 0);
    close(m.shortestEnd([1, 0, 0, 0], [0.6, 0.8, 0, 0]), [0.6, 0.8, 0, 0], 0);
  });

  test('slide 12: Euler interpolation and the gimbal rings', () => {
    close(m.lerpYpr([0, 0, 0], [90, -90, -90], 0.5), [45, -45, -45], 0);
    const r = m.gimbalRings(0, 0, 0);
    expect(r.length).toBe(12);
    // The yaw ring turns its z onto the world's y.
    close(m.quatRotate(r.subarray(0, 4), [0, 0, 1]), [0, 1, 0], 1e-15);
    close(r.subarray(8, 12), [1, 0, 0, 0], 0);
  });

  test('slide 9: the average of R_y(90°) and R_z(90°)', () => {
    const avg = m.mat3Average(m.yprToMat3(Math.PI / 2, 0, 0), m.yprToMat3(0, 0, Math.PI / 2));
    expect(m.mat3Determinant(avg)).toBeCloseTo(0.25, 15);
  });

  test('slides 6–7: target paths, lags and headings', () => {
    close(m.followTarget('circle', 0, 8), [3, 0, 0], 0);
    close(m.followTarget('drawn', 2, 4, [0, 0, 2, 0]), [1, 0, 0], 1e-15);
    const targets = [1, 0, 0, 2, 0, 0];
    const cams = m.followSimulate([0, 0, 0], targets, 0.5, false);
    close(m.followLagDistances(cams, targets), [0.5, 0.75], 1e-15);
    close(m.followHeading([0, 0, 0]), [1, 0, 0, 0], 0);
    close(m.quatRotate(m.followHeading([2, 0, 0]), [0, 0, 1]), [1, 0, 0], 1e-15);
  });
});

describe('bad input: an Error naming the argument, never a NaN or a panic', () => {
  const cases: [string, () => unknown, RegExp][] = [
    ['wrong length', () => m.quatMul([1, 0, 0], [1, 0, 0, 0]), /^a must have 4 numbers, got 3$/],
    ['non-finite number', () => m.slerp([1, 0, 0, 0], [NaN, 0, 0, 1], 0.5), /^b\[0\] must be a finite number/],
    ['infinite t', () => m.slerp([1, 0, 0, 0], [0, 1, 0, 0], Infinity), /^t must be a finite number/],
    ['not a number in an array', () => m.quatConj([1, '2', 0, 0] as unknown as number[]), /^q\[1\] must be a number, got string/],
    ['not an array', () => m.quatNorm(5 as unknown as number[]), /^q must be an array of numbers, got number/],
    ['zero quaternion inverse', () => m.quatInv([0, 0, 0, 0]), /^q must be a non-zero quaternion/],
    ['zero quaternion in slerp', () => m.slerpShortest([0, 0, 0, 0], [1, 0, 0, 0], 0.5), /^a must be a non-zero quaternion/],
    ['zero axis', () => m.quatFromAxisAngle([0, 0, 0], 1), /^axis: the vector has zero length/],
    ['matrix not a rotation', () => m.mat3ToQuat([0, -0.5, 0.5, 0.5, 0.5, 0, -0.5, 0, 0.5]), /^m: the matrix is not a rotation.*det = 0\.25/],
    ['matrix wrong length', () => m.mat3ToYpr([1, 0, 0, 0, 1, 0]), /^m must have 9 numbers, got 6$/],
    ['empty interval', () => m.easeIn(0, 1, 2, 3, 3, 3), /^u1: the interval \[3, 3\] is empty: u1 must be greater than u0/],
    ['mismatched shapes', () => m.hermite([0, 0], 1, [0, 0], [1, 1], 0.5), /^v0 must have the shape of x0/],
    ['alpha out of range', () => m.followStep(0, 1, 1.5), /^alpha must lie in \[0, 1\], got 1\.5$/],
    ['bad Euler axes', () => m.eulerToQuat('XXY', true, 0, 0, 0), /^axes must be three of X, Y, Z/],
    ['batch not a Float32Array', () => m.slerpBatch([1, 0, 0, 0] as unknown as Float32Array, new Float32Array(4), 0.5, new Float32Array(4)), /^a must be a Float32Array, got object/],
    ['batch lengths differ', () => m.slerpBatch(new Float32Array(8), new Float32Array(4), 0.5, new Float32Array(8)), /^b must have 8 floats like a, got 4$/],
    ['batch out too short', () => m.slerpBatch(new Float32Array(8), new Float32Array(8), 0.5, new Float32Array(4)), /^out must have 8 floats, got 4$/],
    ['batch t of wrong count', () => m.slerpBatch(new Float32Array(8), new Float32Array(8), new Float32Array(3), new Float32Array(8)), /^t must have 2 floats/],
    ['batch NaN', () => m.slerpBatch(new Float32Array([1, 0, 0, NaN]), new Float32Array(4), 0.5, new Float32Array(4)), /^a\[3\] must be a finite number/],
  ];
  for (const [name, f, message] of cases) {
    test(name, () => {
      const e = thrown(f);
      expect(e).toBeInstanceOf(Error);
      expect(e.message).toMatch(message);
      // Every error also carries what a page needs to say it in its own language.
      expect(typeof e.code).toBe('string');
      expect(typeof e.argument).toBe('string');
      expect(typeof e.params).toBe('object');
    });
  }

  const coded: [string, () => unknown, { argument: string; code: string; params?: Record<string, unknown> }][] = [
    ['wrong length', () => m.quatMul([1, 0, 0], [1, 0, 0, 0]), { argument: 'a', code: 'wrong-length', params: { expected: 4, actual: 3 } }],
    ['non-finite', () => m.slerp([1, 0, 0, 0], [NaN, 0, 0, 1], 0.5), { argument: 'b[0]', code: 'not-finite', params: { index: 0 } }],
    ['zero quaternion', () => m.quatInv([0, 0, 0, 0]), { argument: 'q', code: 'zero-quaternion' }],
    ['not a rotation', () => m.mat3ToQuat([0, -0.5, 0.5, 0.5, 0.5, 0, -0.5, 0, 0.5]), { argument: 'm', code: 'not-a-rotation', params: { determinant: 0.25 } }],
    ['empty interval', () => m.easeIn(0, 1, 2, 3, 3, 3), { argument: 'u1', code: 'empty-interval', params: { u0: 3, u1: 3 } }],
    ['alpha of simulate', () => m.followSimulate([0], [1], 1, false), { argument: 'alpha', code: 'out-of-range', params: { value: 1 } }],
    ['look along up', () => m.lookRotation([0, 1, 0], [0, 2, 0]), { argument: 'up', code: 'parallel-vectors' }],
    ['axes not a string', () => m.eulerToQuat(5 as unknown as string, true, 0, 0, 0), { argument: 'axes', code: 'bad-euler-axes' }],
    ['intrinsic not a boolean', () => m.eulerToQuat('YXZ', 'yes' as unknown as boolean, 0, 0, 0), { argument: 'intrinsic', code: 'not-a-boolean' }],
    ['mode not a string', () => m.sampleOrientationTrack([0, 1], [1, 0, 0, 0, 1, 0, 0, 0], 7 as unknown as 'slerp', [0.5]), { argument: 'mode', code: 'not-a-choice' }],
    ['unknown path', () => m.followTarget('square' as 'circle', 0, 8), { argument: 'path', code: 'not-a-choice' }],
    // Finite inputs whose exact result is beyond f64: refused, never returned as ±Infinity or NaN.
    ['product beyond f64', () => m.quatMul([1e200, 0, 0, 0], [1e200, 0, 0, 0]), { argument: 'a, b', code: 'overflow' }],
    ['u³ beyond f64', () => m.hermiteBasis(1e103), { argument: 'u', code: 'overflow' }],
    ['determinant beyond f64', () => m.mat3Determinant([1e103, 0, 0, 0, 1e103, 0, 0, 0, 1e103]), { argument: 'm', code: 'overflow' }],
    ['phase beyond f64', () => m.followTarget('circle', 1, 5e-324), { argument: 't, period', code: 'overflow' }],
    ['batch t outside [0, 1]', () => m.slerpBatch(new Float32Array([1, 0, 0, 0]), new Float32Array([0, 1, 0, 0]), 1.5, new Float32Array(4)), { argument: 't', code: 'out-of-range', params: { value: 1.5 } }],
    ['batch component beyond 2^60', () => m.quatMulBatch(new Float32Array([1, 0, 2e18, 0]), new Float32Array(4), new Float32Array(4)), { argument: 'a[2]', code: 'out-of-range', params: { index: 2 } }],
  ];
  for (const [name, f, want] of coded) {
    test(`code and parameters: ${name}`, () => {
      const e = thrown(f);
      expect(e.argument).toBe(want.argument);
      expect(e.code).toBe(want.code);
      for (const [k, v] of Object.entries(want.params ?? {})) expect(e.params[k]).toBeCloseTo(v as number, 12);
    });
  }

  test('the module still works after every error', () => {
    close(m.quatMul([0, 1, 0, 0], [0, 0, 1, 0]), [0, 0, 0, 1], 0);
    expect(m.lastPanic()).toBeUndefined();
  });
});
