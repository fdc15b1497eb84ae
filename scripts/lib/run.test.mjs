// The step runner: a finished step leaves nothing pending, and the heartbeat comes when it says.
import { mock, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { heartbeat } from './run.mjs';

test('heartbeat: first line at 20 s, then every 30 s, none after stop()', () => {
  mock.timers.enable({ apis: ['setTimeout', 'Date'] });
  try {
    const said = [];
    const stop = heartbeat((s) => said.push(s));
    mock.timers.tick(19_999);
    assert.deepEqual(said, []);
    mock.timers.tick(1);
    assert.deepEqual(said, [20]);
    mock.timers.tick(30_000);
    assert.deepEqual(said, [20, 50]);
    mock.timers.tick(30_000);
    assert.deepEqual(said, [20, 50, 80]);
    stop();
    mock.timers.tick(120_000);
    assert.deepEqual(said, [20, 50, 80]);
  } finally {
    mock.timers.reset();
  }
});

test('a step that takes 0 s returns at once and lets the process exit', () => {
  // Before the fix a 20 s timer outlived every step, so this script took 20 s to exit.
  const script = `
    const { run } = await import(${JSON.stringify(new URL('./run.mjs', import.meta.url).href)});
    const t = Date.now();
    await run('Doing nothing', process.execPath, ['-e', '']);
    process.stdout.write('RETURNED ' + (Date.now() - t) + '\\n');
  `;
  const started = Date.now();
  const r = spawnSync(process.execPath, ['--input-type=module', '-e', script], { encoding: 'utf8', timeout: 15_000 });
  const wall = Date.now() - started;
  assert.equal(r.status, 0, r.stderr);
  assert.match(r.stdout, /RETURNED \d+/);
  // 20 s is what the leaked timer cost; anything near it is the bug, whatever the machine's speed.
  assert.ok(wall < 10_000, `the process exited ${wall} ms after the step started`);
});
