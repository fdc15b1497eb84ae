// The stamps that let `npm test` skip the Rust parts: every input named changes the hash, and a part is
// skipped only after it passed with the same hash.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { RUST_TEST_READS, rustInputsHash, unlessPassed } from './stamps.mjs';

const TOOLS = { rustc: 'rustc 1.95.0', cargo: 'cargo 1.95.0', clippy: 'clippy 0.1.95', 'wasm-pack': '0.15.1', 'wasm-bindgen': '0.2.130' };

function workspace() {
  const root = mkdtempSync(join(tmpdir(), 'rust-hash-'));
  mkdirSync(join(root, 'crates', 'a', 'tests', 'reference'), { recursive: true });
  writeFileSync(join(root, 'crates', 'a', 'tests', 'reference', 'x.png'), 'png');
  writeFileSync(join(root, 'Cargo.toml'), '[workspace]');
  for (const f of RUST_TEST_READS) {
    mkdirSync(join(root, f, '..'), { recursive: true });
    writeFileSync(join(root, f), 'data');
  }
  return root;
}

for (const [what, change] of [
  ['a reference image under crates/', (root) => writeFileSync(join(root, 'crates', 'a', 'tests', 'reference', 'x.png'), 'other')],
  ['a new file under crates/', (root) => writeFileSync(join(root, 'crates', 'a', 'new.rs'), '')],
  ['rustfmt.toml', (root) => writeFileSync(join(root, 'rustfmt.toml'), 'max_width = 100')],
  ...RUST_TEST_READS.map((f) => [f, (root) => writeFileSync(join(root, f), 'changed')]),
]) {
  test(`a change to ${what} changes the hash`, () => {
    const root = workspace();
    try {
      const before = rustInputsHash(root, TOOLS);
      change(root);
      assert.notEqual(rustInputsHash(root, TOOLS), before);
    } finally {
      rmSync(root, { recursive: true });
    }
  });
}

test('another clippy changes the hash; a target folder does not', () => {
  const root = workspace();
  try {
    const before = rustInputsHash(root, TOOLS);
    assert.notEqual(rustInputsHash(root, { ...TOOLS, clippy: 'clippy 0.1.96' }), before);
    mkdirSync(join(root, 'crates', 'a', 'target'));
    writeFileSync(join(root, 'crates', 'a', 'target', 'junk'), 'x');
    assert.equal(rustInputsHash(root, TOOLS), before);
  } finally {
    rmSync(root, { recursive: true });
  }
});

test('a part runs until it has passed with the same inputs; a failure records nothing; --all runs it anyway', async () => {
  const name = `stamp-test-${process.pid}-${Date.now()}`;
  let runs = 0;
  const ok = async () => runs++;
  await assert.rejects(unlessPassed(name, 'h1', false, async () => { throw new Error('red'); }));
  assert.equal(await unlessPassed(name, 'h1', false, ok), undefined);
  assert.match((await unlessPassed(name, 'h1', false, ok)).skipped, /nothing it reads changed since it passed at/);
  assert.equal(await unlessPassed(name, 'h2', false, ok), undefined);
  assert.equal(await unlessPassed(name, 'h2', true, ok), undefined);
  assert.equal(runs, 3);
  rmSync(join(import.meta.dirname, '..', '..', 'target', 'test-stamps', `${name}.json`));
});
