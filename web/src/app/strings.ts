// Per-module string tables: Polish first (the lecture's language), English with exactly the same keys.

import type { Lang } from './i18n';

export function strings<K extends string>(pl: Record<K, string>, en: Record<K, string>): (lang: Lang) => (key: K) => string {
  return (lang) => (key) => (lang === 'pl' ? pl : en)[key];
}
