// Installs what the playground needs, skipping what is already there. Each check is cheap, so a second
// run installs nothing and takes a second or two.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, capture, log, run } from './run.mjs';

export const WASM_PACK_VERSION = '0.15.1';

/** The wasm-bindgen version that Cargo.lock pins; the CLI must be exactly this version. */
export function wasmBindgenVersion() {
  const lock = readFileSync(join(ROOT, 'Cargo.lock'), 'utf8');
  const m = lock.match(/name = "wasm-bindgen"\nversion = "([^"]+)"/);
  if (!m) throw new Error('Cargo.lock does not pin wasm-bindgen');
  return m[1];
}

async function rustTarget() {
  if (!capture('rustup', ['--version'])) {
    throw new Error('rustup is not installed: see https://rustup.rs (then run this command again)');
  }
  const installed = capture('rustup', ['target', 'list', '--installed']) ?? '';
  if (!installed.split('\n').includes('wasm32-unknown-unknown')) {
    await run('Adding the Rust target wasm32-unknown-unknown', 'rustup', ['target', 'add', 'wasm32-unknown-unknown']);
  }
}

/** rustfmt and clippy, for the lint part of `npm test` (rustup's minimal profile leaves them out). */
async function rustLintComponents() {
  const installed = (capture('rustup', ['component', 'list', '--installed']) ?? '').split('\n');
  const missing = ['rustfmt', 'clippy'].filter((c) => !installed.some((line) => line.startsWith(`${c}-`)));
  if (missing.length) await run(`Adding the Rust components ${missing.join(', ')}`, 'rustup', ['component', 'add', ...missing]);
}

/**
 * How the two tools are compiled: into one target folder, so that the crates both use are compiled once,
 * and at opt-level 1 without LTO, which compiles faster and does not slow what the tools do here (bind
 * and pack a few megabytes of wasm; wasm-opt, the slow step, is binaryen's). Measured on a 2-core machine
 * from nothing: 210 s + 139 s, against 260 s + 157 s with their own release profiles.
 */
export const TOOL_BUILD_ENV = {
  CARGO_TARGET_DIR: join(ROOT, 'target', 'cargo-install'),
  CARGO_PROFILE_RELEASE_OPT_LEVEL: '1',
  CARGO_PROFILE_RELEASE_LTO: 'false',
  CARGO_PROFILE_RELEASE_CODEGEN_UNITS: '16',
  CARGO_PROFILE_RELEASE_DEBUG: '0',
  CARGO_PROFILE_RELEASE_STRIP: 'true',
};

async function cargoTool(bin, crate, version, extra) {
  const out = capture(bin, ['--version']);
  if (out?.includes(version)) return;
  await run(
    `Installing ${crate} ${version} with cargo (once; a few minutes)`,
    'cargo',
    ['install', crate, '--version', version, '--force', ...extra],
    { env: TOOL_BUILD_ENV },
  );
}

async function npmPackages() {
  const marker = join(ROOT, 'node_modules', '.package-lock.json');
  const lock = join(ROOT, 'package-lock.json');
  if (existsSync(marker) && statSync(marker).mtimeMs >= statSync(lock).mtimeMs) return;
  await run('Installing npm packages (npm ci)', 'npm', ['ci', '--no-audit', '--no-fund']);
}

/** Everything `npm start` and `npm run build` need: Rust's wasm target, wasm-bindgen-cli, wasm-pack, npm packages. */
export async function setupBuild() {
  await rustTarget();
  // --locked fails for wasm-bindgen-cli here: its lock pins a crate version the registry lacks.
  await cargoTool('wasm-bindgen', 'wasm-bindgen-cli', wasmBindgenVersion(), []);
  await cargoTool('wasm-pack', 'wasm-pack', WASM_PACK_VERSION, ['--locked']);
  await npmPackages();
}

const DEBIAN_TEST_PACKAGES = [
  'chromium',
  'chromium-driver',
  'mesa-vulkan-drivers',
  'libvulkan1',
  'libegl1',
  'libegl-mesa0',
  'libgl1-mesa-dri',
];

/** On Debian: installs the missing test packages as root, or says how to. Elsewhere: nothing. */
async function debianTestPackages() {
  const isDebian = existsSync('/etc/debian_version') && capture('dpkg', ['--version']) !== null;
  if (!isDebian) return;
  const missing = DEBIAN_TEST_PACKAGES.filter((p) => {
    // biome-ignore lint/suspicious/noTemplateCurlyInString: dpkg-query expands ${Status} itself
    const s = capture('dpkg-query', ['-W', '-f=${Status}', p]);
    return !s?.includes('install ok installed');
  });
  if (missing.length && process.getuid?.() === 0) {
    const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
    await run('Updating the apt package lists', 'apt-get', ['update'], { env });
    await run(`Installing ${missing.join(', ')} with apt`, 'apt-get', ['install', '-y', '--no-install-recommends', ...missing], { env });
  } else if (missing.length && !process.env.CHROME_PATH) {
    throw new Error(
      `the tests need these Debian packages: ${missing.join(' ')}\n` +
        `  install them with: sudo apt-get install -y ${missing.join(' ')}\n` +
        '  (or set CHROME_PATH and CHROMEDRIVER to a Chromium and its chromedriver)',
    );
  }
}

/**
 * What the tests need beyond the build: a Chromium with its driver, and Mesa's software Vulkan/GL for
 * native wgpu. On Debian as root they are installed with apt; elsewhere CHROME_PATH (and CHROMEDRIVER)
 * must point at them. Returns the paths to use.
 */
export async function setupTest() {
  // apt waits on the network and the disk, the cargo installs on the CPU: run them side by side.
  await Promise.all([setupBuild().then(rustLintComponents), debianTestPackages()]);
  const chrome = process.env.CHROME_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : null);
  const driver = process.env.CHROMEDRIVER || (existsSync('/usr/bin/chromedriver') ? '/usr/bin/chromedriver' : null);
  if (!chrome || !driver) {
    throw new Error(
      'no Chromium found for the browser tests. On Debian: apt-get install -y chromium chromium-driver ' +
        'mesa-vulkan-drivers libvulkan1 libegl1 libegl-mesa0 libgl1-mesa-dri; elsewhere set CHROME_PATH ' +
        'to a Chromium or Chrome binary and CHROMEDRIVER to the matching chromedriver.',
    );
  }
  log(`browser: ${chrome}, driver: ${driver}`);
  return { chrome, driver };
}
