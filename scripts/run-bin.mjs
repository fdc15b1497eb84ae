// Runs a binary from node_modules/.bin with the project's PATH (used by package.json scripts).
import { spawnSync } from 'node:child_process';
import { env, ROOT } from './lib/run.mjs';
const [cmd, ...args] = process.argv.slice(2);
const r = spawnSync(cmd, args, { stdio: 'inherit', env: env(), cwd: ROOT });
process.exit(r.status ?? 1);
