// The 3D view's words: the solid bodies named with their yaw, pitch, roll and quaternion, helpers left
// out, long scenes cut short; and the live region's throttle (ui/live.ts).

import { readFileSync } from 'node:fs';
import { afterEach, beforeAll, expect, test, vi } from 'vitest';
import init, * as m from '../wasm/math/anim_math.js';
import { LIVE_INTERVAL_MS, LiveRegion } from '../ui/live';
import { setNumberLanguage } from '../ui/numbers';
import { SceneBuilder } from './scene';
import { summarizeBodies } from './summary';

beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

const DEG = Math.PI / 180;
const toYpr = (q: number[]) => m.quatToYpr(q);

test('a solid airplane is named with its angles and quaternion; ghosts, rings and arrows are not', () => {
  setNumberLanguage('en');
  const q = m.yprToQuat(40 * DEG, -33 * DEG, 71 * DEG);
  const scene = new SceneBuilder()
    .body({ rotation: q })
    .body({ rotation: [1, 0, 0, 0], opacity: 0.3 })
    .body({ kind: 'ring', rotation: [1, 0, 0, 0] })
    .body({ kind: 'arrow', rotation: [1, 0, 0, 0] })
    .build();
  const text = summarizeBodies(scene.bodies, 'en', toYpr);
  expect(text).toMatch(/^Airplane: yaw 40°, pitch -?−?33°, roll 71°; q = \(0\.\d{3}; /);
  expect(text.match(/Airplane|Camera/g)).toHaveLength(1);
});

test('Polish words and decimal commas; a camera; more than three bodies are counted', () => {
  setNumberLanguage('pl');
  const b = new SceneBuilder().body({ kind: 'camera', rotation: m.yprToQuat(90 * DEG, 0, 0) });
  for (let i = 0; i < 4; i++) b.body({ rotation: [1, 0, 0, 0] });
  const text = summarizeBodies(b.build().bodies, 'pl', toYpr);
  expect(text).toMatch(/^Kamera: odchylenie 90°, pochylenie 0°, przechylenie 0°; q = \(0,707; /);
  // Two of a kind or more are numbered; beyond three bodies, counted.
  expect(text).toMatch(/\. Samolot 1: .*\. Samolot 2: .*i jeszcze 2…\.$/);
  setNumberLanguage('en');
});

test('an empty scene says so, and a zero quaternion is left out rather than thrown', () => {
  expect(summarizeBodies(new Float32Array(0), 'en', toYpr)).toBe('The 3D view is empty.');
  expect(summarizeBodies(new SceneBuilder().body({ rotation: [0, 0, 0, 0] }).build().bodies, 'en', toYpr)).toBe('The 3D view is empty.');
});

afterEach(() => {
  vi.useRealTimers();
});

test('the live region announces at once, then at most once per interval, the latest text winning', () => {
  vi.useFakeTimers();
  const live = new LiveRegion({}, { textContent: '' } as HTMLElement);
  live.set('a', 0);
  expect(live.element.textContent).toBe('a');
  live.set('b', 10);
  live.set('c', 20);
  expect(live.element.textContent).toBe('a');
  vi.advanceTimersByTime(LIVE_INTERVAL_MS);
  expect(live.element.textContent).toBe('c');
  // The same text again is not announced again.
  live.set('c', 5 * LIVE_INTERVAL_MS);
  expect(vi.getTimerCount()).toBe(0);
});

test('a text given as a function is built only when an announcement is due', () => {
  vi.useFakeTimers();
  const live = new LiveRegion({}, { textContent: '' } as HTMLElement);
  let built = 0;
  const text = (s: string) => () => {
    built++;
    return s;
  };
  live.set(text('a'), 0);
  expect([live.element.textContent, built]).toEqual(['a', 1]);
  for (let i = 1; i <= 50; i++) live.set(text(`frame ${i}`), i);
  expect(built).toBe(1);
  vi.advanceTimersByTime(LIVE_INTERVAL_MS);
  expect([live.element.textContent, built]).toEqual(['frame 50', 2]);
});
