import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// Relative base: the built folder works from any sub-folder of a course site, or opened through any
// static server, with no configuration.
export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    reportCompressedSize: true,
  },
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1' },
});
