// The page's URL parameters: read defensively (anything malformed falls back to a default and is
// reported as a notice; nothing from the URL ever reaches the page as markup), and written back.

import { browserLang, type Lang } from './i18n';

export type BackendChoice = 'auto' | 'webgpu' | 'webgl2';

export interface PageParams {
  /** The demo id, or null for the index. */
  demo: string | null;
  lang: Lang;
  backend: BackendChoice;
  embed: boolean;
  /** Names of parameters that were present but invalid. */
  invalid: string[];
  /** All parameters, for the demo's own state. */
  search: URLSearchParams;
}

const ID = /^[a-z][a-z0-9-]{0,31}$/;

export function readPageParams(search: string, languages: readonly string[]): PageParams {
  const p = new URLSearchParams(search);
  const invalid: string[] = [];
  let demo = p.get('demo');
  if (demo !== null && !ID.test(demo)) {
    invalid.push('demo');
    demo = null;
  }
  const lang = choice<Lang>(['pl', 'en'], browserLang(languages)).read(p, 'lang', invalid);
  const backend = choice<BackendChoice>(['auto', 'webgpu', 'webgl2'], 'auto').read(p, 'backend', invalid);
  const embed = flag(false).read(p, 'embed', invalid);
  return { demo, lang, backend, embed, invalid, search: p };
}

/**
 * One URL parameter: how to read it (a malformed value gives the default and puts the key in `invalid`;
 * a missing one gives the default silently) and how to write it back. `key` overrides the state field's
 * name as the parameter's name.
 */
export interface Param<T> {
  readonly key?: string;
  read(p: URLSearchParams, key: string, invalid: string[]): T;
  write(v: T): string;
  /** The same parameter under another name in the URL. */
  at(key: string): Param<T>;
}

function param<T>(read: Param<T>['read'], write: Param<T>['write'], key?: string): Param<T> {
  return { read, write, at: (k) => param(read, write, k), ...(key === undefined ? {} : { key }) };
}

/** A number in [min, max] (clamped), written with at most `digits` decimals. */
export function num(def: number, min: number, max: number, digits = 4): Param<number> {
  return param((p, key, invalid) => readNumber(p, key, def, min, max, invalid), (v) => formatParam(v, digits));
}

/** An integer in [min, max] (a fraction is rounded). */
export function int(def: number, min: number, max: number): Param<number> {
  return param((p, key, invalid) => Math.round(readNumber(p, key, def, min, max, invalid)), (v) => String(Math.round(v)));
}

/** `count` numbers, comma-separated, each clamped into [min, max]. */
export function numbers(def: readonly number[], min: number, max: number, digits = 2): Param<number[]> {
  return param((p, key, invalid) => readNumbers(p, key, def, min, max, invalid), (v) => v.map((x) => formatParam(x, digits)).join(','));
}

/** Three numbers (a yaw/pitch/roll triple, a vector), comma-separated, each clamped into [min, max]. */
export function triple(def: readonly [number, number, number], min: number, max: number, digits = 2): Param<[number, number, number]> {
  const list = numbers(def, min, max, digits);
  return param<[number, number, number]>((p, key, invalid) => {
    const v = list.read(p, key, invalid);
    return [v[0] ?? def[0], v[1] ?? def[1], v[2] ?? def[2]];
  }, list.write);
}

/** Two numbers (a pair of joint angles), comma-separated, each clamped into [min, max]. */
export function pair(def: readonly [number, number], min: number, max: number, digits = 2): Param<[number, number]> {
  const list = numbers(def, min, max, digits);
  return param<[number, number]>((p, key, invalid) => {
    const v = list.read(p, key, invalid);
    return [v[0] ?? def[0], v[1] ?? def[1]];
  }, list.write);
}

/** One of `values`. */
export function choice<T extends string>(values: readonly T[], def: T): Param<T> {
  return param((p, key, invalid) => {
    const v = p.get(key);
    if (v === null) return def;
    const hit = values.find((x) => x === v);
    if (hit === undefined) invalid.push(key);
    return hit ?? def;
  }, (v) => v);
}

/** A number that must be one of `values` (a select's options), written as is. */
export function numberChoice(values: readonly number[], def: number): Param<number> {
  const c = choice(values.map(String), String(def));
  return param((p, key, invalid) => Number(c.read(p, key, invalid)), (v) => String(v));
}

/** Free text (a pasted value), at most `max` characters; longer is refused as malformed. */
export function text(def: string, max = 400): Param<string> {
  return param((p, key, invalid) => {
    const v = p.get(key);
    if (v === null) return def;
    if (v.length > max) {
      invalid.push(key);
      return def;
    }
    return v;
  }, (v) => v);
}

/** `1` or `0`. */
export function flag(def: boolean): Param<boolean> {
  const c = choice(['0', '1'] as const, def ? '1' : '0');
  return param((p, key, invalid) => c.read(p, key, invalid) === '1', (v) => (v ? '1' : '0'));
}

/** A demo's URL state, declared once: a `Param` per field. */
export type Schema<S> = { readonly [K in keyof S]: Param<S[K]> };

/** Reads every field of `schema` from `p` (see [`Param`]). */
export function readParams<S>(schema: Schema<S>, p: URLSearchParams, invalid: string[]): S {
  const out = {} as S;
  for (const k of Object.keys(schema) as (keyof S & string)[]) out[k] = schema[k].read(p, schema[k].key ?? k, invalid);
  return out;
}

/** Writes every field of `state` as its parameter (see [`Param`]). */
export function writeParams<S>(schema: Schema<S>, state: S): Record<string, string> {
  const out: Record<string, string> = {};
  for (const k of Object.keys(schema) as (keyof S & string)[]) out[schema[k].key ?? k] = schema[k].write(state[k]);
  return out;
}

/**
 * `count` comma-separated finite numbers from parameter `key`, each clamped into [min, max].
 * Missing: the defaults. Malformed: the defaults, and `key` added to `invalid`.
 */
export function readNumbers(
  p: URLSearchParams,
  key: string,
  defaults: readonly number[],
  min: number,
  max: number,
  invalid: string[],
): number[] {
  const raw = p.get(key);
  if (raw === null) return [...defaults];
  const parts = raw.split(',');
  const values = parts.map((s) => (s.trim() === '' ? Number.NaN : Number(s)));
  if (parts.length !== defaults.length || values.some((v) => !Number.isFinite(v))) {
    invalid.push(key);
    return [...defaults];
  }
  return values.map((v) => Math.min(max, Math.max(min, v)));
}

/** One number from parameter `key` (see [`readNumbers`]). */
export function readNumber(p: URLSearchParams, key: string, def: number, min: number, max: number, invalid: string[]): number {
  return readNumbers(p, key, [def], min, max, invalid)[0] ?? def;
}

/** Shortest decimal text of `v` with at most `digits` decimals (no trailing zeros; `0` for what rounds to ±0). */
export function formatParam(v: number, digits = 4): string {
  const s = v.toFixed(digits);
  const short = s.includes('.') ? s.replace(/\.?0+$/, '') : s;
  // A tiny negative rounds to "-0.00": written as "-0", it would read back as −0 and be written "0".
  return short === '-0' ? '0' : short;
}

/** The query string for the page: shared parameters plus the demo's own state, in a stable order. */
export function writePageParams(page: Pick<PageParams, 'demo' | 'lang' | 'backend' | 'embed'>, state: Record<string, string>): string {
  const p = new URLSearchParams();
  if (page.demo) p.set('demo', page.demo);
  p.set('lang', page.lang);
  if (page.backend !== 'auto') p.set('backend', page.backend);
  if (page.embed) p.set('embed', '1');
  for (const [k, v] of Object.entries(state)) p.set(k, v);
  return `?${p.toString().replace(/%2C/g, ',')}`;
}
