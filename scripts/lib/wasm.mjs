// Builds the four wasm modules with wasm-pack into web/src/wasm/, skipping a module whose inputs
// (see inputsHash) have not changed since it was built.
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { ROOT, capture, log, run } from './run.mjs';

/**
 * The modules and their cargo features (none given: the crate's defaults): the whole math API for course
 * authors, the renderer once per wgpu backend with the math every page needs, and the classes of bodies
 * (`Skeleton`, `Bvh`, `RigidBody`, `PlanarArm`, `MassSpring`, `ParticleSystem`, `Fluid`, `Flock`, `Sky`) that only
 * the demos of bodies load, beside their page's module.
 */
export const MODULES = [
  { name: 'math', outName: 'anim_math', features: [], lane: 'a' },
  { name: 'webgpu', outName: 'anim_render_webgpu', features: ['math', 'render-webgpu'], lane: 'a' },
  { name: 'webgl', outName: 'anim_render_webgl', features: ['math', 'render-webgl'], lane: 'b' },
  { name: 'bodies', outName: 'anim_bodies', features: ['articulated', 'dynamics', 'sky'], lane: 'a' },
];

/**
 * The modules are built in two lanes side by side, each with a cargo target folder of its own (cargo locks
 * a target folder for the whole build, so two builds in one folder would take turns): the end of a release
 * build — LTO into one codegen unit, then wasm-opt — runs on one core, and two lanes keep both cores of a
 * small machine busy. The WebGL2 module (wgpu-core, its GL backend and naga: measured on 2 cores from
 * nothing, 127 s) is a lane of its own; the other three (52 s, 42 s and 18 s one after another, sharing glam,
 * wasm-bindgen and js-sys) the other.
 */
export const LANES = ['a', 'b'];
export const laneTargetDir = (lane) => join(ROOT, 'target', `wasm-${lane}`);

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
  hashTree(h, root, join(root, 'crates'), { skip: ['target', 'tests', 'benches'], keep: (name) => /\.(rs|wgsl|toml)$/.test(name) });
  hashFiles(h, root, ['Cargo.toml', 'Cargo.lock', join('.cargo', 'config.toml')]);
  for (const [tool, version] of Object.entries(tools)) h.update(`${tool}=${version}`);
  return h.digest('hex');
}

/**
 * Feeds `h` every file under `dir` whose name `keep` accepts, path (relative to `root`) and bytes, in
 * sorted order, leaving out the folders named in `skip`.
 */
export function hashTree(h, root, dir, { skip = ['target'], keep = () => true } = {}) {
  for (const e of readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name))) {
    const p = join(dir, e.name);
    if (e.isDirectory()) {
      if (!skip.includes(e.name)) hashTree(h, root, p, { skip, keep });
    } else if (keep(e.name)) {
      h.update(relative(root, p));
      h.update(readFileSync(p));
    }
  }
}

/** Feeds `h` each of `files` (relative to `root`): its name, and its bytes or `absent`. */
export function hashFiles(h, root, files) {
  for (const f of files) {
    const p = join(root, f);
    h.update(f);
    h.update(existsSync(p) ? readFileSync(p) : 'absent');
  }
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

/**
 * Builds every module whose inputs changed, the two lanes side by side; `profile` is `release` (optimised,
 * wasm-opt) or `dev`. Rejects once both lanes have finished, naming every module that failed.
 */
export async function buildWasm({ profile = 'release' } = {}) {
  const hash = `${profile}:${inputsHash()}`;
  const lane = async (name) => {
    const failed = [];
    for (const m of MODULES.filter((x) => x.lane === name)) {
      const out = join(WASM_DIR, m.name);
      const stamp = join(out, '.inputs-hash');
      if (existsSync(stamp) && readFileSync(stamp, 'utf8') === hash && existsSync(join(out, `${m.outName}_bg.wasm`))) {
        continue;
      }
      const args = ['build', 'crates/anim-wasm', `--${profile}`, '--target', 'web', '--no-pack', '--out-dir', out, '--out-name', m.outName];
      if (m.features.length) args.push('--', ...featureArgs(m));
      try {
        await run(`Building the ${m.name} wasm module (${profile})`, 'wasm-pack', args, { env: { CARGO_TARGET_DIR: laneTargetDir(name) } });
      } catch (e) {
        failed.push(e.message);
        continue;
      }
      writeFileSync(stamp, hash);
      const size = statSync(join(out, `${m.outName}_bg.wasm`)).size;
      log(`  ${m.outName}_bg.wasm: ${(size / 1024).toFixed(1)} KiB`);
    }
    return failed;
  };
  const failed = (await Promise.all(LANES.map(lane))).flat();
  if (failed.length) throw new Error(failed.join('; '));
}
