// Shared by the generated-input tests (fast-check): the seed and the number of runs.
//
// The seed changes every run and is printed on failure; FUZZ_SEED=n replays one. The counts written in
// the tests are the full ones (`npm run test:soak`, 100,000 calls over the JS API); `npm test` sets
// FUZZ_SCALE=0.1 and runs a tenth of each, from a new seed every time, so the default tier still meets
// new inputs on every run and the soak tier keeps the full count.

import { expect } from 'vitest';

/** The run's seed: FUZZ_SEED when set, else the clock's. */
export const SEED = process.env.FUZZ_SEED ? Number(process.env.FUZZ_SEED) : Date.now() % 2 ** 31;

/** FUZZ_SCALE in (0, 1], 1 when unset. A value that is not such a number fails loudly rather than silently running the full count. */
export const SCALE = (() => {
  const raw = process.env.FUZZ_SCALE;
  if (raw === undefined || raw === '') return 1;
  const s = Number(raw);
  if (!(s > 0 && s <= 1)) throw new Error(`FUZZ_SCALE must be a number in (0, 1], got ${JSON.stringify(raw)}`);
  return s;
})();

/** `full` runs scaled by FUZZ_SCALE, at least `floor` (1 unless given). */
export function runs(full: number, floor = 1): number {
  return Math.max(floor, Math.round(full * SCALE));
}

/**
 * A lower bound on how often a generated session reached some path (a step that ran), for `expect(…)
 * .toBeGreaterThan(…)`: `full` at full count, 0 (it was reached at all) when scaled down. Such counts vary
 * a lot over a tenth of the runs (the elastic sessions' steps: 2 to 15 over 100 runs, 62 over 1,000), so a
 * scaled bound would fail by chance; the full one is the soak tier's.
 */
export function reachedAtLeast(full: number): number {
  return SCALE === 1 ? full : 0;
}

/**
 * Asserts that a fast-check run (`fc.check(…)`'s result) found no counterexample; on failure the message is
 * the counterexample (shortened to `limit` characters) and its error, with the seed to replay it.
 */
export function expectNoCounterexample(out: { failed: boolean; counterexample: unknown; errorInstance?: unknown }, limit = 400): void {
  const shown = (v: unknown) => (typeof v === 'string' ? v : JSON.stringify(v))?.slice(0, limit);
  expect(out.failed ? `${shown(out.counterexample)}: ${(out.errorInstance as Error | undefined)?.message}` : null, `seed ${SEED} (replay with FUZZ_SEED=${SEED})`).toBe(null);
}
