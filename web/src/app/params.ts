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
  const pick = <T extends string>(key: string, allowed: readonly T[], fallback: T): T => {
    const v = p.get(key);
    if (v === null) return fallback;
    if ((allowed as readonly string[]).includes(v)) return v as T;
    invalid.push(key);
    return fallback;
  };
  let demo = p.get('demo');
  if (demo !== null && !ID.test(demo)) {
    invalid.push('demo');
    demo = null;
  }
  const lang = pick<Lang>('lang', ['pl', 'en'], browserLang(languages));
  const backend = pick<BackendChoice>('backend', ['auto', 'webgpu', 'webgl2'], 'auto');
  const embed = pick('embed', ['0', '1'], '0') === '1';
  return { demo, lang, backend, embed, invalid, search: p };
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

/** Shortest decimal text of `v` with at most `digits` decimals (no trailing zeros). */
export function formatParam(v: number, digits = 4): string {
  const s = v.toFixed(digits);
  return s.includes('.') ? s.replace(/\.?0+$/, '') : s;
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
