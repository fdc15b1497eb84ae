import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';

// TypeScript unit tests run under Node: state, URL handling, and the JS math API loaded from its wasm.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  // The generated-input tests make 100,000 calls each: seconds here, longer on a busy two-core machine;
  // a test is about what it checks, not how fast (speed lives in `npm run bench`).
  test: { include: ['src/**/*.test.ts'], environment: 'node', testTimeout: 120_000 },
});
