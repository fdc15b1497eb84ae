// Seeds: a small, fast, well-mixed generator (mulberry32) and the draw of an exercise's parameters from their
// ranges. The same seed gives the same parameters on every machine.

import type { Params, Range } from './types';

/** A generator of numbers in [0, 1) from a 32-bit seed. */
export function generator(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** One value of `r`: a whole number of steps from its minimum, or one of its values. */
function pick(r: Range, next: () => number): number {
  if ('values' in r) return r.values[Math.floor(next() * r.values.length)]!;
  const steps = Math.round((r.max - r.min) / r.step);
  // Rounded to the step's decimals, so that 0.1 + 0.2 prints as 0.3.
  const digits = (String(r.step).split('.')[1] ?? '').length;
  return Number((r.min + Math.floor(next() * (steps + 1)) * r.step).toFixed(digits));
}

/** The parameters for `seed`, each drawn from its range in the ranges' key order; no seed: `defaults`. */
export function draw(ranges: Record<string, Range>, defaults: Params, seed: number | null): Params {
  if (seed === null) return { ...defaults };
  const next = generator(seed);
  const out: Params = { ...defaults };
  for (const key of Object.keys(ranges).sort()) out[key] = pick(ranges[key]!, next);
  return out;
}

/** A new seed for a student (1 to 2³¹ − 1), from the browser's random numbers. */
export function newSeed(): number {
  const a = new Uint32Array(1);
  crypto.getRandomValues(a);
  return (a[0]! % 2147483646) + 1;
}

/** The seed of a set's `item`-th exercise from the student's seed: different for each item, repeatable. */
export function itemSeed(seed: number, item: number): number {
  return (Math.floor(generator(seed ^ Math.imul(item + 1, 0x9e3779b1))() * 2147483646) + 1) >>> 0;
}
