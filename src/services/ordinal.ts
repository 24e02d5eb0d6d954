// Ordinal numbers in both languages ("3rd", "3."): one rule for every catalogue and exercise text.
import type { Lang } from './i18n';

const EN_SUFFIX: Readonly<Record<string, string>> = { one: 'st', two: 'nd', few: 'rd', other: 'th' };
const enRules = new Intl.PluralRules('en', { type: 'ordinal' });

/** The ordinal of an integer: German writes "3.", English "3rd" (1st, 2nd, 3rd, 4th, 11th, 21st, 112th). */
export function ordinal(n: number, lang: Lang): string {
  if (lang === 'de') return `${n}.`;
  return `${n}${EN_SUFFIX[enRules.select(n)] ?? 'th'}`;
}
