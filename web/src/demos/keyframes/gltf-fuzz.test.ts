// A glTF file of any shape — truncated or mutated exports, random bytes, .glb headers with lying chunk
// lengths, accessors pointing anywhere — is an animation the keyframe model accepts (fromJson of its
// export reads it back) or an Error whose code the page has Polish and English words for. Seeded
// (fast-check; FUZZ_SEED replays a run).

import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { beforeAll, test } from 'vitest';
import { errorText } from '../../app/errors';
import init, * as m from '../../wasm/math/anim_math.js';
import { exportGltf, importGltf } from './gltf';
import { DEFAULT_ANIMATION, fromJson, toJson } from './model';
import { expectNoCounterexample, runs, SEED } from '../../app/fuzz.testkit';


beforeAll(async () => {
  await init({ module_or_path: readFileSync(new URL('../../wasm/math/anim_math_bg.wasm', import.meta.url)) });
});

test('glTF import under generated files: a valid animation, or an Error the page can word', () => {
  const good = JSON.stringify(exportGltf(m, DEFAULT_ANIMATION));
  const doc = JSON.parse(good);
  const jsonEdit = fc.tuple(fc.constantFrom('accessors', 'bufferViews', 'buffers', 'animations', 'asset'), fc.nat(6), fc.constantFrom('count', 'byteOffset', 'byteLength', 'componentType', 'type', 'uri', 'input', 'output', 'sampler', 'interpolation', 'version', 'bufferView'), fc.oneof(fc.integer({ min: -5, max: 100_000 }), fc.constantFrom('VEC2', 'MAT4', 'LINEAR', 'STEP', 'CUBIC', null, 'data:,', '2.0', 1e300)))
    .map(([list, i, key, value]) => {
      const d = structuredClone(doc);
      const target = Array.isArray(d[list]) ? d[list][i % d[list].length] : d[list];
      if (target && typeof target === 'object') target[key] = value;
      return JSON.stringify(d);
    });
  const file = fc.oneof(
    fc.nat({ max: good.length }).map((n) => good.slice(0, n)),
    fc.tuple(fc.nat({ max: good.length - 1 }), fc.string({ minLength: 1, maxLength: 4 })).map(([i, s]) => good.slice(0, i) + s + good.slice(i + 1)),
    jsonEdit,
    fc.uint8Array({ maxLength: 300 }),
    fc.tuple(fc.uint8Array({ minLength: 0, maxLength: 64 }), fc.nat(), fc.nat()).map(([tail, a, b]) => {
      const head = new Uint8Array(20);
      const dv = new DataView(head.buffer);
      dv.setUint32(0, 0x46546c67, true);
      dv.setUint32(4, 2, true);
      dv.setUint32(8, a, true);
      dv.setUint32(12, b % 1000, true);
      dv.setUint32(16, 0x4e4f534a, true);
      return new Uint8Array([...head, ...tail]);
    }),
  );
  const out = fc.check(
    fc.property(file, (input) => {
      let result: ReturnType<typeof importGltf>;
      try {
        result = importGltf(m, input, 6);
      } catch (e) {
        if (!(e instanceof Error)) throw new Error(`threw a non-Error ${String(e)}`);
        const code = (e as { code?: unknown }).code;
        if (typeof code !== 'string') throw new Error(`an Error without a code: ${e.message}`);
        // The page has words for it in both languages (errorText falls back to the English message otherwise).
        if (errorText(e, 'pl') === e.message) throw new Error(`no Polish words for ${code}`);
        return true;
      }
      // Whatever was read is an animation the keyframe model itself accepts.
      fromJson(toJson(result.animation));
      return true;
    }),
    { numRuns: runs(3_000), seed: SEED },
  );
  expectNoCounterexample(out, 300);
});
