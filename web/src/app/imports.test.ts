// No module imports one that imports it back, in the page's TypeScript (web/src, type imports included:
// a type-only circle still ties two files together) or in the Rust crates (between a crate's top-level
// modules: a child's `use super::` is its parent's business, not a circle). Each circle found is named
// with its path.

import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { expect, test } from 'vitest';

const WEB = resolve(new URL('..', import.meta.url).pathname);
const CRATES = resolve(WEB, '../../crates');

type Graph = Map<string, Set<string>>;

function files(dir: string, ext: string, skip: (p: string) => boolean = () => false): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    if (skip(p)) return [];
    if (statSync(p).isDirectory()) return files(p, ext, skip);
    return p.endsWith(ext) ? [p] : [];
  });
}

/** The relative imports of a TypeScript source (static, re-exports, dynamic), as written. */
function tsImports(source: string): string[] {
  const out: string[] = [];
  for (const m of source.matchAll(/(?:^|\n)\s*(?:import|export)\b[^'"`;]*?from\s*['"]([^'"]+)['"]/g)) out.push(m[1]!);
  for (const m of source.matchAll(/(?:^|\n)\s*import\s*['"]([^'"]+)['"]/g)) out.push(m[1]!);
  for (const m of source.matchAll(/\bimport\(\s*['"]([^'"]+)['"]\s*\)/g)) out.push(m[1]!);
  return out.filter((s) => s.startsWith('.'));
}

function tsGraph(): Graph {
  const g: Graph = new Map();
  const all = files(WEB, '.ts', (p) => p.includes(`${join(WEB, 'wasm')}`) || p.includes('node_modules') || p.includes(`${join(WEB, 'dist')}`));
  for (const f of all.filter((p) => !p.endsWith('.test.ts') && !p.endsWith('.d.ts'))) {
    const from = relative(WEB, f);
    const to = new Set<string>();
    for (const spec of tsImports(readFileSync(f, 'utf8'))) {
      const base = resolve(dirname(f), spec);
      const target = [base, `${base}.ts`, base.replace(/\.js$/, '.ts'), join(base, 'index.ts')].find((p) => existsSync(p) && statSync(p).isFile() && p.endsWith('.ts'));
      if (target) to.add(relative(WEB, target));
    }
    g.set(from, to);
  }
  return g;
}

/**
 * The top-level modules a Rust source under module `top` refers to through `crate::…` (names the crate
 * root re-exports resolved to their module through `reexports`).
 */
function rustUses(source: string, top: string, modules: ReadonlySet<string>, reexports: ReadonlyMap<string, string>): string[] {
  const code = source.replace(/\/\/[^\n]*/g, '');
  const out = new Set<string>();
  for (const m of code.matchAll(/crate::(\{[^}]*\}|\w+)/g)) {
    const g = m[1]!;
    const names = g.startsWith('{') ? g.slice(1, -1).split(',').map((x) => x.trim().split('::')[0]!) : [g];
    for (const n of names) {
      const t = reexports.get(n) ?? n;
      if (t !== top && modules.has(t)) out.add(t);
    }
  }
  return [...out];
}

function rustGraph(crate: string): Graph {
  const src = join(CRATES, crate, 'src');
  const lib = readFileSync(join(src, 'lib.rs'), 'utf8');
  const reexports = new Map<string, string>();
  for (const m of lib.matchAll(/pub use (\w+)::\{?([\w, ]+)\}?;/g)) for (const n of m[2]!.split(',')) reexports.set(n.trim(), m[1]!);
  const modules = new Set(readdirSync(src).map((n) => n.replace(/\.rs$/, '')).filter((n) => n !== 'lib'));
  const g: Graph = new Map();
  for (const f of files(src, '.rs')) {
    const rel = relative(src, f);
    if (rel === 'lib.rs') continue;
    const top = rel.split('/')[0]!.replace(/\.rs$/, '');
    const key = `${crate}::${top}`;
    const to = g.get(key) ?? new Set<string>();
    for (const t of rustUses(readFileSync(f, 'utf8'), top, modules, reexports)) to.add(`${crate}::${t}`);
    g.set(key, to);
  }
  return g;
}

/** Every circle of `g`, once each (from its smallest node), as the path round it. */
function circles(g: Graph): string[][] {
  const found = new Map<string, string[]>();
  const visit = (start: string, node: string, path: string[], seen: Set<string>) => {
    for (const next of g.get(node) ?? []) {
      if (next === start) {
        const cycle = [...path];
        const min = [...cycle].sort()[0]!;
        const i = cycle.indexOf(min);
        const canonical = [...cycle.slice(i), ...cycle.slice(0, i)];
        found.set(canonical.join(' → '), [...canonical, min]);
      } else if (!seen.has(next) && next > start) {
        seen.add(next);
        visit(start, next, [...path, next], seen);
      }
    }
  };
  for (const start of g.keys()) visit(start, start, [start], new Set([start]));
  return [...found.values()];
}

test('no TypeScript module imports one that imports it back', () => {
  const g = tsGraph();
  expect(g.size).toBeGreaterThan(60);
  expect(g.get('app/runtime.ts')?.has('app/fast-math.ts')).toBe(true);
  expect(circles(g).map((c) => c.join(' → '))).toEqual([]);
});

test('no Rust module imports one that imports it back', () => {
  const g: Graph = new Map();
  for (const crate of ['anim-core', 'anim-render', 'anim-wasm']) for (const [k, v] of rustGraph(crate)) g.set(k, v);
  expect(g.get('anim-core::skeleton')?.has('anim-core::limits')).toBe(true);
  expect(circles(g).map((c) => c.join(' → '))).toEqual([]);
});

test('the readers see the imports and the rule catches a circle', () => {
  expect(tsImports("import type { A } from './a';\nimport { b } from '../b';\nexport { c } from './c';\nconst m = import('./d');\nimport x from 'vitest';")).toEqual(['./a', '../b', './c', './d']);
  const modules = new Set(['ik', 'skeleton', 'quat']);
  const reexports = new Map([['AnimError', 'error']]);
  expect(rustUses('use crate::ik::JointLimit;\nuse crate::{AnimError, quat};\n// crate::skeleton in a comment', 'skeleton', modules, reexports)).toEqual(['ik', 'quat']);
  const g: Graph = new Map([['a', new Set(['b'])], ['b', new Set(['c'])], ['c', new Set(['a'])], ['d', new Set(['a'])]]);
  expect(circles(g)).toEqual([['a', 'b', 'c', 'a']]);
  expect(circles(new Map([['a', new Set(['b'])], ['b', new Set<string>()]]))).toEqual([]);
});
