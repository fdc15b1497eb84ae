// npm run build: a static site in web/dist/ with relative asset paths.
import { setupBuild } from './lib/setup.mjs';
import { buildWasm } from './lib/wasm.mjs';
import { BIN, ROOT, log, main, run } from './lib/run.mjs';
import { join } from 'node:path';

export async function buildSite() {
  await setupBuild();
  await buildWasm({ profile: 'release' });
  await run('Type-checking the web front-end', join(BIN, 'tsc'), ['-p', 'web/tsconfig.json', '--noEmit']);
  await run('Type-checking the TypeScript tests', join(BIN, 'tsc'), ['-p', 'web/tsconfig.test.json', '--noEmit']);
  await run('Building the static site into web/dist', join(BIN, 'vite'), ['build', '--config', 'web/vite.config.ts']);
  log(`static site: ${join(ROOT, 'web', 'dist')} (open index.html through any static server, or copy the folder)`);
}

if (import.meta.url === `file://${process.argv[1]}`) main(buildSite);
