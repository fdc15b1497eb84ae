// glTF 2.0 export and import of the keyframe animation: one node (the airplane, as boxes) with a
// `translation` and a `rotation` channel. Samplers: positions `LINEAR` for the linear mode and `CUBICSPLINE`
// for the Hermite modes (the spec's cubic spline is slide 5's Hermite curve with the tangents scaled by the
// key interval, `(t_{k+1} − t_k)·v`: Hermite, Catmull-Rom and ease in/out are written with the velocity each
// key has in that mode); rotations `LINEAR`, which the spec defines as slerp (squad and Euler interpolation
// have no glTF form: they are written as slerp between the same keys, and the page says so); or both
// `STEP` (each key held until the next). Import reads such a file (`.gltf` with embedded buffers, or
// `.glb`) back, validating every accessor it uses. Numbers come from the math API; no DOM here.

import type { MathApi } from '../../app/runtime';
import type { Animation, Key } from './model';
import { DEG } from '../../app/units';

export type GltfSampling = 'as-played' | 'step';

const FLOAT = 5126;
const ARRAY_BUFFER = 34962;

/** An import error with a code for the page's language (app/errors.ts). */
function gltfError(code: string, message: string, params: Record<string, string | number> = {}): Error {
  return Object.assign(new Error(message), { code, params });
}

/** The airplane as boxes (nose +z, top +y, left wing +x, as the playground draws it): triangles, flat normals, colours. */
export function airplaneBoxes(): { positions: number[]; normals: number[]; colors: number[] } {
  const positions: number[] = [];
  const normals: number[] = [];
  const colors: number[] = [];
  const box = (lo: number[], hi: number[], c: number[]) => {
    const faces: [number, number, number[]][] = [[0, 1, [1, 0, 0]], [0, -1, [-1, 0, 0]], [1, 1, [0, 1, 0]], [1, -1, [0, -1, 0]], [2, 1, [0, 0, 1]], [2, -1, [0, 0, -1]]];
    for (const [axis, sign, n] of faces) {
      const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
      const corner = (a: number, b: number) => {
        const p = [0, 0, 0];
        p[axis] = sign > 0 ? hi[axis]! : lo[axis]!;
        p[u] = a ? hi[u]! : lo[u]!;
        p[v] = b ? hi[v]! : lo[v]!;
        return p;
      };
      // Counter-clockwise seen from outside: (u, v) is right-handed about +axis, so flip for −axis.
      const quad = sign > 0 ? [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)] : [corner(0, 0), corner(0, 1), corner(1, 1), corner(1, 0)];
      for (const i of [0, 1, 2, 0, 2, 3]) {
        positions.push(...quad[i]!);
        normals.push(...n);
        colors.push(...c);
      }
    }
  };
  box([-0.13, -0.13, -1], [0.13, 0.13, 0.8], [0.78, 0.8, 0.84]);
  box([-0.08, -0.08, 0.8], [0.08, 0.08, 1.2], [0.95, 0.45, 0.03]);
  box([-0.09, 0.13, 0.25], [0.09, 0.24, 0.62], [0.1, 0.14, 0.2]);
  box([-1.05, -0.03, -0.22], [1.05, 0.03, 0.28], [0.55, 0.6, 0.68]);
  box([1.05, -0.045, -0.22], [1.2, 0.045, 0.28], [0.85, 0.08, 0.06]);
  box([-1.2, -0.045, -0.22], [-1.05, 0.045, 0.28], [0.1, 0.62, 0.1]);
  box([-0.45, -0.025, -1], [0.45, 0.025, -0.72], [0.55, 0.6, 0.68]);
  box([-0.025, 0.13, -1], [0.025, 0.62, -0.66], [0.95, 0.8, 0.1]);
  return { positions, normals, colors };
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/** The animation as a glTF 2.0 document (JSON with its buffer embedded as a data URI). */
export function exportGltf(m: MathApi, a: Animation, sampling: GltfSampling = 'as-played'): object {
  const keys = [...a.keys].sort((x, y) => x.time - y.time);
  const times = keys.map((k) => k.time);
  const values = keys.flatMap((k) => k.position);
  const tangents = keys.flatMap((k) => k.tangent);
  const cubic = sampling === 'as-played' && a.position !== 'linear';
  const v = cubic ? Array.from(m.positionTrackTangents(times, values, tangents, a.position)) : [];
  // Each key's quaternion in glTF's order (x, y, z, w), in the hemisphere of the one before, so that
  // every reader's slerp (shortest arc or not) goes the way ours does.
  const quats: number[][] = [];
  for (const k of keys) {
    const q = Array.from(m.yprToQuat(k.ypr[0] * DEG, k.ypr[1] * DEG, k.ypr[2] * DEG));
    const prev = quats[quats.length - 1];
    const flip = prev && prev[3]! * q[0]! + prev[0]! * q[1]! + prev[1]! * q[2]! + prev[2]! * q[3]! < 0;
    quats.push(flip ? [-q[1]!, -q[2]!, -q[3]!, -q[0]!] : [q[1]!, q[2]!, q[3]!, q[0]!]);
  }
  // CUBICSPLINE output per key: in-tangent, value, out-tangent (units per second; the spec scales them by the interval).
  const translation = cubic ? keys.flatMap((k, i) => [...v.slice(3 * i, 3 * i + 3), ...k.position, ...v.slice(3 * i, 3 * i + 3)]) : values;
  const mesh = airplaneBoxes();
  const arrays = [mesh.positions, mesh.normals, mesh.colors, times, translation, quats.flat()];
  const bytes = new Float32Array(arrays.reduce((n, x) => n + x.length, 0));
  const views: { buffer: number; byteOffset: number; byteLength: number; target?: number }[] = [];
  let at = 0;
  arrays.forEach((x, i) => {
    bytes.set(x, at);
    views.push({ buffer: 0, byteOffset: 4 * at, byteLength: 4 * x.length, ...(i < 3 ? { target: ARRAY_BUFFER } : {}) });
    at += x.length;
  });
  const bounds = (xs: number[], n: number) => {
    const min = Array.from({ length: n }, (_, k) => Math.min(...xs.filter((_, i) => i % n === k)));
    const max = Array.from({ length: n }, (_, k) => Math.max(...xs.filter((_, i) => i % n === k)));
    return { min, max };
  };
  const count = mesh.positions.length / 3;
  const interpolation = sampling === 'step' ? 'STEP' : 'LINEAR';
  return {
    asset: { version: '2.0', generator: 'Animation Basics Playground (keyframes demo)' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ name: 'airplane', mesh: 0 }],
    meshes: [{ name: 'airplane', primitives: [{ attributes: { POSITION: 0, NORMAL: 1, COLOR_0: 2 }, mode: 4 }] }],
    animations: [{
      name: 'keyframes',
      samplers: [
        { input: 3, output: 4, interpolation: cubic ? 'CUBICSPLINE' : interpolation },
        { input: 3, output: 5, interpolation },
      ],
      channels: [
        { sampler: 0, target: { node: 0, path: 'translation' } },
        { sampler: 1, target: { node: 0, path: 'rotation' } },
      ],
    }],
    accessors: [
      { bufferView: 0, componentType: FLOAT, count, type: 'VEC3', ...bounds(mesh.positions, 3) },
      { bufferView: 1, componentType: FLOAT, count, type: 'VEC3' },
      { bufferView: 2, componentType: FLOAT, count, type: 'VEC3' },
      { bufferView: 3, componentType: FLOAT, count: times.length, type: 'SCALAR', min: [Math.min(...times)], max: [Math.max(...times)] },
      { bufferView: 4, componentType: FLOAT, count: translation.length / 3, type: 'VEC3' },
      { bufferView: 5, componentType: FLOAT, count: keys.length, type: 'VEC4' },
    ],
    bufferViews: views,
    buffers: [{ byteLength: bytes.byteLength, uri: `data:application/octet-stream;base64,${base64(new Uint8Array(bytes.buffer))}` }],
  };
}

/** What import found beyond the keys: notes for the page (a STEP sampler read as linear, other nodes ignored). */
export interface GltfImport {
  animation: Animation;
  notes: ('step-as-linear' | 'other-channels' | 'in-out-tangents')[];
}

type Json = Record<string, unknown>;
const isObj = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

/** The JSON part and the binary chunk of a `.glb`, or the text of a `.gltf`. */
function container(input: string | Uint8Array): { doc: Json; bin: Uint8Array | null } {
  let text: string;
  let bin: Uint8Array | null = null;
  if (typeof input !== 'string') {
    const dv = new DataView(input.buffer, input.byteOffset, input.byteLength);
    if (input.byteLength >= 12 && dv.getUint32(0, true) === 0x46546c67) {
      if (dv.getUint32(4, true) !== 2) throw gltfError('gltf-version', 'only glTF 2.0 is read');
      const total = Math.min(dv.getUint32(8, true), input.byteLength);
      let off = 12;
      let json: string | null = null;
      while (off + 8 <= total) {
        const len = dv.getUint32(off, true);
        const type = dv.getUint32(off + 4, true);
        if (off + 8 + len > total) throw gltfError('gltf-buffer', 'a .glb chunk runs past the end of the file');
        const chunk = input.subarray(off + 8, off + 8 + len);
        if (type === 0x4e4f534a) json = new TextDecoder().decode(chunk);
        else if (type === 0x004e4942) bin = chunk;
        off += 8 + len + ((4 - (len % 4)) % 4);
      }
      if (json === null) throw gltfError('gltf-syntax', 'the .glb has no JSON chunk');
      text = json;
    } else {
      text = new TextDecoder().decode(input);
    }
  } else {
    text = input;
  }
  let doc: unknown;
  try {
    doc = JSON.parse(text);
  } catch {
    throw gltfError('gltf-syntax', 'this is neither glTF JSON nor a .glb file');
  }
  if (!isObj(doc) || !isObj(doc.asset) || doc.asset.version !== '2.0') throw gltfError('gltf-version', 'only glTF 2.0 is read (asset.version must be "2.0")');
  return { doc, bin };
}

function decodeBase64(s: string): Uint8Array {
  let raw: string;
  try {
    raw = atob(s);
  } catch {
    throw gltfError('gltf-buffer', 'a buffer’s data URI is not valid base64');
  }
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}

/** The floats of accessor `index`, checked: FLOAT components, the expected type, inside its buffer view and buffer. */
function floats(doc: Json, buffers: Uint8Array[], index: unknown, type: string): { data: Float32Array; count: number } {
  const accessors = Array.isArray(doc.accessors) ? doc.accessors : [];
  const acc = typeof index === 'number' ? accessors[index] : undefined;
  const bad = (why: string) => gltfError('gltf-accessor', `accessor ${String(index)}: ${why}`, { index: String(index), why });
  if (!isObj(acc)) throw bad('missing');
  if (acc.componentType !== FLOAT) throw bad('not 32-bit floats');
  if (acc.type !== type) throw bad(`type ${String(acc.type)}, expected ${type}`);
  const count = acc.count;
  if (typeof count !== 'number' || !Number.isInteger(count) || count < 1 || count > 1_000_000) throw bad('a bad count');
  const width = { SCALAR: 1, VEC3: 3, VEC4: 4 }[type] ?? 1;
  const views = Array.isArray(doc.bufferViews) ? doc.bufferViews : [];
  const view = typeof acc.bufferView === 'number' ? views[acc.bufferView] : undefined;
  if (!isObj(view)) throw bad('no buffer view (sparse accessors are not read)');
  const buffer = typeof view.buffer === 'number' ? buffers[view.buffer] : undefined;
  if (!buffer) throw bad('its buffer is missing');
  const stride = typeof view.byteStride === 'number' ? view.byteStride : 4 * width;
  const start = (typeof view.byteOffset === 'number' ? view.byteOffset : 0) + (typeof acc.byteOffset === 'number' ? acc.byteOffset : 0);
  const end = start + stride * (count - 1) + 4 * width;
  const viewEnd = (typeof view.byteOffset === 'number' ? view.byteOffset : 0) + (typeof view.byteLength === 'number' ? view.byteLength : 0);
  if (start % 4 !== 0 || stride % 4 !== 0 || stride < 4 * width || end > viewEnd || viewEnd > buffer.byteLength) throw bad('outside its buffer');
  const dv = new DataView(buffer.buffer, buffer.byteOffset, buffer.byteLength);
  const data = new Float32Array(count * width);
  for (let i = 0; i < count; i++) for (let k = 0; k < width; k++) data[i * width + k] = dv.getFloat32(start + i * stride + 4 * k, true);
  if (!data.every(Number.isFinite)) throw bad('a value is not finite');
  return { data, count };
}

/** The largest glTF file the demo reads: 16 MB (an exported animation is about 15 kB). */
export const MAX_GLTF_BYTES = 16 * 1024 * 1024;

/** The most keys the keyframe demo holds. */
export const MAX_GLTF_KEYS = 100;

/** Reads an animation back from glTF (`.gltf` text or `.glb` bytes): the first animation's translation and rotation of one node. */
export function importGltf(m: MathApi, input: string | Uint8Array, duration: number): GltfImport {
  const { doc, bin } = container(input);
  const notes: GltfImport['notes'] = [];
  const buffers = (Array.isArray(doc.buffers) ? doc.buffers : []).map((b, i) => {
    if (!isObj(b)) throw gltfError('gltf-buffer', `buffer ${i} is not an object`);
    if (typeof b.uri !== 'string') {
      if (i === 0 && bin) return bin;
      throw gltfError('gltf-buffer', `buffer ${i} has no data`);
    }
    const match = /^data:[^;,]*;base64,(.*)$/s.exec(b.uri);
    if (!match) throw gltfError('gltf-external', 'the file refers to other files: export it with embedded buffers, or as .glb');
    return decodeBase64(match[1]!);
  });
  const anim = Array.isArray(doc.animations) ? doc.animations[0] : undefined;
  if (!isObj(anim) || !Array.isArray(anim.channels) || !Array.isArray(anim.samplers)) throw gltfError('gltf-no-animation', 'the file has no animation');
  const channels = anim.channels.filter(isObj);
  const node = channels.map((c) => (isObj(c.target) ? c.target.node : undefined)).find((n) => typeof n === 'number');
  const pick = (path: string) => channels.find((c) => isObj(c.target) && c.target.node === node && c.target.path === path);
  if (channels.some((c) => !isObj(c.target) || c.target.node !== node || !['translation', 'rotation'].includes(String(c.target.path)))) notes.push('other-channels');
  const samplers: unknown[] = anim.samplers;
  const sampler = (c: Json | undefined) => (c && typeof c.sampler === 'number' ? samplers[c.sampler] : undefined);
  const tS = sampler(pick('translation'));
  const rS = sampler(pick('rotation'));
  if (!isObj(tS) && !isObj(rS)) throw gltfError('gltf-no-animation', 'the animation moves no node’s translation or rotation');
  const read = (s: Json, type: 'VEC3' | 'VEC4') => {
    const interp = typeof s.interpolation === 'string' ? s.interpolation : 'LINEAR';
    if (!['LINEAR', 'STEP', 'CUBICSPLINE'].includes(interp)) throw gltfError('gltf-interpolation', `unknown interpolation ${interp}`, { what: interp });
    const input = floats(doc, buffers, s.input, 'SCALAR');
    const output = floats(doc, buffers, s.output, type);
    const per = interp === 'CUBICSPLINE' ? 3 : 1;
    if (output.count !== per * input.count) throw gltfError('gltf-accessor', `the output has ${output.count} values for ${input.count} times`, { index: String(s.output), why: 'count' });
    if (input.count > MAX_GLTF_KEYS) throw gltfError('gltf-keys', `more than ${MAX_GLTF_KEYS} keys`, { max: MAX_GLTF_KEYS });
    for (let i = 1; i < input.count; i++) if (!(input.data[i]! > input.data[i - 1]!)) throw gltfError('gltf-times', 'key times must increase');
    if (interp === 'STEP') notes.push('step-as-linear');
    return { interp, times: Array.from(input.data), values: output.data, width: type === 'VEC3' ? 3 : 4, per };
  };
  const tr = isObj(tS) ? read(tS, 'VEC3') : null;
  const ro = isObj(rS) ? read(rS, 'VEC4') : null;
  const times = tr?.times ?? ro!.times;
  if (tr && ro && (tr.times.length !== ro.times.length || tr.times.some((t, i) => Math.abs(t - ro.times[i]!) > 1e-6 * (1 + Math.abs(t))))) {
    throw gltfError('gltf-times', 'translation and rotation must have the same key times (the keyframe demo keys both at once)');
  }
  const pos = (i: number): [number, number, number] => {
    if (!tr) return [0, 0, 0];
    const o = 3 * (tr.per * i + (tr.per === 3 ? 1 : 0));
    return [tr.values[o]!, tr.values[o + 1]!, tr.values[o + 2]!];
  };
  const tangent = (i: number): [number, number, number] => {
    if (tr?.per !== 3) return [0, 0, 0];
    const inT = tr.values.subarray(9 * i, 9 * i + 3);
    const outT = tr.values.subarray(9 * i + 6, 9 * i + 9);
    if (inT.some((x, k) => Math.abs(x - outT[k]!) > 1e-6 * (1 + Math.abs(x)))) notes.push('in-out-tangents');
    return [outT[0]!, outT[1]!, outT[2]!];
  };
  const ypr = (i: number): [number, number, number] => {
    if (!ro) return [0, 0, 0];
    const o = 4 * (ro.per * i + (ro.per === 3 ? 1 : 0));
    const [x, y, z, w] = [ro.values[o]!, ro.values[o + 1]!, ro.values[o + 2]!, ro.values[o + 3]!];
    const a = m.quatToYpr([w, x, y, z]);
    return [Number((a[0]! / DEG).toFixed(6)), Number((a[1]! / DEG).toFixed(6)), Number((a[2]! / DEG).toFixed(6))];
  };
  const keys: Key[] = times.map((time, i) => ({ time, position: pos(i), ypr: ypr(i), tangent: tangent(i) }));
  const last = times[times.length - 1]!;
  const animation: Animation = {
    keys,
    position: tr?.interp === 'CUBICSPLINE' ? 'hermite' : 'linear',
    orientation: 'slerp',
    duration: Math.max(duration > 0 ? Math.min(600, duration) : 0, Math.min(600, Math.max(last, 1e-3))),
  };
  return { animation, notes: [...new Set(notes)] };
}
