// Errors in the page's language: the JS API's errors carry a code and parameters, and the page has its own
// Polish (and English) text for each code the demos can meet.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { fromJson } from '../demos/keyframes/model';
import { parseExpression } from '../ui/expr';
import { setNumberLanguage } from '../ui/numbers';
import { errorText } from './errors';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error('expected an error');
}

test('API errors in Polish, with their parameters', () => {
  setNumberLanguage('pl');
  expect(errorText(thrown(() => m.quatFromAxisAngle([0, 0, 0], 1)), 'pl')).toBe('axis: wektor ma długość zero, więc nie wyznacza kierunku');
  expect(errorText(thrown(() => m.quatMul([1, 0, 0], [1, 0, 0, 0])), 'pl')).toBe('a: potrzeba 4 liczb, jest 3');
  expect(errorText(thrown(() => m.mat3ToQuat([0, -0.5, 0.5, 0.5, 0.5, 0, -0.5, 0, 0.5])), 'pl')).toBe('m: to nie jest macierz obrotu (wyznacznik 0,25)');
  expect(errorText(thrown(() => m.easeIn(0, 1, 2, 3, 3, 3)), 'pl')).toMatch(/^przedział \[3, 3\] jest pusty/);
  setNumberLanguage('en');
  expect(errorText(thrown(() => m.mat3ToQuat([0, -0.5, 0.5, 0.5, 0.5, 0, -0.5, 0, 0.5])), 'en')).toBe('m: the matrix is not a rotation (determinant 0.25)');
});

test('the keyframe import and the answer reader speak Polish too', () => {
  expect(errorText(thrown(() => fromJson('{')), 'pl')).toBe('to nie jest poprawny JSON');
  expect(errorText(thrown(() => fromJson('{"format": "nope"}')), 'pl')).toMatch(/^pole format musi mieć wartość/);
  expect(errorText(thrown(() => parseExpression('x')), 'pl')).toBe('nie rozumiem „x”');
});

test('a BVH file refused keeps its reason, in Polish too', () => {
  setNumberLanguage('pl');
  const open = 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  JOINT Spine\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n';
  expect(errorText(thrown(() => m.Bvh.parse(open)), 'pl')).toMatch(/^wiersz \d+, kolumna \d+: nawiasy klamrowe nie tworzą par: plik kończy się wewnątrz stawu \(brakuje „}”\)$/);
  expect(errorText(thrown(() => m.Bvh.parse(open)), 'en')).toMatch(/unbalanced braces: the file ends inside a joint \(a '}' is missing\)$/);
  const twice = 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Zrotation Zrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0\n';
  expect(errorText(thrown(() => m.Bvh.parse(twice)), 'pl')).toMatch(/zła hierarchia: kanał jest wymieniony dwa razy$/);
  setNumberLanguage('en');
});

test('an error without a known code keeps its own message', () => {
  expect(errorText(new Error('something else'), 'pl')).toBe('something else');
  expect(errorText('text', 'pl')).toBe('text');
});
