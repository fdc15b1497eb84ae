// The keyframe demo's state: keys for position and orientation, the interpolation modes, and their JSON
// form (export and import, with clear errors for bad input).

export type PositionMode = 'linear' | 'hermite' | 'catmull-rom' | 'ease-in-out';
export type OrientationMode = 'slerp' | 'squad' | 'euler';

export interface Key {
  time: number;
  position: [number, number, number];
  /** Yaw, pitch, roll in degrees. */
  ypr: [number, number, number];
  /** Velocity at the key (units per second), used by Hermite. */
  tangent: [number, number, number];
}

export interface Animation {
  keys: Key[];
  position: PositionMode;
  orientation: OrientationMode;
  duration: number;
}

export const POSITION_MODES: PositionMode[] = ['linear', 'hermite', 'catmull-rom', 'ease-in-out'];
export const ORIENTATION_MODES: OrientationMode[] = ['slerp', 'squad', 'euler'];

export const DEFAULT_ANIMATION: Animation = {
  duration: 6,
  position: 'catmull-rom',
  orientation: 'squad',
  keys: [
    { time: 0, position: [-3, 0, 0], ypr: [90, 0, 0], tangent: [2, 0, 0] },
    { time: 2, position: [0, 1, -2], ypr: [30, -30, 40], tangent: [1, 0, -1] },
    { time: 4, position: [3, 0.5, 0], ypr: [-60, 20, -30], tangent: [0, 0, 2] },
    { time: 6, position: [0, 0, 2.5], ypr: [-170, 0, 0], tangent: [-2, 0, 0] },
  ],
};

/** Keys sorted by time (the track needs strictly increasing times). */
export function sortKeys(keys: Key[]): Key[] {
  return [...keys].sort((a, b) => a.time - b.time);
}

/** Whether the key times are strictly increasing (moving a key onto another's time is refused). */
export function timesDistinct(keys: Key[]): boolean {
  return sortKeys(keys).every((k, i, a) => i === 0 || k.time > a[i - 1]!.time);
}

/** The exported form, its fields always in one order (so that equal animations give equal text). */
export function exportable(a: Animation): object {
  return {
    format: 'animation-basics-keyframes', version: 1, duration: a.duration, position: a.position, orientation: a.orientation,
    keys: a.keys.map((k) => ({ time: k.time, position: k.position, ypr: k.ypr, tangent: k.tangent })),
  };
}

/** The JSON a student exports (and imports back with [`fromJson`]). */
export function toJson(a: Animation): string {
  return JSON.stringify(exportable(a), null, 2);
}

/**
 * An import error: the English `message`, and a `code` with `params` for the page's own language
 * (app/errors.ts has the Polish texts).
 */
function importError(code: string, message: string, params: Record<string, string | number> = {}): Error {
  return Object.assign(new Error(message), { code, params });
}

const triple = (v: unknown, what: string): [number, number, number] => {
  if (!Array.isArray(v) || v.length !== 3 || !v.every((x) => typeof x === 'number' && Number.isFinite(x))) {
    throw importError('json-triple', `${what} must be an array of 3 finite numbers`, { what });
  }
  return [v[0], v[1], v[2]];
};

/**
 * The longest JSON text the import reads: 1,000,000 characters. The largest animation it accepts (100
 * keys, every number at full precision, indented) is about 40 kB; a longer text is refused before
 * `JSON.parse` is called, so a pasted 100 MB file costs one length check, not a frozen tab.
 */
export const MAX_JSON_CHARS = 1_000_000;

/**
 * Throws the `json-file-too-large` error for a file of more than [`MAX_JSON_CHARS`] bytes (a UTF-8 file
 * has at least as many bytes as characters, so no file this size could be read), checked before reading.
 */
export function checkFileSize(bytes: number): void {
  if (bytes > MAX_JSON_CHARS) {
    throw importError('json-file-too-large', `the file has ${bytes} bytes, more than ${MAX_JSON_CHARS}`, { length: bytes, max: MAX_JSON_CHARS });
  }
}

/** Parses exported JSON; throws an Error saying what is wrong (the current animation stays as it was). */
export function fromJson(text: string): Animation {
  if (text.length > MAX_JSON_CHARS) {
    throw importError('json-too-large', `the text has ${text.length} characters, more than ${MAX_JSON_CHARS}`, { length: text.length, max: MAX_JSON_CHARS });
  }
  let d: unknown;
  try {
    d = JSON.parse(text);
  } catch (e) {
    throw importError('json-syntax', `not JSON: ${(e as Error).message}`);
  }
  if (typeof d !== 'object' || d === null) throw importError('json-not-object', 'expected an object');
  const o = d as Record<string, unknown>;
  if (o.format !== 'animation-basics-keyframes') throw importError('json-format', 'format must be "animation-basics-keyframes"');
  if (!POSITION_MODES.includes(o.position as PositionMode)) throw importError('json-choice', `position must be one of ${POSITION_MODES.join(', ')}`, { what: 'position', values: POSITION_MODES.join(', ') });
  if (!ORIENTATION_MODES.includes(o.orientation as OrientationMode)) throw importError('json-choice', `orientation must be one of ${ORIENTATION_MODES.join(', ')}`, { what: 'orientation', values: ORIENTATION_MODES.join(', ') });
  if (typeof o.duration !== 'number' || !(o.duration > 0 && o.duration <= 600)) throw importError('json-duration', 'duration must be a number in (0, 600]');
  if (!Array.isArray(o.keys) || o.keys.length < 1 || o.keys.length > 100) throw importError('json-keys', 'keys must be an array of 1 to 100 keys');
  const keys = o.keys.map((k: unknown, i: number) => {
    if (typeof k !== 'object' || k === null) throw importError('json-key-object', `keys[${i}] must be an object`, { what: `keys[${i}]` });
    const r = k as Record<string, unknown>;
    if (typeof r.time !== 'number' || !Number.isFinite(r.time)) throw importError('json-key-time', `keys[${i}].time must be a finite number`, { what: `keys[${i}].time` });
    return { time: r.time, position: triple(r.position, `keys[${i}].position`), ypr: triple(r.ypr, `keys[${i}].ypr`), tangent: triple(r.tangent, `keys[${i}].tangent`) };
  });
  if (!timesDistinct(keys)) throw importError('json-times-distinct', 'key times must all differ');
  return { keys: sortKeys(keys), position: o.position as PositionMode, orientation: o.orientation as OrientationMode, duration: o.duration };
}

/** Where time `t` falls among the keys (sorted by time), as anim-core's tracks locate it. */
export type Segment =
  | { kind: 'before' | 'after'; key: number }
  | { kind: 'between'; i: number; u: number; dt: number };

/**
 * The segment `i` with `t_i ≤ t < t_{i+1}`, its length `dt` and the local parameter
 * `u = (t − t_i)/(t_{i+1} − t_i)`; at or before the first key (or with one key) `before`, at or after the
 * last `after`: the track holds that key's value there.
 */
export function segmentAt(keys: readonly Key[], t: number): Segment {
  const n = keys.length;
  if (n === 1 || t <= keys[0]!.time) return { kind: 'before', key: 0 };
  if (t >= keys[n - 1]!.time) return { kind: 'after', key: n - 1 };
  let i = 0;
  while (keys[i + 1]!.time <= t) i++;
  const dt = keys[i + 1]!.time - keys[i]!.time;
  return { kind: 'between', i, u: (t - keys[i]!.time) / dt, dt };
}
