// The demos call the math API for every formula (ARCHITECTURE.md, "One place for the mathematics"): no
// trigonometry, square roots, powers, logarithms or arithmetic on π of their own. Drawing code that only
// maps numbers to pixels may use them on a line marked `// pixels only`; a named constant may be made of
// π once (`export const DEG = Math.PI / 180`).

import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { expect, test } from 'vitest';

const DEMOS = new URL('.', import.meta.url).pathname;
/** The exercises: their truths are the math API's too. */
const EXERCISES = new URL('../exercises/', import.meta.url).pathname;
const FORBIDDEN = [
  /\bMath\.(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|hypot|sqrt|cbrt|exp|expm1|log|log1p|log10|log2|pow)\b/,
  // `x ** y`: a power (a square is a formula too).
  /\*\*/,
  // Arithmetic on π: `2 * Math.PI`, `Math.PI / 2`, `x - Math.PI`.
  /[-+*/%]\s*Math\.PI\b|\bMath\.PI\s*[-+*/%]/,
];
/** A named constant of π, defined once: `export const DEG = Math.PI / 180;`. */
const CONSTANT = /^\s*(export\s+)?const\s+[A-Z][A-Z0-9_]*\s*=\s*[^;]*Math\.PI[^;]*;\s*(\/\/.*)?$/;

/** A line of a comment (`//`, `/**`, ` * …`): prose, not code. */
const COMMENT = /^\s*(\/\/|\/\*|\*)/;

function forbidden(line: string): boolean {
  if (COMMENT.test(line) || CONSTANT.test(line) || line.includes('// pixels only')) return false;
  return FORBIDDEN.some((r) => r.test(line));
}

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return sources(p);
    return e.name.endsWith('.ts') && !e.name.endsWith('.test.ts') ? [p] : [];
  });
}

test('no demo and no exercise computes a formula of its own', () => {
  const files = [...sources(DEMOS), ...sources(EXERCISES)];
  expect(files.length).toBeGreaterThan(9);
  const found = files.flatMap((f) =>
    readFileSync(f, 'utf8')
      .split('\n')
      .map((line, i) => ({ line, at: `${f}:${i + 1}` }))
      .filter(({ line }) => forbidden(line))
      .map(({ line, at }) => `${at}: ${line.trim()}`),
  );
  expect(found).toEqual([]);
});

test('the rule catches a formula', () => {
  expect(forbidden('const phi = 2 * Math.atan2(a, b);')).toBe(true);
  expect(forbidden('const d = (x - y) ** 2;')).toBe(true);
  expect(forbidden('const e = Math.log10(Math.abs(x));')).toBe(true);
  expect(forbidden('const turn = angle - Math.PI / 2;')).toBe(true);
  expect(forbidden('const a = (s.tilt * Math.PI) / 180;')).toBe(true);
  expect(forbidden('const n = Math.round(x);')).toBe(false);
  expect(forbidden('export const DEG = Math.PI / 180;')).toBe(false);
  expect(forbidden('const x = Math.sqrt(a); // pixels only')).toBe(false);
  expect(forbidden('let x = Math.PI;')).toBe(false);
  expect(forbidden(' * The cloth: 16 × 16 points, 5³ … (a ** b in prose)')).toBe(false);
});

// The bindings (crates/anim-wasm) only translate: no float method of their own on a number (a length, a
// root, a sine) and no arithmetic with a literal (a half, a default computed in place). What a rule cannot
// tell apart (a JS array's `.length()`, a comparison with −1) it leaves alone; a line marked
// `// not a formula: …` says why it is none.
const BINDINGS = new URL('../../../crates/anim-wasm/src/', import.meta.url).pathname;
const BINDING_RULES = [
  /\.(sqrt|cbrt|sin|cos|tan|asin|acos|atan|atan2|sin_cos|powi|powf|exp|ln|log10|log2|hypot|length_squared|dot|cross|normalize|distance)\(/,
  /\.length\(\)(?!\s*as\b)/,
  /(?<![=<>!]\s?)[-+*/]\s*\d+\.\d+|\b\d+\.\d+\s*[-+*/](?!\/)/,
];

function bindingFormula(line: string): boolean {
  const code = line.replace(/\/\/.*$/, '');
  if (/^\s*(\/\/|\*)/.test(line) || line.includes('// not a formula')) return false;
  return BINDING_RULES.some((r) => r.test(code));
}

function rustSources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = join(dir, e.name);
    if (e.isDirectory()) return rustSources(p);
    return e.name.endsWith('.rs') ? [p] : [];
  });
}

test('no binding computes a formula of its own', () => {
  const files = rustSources(BINDINGS);
  expect(files.length).toBeGreaterThan(15);
  const found = files.flatMap((f) =>
    readFileSync(f, 'utf8')
      .split('\n')
      .map((line, i) => ({ line, at: `${f.slice(BINDINGS.length)}:${i + 1}` }))
      .filter(({ line }) => bindingFormula(line))
      .map(({ line, at }) => `${at}: ${line.trim()}`),
  );
  expect(found).toEqual([]);
});

test('the bindings rule catches a formula', () => {
  expect(bindingFormula('        let rot = e - 0.5 * m * v.length_squared();')).toBe(true);
  expect(bindingFormula('        Ok(RigidBody { half: size * 0.5 })')).toBe(true);
  expect(bindingFormula('    let n = m.col(c).length();')).toBe(true);
  expect(bindingFormula('        if out.length() as usize != len {')).toBe(false);
  expect(bindingFormula('            if x == -1.0 {')).toBe(false);
  expect(bindingFormula('    /// `‖Rᵀ L‖` = 0.5 * x')).toBe(false);
  expect(bindingFormula('        let k = 1e-5;')).toBe(false);
});
