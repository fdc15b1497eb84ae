// npm test: installs what the tests need, then runs every part and reports each; exits non-zero when any
// part fails or could not run.
//   1. lint and format: cargo fmt --check, cargo clippy -D warnings (native, and wasm32 for anim-wasm),
//      biome lint over the TypeScript and JavaScript
//   2. cargo test --workspace                    (native; anim-render draws on Mesa's software adapter)
//   3. anim-core's tests as wasm in headless Chromium (wasm-bindgen-test through wasm-pack)
//   4. the production build (npm run build)
//   5. unit tests: TypeScript (vitest, under Node) and the scripts' own (node:test)
//   6. browser end-to-end tests against web/dist served on a free loopback port (playwright-core)
import { mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { setupTest } from './lib/setup.mjs';
import { buildSite } from './build.mjs';
import { MODULES, featureArgs } from './lib/wasm.mjs';
import { BIN, ROOT, log, main, run } from './lib/run.mjs';
import { HEADLESS_GPU_ARGS } from '../tests/e2e/lib/chrome-flags.mjs';


/** The scripts' own tests: every `*.test.mjs` under scripts/. */
function scriptTests() {
  return readdirSync(join(ROOT, 'scripts'), { recursive: true })
    .filter((f) => f.endsWith('.test.mjs'))
    .map((f) => join('scripts', f));
}

/** Every finding of rustfmt, clippy and biome fails; each tool runs even when an earlier one found something. */
async function lint() {
  const steps = [
    ['Checking Rust formatting (cargo fmt --check)', 'cargo', ['fmt', '--all', '--check']],
    ['Linting Rust (cargo clippy, native)', 'cargo', ['clippy', '--workspace', '--all-targets', '--', '-D', 'warnings']],
    // The three wasm builds (math only, WebGPU, WebGL2) compile different code: lint each.
    ...MODULES.map((m) => [
      `Linting the ${m.name} wasm module for wasm32 (cargo clippy)`,
      'cargo',
      ['clippy', '-p', 'anim-wasm', '--target', 'wasm32-unknown-unknown', ...featureArgs(m), '--', '-D', 'warnings'],
    ]),
    ['Linting TypeScript and JavaScript (biome lint)', join(BIN, 'biome'), ['lint', '--error-on-warnings']],
  ];
  const failed = [];
  for (const [what, cmd, args] of steps) {
    await run(what, cmd, args).catch((e) => failed.push(e.message));
  }
  if (failed.length) throw new Error(failed.join('; '));
}

main(async () => {
  const started = Date.now();
  const { chrome, driver } = await setupTest();
  const webdriverJson = join(ROOT, 'target', 'webdriver.json');
  mkdirSync(join(ROOT, 'target'), { recursive: true });
  writeFileSync(webdriverJson, JSON.stringify({ 'goog:chromeOptions': { binary: chrome, args: HEADLESS_GPU_ARGS } }, null, 2));
  const testEnv = { ...process.env, CHROME_PATH: chrome, CHROMEDRIVER: driver, WASM_BINDGEN_TEST_WEBDRIVER_JSON: webdriverJson };

  const parts = [
    ['lint and format', () => lint()],
    ['cargo test --workspace (native)', () => run('Running cargo test --workspace', 'cargo', ['test', '--workspace'])],
    [
      'anim-core as wasm in headless Chromium',
      () => run('Running anim-core tests as wasm in Chromium', 'wasm-pack', ['test', '--headless', '--chrome', 'crates/anim-core'], { env: { ...testEnv, PATH: `${BIN}:${process.env.PATH}` } }),
    ],
    ['production build', () => buildSite()],
    ['TypeScript unit tests', () => run('Running TypeScript unit tests', join(BIN, 'vitest'), ['run', '--config', 'web/vitest.config.ts'])],
    // The files by name: given the folder, node --test would also run scripts/test.mjs (this file) itself.
    ['script tests', () => run('Running the scripts\' tests', process.execPath, ['--test', '--test-reporter=spec', ...scriptTests()])],
    [
      'browser end-to-end tests',
      () => run('Running browser end-to-end tests', process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=spec', 'tests/e2e/'], { env: { ...testEnv, PATH: `${BIN}:${process.env.PATH}` } }),
    ],
  ];
  const failed = [];
  for (const [name, part] of parts) {
    try {
      await part();
    } catch (e) {
      failed.push(`${name}: ${e.message}`);
      // Without a build the browser tests cannot run; say so instead of running them against nothing.
      if (name === 'production build') {
        failed.push('browser end-to-end tests: not run (no build)');
        break;
      }
    }
  }
  const secs = ((Date.now() - started) / 1000).toFixed(0);
  if (failed.length) throw new Error(`npm test failed after ${secs} s:\n  - ${failed.join('\n  - ')}`);
  log(`all tests passed in ${secs} s (screenshots in test-output/e2e/, render test images in target/render-test-output/)`);
});
