// Builds the three wasm modules with wasm-pack into web/src/wasm/, skipping a module whose inputs
// (the crates' sources, Cargo.toml, Cargo.lock) have not changed since it was built.
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { ROOT, log, run } from './run.mjs';

/** The modules: the math API, and the renderer once per wgpu backend. */
export const MODULES = [
  { name: 'math', outName: 'anim_math', features: [] },
  { name: 'webgpu', outName: 'anim_render_webgpu', features: ['render-webgpu'] },
  { name: 'webgl', outName: 'anim_render_webgl', features: ['render-webgl'] },
];

export const WASM_DIR = join(ROOT, 'web', 'src', 'wasm');

function inputsHash() {
  const h = createHash('sha256');
  const walk = (dir) => {
    for (const e of readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
      const p = join(dir, e.name);
      if (e.isDirectory()) {
        if (!['target', 'tests', 'benches'].includes(e.name)) walk(p);
      } else if (/\.(rs|wgsl|toml)$/.test(e.name)) {
        h.update(relative(ROOT, p));
        h.update(readFileSync(p));
      }
    }
  };
  walk(join(ROOT, 'crates'));
  for (const f of ['Cargo.toml', 'Cargo.lock']) h.update(readFileSync(join(ROOT, f)));
  return h.digest('hex');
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
    if (m.features.length) args.push('--', '--features', m.features.join(','));
    await run(`Building the ${m.name} wasm module (${profile})`, 'wasm-pack', args);
    writeFileSync(stamp, hash);
    const size = statSync(join(out, `${m.outName}_bg.wasm`)).size;
    log(`  ${m.outName}_bg.wasm: ${(size / 1024).toFixed(1)} KiB`);
  }
}
