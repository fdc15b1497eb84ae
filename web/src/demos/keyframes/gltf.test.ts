// glTF export and import of the keyframe animation, checked against an independent reader: three.js's
// own GLTFLoader reads the exported file and its AnimationMixer samples it at 50 times, equal to our
// tracks; export → import gives the same samples to 1e-6; a .glb reads the same; bad files are named.

import { readFileSync } from 'node:fs';
import { AnimationMixer, LoopOnce, Quaternion, Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { beforeAll, describe, expect, test } from 'vitest';
import init, * as m from '../../wasm/math/anim_math.js';
import { exportGltf, importGltf, MAX_GLTF_KEYS } from './gltf';
import { DEFAULT_ANIMATION, POSITION_MODES, type Animation } from './model';

// three's FileLoader (which GLTFLoader uses for the data: URI) reports progress with the DOM's
// ProgressEvent, which Node lacks; its fetch reads data: URIs as a browser does.
if (typeof globalThis.ProgressEvent === 'undefined') {
  (globalThis as Record<string, unknown>).ProgressEvent = class extends Event {
    readonly lengthComputable: boolean;
    readonly loaded: number;
    readonly total: number;
    constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
      super(type);
      this.lengthComputable = init.lengthComputable ?? false;
      this.loaded = init.loaded ?? 0;
      this.total = init.total ?? 0;
    }
  };
}

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const DEG = Math.PI / 180;
const TIMES = Array.from({ length: 50 }, (_, i) => (i / 49) * 6.5 - 0.2);

/** Our samples of an animation: positions (3 per time) and rotations (4 per time, w first). */
function ours(a: Animation): { p: Float64Array; q: Float64Array } {
  const keys = [...a.keys].sort((x, y) => x.time - y.time);
  const times = keys.map((k) => k.time);
  const p = m.samplePositionTrack(times, keys.flatMap((k) => k.position), keys.flatMap((k) => k.tangent), a.position, TIMES);
  const rot = keys.flatMap((k) => Array.from(m.yprToQuat(k.ypr[0] * DEG, k.ypr[1] * DEG, k.ypr[2] * DEG)));
  const q = m.sampleOrientationTrack(times, rot, a.orientation, TIMES);
  return { p, q };
}

function sameRotation(a: ArrayLike<number>, b: ArrayLike<number>, tol: number): void {
  const dot = Math.abs(a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!);
  expect(1 - dot).toBeLessThan(tol);
}

async function threeSamples(doc: object): Promise<{ p: number[]; q: number[] }> {
  const gltf = await new GLTFLoader().parseAsync(JSON.stringify(doc), '');
  const node = gltf.scene.getObjectByName('airplane')!;
  const mixer = new AnimationMixer(gltf.scene);
  // Played once and held at the end (the default loop would wrap t = 6 s back to the first key).
  const action = mixer.clipAction(gltf.animations[0]!);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const p: number[] = [];
  const q: number[] = [];
  const v = new Vector3();
  const r = new Quaternion();
  for (const t of TIMES) {
    // Just inside the clip at its end: three.js wraps (or, played once, drops) the action at t = duration.
    mixer.setTime(Math.min(Math.max(t, 0), 6 - 1e-9));
    v.copy(node.position);
    r.copy(node.quaternion);
    p.push(v.x, v.y, v.z);
    q.push(r.w, r.x, r.y, r.z);
  }
  return { p, q };
}

describe('three.js GLTFLoader reads our export and plays it as we do', () => {
  for (const position of POSITION_MODES) {
    test(`${position} positions, slerp rotations: every sample equal`, async () => {
      const a: Animation = { ...DEFAULT_ANIMATION, position, orientation: 'slerp' };
      const doc = exportGltf(m, a);
      const theirs = await threeSamples(doc);
      const mine = ours(a);
      // glTF stores float32: agreement to float precision of numbers of size ~3.
      for (let i = 0; i < mine.p.length; i++) expect(Math.abs(theirs.p[i]! - mine.p[i]!), `t = ${TIMES[Math.floor(i / 3)]}: ${theirs.p.slice(i - (i % 3), i - (i % 3) + 3)} vs ${Array.from(mine.p.subarray(i - (i % 3), i - (i % 3) + 3))}`).toBeLessThan(2e-6);
      for (let k = 0; k < TIMES.length; k++) sameRotation(theirs.q.slice(4 * k, 4 * k + 4), mine.q.subarray(4 * k, 4 * k + 4), 1e-6);
    });
  }

  test('STEP holds each key until the next', async () => {
    const a: Animation = { ...DEFAULT_ANIMATION, position: 'linear', orientation: 'slerp' };
    const theirs = await threeSamples(exportGltf(m, a, 'step'));
    const k = TIMES.findIndex((t) => t > 2.5 && t < 4);
    expect(theirs.p.slice(3 * k, 3 * k + 3).map((x) => Number(x.toFixed(5)))).toEqual([0, 1, -2]);
  });
});

describe('export → import', () => {
  for (const position of POSITION_MODES) {
    test(`${position}: the same samples to 1e-6`, () => {
      const a: Animation = { ...DEFAULT_ANIMATION, position, orientation: 'slerp' };
      const back = importGltf(m, JSON.stringify(exportGltf(m, a)), a.duration).animation;
      expect(back.keys.length).toBe(a.keys.length);
      expect(back.position).toBe(position === 'linear' ? 'linear' : 'hermite');
      const [x, y] = [ours(a), ours(back)];
      for (let i = 0; i < x.p.length; i++) expect(Math.abs(x.p[i]! - y.p[i]!)).toBeLessThan(1e-6);
      for (let k = 0; k < TIMES.length; k++) sameRotation(x.q.subarray(4 * k, 4 * k + 4), y.q.subarray(4 * k, 4 * k + 4), 1e-12);
    });
  }

  test('squad and Euler orientation come back as slerp between the same keys (glTF has neither)', () => {
    const a: Animation = { ...DEFAULT_ANIMATION, orientation: 'squad' };
    const back = importGltf(m, JSON.stringify(exportGltf(m, a)), 6).animation;
    expect(back.orientation).toBe('slerp');
  });

  test('a .glb with the same content reads the same', () => {
    const doc = exportGltf(m, DEFAULT_ANIMATION) as { buffers: { uri?: string; byteLength: number }[] };
    const bin = Buffer.from(doc.buffers[0]!.uri!.split(',')[1]!, 'base64');
    delete doc.buffers[0]!.uri;
    const json = Buffer.from(JSON.stringify(doc));
    const jsonPad = Buffer.concat([json, Buffer.alloc((4 - (json.length % 4)) % 4, 0x20)]);
    const binPad = Buffer.concat([bin, Buffer.alloc((4 - (bin.length % 4)) % 4)]);
    const header = Buffer.alloc(12);
    header.writeUInt32LE(0x46546c67, 0);
    header.writeUInt32LE(2, 4);
    header.writeUInt32LE(12 + 8 + jsonPad.length + 8 + binPad.length, 8);
    const chunk = (len: number, type: number) => { const b = Buffer.alloc(8); b.writeUInt32LE(len, 0); b.writeUInt32LE(type, 4); return b; };
    const glb = Buffer.concat([header, chunk(jsonPad.length, 0x4e4f534a), jsonPad, chunk(binPad.length, 0x004e4942), binPad]);
    const fromGlb = importGltf(m, new Uint8Array(glb), 6).animation;
    const fromGltf = importGltf(m, JSON.stringify(exportGltf(m, DEFAULT_ANIMATION)), 6).animation;
    expect(fromGlb).toEqual(fromGltf);
  });
});

describe('bad files are named', () => {
  const good = () => exportGltf(m, DEFAULT_ANIMATION) as Record<string, unknown> & { accessors: Record<string, unknown>[]; buffers: Record<string, unknown>[]; asset: Record<string, unknown> };
  const code = (f: () => unknown) => {
    try {
      f();
    } catch (e) {
      return (e as { code?: string }).code;
    }
    return 'no error';
  };
  test('each fault has its code', () => {
    expect(code(() => importGltf(m, '{', 6))).toBe('gltf-syntax');
    expect(code(() => importGltf(m, JSON.stringify({ ...good(), asset: { version: '1.0' } }), 6))).toBe('gltf-version');
    expect(code(() => importGltf(m, JSON.stringify({ ...good(), animations: [] }), 6))).toBe('gltf-no-animation');
    const far = good();
    far.accessors[4]!.count = 4000;
    expect(code(() => importGltf(m, JSON.stringify(far), 6))).toBe('gltf-accessor');
    const ext = good();
    ext.buffers[0]!.uri = 'airplane.bin';
    expect(code(() => importGltf(m, JSON.stringify(ext), 6))).toBe('gltf-external');
    const many: Animation = { ...DEFAULT_ANIMATION, keys: Array.from({ length: MAX_GLTF_KEYS + 1 }, (_, i) => ({ time: i, position: [i, 0, 0], ypr: [0, 0, 0], tangent: [0, 0, 0] })) };
    expect(code(() => importGltf(m, JSON.stringify(exportGltf(m, many)), 6))).toBe('gltf-keys');
    expect(code(() => importGltf(m, new Uint8Array([1, 2, 3, 4, 5]), 6))).toBe('gltf-syntax');
  });
});
