// Shared by the generated-input tests (fast-check): the seed and the number of runs.
//
// The seed changes every run and is printed on failure; FUZZ_SEED=n replays one. The counts written in
// the tests are the full ones (`npm run test:soak`, 100,000 calls over the JS API); `npm test` sets
// FUZZ_SCALE=0.1 and runs a tenth of each, from a new seed every time, so the default tier still meets
// new inputs on every run and the soak tier keeps the full count.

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

/** `full` runs scaled by FUZZ_SCALE, at least 1. */
export function runs(full: number): number {
  return Math.max(1, Math.round(full * SCALE));
}
