import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The benchmark pages, built with the same settings as the playground (web/vite.config.ts): relative
// base, es2022, no inlining. Not shipped.
const root = fileURLToPath(new URL('.', import.meta.url));
export default defineConfig({
  root,
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    rollupOptions: { input: { three: `${root}three/index.html`, math: `${root}math/index.html`, frame: `${root}frame/index.html`, kinematics: `${root}kinematics/index.html`, bodies: `${root}bodies/index.html`, particles: `${root}particles/index.html` } },
  },
});
