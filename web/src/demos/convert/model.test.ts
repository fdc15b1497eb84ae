// The converter's model against the libraries it names: every snippet is evaluated as code with three.js and
// gl-matrix in scope and must be the same rotation to 1e-12, in all 24 Euler settings; Unity's (not in the
// project) against its documented convention written out here — Quaternion.Euler = q_y·q_x·q_z in a
// left-handed frame, ours with x mirrored; every shown value and snippet read back gives the same rotation.

import { readFileSync } from 'node:fs';
import * as glMatrix from 'gl-matrix';
import * as THREE from 'three';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import type { MathApi } from '../../app/runtime';
import { setNumberLanguage, fmtList } from '../../ui/numbers';
import { ReadError, convert, readRotation, readValue, snippets } from './model';
import { ORDERS, type ConvertState, type Format } from './state';

beforeAll(async () => {
  // gl-matrix's own default is Float32Array, which would round its answers to 1e-7.
  glMatrix.glMatrix.setMatrixArrayType(Array);
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const api = m as unknown as MathApi;

/** 1 − |⟨p, q⟩|: 0 for one rotation (q and −q alike). */
const apart = (p: ArrayLike<number>, q: ArrayLike<number>) => 1 - Math.abs(p[0]! * q[0]! + p[1]! * q[1]! + p[2]! * q[2]! + p[3]! * q[3]!);

function rng(seed: number): () => number[] {
  let s = seed >>> 0 || 1;
  const next = () => { s ^= s << 13; s >>>= 0; s ^= s >>> 17; s ^= s << 5; s >>>= 0; return s / 2 ** 32 - 0.5; };
  return () => { const q = [next(), next(), next(), next()]; const n = Math.hypot(...q); return q.map((c) => c / n); };
}

/** A snippet evaluated as the code it is, with the library in scope (gl-matrix on plain arrays: full precision). */
function evaluate(text: string): number[] {
  // glTF's is a JSON member, not code.
  if (text.startsWith('"rotation"')) { const [x, y, z, w] = (JSON.parse(`{${text}}`) as { rotation: number[] }).rotation; return [w!, x!, y!, z!]; }
  const v = new Function('THREE', 'quat', `return ${text}`)(THREE, glMatrix.quat) as THREE.Quaternion | THREE.Euler | number[];
  if (v instanceof THREE.Quaternion) return [v.w, v.x, v.y, v.z];
  if (v instanceof THREE.Euler) { const q = new THREE.Quaternion().setFromEuler(v); return [q.w, q.x, q.y, q.z]; }
  return [v[3]!, v[0]!, v[1]!, v[2]!];
}

test('reads what other tools write: lists, calls, labels, decimal commas, fractions and √', () => {
  const cases: [string, number, number[]][] = [
    ['0.5, -0.5, 0.5, 0.5', 4, [0.5, -0.5, 0.5, 0.5]],
    ['0,5; −0,5; 0,5; 0,5', 4, [0.5, -0.5, 0.5, 0.5]],
    ['[0,5; 0,25]', 2, [0.5, 0.25]],
    ['0,5, 0,25', 2, [0.5, 0.25]],
    ['new THREE.Quaternion(0.1, 0.2, 0.3, 0.9)', 4, [0.1, 0.2, 0.3, 0.9]],
    ['"rotation": [0, 0.6, 0, 0.8]', 4, [0, 0.6, 0, 0.8]],
    ['new Quaternion(0.1f, -0.2f, 0.3f, 0.9f)', 4, [0.1, -0.2, 0.3, 0.9]],
    ['Quaternion.Euler(30f, 20f, 10f)', 3, [30, 20, 10]],
    ['{ x: 1, y: 2, z: 3 }', 3, [1, 2, 3]],
    ['√2/2, 0, √2 / 2, 0', 4, [Math.SQRT1_2, 0, Math.SQRT1_2, 0]],
    ['1/2 -1/2 1/2 1/2', 4, [0.5, -0.5, 0.5, 0.5]],
    ['1 0 0\n0 1 0\n0 0 1', 9, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['1 0 0; 0 1 0; 0 0 1', 9, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ["quat.fromEuler(quat.create(), 10, 20.5, 30, 'yxz')", 3, [10, 20.5, 30]],
    ['(1e-3, 2.5E2, -4)', 3, [0.001, 250, -4]],
  ];
  for (const [text, count, want] of cases) {
    const got = readValue(text, count).numbers;
    expect(got.length, text).toBe(count);
    got.forEach((v, i) => { expect(v, text).toBeCloseTo(want[i]!, 14); });
  }
  expect(readValue("new THREE.Euler(1, 2, 3, 'YXZ')", 3).quoted).toContain('YXZ');
  const wrong = (() => { try { readValue('1, 2, 3', 4); } catch (e) { return e; } return null; })();
  expect(wrong).toBeInstanceOf(ReadError);
  expect((wrong as ReadError).code).toBe('count');
  expect(() => readValue('one, two', 2)).toThrow(ReadError);
});

test('three.js and gl-matrix: every snippet, run as code, is the same rotation to 1e-12, in all 24 Euler settings', () => {
  const next = rng(41);
  for (const order of ORDERS) {
    for (const kind of ['intrinsic', 'extrinsic'] as const) {
      for (let i = 0; i < 1000 / 24 + 1; i++) {
        const q = next();
        const c = convert(api, q, { order, kind });
        for (const { id, text } of snippets(c)) {
          if (id.startsWith('unity')) continue;
          expect(apart(evaluate(text), q), `${id} ${order} ${kind}: ${text}`).toBeLessThan(1e-12);
        }
      }
    }
  }
});

test('the shown Euler triple and its other triple are the chosen order’s, checked by three.js where it has the order', () => {
  const next = rng(43);
  for (const order of ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'XZY', 'YZX'] as const) {
    for (let i = 0; i < 100; i++) {
      const q = next();
      const c = convert(api, q, { order, kind: 'intrinsic' });
      for (const abc of [c.euler.angles, c.euler.other]) {
        const xyz = [0, 1, 2].map((k) => abc[order.indexOf('XYZ'[k]!)]!);
        const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(xyz[0], xyz[1], xyz[2], order));
        expect(apart([t.w, t.x, t.y, t.z], q)).toBeLessThan(1e-12);
      }
    }
  }
});

/** Unity's documented Quaternion.Euler(x, y, z): z about z, then x about x, then y about y, fixed axes: q_y·q_x·q_z. */
function unityEuler(x: number, y: number, z: number): number[] {
  const axis = (k: number, deg: number) => { const h = (deg * Math.PI) / 360; const q = [Math.cos(h), 0, 0, 0]; q[k + 1] = Math.sin(h); return q; };
  const mul = (a: number[], b: number[]) => [
    a[0]! * b[0]! - a[1]! * b[1]! - a[2]! * b[2]! - a[3]! * b[3]!, a[0]! * b[1]! + a[1]! * b[0]! + a[2]! * b[3]! - a[3]! * b[2]!,
    a[0]! * b[2]! - a[1]! * b[3]! + a[2]! * b[0]! + a[3]! * b[1]!, a[0]! * b[3]! + a[1]! * b[2]! - a[2]! * b[1]! + a[3]! * b[0]!,
  ];
  return mul(mul(axis(1, y), axis(0, x)), axis(2, z));
}
/** R(q)·v, the standard formula (Unity's `q * v` is the same in its own coordinates). */
function rotate(q: number[], v: number[]): number[] {
  const three = new THREE.Vector3(v[0], v[1], v[2]).applyQuaternion(new THREE.Quaternion(q[1], q[2], q[3], q[0]));
  return [three.x, three.y, three.z];
}

test('Unity: its quaternion and Euler snippets, by its documented convention, turn every vector as ours does with x mirrored', () => {
  const next = rng(47);
  for (let i = 0; i < 1000; i++) {
    const q = next();
    const c = convert(api, q, { order: 'YXZ', kind: 'intrinsic' });
    const [ux, uy, uz, uw] = Array.from(c.unity.q);
    const fromEuler = unityEuler(...c.unity.euler);
    expect(apart(fromEuler, [uw!, ux!, uy!, uz!])).toBeLessThan(1e-12);
    const v = [next()[0]!, next()[1]!, next()[2]!];
    const ours = rotate(q, v);
    // In Unity's frame the vector is (−x, y, z); Unity's rotation of it, mirrored back, is ours.
    const there = rotate([uw!, ux!, uy!, uz!], [-v[0]!, v[1]!, v[2]!]);
    [-there[0]!, there[1]!, there[2]!].forEach((x, k) => { expect(Math.abs(x - ours[k]!)).toBeLessThan(1e-12); });
  }
  // Documented examples: Unity's Quaternion.Euler(0, 90, 0) turns forward (z) to right (x); for us that is
  // the nose turned to our −x (the right wing), a yaw of −90°.
  const right = convert(api, m.yprToQuat(-Math.PI / 2, 0, 0), { order: 'YXZ', kind: 'intrinsic' });
  expect(right.unity.euler.map((d) => Math.round(d * 1e9) / 1e9)).toEqual([0, 90, 0]);
});

test('every value shown, and every snippet, read back in its notation is the same rotation (in Polish and English)', () => {
  const next = rng(53);
  for (const lang of ['pl', 'en'] as const) {
    setNumberLanguage(lang);
    for (let i = 0; i < 50; i++) {
      const q = next();
      const settings = { order: ORDERS[i % 12]!, kind: i % 2 ? 'extrinsic' : 'intrinsic' } as const;
      const c = convert(api, q, settings);
      const back = (from: Format, text: string, unit: 'deg' | 'rad' = 'rad', tol = 1e-10) => {
        const s: ConvertState = { from, text, unit, ...settings };
        expect(apart(readRotation(api, s).q, q), `${from}: ${text}`).toBeLessThan(tol);
      };
      // Shown with 6 decimals: the same rotation to about 1e-11 in 1 − |⟨p, q⟩|.
      back('wxyz', fmtList(c.q, 12));
      back('wxyz', fmtList(c.minus, 12));
      back('xyzw', fmtList([c.q[1]!, c.q[2]!, c.q[3]!, c.q[0]!], 12));
      back('axis-angle', fmtList([...c.axis, c.angle], 12));
      back('rotvec', fmtList(c.rotvec, 12));
      back('matrix', fmtList(c.matrix, 12));
      back('euler', fmtList(c.euler.angles, 12));
      back('euler', fmtList(c.euler.other, 12));
      back('ypr', fmtList(c.ypr.angles, 12));
      back('ypr', fmtList(c.ypr.other, 12));
      back('aviation', fmtList(c.aviation, 12));
      const as: Record<string, Format> = { gltf: 'xyzw', 'three-quat': 'xyzw', 'three-euler': 'three-euler', 'gl-matrix': 'xyzw', 'gl-matrix-euler': 'gl-matrix-euler', 'unity-quat': 'unity-quat', 'unity-euler': 'unity-euler' };
      for (const { id, text } of snippets(c)) back(as[id]!, text, 'rad', id.startsWith('unity') ? 1e-13 * 1e6 : 1e-12);
    }
  }
  setNumberLanguage('en');
});

test('a matrix that is not a rotation is replaced by the nearest one, and says so; a zero quaternion is an Error', () => {
  const r = readRotation(api, { from: 'matrix', text: '2 0 0; 0 1 0; 0 0 1', unit: 'deg', order: 'XYZ', kind: 'intrinsic' });
  expect(r.note?.kind).toBe('nearest');
  expect(apart(r.q, [1, 0, 0, 0])).toBeLessThan(1e-12);
  const n = readRotation(api, { from: 'wxyz', text: '2 0 0 0', unit: 'deg', order: 'XYZ', kind: 'intrinsic' });
  expect(n.note).toEqual({ kind: 'normalised', norm: 2 });
  expect(() => readRotation(api, { from: 'wxyz', text: '0 0 0 0', unit: 'deg', order: 'XYZ', kind: 'intrinsic' })).toThrow();
});

test('gimbal lock is flagged with the other triple: the lecture’s pitch 90°, ZXZ at β = 0', () => {
  const lock = convert(api, m.yprToQuat(0.7, Math.PI / 2, 0.4), { order: 'ZXZ', kind: 'intrinsic' });
  expect(lock.ypr.lock).toBeLessThan(1e-9);
  const ident = convert(api, [1, 0, 0, 0], { order: 'ZXZ', kind: 'intrinsic' });
  expect(ident.euler.lock).toBeLessThan(1e-12);
  expect(apart(m.eulerToQuat('ZXZ', true, ident.euler.other[0]!, ident.euler.other[1]!, ident.euler.other[2]!), [1, 0, 0, 0])).toBeLessThan(1e-12);
});
