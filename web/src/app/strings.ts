// Per-module string tables: Polish first (the lecture's language), English with exactly the same keys.

import type { Lang } from './i18n';

/** A module's words: call with a language to get the lookup; `tables` is for the tests (strings.test.ts). */
export interface Strings<K extends string> {
  (lang: Lang): (key: K) => string;
  readonly tables: { readonly pl: Record<K, string>; readonly en: Record<K, string> };
}

export function strings<K extends string>(pl: Record<K, string>, en: Record<K, string>): Strings<K> {
  const lookup = (lang: Lang) => (key: K) => (lang === 'pl' ? pl : en)[key];
  return Object.assign(lookup, { tables: { pl, en } });
}
