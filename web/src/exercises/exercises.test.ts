// The exercises: the checker (tolerances, q and −q as each exercise states, wrapped angles, choices), seeds that
// repeat and stay in their ranges, problem sets and answers through the URL, and every exercise of the
// catalogue with its defaults and 25 seeds: a truth of the right shape that scores itself 1 and a wrong answer 0,
// a demo state its demo reads without complaint, a prompt with every parameter filled, in Polish without English.

import { readFileSync } from 'node:fs';
import { beforeAll, expect, test } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import initBodies, * as b from '../wasm/bodies/anim_bodies.js';
import type { BodiesApi } from '../app/runtime';
import { DEMOS } from '../demos/registry';
import { englishWords } from '../../../tests/lib/polish-words.mjs';
import { check } from './check';
import { EXERCISES } from './catalogue';
import { draw, generator, itemSeed, narrow } from './seed';
import { paramsOf, promptText } from './session';
import { decodeAnswers, decodeSet, encodeAnswers, encodeSet, validSet } from './sets';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
  await initBodies({ module_or_path: readFileSync(new URL('../wasm/bodies/anim_bodies_bg.wasm', import.meta.url)) });
});
const api = { ...m, Skeleton: b.Skeleton, Bvh: b.Bvh, RigidBody: b.RigidBody, PlanarArm: b.PlanarArm, MassSpring: b.MassSpring, ParticleSystem: b.ParticleSystem, Fluid: b.Fluid, Flock: b.Flock, Sky: b.Sky, Skin: b.Skin, Retarget: b.Retarget } as unknown as BodiesApi;
const states = import.meta.glob<{ readState(p: URLSearchParams, invalid: string[]): unknown }>('../demos/*/state.ts', { eager: true });

test('the checker: within the tolerance 1, outside 0; q and −q as stated; angles wrapped; choices', () => {
  expect(check(api, { kind: 'number', tolerance: 0.01 }, [0.505], [0.5])).toEqual({ score: 1, error: expect.closeTo(0.005, 12) });
  expect(check(api, { kind: 'number', tolerance: 0.01 }, [0.52], [0.5]).score).toBe(0);
  expect(check(api, { kind: 'vector', n: 3, tolerance: 0.01 }, [1, 2, 3.02], [1, 2, 3]).score).toBe(0);
  const q = [0.5, 0.5, -0.5, 0.5], minus = q.map((v) => -v);
  expect(check(api, { kind: 'quaternion', sign: 'rotation', tolerance: 1e-3 }, minus, q).score).toBe(1);
  expect(check(api, { kind: 'quaternion', sign: 'exact', tolerance: 1e-3 }, minus, q).score).toBe(0);
  expect(check(api, { kind: 'quaternion', sign: 'exact', tolerance: 1e-3 }, q, q).score).toBe(1);
  // An orientation: the angle of the rotation between guess and truth, q ≡ −q.
  const yaw = (d: number) => Array.from(m.yprToQuat((d * Math.PI) / 180, 0, 0));
  expect(check(api, { kind: 'orientation', tolerance: 10 }, yaw(38), yaw(30))).toEqual({ score: 1, error: expect.closeTo(8, 9) });
  expect(check(api, { kind: 'orientation', tolerance: 10 }, yaw(41), yaw(30)).score).toBe(0);
  expect(check(api, { kind: 'orientation', tolerance: 10 }, yaw(30).map((v) => -v), yaw(30)).score).toBe(1);
  // 179° and −179° are 2° apart, not 358°.
  expect(check(api, { kind: 'angles', n: 1, tolerance: 2.5 }, [179], [-179])).toEqual({ score: 1, error: expect.closeTo(2, 9) });
  expect(check(api, { kind: 'angles', n: 1, tolerance: 1 }, [179], [-179]).score).toBe(0);
  const choice = { kind: 'choice' as const, options: () => [] };
  expect(check(api, choice, 'a', 'a').score).toBe(1);
  expect(check(api, choice, 'b', 'a').score).toBe(0);
  // A wrong count or a non-finite number is wrong, never an exception.
  expect(check(api, { kind: 'vector', n: 3, tolerance: 1 }, [1, 2], [1, 2, 3]).score).toBe(0);
  expect(check(api, { kind: 'number', tolerance: 1 }, [Number.NaN], [0]).score).toBe(0);
});

test('seeds repeat, stay in their ranges and on their steps; no seed gives the slide’s numbers', () => {
  const ranges = { a: { min: -1, max: 1, step: 0.1 }, b: { values: [30, 60, 120] } };
  expect(draw(ranges, { a: 0.25, b: 60 }, null)).toEqual({ a: 0.25, b: 60 });
  const seen = new Set<string>();
  for (let seed = 1; seed < 200; seed++) {
    const p = draw(ranges, { a: 0, b: 30 }, seed);
    expect(draw(ranges, { a: 0, b: 30 }, seed)).toEqual(p);
    expect(p.a).toBeGreaterThanOrEqual(-1);
    expect(p.a).toBeLessThanOrEqual(1);
    expect(Math.abs(p.a! * 10 - Math.round(p.a! * 10))).toBeLessThan(1e-9);
    expect([30, 60, 120]).toContain(p.b);
    seen.add(JSON.stringify(p));
  }
  // 21 × 3 combinations: 199 seeds reach most of them.
  expect(seen.size).toBeGreaterThan(40);
  const items = new Set(Array.from({ length: 20 }, (_, i) => itemSeed(12345, i)));
  expect(items.size).toBe(20);
  expect(itemSeed(12345, 3)).toBe(itemSeed(12345, 3));
  // A lecturer's narrower range: on the same grid, within it; values filtered.
  expect(narrow({ min: -1, max: 1, step: 0.1 }, [0.25, 0.62])).toEqual({ min: 0.3, max: 0.6, step: 0.1 });
  expect(narrow({ values: [30, 60, 120] }, [50, 200])).toEqual({ values: [60, 120] });
  expect(narrow({ min: 0, max: 1, step: 0.5 }, [0.6, 0.9])).toEqual({ min: 0, max: 1, step: 0.5 });
  for (let seed = 1; seed < 100; seed++) {
    const p = draw(ranges, { a: 0, b: 30 }, seed, { a: [0.25, 0.62], b: [50, 200] });
    expect(p.a).toBeGreaterThanOrEqual(0.3 - 1e-12);
    expect(p.a).toBeLessThanOrEqual(0.6 + 1e-12);
    expect([60, 120]).toContain(p.b);
  }
  const g = generator(7), h = generator(7);
  for (let i = 0; i < 10; i++) expect(g()).toBe(h());
});

test('problem sets and answers travel in the URL and come back; anything else is refused', () => {
  const set = { v: 1 as const, title: 'Kolokwium — ćwiczenie', items: [{ demo: 'slerp', exercise: 'third' }, { demo: 'ypr', exercise: 'entry', seed: 0, note: 'bez kalkulatora' }, { demo: 'follow', exercise: 'filter', seed: 42, tolerance: 0.01, ranges: { n: [2, 4] as [number, number] } }] };
  expect(decodeSet(encodeSet(set))).toEqual(set);
  expect(encodeSet(set)).toMatch(/^[A-Za-z0-9_-]+$/);
  expect(decodeSet('not base64!')).toBeNull();
  for (const bad of [{ v: 2, items: set.items }, { v: 1, items: [] }, { v: 1, items: [{ demo: '<b>', exercise: 'x' }] }, { v: 1, items: [{ demo: 'a', exercise: 'b', seed: -1 }] }, { v: 1, items: [{ demo: 'a', exercise: 'b', tolerance: 0 }] }, { v: 1, items: [{ demo: 'a', exercise: 'b', ranges: { n: [3, 1] } }] }, { v: 1, items: [{ demo: 'a', exercise: 'b', ranges: { n: 'x' } }] }]) {
    expect(validSet(bad)).toBeNull();
  }
  const answers = [{ a: [0.5, 0.25], ms: 12000 }, null, { a: 'q2', ms: 3000 }];
  expect(decodeAnswers(encodeAnswers(answers))).toEqual(answers);
  expect(decodeAnswers('garbage')).toEqual([]);
});

test('every demo has at least two exercises', () => {
  const missing = DEMOS.filter((d) => EXERCISES.filter((e) => e.demo === d.id).length < 2).map((d) => d.id);
  expect(missing).toEqual([]);
});

for (const ex of EXERCISES) {
  test(`${ex.demo}/${ex.id}: its truth scores 1, a wrong answer 0, its demo reads the state, its prompt is whole`, () => {
    const seeds = [null, ...Array.from({ length: 25 }, (_, i) => 1000 + 7919 * i)];
    for (const seed of seeds) {
      const p = paramsOf(api, ex, seed);
      const truth = ex.truth(api, p);
      const kind = ex.answer;
      if (kind.kind === 'choice') {
        const ids = kind.options(api, p, 'pl').map((o) => o.id);
        expect(ids).toContain(truth);
        expect(check(api, kind, truth, truth).score).toBe(1);
        expect(check(api, kind, ids.find((i) => i !== truth)!, truth).score).toBe(0);
      } else {
        const n = kind.kind === 'number' ? 1 : kind.kind === 'point' ? 2 : kind.kind === 'quaternion' || kind.kind === 'orientation' ? 4 : kind.n;
        expect(truth.length, `${seed}`).toBe(n);
        expect((truth as number[]).every(Number.isFinite)).toBe(true);
        expect(check(api, kind, truth as number[], truth).score).toBe(1);
        // Off by three tolerances: a number moved, or an orientation turned that far about x.
        const off = kind.kind === 'orientation'
          ? Array.from(api.quatMul(truth as number[], api.quatFromAxisAngle([1, 0, 0], (3 * kind.tolerance * Math.PI) / 180)))
          : (truth as number[]).map((v, i) => (i === 0 ? v + 3 * kind.tolerance : v));
        expect(check(api, kind, off, truth).score).toBe(0);
        if (kind.kind === 'orientation') {
          // −q is the same orientation: full marks.
          expect(check(api, kind, (truth as number[]).map((v) => -v), truth).score).toBe(1);
        }
      }
      const state = ex.setup(api, p);
      const mod = states[`../demos/${ex.demo}/state.ts`];
      expect(mod, `${ex.demo} has a state module`).toBeDefined();
      const invalid: string[] = [];
      mod!.readState(new URLSearchParams(state), invalid);
      expect(invalid, JSON.stringify(state)).toEqual([]);
      for (const lang of ['pl', 'en'] as const) expect(promptText({ exercise: ex, params: p }, lang)).not.toMatch(/\{\w+\}/);
    }
    // The prompt as shown (its placeholders' names are not words of the page).
    expect(englishWords(`${ex.title.pl} ${promptText({ exercise: ex, params: paramsOf(api, ex, null) }, 'pl')}`)).toEqual([]);
    expect(ex.prompt.pl).not.toBe(ex.prompt.en);
    expect(DEMOS.some((d) => d.id === ex.demo)).toBe(true);
  });
}

test('kinematics/ccd: after one CCD iteration the tip lies on the ray from the shoulder to the target (its last turn)', () => {
  const ex = EXERCISES.find((e) => e.demo === 'kinematics' && e.id === 'ccd')!;
  for (const seed of [null, ...Array.from({ length: 20 }, (_, i) => 31 + 97 * i)]) {
    const p = paramsOf(api, ex, seed);
    const [x, y] = ex.truth(api, p) as number[];
    const phi = (p.phi! * Math.PI) / 180;
    // The shoulder's turn, CCD's last, points the tip at T: the tip's angle is φ.
    const r = Math.hypot(x!, y!);
    expect(x! / r, `${seed}`).toBeCloseTo(Math.cos(phi), 9);
    expect(y! / r, `${seed}`).toBeCloseTo(Math.sin(phi), 9);
    // The elbow's turn before it kept the links' lengths: the tip within their reach, at least |2 − 1.6|.
    expect(r).toBeLessThanOrEqual(3.6 + 1e-9);
    expect(r).toBeGreaterThanOrEqual(0.4 - 1e-9);
  }
});

test('particles/landing: anim-core’s spark lands within the tolerance of the projectile’s closed form', () => {
  const ex = EXERCISES.find((e) => e.demo === 'particles' && e.id === 'landing')!;
  const kind = ex.answer as Extract<typeof ex.answer, { kind: 'point' }>;
  let worst = 0;
  for (const seed of [null, ...Array.from({ length: 30 }, (_, i) => 17 + 101 * i)]) {
    const p = paramsOf(api, ex, seed);
    const th = (p.th! * Math.PI) / 180;
    const [vx, vy] = [p.v! * Math.cos(th), p.v! * Math.sin(th)];
    // y(t) = h + vy t − g t²/2 = 0 at its positive root.
    const t = (vy + Math.sqrt(vy * vy + 2 * 9.81 * p.h!)) / 9.81;
    const [x, y] = ex.truth(api, p) as number[];
    expect(y).toBe(0);
    worst = Math.max(worst, Math.abs(x! - vx * t));
  }
  // The fixed step (1/120 s) stops the spark within one step's travel of the exact point: a right answer scores.
  expect(worst).toBeLessThan(kind.tolerance / 2);
  expect(worst).toBeGreaterThan(0);
});
