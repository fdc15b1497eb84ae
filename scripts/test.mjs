// npm test: installs what the tests need, then runs every part and reports each; exits non-zero when any
// part fails or could not run.
//   1. cargo test --workspace                    (native; anim-render draws on Mesa's software adapter)
//   2. anim-core's tests as wasm in headless Chromium (wasm-bindgen-test through wasm-pack)
//   3. the production build (npm run build)
//   4. TypeScript unit tests (vitest, under Node)
//   5. browser end-to-end tests against web/dist served on a free loopback port (playwright-core)
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { setupTest } from './lib/setup.mjs';
import { buildSite } from './build.mjs';
import { BIN, ROOT, log, main, run } from './lib/run.mjs';

const CHROME_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-angle=swiftshader',
];

main(async () => {
  const started = Date.now();
  const { chrome, driver } = await setupTest();
  const webdriverJson = join(ROOT, 'target', 'webdriver.json');
  mkdirSync(join(ROOT, 'target'), { recursive: true });
  writeFileSync(webdriverJson, JSON.stringify({ 'goog:chromeOptions': { binary: chrome, args: CHROME_ARGS } }, null, 2));
  const testEnv = { ...process.env, CHROME_PATH: chrome, CHROMEDRIVER: driver, WASM_BINDGEN_TEST_WEBDRIVER_JSON: webdriverJson };

  const parts = [
    ['cargo test --workspace (native)', () => run('Running cargo test --workspace', 'cargo', ['test', '--workspace'])],
    [
      'anim-core as wasm in headless Chromium',
      () => run('Running anim-core tests as wasm in Chromium', 'wasm-pack', ['test', '--headless', '--chrome', 'crates/anim-core'], { env: { ...testEnv, PATH: `${BIN}:${process.env.PATH}` } }),
    ],
    ['production build', () => buildSite()],
    ['TypeScript unit tests', () => run('Running TypeScript unit tests', join(BIN, 'vitest'), ['run', '--config', 'web/vitest.config.ts'])],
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
