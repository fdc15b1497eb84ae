// npm start: install what is missing, build the wasm, start the Vite dev server and print its URL.
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { setupBuild } from './lib/setup.mjs';
import { buildWasm } from './lib/wasm.mjs';
import { BIN, ROOT, env, log, main } from './lib/run.mjs';

main(async () => {
  const started = Date.now();
  await setupBuild();
  await buildWasm({ profile: 'release' });
  log(`ready to serve after ${((Date.now() - started) / 1000).toFixed(1)} s; starting Vite (Ctrl+C stops it)`);
  const args = ['--config', 'web/vite.config.ts', ...process.argv.slice(2)];
  const vite = spawn(join(BIN, 'vite'), args, { stdio: 'inherit', env: env(), cwd: ROOT });
  vite.on('exit', (code) => process.exit(code ?? 0));
});
