import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';
import { availableParallelism } from 'node:os';

// TypeScript unit tests run under Node: state, URL handling, and the JS math API loaded from its wasm.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  // The generated-input tests make 100,000 calls each: seconds here, longer on a busy two-core machine;
  // a test is about what it checks, not how fast (speed lives in `npm run bench`).
  // Worker threads, at least two: vitest's default (one fewer than the cores) is one worker on a 2-core
  // machine, where two threads ran the suite in 28 s instead of 52 s (most files spend their time
  // instantiating wasm and waiting on it, not computing).
  test: {
    include: ['src/**/*.test.ts'],
    environment: 'node',
    testTimeout: 120_000,
    pool: 'threads',
    maxWorkers: Math.max(2, availableParallelism() - 1),
  },
});
