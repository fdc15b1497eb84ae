// Every error code the Rust sources emit has its text in both languages: the codes are read from the sources
// themselves (anim-wasm's `fail(…, "code", …)` and `fail_gpu("code", …)`, anim-core's `fn code()` tables), so a
// new code without a Polish text fails here. Each Polish text, filled with sample parameters, is read for
// English words.

import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from 'vitest';
import { englishWords } from '../../../tests/lib/polish-words.mjs';
import { ERROR_CODES, errorText, rangePl } from './errors';

const CRATES = fileURLToPath(new URL('../../../crates/', import.meta.url));

function rustFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? rustFiles(join(dir, e.name)) : e.name.endsWith('.rs') ? [join(dir, e.name)] : [],
  );
}

/** Every code in the sources of anim-wasm, anim-core and anim-render, with the file it is in. */
function rustCodes(): Map<string, string> {
  const codes = new Map<string, string>();
  for (const crate of ['anim-wasm', 'anim-core', 'anim-render']) {
    for (const f of rustFiles(join(CRATES, crate, 'src'))) {
      const s = readFileSync(f, 'utf8');
      // fail(argument, "code", …): the argument is a name, a string or a `&name`, on any line.
      for (const m of s.matchAll(/\bfail\(\s*(?:[^,()]|\([^()]*\))+,\s*"([a-z0-9]+(?:-[a-z0-9]+)*)"/g)) codes.set(m[1]!, f);
      for (const m of s.matchAll(/\bfail_gpu\(\s*"([a-z0-9]+(?:-[a-z0-9]+)*)"/g)) codes.set(m[1]!, f);
      for (const body of s.matchAll(/fn code\(&self\)[^{]*\{([\s\S]*?)\n {4}\}/g)) {
        for (const m of body[1]!.matchAll(/=> "([a-z0-9]+(?:-[a-z0-9]+)*)"/g)) codes.set(m[1]!, f);
      }
    }
  }
  return codes;
}

test('the sources are read: the codes of each kind are found', () => {
  const codes = rustCodes();
  // One of each way a code is written: fail(…), fail_gpu(…), AnimError::code, the BVH reader's code().
  for (const c of ['not-a-number', 'no-adapter', 'zero-quaternion', 'bvh-expected']) expect(codes.has(c), c).toBe(true);
  expect(codes.size).toBeGreaterThan(40);
});

test('every code the Rust sources emit has its text in Polish and English', () => {
  const missing = [...rustCodes()].filter(([c]) => !ERROR_CODES.includes(c)).map(([c, f]) => `${c} (${f.slice(CRATES.length)})`);
  expect(missing).toEqual([]);
});

const SAMPLE = { value: 2.5, max: 4, expected: 3, actual: 2, per: 4, values: '"a", "b"', name: 'qs', why: 'a key time is not finite', joint: 1, problem: 'length', floats: 10, record: 8, index: 2, kind: 9, line: 3, column: 4, found: 'x', count: 2, step: 7, u0: 1, u1: 0, range: '[0, 1]', text: 'x', length: 5, what: 'x' };

test('no Polish error text has an English word, and none is left as the English message', () => {
  const problems: string[] = [];
  // The glTF reader's reasons, each as its Polish text reads it.
  const whys = ['missing', 'not 32-bit floats', 'type VEC3, expected VEC4', 'a bad count', 'no buffer view (sparse accessors are not read)', 'its buffer is missing', 'outside its buffer', 'a value is not finite', 'count'];
  for (const why of whys) {
    const pl = errorText(Object.assign(new Error('x'), { code: 'gltf-accessor', params: { index: '1', why } }), 'pl');
    for (const w of englishWords(pl)) problems.push(`gltf-accessor (${why}): “${w}” in ${pl}`);
  }
  for (const code of ERROR_CODES.filter((c) => c !== 'gltf-accessor')) {
    const e = Object.assign(new Error('THE ENGLISH MESSAGE'), { code, argument: 'arg', params: SAMPLE });
    const pl = errorText(e, 'pl');
    if (pl === 'THE ENGLISH MESSAGE') problems.push(`${code}: the English message`);
    // Polish quotes with „…”, never with the typewriter's ".
    if (pl.includes('"')) problems.push(`${code}: a " in ${pl}`);
    // What wgpu said stays in its words, and „…” quotes a file's own keyword (BVH's „Frames:”).
    for (const w of englishWords(pl.replace('THE ENGLISH MESSAGE', '').replace(/„[^”]*”/g, ''))) problems.push(`${code}: “${w}” in ${pl}`);
  }
  expect(problems).toEqual([]);
});

/** Every range text the Rust sources quote in an out-of-range error (`range: "…"`, or a check's last argument). */
function rustRanges(): Set<string> {
  const out = new Set<string>();
  for (const crate of ['anim-core', 'anim-wasm', 'anim-render']) {
    for (const f of rustFiles(join(CRATES, crate, 'src'))) {
      const s = readFileSync(f, 'utf8');
      for (const m of s.matchAll(/range: "([^"]+)"/g)) out.add(m[1]!);
      for (const m of s.matchAll(/\b(?:out_of_range|within)\([^;]*?"([^"]+)"\)/g)) out.add(m[1]!);
      for (const m of s.matchAll(/(?:symmetric_bound|count_bound)!\([\s\S]*?(\w+_RANGE) = ([\d.e]+)\s*\)/g)) out.add(m[0].includes('symmetric') ? `[-${m[2]}, ${m[2]}]` : `[1, ${m[2]}]`);
    }
  }
  return out;
}

test('every range an error quotes reads as Polish in a Polish message', () => {
  const ranges = rustRanges();
  expect(ranges.size).toBeGreaterThan(30);
  // A range with a word in it (two letters or more, not an exponent) must have been translated.
  const worded = (r: string) => /[A-Za-z]{2,}/.test(r.replace(/\d[eE][-+]?\d+/g, ''));
  const english = [...ranges].map((r) => [r, rangePl(r)] as const).filter(([r, pl]) => englishWords(pl).length > 0 || (worded(r) && pl === r));
  expect(english).toEqual([]);
  expect([...ranges].filter(worded).length).toBeGreaterThan(8);
  expect(rangePl('[0.001, 1e4]')).toBe('[0,001; 1e4]');
  expect(rangePl('(0, ∞)')).toBe('(0; ∞)');
  expect(rangePl('[0.002, radius]')).toBe('[0,002; promień]');
  expect(rangePl('1e-6 and more')).toBe('1e-6 and more');
  const e = Object.assign(new Error('options.radius: …'), { code: 'out-of-range', argument: 'options.radius', params: { value: 5, range: "the fluid's own radius and box" } });
  expect(errorText(e, 'pl')).toContain('promień i pudło');
});
