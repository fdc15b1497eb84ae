// Running commands for the setup, build and test scripts: output streamed, long steps announced
// with a heartbeat, failures stop the script with the step's name.
import { spawn, spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const BIN = join(ROOT, 'node_modules', '.bin');

/** PATH with the project's npm binaries (wasm-opt, vite, tsc) and cargo's bin folder in front. */
export function toolPath() {
  const home = process.env.CARGO_HOME || join(process.env.HOME || '/root', '.cargo');
  return [BIN, join(home, 'bin'), process.env.PATH].join(':');
}

// NODEVICE_SELECT=1 turns off Mesa's device-select layer, which otherwise prints "XDG_RUNTIME_DIR is
// invalid" for every Vulkan instance that native wgpu (cargo test) creates on a machine without a session.
/** The environment every command runs in, with `extra` variables set over it. */
export const env = (extra = {}) => ({ ...process.env, PATH: toolPath(), NODEVICE_SELECT: '1', ...extra });

export function log(msg) {
  process.stdout.write(`\x1b[1m[playground]\x1b[0m ${msg}\n`);
}

/** The trimmed stdout of a command, or null when it cannot run or fails. */
export function capture(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { encoding: 'utf8', env: env(), cwd: ROOT, ...opts });
  return r.status === 0 ? r.stdout.trim() : null;
}

/**
 * Calls `say(seconds)` once `first` ms after it starts and then every `every` ms, until the returned
 * `stop()` is called. Nothing is left pending after `stop()`, so a finished step never keeps the
 * process alive.
 */
export function heartbeat(say, { first = 20_000, every = 30_000 } = {}) {
  const started = Date.now();
  let timer = null;
  const beat = (delay) => {
    timer = setTimeout(() => {
      say(Math.round((Date.now() - started) / 1000));
      beat(every);
    }, delay);
  };
  beat(first);
  return () => clearTimeout(timer);
}

/**
 * Runs a command with inherited output. `what` names the step; when it runs longer than 20 s a line
 * says it is still going, then every 30 s. Rejects with the step's name on a non-zero exit. `opts.env`
 * holds the variables to set over `env()` (not a whole environment).
 */
export function run(what, cmd, args, opts = {}) {
  const started = Date.now();
  log(`${what}…`);
  return new Promise((resolve, reject) => {
    const child = spawn(cmd, args, { stdio: 'inherit', cwd: ROOT, ...opts, env: env(opts.env) });
    const stop = heartbeat((secs) => log(`  still ${what.charAt(0).toLowerCase() + what.slice(1)} (${secs} s)`));
    child.on('error', (e) => {
      stop();
      reject(new Error(`${what}: cannot run ${cmd}: ${e.message}`));
    });
    child.on('exit', (code, signal) => {
      stop();
      const secs = ((Date.now() - started) / 1000).toFixed(1);
      if (code === 0) {
        log(`  ${what}: done in ${secs} s`);
        resolve();
      } else {
        reject(new Error(`${what} failed (${signal ?? `exit code ${code}`}) after ${secs} s`));
      }
    });
  });
}

/** Runs `main`, printing a failure as one clear line and exiting non-zero. */
export function main(fn) {
  fn().catch((e) => {
    process.stderr.write(`\n\x1b[31m[playground] ${e.message}\x1b[0m\n`);
    process.exit(1);
  });
}
