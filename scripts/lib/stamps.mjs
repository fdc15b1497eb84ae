// The Rust parts of `npm test` (clippy, cargo test, the wasm tests) are skipped when nothing they read has
// changed since they last passed on this machine: a stamp in target/test-stamps/ holds the hash of their
// inputs at that pass. A change to a TypeScript file then costs no Rust time; any change to a crate, the
// workspace's Cargo files, the toolchain or a file a Rust test reads runs them again. A clean clone (CI) has
// no stamps and runs everything; `npm test -- --all` ignores the stamps.
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, capture } from './run.mjs';
import { hashFiles, hashTree } from './wasm.mjs';

const STAMPS = join(ROOT, 'target', 'test-stamps');

/** Files outside crates/ that Rust tests read (include_str!, or at run time). */
export const RUST_TEST_READS = ['tests/vectors/vectors.json', 'web/src/demos/mocap/walk.bvh'];

/**
 * A hash of everything the Rust parts read: every file under crates/ (sources, tests, reference images),
 * the workspace's Cargo.toml and Cargo.lock, .cargo/config.toml, rustfmt.toml, RUST_TEST_READS, and the
 * versions of rustc, cargo, clippy, wasm-pack and wasm-bindgen. `tools` is for tests.
 */
export function rustInputsHash(root = ROOT, tools = rustToolVersions()) {
  const h = createHash('sha256');
  hashTree(h, root, join(root, 'crates'));
  hashFiles(h, root, ['Cargo.toml', 'Cargo.lock', join('.cargo', 'config.toml'), 'rustfmt.toml', ...RUST_TEST_READS]);
  for (const [tool, version] of Object.entries(tools)) h.update(`${tool}=${version}`);
  return h.digest('hex');
}

function rustToolVersions() {
  return {
    rustc: capture('rustc', ['-vV']),
    cargo: capture('cargo', ['-V']),
    clippy: capture('cargo', ['clippy', '-V']),
    'wasm-pack': capture('wasm-pack', ['--version']),
    'wasm-bindgen': capture('wasm-bindgen', ['--version']),
  };
}

/** When part `name` last passed with inputs `hash` (an ISO date), or null. */
export function passedWith(name, hash) {
  const f = join(STAMPS, `${name}.json`);
  if (!existsSync(f)) return null;
  try {
    const s = JSON.parse(readFileSync(f, 'utf8'));
    return s.hash === hash ? s.at : null;
  } catch {
    return null;
  }
}

/** Records that part `name` passed with inputs `hash`. */
export function recordPass(name, hash) {
  mkdirSync(STAMPS, { recursive: true });
  writeFileSync(join(STAMPS, `${name}.json`), JSON.stringify({ hash, at: new Date().toISOString() }));
}

/**
 * `run` unless part `name` passed with the inputs `hash` before (and `force` is not set); records a pass.
 * Resolves to what `runParts` takes: undefined, or `{ skipped: reason }`.
 */
export async function unlessPassed(name, hash, force, run) {
  const at = force ? null : passedWith(name, hash);
  if (at) return { skipped: `nothing it reads changed since it passed at ${at.slice(0, 16).replace('T', ' ')} UTC; --all runs it` };
  await run();
  recordPass(name, hash);
  return undefined;
}
