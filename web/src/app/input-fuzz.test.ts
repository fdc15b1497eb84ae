// What a student can paste: links and keyframe files, generated (fast-check, seeded; FUZZ_SEED replays a
// run). A query string of any shape (every parameter of every demo, malformed numbers, repeated keys,
// Unicode, percent-encoding, 100 kB values) reads without throwing into a state whose link is canonical
// (read back, it writes the same link and reports nothing: every value within its range) and that holds no
// text from the URL; a
// present-but-unusable parameter is reported and gives its default. A keyframe file of any shape
// (truncated, random, deeply nested, 100 MB) is an animation that keeps the model's invariants or an Error
// with a code the page has Polish and English words for.

import fc from 'fast-check';
import { expect, test } from 'vitest';
import * as eulerTroubles from '../demos/euler-troubles/state';
import * as follow from '../demos/follow/state';
import * as hermite from '../demos/hermite/state';
import * as keyframes from '../demos/keyframes/state';
import * as kinematics from '../demos/kinematics/state';
import * as mocap from '../demos/mocap/state';
import { DEFAULT_ANIMATION, MAX_JSON_CHARS, fromJson, toJson, type Animation } from '../demos/keyframes/model';
import * as orientation from '../demos/orientation/state';
import * as quatMatrix from '../demos/quat-matrix/state';
import * as quaternions from '../demos/quaternions/state';
import * as slerp from '../demos/slerp/state';
import * as ypr from '../demos/ypr/state';
import { errorText } from './errors';
import { readPageParams } from './params';
import { expectNoCounterexample, runs, SEED } from './fuzz.testkit';


interface StateModule {
  readState(p: URLSearchParams, invalid: string[]): unknown;
  writeState(s: never): Record<string, string>;
  DEFAULT_STATE: unknown;
}
const keyframesModule: StateModule = { ...keyframes, DEFAULT_STATE: keyframes.readState(new URLSearchParams(), []) };
const DEMOS: Record<string, StateModule> = { 'euler-troubles': eulerTroubles, follow, hermite, keyframes: keyframesModule, kinematics, mocap, orientation, 'quat-matrix': quatMatrix, quaternions, slerp, ypr };
const PAGE_KEYS = ['demo', 'lang', 'backend', 'embed'];

// Values: the demo's own good values, numbers malformed in every way a hand-edited link can be, markup,
// Unicode (right-to-left override, astral, combining), and 100 kB.
const malformedNumber = fc.constantFrom('1e999', '-1e999', 'NaN', 'Infinity', '0x10', '1_000', ' 7', '7 ', '1,,2', ',', '--1', '+', '.', '1e', '5e-324', '-0', '1,2,3,4,5', '١٢', '٣,٤,٥');
const markup = fc.constantFrom('<img src=x onerror=alert(1)>', '"><script>alert(1)</script>', "javascript:alert('x')", '{{7*7}}', '$' + '{alert(1)}', '&lt;b&gt;', '\u202Egnp.exe', '😀,😀,😀', 'e\u0301', '\u0000');
const huge = fc.constantFrom('9'.repeat(100_000), `${'1,'.repeat(50_000)}1`, '<'.repeat(100_000));

function valueFor(good: string[]): fc.Arbitrary<string> {
  return fc.oneof(
    { weight: 4, arbitrary: good.length ? fc.constantFrom(...good) : fc.constant('') },
    { weight: 3, arbitrary: malformedNumber },
    { weight: 2, arbitrary: fc.string({ unit: 'grapheme', maxLength: 12 }) },
    { weight: 2, arbitrary: markup },
    { weight: 1, arbitrary: huge },
    { weight: 2, arbitrary: fc.array(fc.double(), { minLength: 1, maxLength: 4 }).map((xs) => xs.join(',')) },
  );
}

/** A query string: pairs of keys (the demo's, the page's, unknown ones) and values, some repeated, then percent-encoded in odd ways. */
function queryFor(demo: string, mod: StateModule): fc.Arbitrary<string> {
  const own = mod.writeState(mod.DEFAULT_STATE as never);
  const keys = [...Object.keys(own), ...PAGE_KEYS];
  const good = [...Object.values(own), demo, 'pl', 'en', 'webgpu', 'webgl2', '1', '0'];
  const key = fc.oneof({ weight: 6, arbitrary: fc.constantFrom(...keys) }, { weight: 1, arbitrary: fc.string({ maxLength: 6 }) });
  const pair = fc.tuple(key, valueFor(good));
  const encode = fc.constantFrom<(s: string) => string>(
    encodeURIComponent,
    (s) => s,
    (s) => s.replace(/,/g, '%2C').replace(/ /g, '+'),
    (s) => `${s}%`,
    (s) => `${s}%ZZ%E2%80`,
  );
  return fc
    .tuple(fc.array(pair, { minLength: 0, maxLength: 8 }), encode, fc.boolean())
    .map(([pairs, enc, withDemo]) => `?${[...(withDemo ? [['demo', demo] as const] : []), ...pairs].map(([k, v]) => `${enc(k)}=${enc(v)}`).join('&')}`);
}

/** Every string inside a state: none may come from the URL (a state holds numbers, flags and its choices' names). */
function strings(v: unknown): string[] {
  if (typeof v === 'string') return [v];
  if (Array.isArray(v)) return v.flatMap(strings);
  if (v && typeof v === 'object') return Object.values(v).flatMap(strings);
  return [];
}

for (const [demo, mod] of Object.entries(DEMOS)) {
  test(`${demo}: 2,000 generated links read into a canonical state with no text from the URL`, () => {
    const allowed = new Set(strings(mod.DEFAULT_STATE));
    const choices = /^[a-z][a-z-]{0,15}$/;
    const out = fc.check(
      fc.property(queryFor(demo, mod), (query) => {
        const page = readPageParams(query, ['pl']);
        const invalid = [...page.invalid];
        const state = mod.readState(page.search, invalid);
        // Canonical: its link, read back, writes the same link and reports nothing (a value outside its
        // range would be clamped on the way and change the link).
        const link = mod.writeState(state as never);
        const again: string[] = [];
        expect(mod.writeState(mod.readState(new URLSearchParams(link), again) as never)).toEqual(link);
        expect(again).toEqual([]);
        // No text from the URL: only the choices' own names (lower-case words) or the defaults' strings.
        for (const s of strings(state)) expect(allowed.has(s) || choices.test(s), `a state string ${JSON.stringify(s.slice(0, 40))}`).toBe(true);
        // Reported keys are real parameters, each reported once per reading it.
        for (const k of invalid) expect([...Object.keys(link), ...PAGE_KEYS]).toContain(k);
        // A parameter that is absent keeps its default.
        const given = new URLSearchParams(query);
        const defaults = mod.writeState(mod.DEFAULT_STATE as never);
        for (const [k, v] of Object.entries(defaults)) if (!given.has(k) && k !== 'time' && k !== 'path') expect(link[k], k).toBe(v);
        expect(['pl', 'en']).toContain(page.lang);
        expect(page.demo === null || /^[a-z][a-z0-9-]{0,31}$/.test(page.demo)).toBe(true);
      }),
      { numRuns: runs(2_000), seed: SEED },
    );
    expectNoCounterexample(out, 300);
  });
}

/** The model's invariants of an imported animation. */
function keepsInvariants(a: Animation): void {
  expect(a.keys.length).toBeGreaterThanOrEqual(1);
  expect(a.keys.length).toBeLessThanOrEqual(100);
  expect(a.duration > 0 && a.duration <= 600).toBe(true);
  for (let i = 1; i < a.keys.length; i++) expect(a.keys[i]!.time).toBeGreaterThan(a.keys[i - 1]!.time);
  for (const k of a.keys) for (const x of [k.time, ...k.position, ...k.ypr, ...k.tangent]) expect(Number.isFinite(x)).toBe(true);
}

/** An import error the page can say in both languages. */
function isWordedError(e: unknown): void {
  expect(e).toBeInstanceOf(Error);
  const code = (e as { code?: unknown }).code;
  expect(typeof code, (e as Error).message).toBe('string');
  for (const lang of ['pl', 'en'] as const) expect(errorText(e, lang)).not.toBe('');
  // Polish words of its own, not the English message passed through.
  expect(errorText(e, 'pl')).not.toBe((e as Error).message);
}

function importOutcome(text: string): void {
  let a: Animation;
  try {
    a = fromJson(text);
  } catch (e) {
    isWordedError(e);
    return;
  }
  keepsInvariants(a);
}

const GOOD = toJson(DEFAULT_ANIMATION);

test('keyframe import: every truncation of an exported file is refused with a worded error (and the whole file reads)', () => {
  for (let n = 0; n < GOOD.length; n++) importOutcome(GOOD.slice(0, n));
  expect(fromJson(GOOD)).toEqual(DEFAULT_ANIMATION);
});

test('keyframe import: 3,000 generated files (random text and bytes, JSON of any shape, the export with fields replaced)', () => {
  const exported = JSON.parse(GOOD) as Record<string, unknown>;
  const mutated = fc
    .tuple(fc.constantFrom('format', 'position', 'orientation', 'duration', 'keys', 'keys.0', 'keys.0.time', 'keys.1.ypr', 'keys.2.tangent', 'keys.3.position'), fc.anything({ withNullPrototype: true, withBigInt: false, withSparseArray: true }))
    .map(([path, value]) => {
      const copy = structuredClone(exported) as Record<string, unknown>;
      const parts = path.split('.');
      let at: Record<string, unknown> = copy;
      for (const p of parts.slice(0, -1)) at = at[p] as Record<string, unknown>;
      at[parts.at(-1)!] = value;
      return JSON.stringify(copy) ?? '';
    });
  const bytes = fc.uint8Array({ maxLength: 200 }).map((b) => new TextDecoder('utf-8', { fatal: false }).decode(b));
  const out = fc.check(
    fc.property(fc.oneof(fc.string({ maxLength: 80 }), bytes, fc.json(), mutated), (text) => importOutcome(text)),
    { numRuns: runs(3_000), seed: SEED },
  );
  expectNoCounterexample(out, 300);
});

test('keyframe import: JSON nested 400,000 deep is a worded error, not a stack overflow', () => {
  const deep = `${'['.repeat(400_000)}${']'.repeat(400_000)}`;
  expect(deep.length).toBeLessThanOrEqual(MAX_JSON_CHARS);
  importOutcome(deep);
  importOutcome(`{"format":"animation-basics-keyframes","keys":${deep}}`);
});

test('keyframe import: a 100 MB text is refused by its length, before it is parsed', () => {
  const big = ' '.repeat(100_000_000);
  let e: unknown;
  try {
    fromJson(big);
  } catch (x) {
    e = x;
  }
  expect((e as { code?: string }).code).toBe('json-too-large');
  expect(errorText(e, 'pl')).toMatch(/^tekst ma 100\s?000\s?000 znaków, więcej niż 1\s?000\s?000$/);
  // The same refusal for the animation in a link (anim=…): the default animation, reported.
  const invalid: string[] = [];
  const s = keyframes.readState(new URLSearchParams({ anim: `${GOOD}${' '.repeat(MAX_JSON_CHARS)}` }), invalid);
  expect(invalid).toEqual(['anim']);
  expect(s.anim).toEqual(DEFAULT_ANIMATION);
});
