// Builds the three wasm modules with wasm-pack into web/src/wasm/, skipping a module whose inputs
// (see inputsHash) have not changed since it was built.
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { ROOT, capture, log, run } from './run.mjs';

/**
 * The modules and their cargo features (none given: the crate's defaults): the whole math API for course
 * authors, the renderer once per wgpu backend with the math every page needs, and the classes of bodies
 * (`Skeleton`, `Bvh`, `RigidBody`) that only the demos of bodies load, beside their page's module.
 */
export const MODULES = [
  { name: 'math', outName: 'anim_math', features: [] },
  { name: 'webgpu', outName: 'anim_render_webgpu', features: ['math', 'render-webgpu'] },
  { name: 'webgl', outName: 'anim_render_webgl', features: ['math', 'render-webgl'] },
  { name: 'bodies', outName: 'anim_bodies', features: ['articulated', 'dynamics'] },
];

/** cargo's feature arguments for module `m`. */
export function featureArgs(m) {
  return m.features.length ? ['--no-default-features', '--features', m.features.join(',')] : [];
}

export const WASM_DIR = join(ROOT, 'web', 'src', 'wasm');

/**
 * A hash of everything a wasm build's output depends on: the crates' sources, the workspace's
 * Cargo.toml and Cargo.lock, `.cargo/config.toml` (the simd128 flags), and the versions of the tools
 * (`rustc -vV`, `wasm-bindgen --version`, `wasm-pack --version`, the npm binaryen that supplies wasm-opt).
 * `tools` is for tests; by default the versions are asked of the installed tools.
 */
export function inputsHash(root = ROOT, tools = toolVersions()) {
  const h = createHash('sha256');
  const walk = (dir) => {
    for (const e of readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      const p = join(dir, e.name);
      if (e.isDirectory()) {
        if (!['target', 'tests', 'benches'].includes(e.name)) walk(p);
      } else if (/\.(rs|wgsl|toml)$/.test(e.name)) {
        h.update(relative(root, p));
        h.update(readFileSync(p));
      }
    }
  };
  walk(join(root, 'crates'));
  for (const f of ['Cargo.toml', 'Cargo.lock', join('.cargo', 'config.toml')]) {
    const p = join(root, f);
    h.update(f);
    h.update(existsSync(p) ? readFileSync(p) : 'absent');
  }
  for (const [tool, version] of Object.entries(tools)) h.update(`${tool}=${version}`);
  return h.digest('hex');
}

/** The versions of the tools that make the wasm (null for one that does not run). */
export function toolVersions() {
  const binaryen = join(ROOT, 'node_modules', 'binaryen', 'package.json');
  return {
    rustc: capture('rustc', ['-vV']),
    'wasm-bindgen': capture('wasm-bindgen', ['--version']),
    'wasm-pack': capture('wasm-pack', ['--version']),
    binaryen: existsSync(binaryen) ? JSON.parse(readFileSync(binaryen, 'utf8')).version : null,
  };
}

/** Builds every module whose inputs changed; `profile` is `release` (optimised, wasm-opt) or `dev`. */
export async function buildWasm({ profile = 'release' } = {}) {
  const hash = `${profile}:${inputsHash()}`;
  for (const m of MODULES) {
    const out = join(WASM_DIR, m.name);
    const stamp = join(out, '.inputs-hash');
    if (existsSync(stamp) && readFileSync(stamp, 'utf8') === hash && existsSync(join(out, `${m.outName}_bg.wasm`))) {
      continue;
    }
    const args = ['build', 'crates/anim-wasm', `--${profile}`, '--target', 'web', '--no-pack', '--out-dir', out, '--out-name', m.outName];
    if (m.features.length) args.push('--', ...featureArgs(m));
    await run(`Building the ${m.name} wasm module (${profile})`, 'wasm-pack', args);
    writeFileSync(stamp, hash);
    const size = statSync(join(out, `${m.outName}_bg.wasm`)).size;
    log(`  ${m.outName}_bg.wasm: ${(size / 1024).toFixed(1)} KiB`);
  }
}
