import { defineConfig } from 'vitest/config';
import { fileURLToPath } from 'node:url';

// TypeScript unit tests run under Node: state, URL handling, and the JS math API loaded from its wasm.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  test: { include: ['src/**/*.test.ts'], environment: 'node' },
});
