// npm test (the default tier) and npm run test:soak (`--soak`, the long tier): installs what the tests
// need, runs every part of the tier, and ends with a table of each part's time and the ten slowest tests
// (per-test times from the runners' JUnit files in target/test-times/). Exits non-zero when any part fails
// or could not run. What each tier runs, and why a check is where it is: README.md, "Tests".
//
// npm test:
//   1. the set-up; rustfmt and biome (seconds: the likeliest findings first)
//   2. the production build (npm run build; a wasm module is rebuilt only when its inputs changed)
//   3. unit tests: TypeScript (vitest under Node; generated inputs at a tenth of the full count, a new seed
//      each run) and the scripts' own (node:test)
//   4. cargo clippy -D warnings (native, and anim-wasm for wasm32 in each of its four builds), cargo test
//      (native; anim-render draws on Mesa's software adapter; proptest at a tenth of its cases), anim-core's
//      tests as wasm in headless Chromium — each skipped when nothing it reads changed since it passed on
//      this machine (scripts/lib/stamps.mjs; `npm test -- --all` runs them anyway; a clean clone has no stamps)
//   5. browser end-to-end tests, tests/e2e/ (playwright-core): the behaviour checks two files at a time,
//      then the measuring ones (the renderer's memory, one long session per backend) alone
// npm run test:soak:
//   1. the production build, as above
//   2. generated inputs at full count: vitest (100,000 calls over the JS API, …) and proptest
//   3. the independent oracle (rapier3d) and the benchmarks' build (crates/anim-oracles)
//   4. the soak browser tests, tests/soak/: every long session on both backends for 2,000 frames, the
//      renderer's memory for 2,000, the audit matrix beyond the default tier's, hostile links in the page,
//      100,000 particles
import { mkdirSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { setupTest } from './lib/setup.mjs';
import { buildSite } from './build.mjs';
import { MODULES, featureArgs } from './lib/wasm.mjs';
import { BIN, ROOT, log, main, run } from './lib/run.mjs';
import { clearTimes, formatTable, runParts, slowestTests, timesFile } from './lib/suite.mjs';
import { rustInputsHash, unlessPassed } from './lib/stamps.mjs';
import { HEADLESS_GPU_ARGS } from '../tests/e2e/lib/chrome-flags.mjs';

const SOAK = process.argv.includes('--soak');
/** `--all`: run the Rust parts even when nothing they read changed since they passed (lib/stamps.mjs). */
const ALL = process.argv.includes('--all');

/** The scripts' own tests: every `*.test.mjs` under scripts/. */
function scriptTests() {
  return readdirSync(join(ROOT, 'scripts'), { recursive: true })
    .filter((f) => f.endsWith('.test.mjs'))
    .map((f) => join('scripts', f));
}

/** The `*.test.mjs` files of a folder under tests/, by name. */
function testFiles(dir, filter = () => true) {
  return readdirSync(join(ROOT, 'tests', dir))
    .filter((f) => f.endsWith('.test.mjs') && filter(f))
    .sort()
    .map((f) => join('tests', dir, f));
}

/**
 * The browser tests that measure (memory, frame times): they run alone, one file at a time, so that
 * another file's browser does not share their two cores. Every other file runs two at a time.
 */
const MEASURING = new Set(['memory.test.mjs', 'sessions.test.mjs']);

/** node --test over `files`, spec to the terminal and JUnit (per-test times) to target/test-times/<name>.xml. */
function nodeTests(what, name, files, { concurrency = 1, env } = {}) {
  const args = [
    '--test',
    `--test-concurrency=${concurrency}`,
    '--test-reporter=spec',
    '--test-reporter-destination=stdout',
    '--test-reporter=junit',
    `--test-reporter-destination=${timesFile(name)}`,
    ...files,
  ];
  return run(what, process.execPath, args, { env });
}

/** Every step runs, even when an earlier one found something; the part fails with all their messages. */
async function allOf(steps) {
  const failed = [];
  for (const [what, cmd, args, opts] of steps) {
    await run(what, cmd, args, opts).catch((e) => failed.push(e.message));
  }
  if (failed.length) throw new Error(failed.join('; '));
}

const vitest = (what, name, scale) =>
  run(what, join(BIN, 'vitest'), ['run', '--config', 'web/vitest.config.ts', '--reporter=default', '--reporter=junit', `--outputFile.junit=${timesFile(name)}`], {
    env: { FUZZ_SCALE: String(scale) },
  });

main(async () => {
  const started = Date.now();
  clearTimes();
  let browserEnv = null;
  const setup = async () => {
    const { chrome, driver } = await setupTest();
    const webdriverJson = join(ROOT, 'target', 'webdriver.json');
    mkdirSync(join(ROOT, 'target'), { recursive: true });
    writeFileSync(webdriverJson, JSON.stringify({ 'goog:chromeOptions': { binary: chrome, args: HEADLESS_GPU_ARGS } }, null, 2));
    browserEnv = { CHROME_PATH: chrome, CHROMEDRIVER: driver, WASM_BINDGEN_TEST_WEBDRIVER_JSON: webdriverJson };
  };

  const SETUP = 'set-up (installs what is missing)';
  // The Rust parts' inputs, hashed once (after the set-up, which installs the tools whose versions it reads).
  let rustHash = null;
  const rust = () => (rustHash ??= rustInputsHash());
  const BUILD = 'production build';
  const fast = [
    [SETUP, setup],
    [
      'format and lint (rustfmt, biome)',
      () =>
        allOf([
          ['Checking Rust formatting (cargo fmt --check)', 'cargo', ['fmt', '--all', '--check']],
          ['Linting TypeScript and JavaScript (biome lint)', join(BIN, 'biome'), ['lint', '--error-on-warnings']],
        ]),
      [SETUP],
    ],
    [BUILD, () => buildSite(), [SETUP]],
    ['TypeScript unit tests (vitest, a tenth of the generated inputs)', () => vitest('Running TypeScript unit tests', 'vitest', 0.1), [BUILD]],
    // The files by name: given the folder, node --test would also run scripts/test.mjs (this file) itself.
    ['script tests', () => nodeTests("Running the scripts' tests", 'scripts', scriptTests())],
    [
      'cargo clippy (native, and the four wasm builds)',
      () =>
        unlessPassed('clippy', rust(), ALL, () =>
          allOf([
            ['Linting Rust (cargo clippy, native)', 'cargo', ['clippy', '--workspace', '--all-targets', '--exclude', 'anim-oracles', '--', '-D', 'warnings']],
            // The four wasm builds (math only, WebGPU, WebGL2, bodies) compile different code: lint each.
            ...MODULES.map((m) => [
              `Linting the ${m.name} wasm module for wasm32 (cargo clippy)`,
              'cargo',
              ['clippy', '-p', 'anim-wasm', '--target', 'wasm32-unknown-unknown', ...featureArgs(m), '--', '-D', 'warnings'],
            ]),
          ]),
        ),
      [SETUP],
    ],
    [
      'cargo test (native)',
      () =>
        unlessPassed('cargo-test', rust(), ALL, () =>
          run('Running cargo test', 'cargo', ['test', '--workspace', '--exclude', 'anim-wasm', '--exclude', 'anim-oracles'], { env: { FUZZ_SCALE: '0.1' } }),
        ),
      [SETUP],
    ],
    [
      'anim-core as wasm in headless Chromium',
      () =>
        unlessPassed('wasm-test', rust(), ALL, () =>
          run('Running anim-core tests as wasm in Chromium', 'wasm-pack', ['test', '--headless', '--chrome', 'crates/anim-core'], { env: browserEnv }),
        ),
      [SETUP],
    ],
    [
      'browser tests (behaviour, two files at a time)',
      () => nodeTests('Running browser end-to-end tests', 'e2e', testFiles('e2e', (f) => !MEASURING.has(f)), { concurrency: 2, env: browserEnv }),
      [BUILD],
    ],
    [
      'browser tests (memory and one long session per backend, alone)',
      () => nodeTests('Running the measuring browser tests', 'e2e-measuring', testFiles('e2e', (f) => MEASURING.has(f)), { env: browserEnv }),
      [BUILD],
    ],
  ];

  const soak = [
    [SETUP, setup],
    [BUILD, () => buildSite(), [SETUP]],
    ['TypeScript generated inputs at full count (vitest)', () => vitest('Running TypeScript unit tests at full count', 'vitest-full', 1), [BUILD]],
    ['proptest at full count', () => run('Running the property tests at full count', 'cargo', ['test', '-p', 'anim-core', '--test', 'core', 'properties::'], { env: { FUZZ_SCALE: '1' } })],
    [
      'independent oracles and the benchmarks (anim-oracles)',
      () =>
        allOf([
          ['Linting anim-oracles (cargo clippy)', 'cargo', ['clippy', '-p', 'anim-oracles', '--all-targets', '--', '-D', 'warnings']],
          ['Running the oracle tests (rapier3d)', 'cargo', ['test', '-p', 'anim-oracles']],
          ['Building the benchmarks (cargo bench --no-run)', 'cargo', ['bench', '-p', 'anim-oracles', '--no-run']],
        ]),
    ],
    ['soak browser tests (tests/soak, one file at a time)', () => nodeTests('Running the soak browser tests', 'soak', testFiles('soak'), { env: browserEnv }), [BUILD]],
  ];

  const parts = await runParts(SOAK ? soak : fast);
  const secs = (Date.now() - started) / 1000;
  process.stdout.write(`\n${formatTable(parts, slowestTests(), secs)}\n\n`);
  const failed = parts.filter((p) => p.status === 'failed' || p.status === 'not run');
  const tier = SOAK ? 'npm run test:soak' : 'npm test';
  if (failed.length) throw new Error(`${tier} failed after ${secs.toFixed(0)} s:\n  - ${failed.map((p) => `${p.name}: ${p.note}`).join('\n  - ')}`);
  log(`${tier}: all passed in ${secs.toFixed(0)} s (screenshots in test-output/e2e/, render test images in target/render-test-output/, per-test times in target/test-times/)`);
});
