// The mocap demo's model: a clip opened from BVH text (the bundled walk, or a student's file), its size
// in the scene, and what the plots need: a joint's trail, and how far apart the slerp, Euler-channel and
// stepped poses of a joint are over the whole clip. Pure: math calls in, numbers out; no DOM.

import type { BodiesApi } from '../../app/runtime';
import type { Interp } from './state';
import { DEG } from '../../app/units';
import { freeOnThrow } from '../../app/owned';

type Bvh = ReturnType<BodiesApi['Bvh']['parse']>;

/** The largest BVH file the demo reads: 64 MB (a 30-joint, 10,000-frame capture is about 14 MB). */
export const MAX_FILE_BYTES = 64 * 1024 * 1024;

export interface Clip {
  bvh: Bvh;
  names: string[];
  parents: Int32Array;
  tips: Uint8Array;
  /** World units per file unit: the figure is drawn about 3.4 units tall. */
  scale: number;
  /** The centre of everything the clip covers (file units, on the ground). */
  origin: [number, number, number];
  /** Half the width of what it covers, world units (the camera's fit). */
  extent: number;
}

/** Throws the `file-too-large` error for a file over [`MAX_FILE_BYTES`], before a byte of it is read. */
export function checkFileSize(bytes: number): void {
  if (bytes > MAX_FILE_BYTES) {
    throw Object.assign(new Error(`the file has ${bytes} bytes, more than ${MAX_FILE_BYTES}`), { code: 'file-too-large', params: { length: bytes, max: MAX_FILE_BYTES } });
  }
}

/** Evenly spread times over the clip: at most `most`, between frames (midway-ish) rather than on them. */
export function sampleTimes(duration: number, frames: number, most: number): number[] {
  if (frames < 2) return [0];
  const n = Math.min(most, 4 * (frames - 1));
  return Array.from({ length: n }, (_, k) => ((k + 0.5) / n) * duration);
}

/** Opens BVH text (throws the reader's Error, naming the line, for a bad file). */
export function openClip(m: BodiesApi, text: string): Clip {
  // Freed if anything below throws: the clip is handed on only once it is whole.
  return freeOnThrow(m.Bvh.parse(text), (bvh) => {
    const times = sampleTimes(bvh.duration, bvh.frameCount, 400);
    const all = bvh.samplePositions(times, 'step');
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < all.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k]!, all[i + k]!);
        hi[k] = Math.max(hi[k]!, all[i + k]!);
      }
    }
    // The height of the figure itself (first frame), not of the ground it covers.
    const first = bvh.worldPositions(0, 'step');
    let top = -Infinity;
    let bottom = Infinity;
    for (let i = 1; i < first.length; i += 3) {
      top = Math.max(top, first[i]!);
      bottom = Math.min(bottom, first[i]!);
    }
    const height = top - bottom > 0 ? top - bottom : 1;
    const scale = 3.4 / height;
    const origin: [number, number, number] = [(lo[0]! + hi[0]!) / 2, lo[1]!, (lo[2]! + hi[2]!) / 2];
    const extent = (Math.max(hi[0]! - lo[0]!, hi[2]! - lo[2]!, height) / 2) * scale;
    return { bvh, names: bvh.jointNames(), parents: bvh.parents(), tips: bvh.endSites(), scale, origin, extent };
  });
}

/** One joint's world rotation (4 numbers) at `time` by `interp`. */
function rotationOf(clip: Clip, joint: number, time: number, interp: Interp): Float64Array {
  return clip.bvh.worldRotations(time, interp).subarray(4 * joint, 4 * joint + 4);
}

/**
 * Slide 12 on real data: for each sample time, the angle (degrees) between the joint's world rotation
 * made by slerp per joint and the one made by interpolating the Euler channels (and by stepping).
 * The two agree on the frames; between them they differ most where a channel jumps (±180°).
 */
export function differences(m: BodiesApi, clip: Clip, joint: number, most = 1200): { times: number[]; euler: number[]; step: number[] } {
  const times = sampleTimes(clip.bvh.duration, clip.bvh.frameCount, most);
  const euler: number[] = [];
  const step: number[] = [];
  for (const t of times) {
    const s = rotationOf(clip, joint, t, 'slerp');
    euler.push(m.rotationAngleBetween(s, rotationOf(clip, joint, t, 'euler')) / DEG);
    step.push(m.rotationAngleBetween(s, rotationOf(clip, joint, t, 'step')) / DEG);
  }
  return { times, euler, step };
}

/** The joint's positions over the `seconds` before `time` (n points, file units), by `interp`. */
export function trail(clip: Clip, joint: number, time: number, interp: Interp, seconds = 1.5, n = 48): number[] {
  const start = Math.max(0, time - seconds);
  const times = Array.from({ length: n }, (_, k) => start + ((time - start) * k) / (n - 1));
  const all = clip.bvh.samplePositions(times, interp);
  const j = clip.names.length;
  return times.flatMap((_, k) => [all[3 * (k * j + joint)]!, all[3 * (k * j + joint) + 1]!, all[3 * (k * j + joint) + 2]!]);
}

/** The frame shown at `time` (the earlier of the two around it) and the fraction to the next. */
export function frameAt(clip: Clip, time: number): { frame: number; fraction: number } {
  const f = Math.min(Math.max(time / clip.bvh.frameTime, 0), Math.max(0, clip.bvh.frameCount - 1));
  const frame = Math.floor(f);
  return { frame, fraction: f - frame };
}
