// The 3D view's text alternative: what the solid bodies of a scene are and how they are turned, as a
// screen reader reads it ("Airplane: yaw 40°, pitch −33°, roll 71°; q = (0.81, …)"). Ghosts (translucent
// bodies), rings, spheres and arrows are the picture's helpers and are left out.

import { BODY_LAYOUT, Kind } from './scene';
import { fmt } from '../ui/numbers';

const NAMES = {
  pl: { [Kind.airplane]: 'Samolot', [Kind.camera]: 'Kamera', yaw: 'odchylenie', pitch: 'pochylenie', roll: 'przechylenie', more: 'i jeszcze', empty: 'Widok 3D jest pusty.' },
  en: { [Kind.airplane]: 'Airplane', [Kind.camera]: 'Camera', yaw: 'yaw', pitch: 'pitch', roll: 'roll', more: 'and', empty: 'The 3D view is empty.' },
} as const;

/** How many bodies the summary names; the rest are counted. */
export const SUMMARY_BODIES = 3;

/**
 * The summary of `bodies` (records as gpu/scene.ts lays them out). `toYpr` turns a quaternion `[w, x, y, z]`
 * into yaw, pitch, roll in radians (the math API's `quatToYpr`).
 */
export function summarizeBodies(bodies: Float32Array, lang: 'pl' | 'en', toYpr: (q: number[]) => ArrayLike<number>): string {
  const L = BODY_LAYOUT;
  const w = NAMES[lang];
  // The solid bodies first, so that a kind that comes more than once is numbered (the slerp demo's three
  // airplanes: lerp, nlerp, slerp).
  const bodiesOf: { kind: 0 | 1; q: number[] }[] = [];
  for (let at = 0; at + L.floats <= bodies.length; at += L.floats) {
    const kind = bodies[at + L.kind]!;
    if ((kind !== Kind.airplane && kind !== Kind.camera) || bodies[at + L.opacity]! < 0.99) continue;
    bodiesOf.push({ kind: kind as 0 | 1, q: Array.from(bodies.subarray(at + L.rotation, at + L.rotation + 4)) });
  }
  const total = (k: 0 | 1) => bodiesOf.filter((b) => b.kind === k).length;
  const many = { [Kind.airplane]: total(Kind.airplane) > 1, [Kind.camera]: total(Kind.camera) > 1 };
  const seen = { [Kind.airplane]: 0, [Kind.camera]: 0 };
  const deg = (r: number) => `${fmt((r * 180) / Math.PI, 0)}°`;
  const solid: string[] = [];
  for (const { kind, q } of bodiesOf) {
    seen[kind]++;
    const name = many[kind] ? `${w[kind]} ${seen[kind]}` : w[kind];
    let a: ArrayLike<number>;
    try {
      a = toYpr(q);
    } catch {
      // A body without an orientation (a zero quaternion) has no angles to say; it is left out.
      continue;
    }
    solid.push(`${name}: ${w.yaw} ${deg(a[0]!)}, ${w.pitch} ${deg(a[1]!)}, ${w.roll} ${deg(a[2]!)}; q = (${q.map((c) => fmt(c, 3)).join('; ')})`);
  }
  if (solid.length === 0) return w.empty;
  const rest = solid.length - SUMMARY_BODIES;
  return `${solid.slice(0, SUMMARY_BODIES).join('. ')}${rest > 0 ? `. ${w.more} ${rest}…` : ''}.`;
}
