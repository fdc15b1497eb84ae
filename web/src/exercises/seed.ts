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

/**
 * `r` narrowed to `[lo, hi]` (a lecturer's choice for a set): steps from the first of `r`'s own grid at or
 * above `lo`, values within; where nothing of `r` is left, `r` itself.
 */
export function narrow(r: Range, [lo, hi]: readonly [number, number]): Range {
  if ('values' in r) {
    const kept = r.values.filter((v) => v >= lo && v <= hi);
    return kept.length ? { values: kept } : r;
  }
  const digits = (String(r.step).split('.')[1] ?? '').length;
  const first = Number((r.min + Math.max(0, Math.ceil((lo - r.min) / r.step - 1e-9)) * r.step).toFixed(digits));
  const last = Math.min(r.max, hi);
  return first <= last + 1e-12 ? { min: first, max: Number((first + Math.floor((last - first) / r.step + 1e-9) * r.step).toFixed(digits)), step: r.step } : r;
}

/**
 * The parameters for `seed`, each drawn from its range (narrowed by `within` where given) in the ranges' key
 * order; no seed: `defaults`.
 */
export function draw(ranges: Record<string, Range>, defaults: Params, seed: number | null, within: Record<string, [number, number]> = {}): Params {
  if (seed === null) return { ...defaults };
  const next = generator(seed);
  const out: Params = { ...defaults };
  for (const key of Object.keys(ranges).sort()) {
    const w = within[key];
    out[key] = pick(w ? narrow(ranges[key]!, w) : ranges[key]!, next);
  }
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
