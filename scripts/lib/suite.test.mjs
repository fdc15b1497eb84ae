// The suite's bookkeeping: JUnit times read back, the slowest tests found, parts that need a failed part not
// run, and the table printed with every part.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { formatTable, parseJUnit, runParts, slowestTests } from './suite.mjs';

const NODE_XML = `<?xml version="1.0" encoding="utf-8"?>
<testsuites>
  <testsuite name="every demo on webgpu" time="3.5" tests="2">
    <testcase name="slerp: ready &amp; drawn" time="1.250" classname="test"/>
    <testcase name="hermite: &quot;u&quot; moves" time="2.250" classname="test">
      <failure message="x"/>
    </testcase>
  </testsuite>
  <testcase name="top level" time="0.010" classname="test"/>
</testsuites>`;

test('parseJUnit: every testcase with its time, entities decoded, nested or not', () => {
  assert.deepEqual(parseJUnit(NODE_XML), [
    { name: 'slerp: ready & drawn', suite: 'every demo on webgpu', secs: 1.25 },
    { name: 'hermite: "u" moves', suite: 'every demo on webgpu', secs: 2.25 },
    { name: 'top level', suite: '', secs: 0.01 },
  ]);
});

test('slowestTests: across files, slowest first, named after the file they came from', () => {
  const dir = mkdtempSync(join(tmpdir(), 'suite-'));
  writeFileSync(join(dir, 'e2e.xml'), NODE_XML);
  writeFileSync(join(dir, 'vitest.xml'), '<testsuites><testsuite><testcase classname="src/a.test.ts" name="fuzz" time="3.1"></testcase></testsuite></testsuites>');
  assert.deepEqual(
    slowestTests(dir, 2).map((t) => [t.runner, t.name, t.secs]),
    [['vitest', 'fuzz', 3.1], ['e2e', 'hermite: "u" moves', 2.25]],
  );
  assert.deepEqual(slowestTests(join(dir, 'absent')), []);
});

test('runParts: a failure is reported and the parts that need it are not run; the others still run', async () => {
  const ran = [];
  const rows = await runParts([
    ['a', async () => ran.push('a')],
    ['b', async () => { throw new Error('b broke'); }],
    ['c', async () => ran.push('c'), ['b']],
    ['d', async () => ({ skipped: 'nothing changed' }), ['a']],
  ]);
  assert.deepEqual(ran, ['a']);
  assert.deepEqual(rows.map((r) => [r.name, r.status, r.note]), [
    ['a', 'passed', undefined],
    ['b', 'failed', 'b broke'],
    ['c', 'not run', 'needs b'],
    ['d', 'skipped', 'nothing changed'],
  ]);
});

test('formatTable: a row a part with its time and result, the total, then the slowest tests', () => {
  const text = formatTable(
    [{ name: 'lint', secs: 12.34, status: 'passed' }, { name: 'browser tests', secs: 100, status: 'failed', note: 'exit code 1' }],
    [{ name: 'slow one', suite: 'x.test.mjs', secs: 9.5, runner: 'e2e' }],
    112.34,
  );
  assert.equal(text, [
    'part               time  result',
    'lint             12.3 s  passed',
    'browser tests   100.0 s  failed (exit code 1)',
    'total           112.3 s',
    '',
    'the slowest tests:',
    '   9.5 s  e2e: x.test.mjs › slow one',
  ].join('\n'));
});
