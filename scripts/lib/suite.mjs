// The test suite's own bookkeeping: each part timed and reported (passed, failed, skipped with its reason),
// per-test times read from the JUnit files the runners write into target/test-times/, and the table that
// `npm test` and `npm run test:soak` print at the end (each part's time, then the ten slowest tests).
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './run.mjs';

/** Where the runners write their JUnit XML: one file a runner invocation, cleared at the start of a run. */
export const TIMES_DIR = join(ROOT, 'target', 'test-times');

/** Empties TIMES_DIR, so that the slowest-tests table shows this run's tests only. */
export function clearTimes() {
  rmSync(TIMES_DIR, { recursive: true, force: true });
  mkdirSync(TIMES_DIR, { recursive: true });
}

/** A runner's JUnit file for `name` (created by the runner; TIMES_DIR exists after `clearTimes`). */
export const timesFile = (name) => join(TIMES_DIR, `${name}.xml`);

const xmlText = (s) => s.replace(/&quot;/g, '"').replace(/&apos;/g, "'").replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');

/**
 * Every `<testcase>` of a JUnit XML text as `{ name, suite, secs }`, `suite` the innermost `<testsuite>`
 * around it (node's reporter: the `describe`, or none at the top level; vitest's: the file).
 */
export function parseJUnit(xml) {
  const cases = [];
  const suites = [];
  const attrsOf = (s) => Object.fromEntries([...s.matchAll(/([\w:-]+)="([^"]*)"/g)].map(([, k, v]) => [k, xmlText(v)]));
  for (const m of xml.matchAll(/<(\/?)(testsuite|testcase)\b([^>]*?)(\/?)>/g)) {
    const [, closing, tag, rest, selfClosing] = m;
    if (tag === 'testsuite') {
      if (closing) suites.pop();
      else if (!selfClosing) suites.push(attrsOf(rest).name ?? '');
    } else if (!closing) {
      const a = attrsOf(rest);
      const secs = Number(a.time);
      if (a.name !== undefined && Number.isFinite(secs)) cases.push({ name: a.name, suite: suites.at(-1) ?? '', secs });
    }
  }
  return cases;
}

/** The `n` slowest tests over every JUnit file in `dir`, each with the runner (file name) it came from. */
export function slowestTests(dir = TIMES_DIR, n = 10) {
  if (!existsSync(dir)) return [];
  const all = [];
  for (const f of readdirSync(dir).filter((f) => f.endsWith('.xml'))) {
    for (const c of parseJUnit(readFileSync(join(dir, f), 'utf8'))) all.push({ ...c, runner: f.replace(/\.xml$/, '') });
  }
  return all.sort((a, b) => b.secs - a.secs).slice(0, n);
}

const pad = (s, n) => (s.length >= n ? s : s + ' '.repeat(n - s.length));
const lpad = (s, n) => (s.length >= n ? s : ' '.repeat(n - s.length) + s);
const cut = (s, n) => (s.length <= n ? s : `${s.slice(0, n - 1)}…`);

/**
 * The end-of-run table: one row a part (`{ name, secs, status, note }`, status passed | failed | skipped),
 * the total, then the slowest tests (`{ name, suite, secs, runner }`). Plain text, no colours, so that it
 * reads the same in a terminal and in a CI log.
 */
export function formatTable(parts, slowest, totalSecs) {
  const w = Math.max(...parts.map((p) => p.name.length), 5);
  const rows = [`${pad('part', w)}  ${lpad('time', 8)}  result`];
  for (const p of parts) rows.push(`${pad(p.name, w)}  ${lpad(`${p.secs.toFixed(1)} s`, 8)}  ${p.status}${p.note ? ` (${p.note})` : ''}`);
  rows.push(`${pad('total', w)}  ${lpad(`${totalSecs.toFixed(1)} s`, 8)}`);
  if (slowest.length) {
    rows.push('', 'the slowest tests:');
    for (const t of slowest) rows.push(`${lpad(`${t.secs.toFixed(1)} s`, 8)}  ${cut(`${t.runner}: ${t.suite ? `${t.suite} › ` : ''}${t.name}`, 150)}`);
  }
  return rows.join('\n');
}

/**
 * Runs `parts` (`[name, fn, needs]`: `fn` resolves, rejects, or resolves to `{ skipped: reason }`; `needs`
 * names the earlier parts it cannot run without) in order, timing each. A part whose need failed is
 * reported as not run, with the reason. Resolves to the rows `formatTable` takes.
 */
export async function runParts(parts) {
  const rows = [];
  for (const [name, fn, needs = []] of parts) {
    const missing = needs.filter((n) => rows.find((r) => r.name === n)?.status !== 'passed');
    if (missing.length) {
      rows.push({ name, secs: 0, status: 'not run', note: `needs ${missing.join(', ')}` });
      continue;
    }
    const t0 = Date.now();
    try {
      const r = await fn();
      const secs = (Date.now() - t0) / 1000;
      rows.push(r?.skipped ? { name, secs, status: 'skipped', note: r.skipped } : { name, secs, status: 'passed' });
    } catch (e) {
      rows.push({ name, secs: (Date.now() - t0) / 1000, status: 'failed', note: e.message });
    }
  }
  return rows;
}
