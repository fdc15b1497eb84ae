// The input hash that decides whether a wasm module is rebuilt: every input it names must change it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { inputsHash } from './wasm.mjs';

const TOOLS = { rustc: 'rustc 1.95.0', 'wasm-bindgen': 'wasm-bindgen 0.2.130', 'wasm-pack': 'wasm-pack 0.15.1', binaryen: '132.0.0' };

function workspace() {
  const root = mkdtempSync(join(tmpdir(), 'wasm-hash-'));
  mkdirSync(join(root, 'crates', 'a', 'src'), { recursive: true });
  mkdirSync(join(root, '.cargo'));
  writeFileSync(join(root, 'crates', 'a', 'src', 'lib.rs'), 'pub fn f() {}');
  writeFileSync(join(root, 'Cargo.toml'), '[workspace]');
  writeFileSync(join(root, 'Cargo.lock'), 'version = 4');
  writeFileSync(join(root, '.cargo', 'config.toml'), 'rustflags = ["-C", "target-feature=+simd128"]');
  return root;
}

test('the same inputs give the same hash', () => {
  const root = workspace();
  try {
    assert.equal(inputsHash(root, TOOLS), inputsHash(root, { ...TOOLS }));
  } finally {
    rmSync(root, { recursive: true });
  }
});

for (const [what, change] of [
  ['a crate source', (root) => writeFileSync(join(root, 'crates', 'a', 'src', 'lib.rs'), 'pub fn g() {}')],
  ['Cargo.lock', (root) => writeFileSync(join(root, 'Cargo.lock'), 'version = 3')],
  ['.cargo/config.toml (the simd128 flags)', (root) => writeFileSync(join(root, '.cargo', 'config.toml'), 'rustflags = []')],
  ['.cargo/config.toml removed', (root) => rmSync(join(root, '.cargo', 'config.toml'))],
]) {
  test(`a change to ${what} changes the hash`, () => {
    const root = workspace();
    try {
      const before = inputsHash(root, TOOLS);
      change(root);
      assert.notEqual(inputsHash(root, TOOLS), before);
    } finally {
      rmSync(root, { recursive: true });
    }
  });
}

for (const tool of Object.keys(TOOLS)) {
  test(`another ${tool} version changes the hash`, () => {
    const root = workspace();
    try {
      assert.notEqual(inputsHash(root, { ...TOOLS, [tool]: `${TOOLS[tool]}-other` }), inputsHash(root, TOOLS));
    } finally {
      rmSync(root, { recursive: true });
    }
  });
}
