// The checks every demo's state.test.ts runs on its state module: a state survives the URL unchanged, no
// parameters give the defaults silently, and each malformed parameter gives the default and is reported.

import { expect, test } from 'vitest';
import { readPageParams, writePageParams } from './params';

export interface StateModule<S> {
  readState(p: URLSearchParams, invalid: string[]): S;
  writeState(s: S): Record<string, string>;
  DEFAULT_STATE: S;
}

/** `sample`: a state unlike the defaults; `malformed`: query strings, each with the parameter it spoils. */
export function stateTests<S>(demo: string, mod: StateModule<S>, sample: S, malformed: [query: string, key: string][]): void {
  test(`${demo}: a state survives the URL`, () => {
    const query = writePageParams({ demo, lang: 'pl', backend: 'auto', embed: false }, mod.writeState(sample));
    const page = readPageParams(query, []);
    expect(page.demo).toBe(demo);
    expect(mod.readState(page.search, page.invalid)).toEqual(sample);
    expect(page.invalid).toEqual([]);
  });

  test(`${demo}: no parameters give the defaults, silently`, () => {
    const invalid: string[] = [];
    expect(mod.readState(new URLSearchParams(''), invalid)).toEqual(mod.DEFAULT_STATE);
    expect(invalid).toEqual([]);
    // A link to the defaults reads back as the same link (numbers are written to a fixed precision).
    const link = mod.writeState(mod.DEFAULT_STATE);
    expect(mod.writeState(mod.readState(new URLSearchParams(link), []))).toEqual(link);
  });

  for (const [query, key] of malformed) {
    test(`${demo}: ${query} falls back and reports ${key}`, () => {
      const invalid: string[] = [];
      const s = mod.readState(new URLSearchParams(query), invalid);
      expect(invalid).toContain(key);
      const defaults = mod.writeState(mod.DEFAULT_STATE);
      expect(mod.writeState(s)[key]).toBe(defaults[key]);
    });
  }
}
