// The audits of every demo, one visit each (lib/audit.mjs): axe-core, Polish words and decimal commas, the
// slides' formulas and their font, touch targets, the layout at 390 px and in a 640 px embed (with the
// machine's fonts and a wide stand-in), and the README's 900×560 embed. This tier audits each demo in Polish
// on a phone and embedded in one language; tests/soak/audit.test.mjs audits the rest of the matrix.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { englishWords } from '../lib/polish-words.mjs';
import { usePlayground } from './lib/app.mjs';
import { FAST_MATRIX, audit, auditIndex } from './lib/audit.mjs';

const app = usePlayground();

describe('the index', () => {
  for (const lang of ['pl', 'en']) test(`the index (${lang}): axe${lang === 'pl' ? ', no English words' : ''}`, () => auditIndex(app, lang));
});

describe('every demo, audited in one visit', () => {
  for (const c of FAST_MATRIX) test(`${c.demo} (${c.lang}, ${c.frame})`, () => audit(app, c));
});

test('the word check catches English and lets the lecture\'s terms through', () => {
  assert.deepEqual(englishWords('forward i up oraz q (camera)'), ['forward', 'up', 'camera']);
  assert.deepEqual(englishWords('odchylenie (yaw), gimbal lock, kierunek „Up”, slerp i mat3ToYpr'), []);
});
