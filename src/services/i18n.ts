// Languages: typed message catalogues (a key missing in one language fails tsc), the current language, and formatting.
import { oneOf, storage } from './storage';

export const LANGS = ['de', 'en'] as const;
export type Lang = (typeof LANGS)[number];

export type Vars = Readonly<Record<string, string | number>>;

export interface Messages<K extends string> {
  readonly de: Readonly<Record<K, string>>;
  readonly en: Readonly<Record<K, string>>;
  /** The message `key` in the current language with `{name}` placeholders filled from `vars`. */
  t(key: K, vars?: Vars): string;
  /** The same in a given language. */
  in(lang: Lang, key: K, vars?: Vars): string;
}

/**
 * Defines a catalogue. The German one fixes the keys; the English one must have exactly the same keys
 * (a missing key is a type error, an extra one an excess-property error).
 */
export function defineMessages<K extends string>(
  de: Readonly<Record<K, string>>,
  en: Readonly<Record<NoInfer<K>, string>>,
): Messages<K> {
  const pick = (lang: Lang, key: K, vars?: Vars): string => fill((lang === 'de' ? de : en)[key], lang, vars);
  return { de, en, t: (key, vars) => pick(current, key, vars), in: pick };
}

const plurals = { de: new Intl.PluralRules('de'), en: new Intl.PluralRules('en') };

/**
 * Fills `{name}` with a value, and `{name|one|other}` with the word for the value's number in `lang`
 * ("{t} {t|Dreieck|Dreiecken}": "1 Dreieck", "4 Dreiecken").
 */
function fill(text: string, lang: Lang, vars?: Vars): string {
  if (vars === undefined) return text;
  return text.replace(
    /\{(\w+)(?:\|([^|{}]*)\|([^|{}]*))?\}/g,
    (whole, name: string, one?: string, other?: string) => {
      if (!Object.hasOwn(vars, name)) return whole;
      const v = vars[name];
      if (one === undefined || other === undefined) return String(v);
      return plurals[lang].select(Number(v)) === 'one' ? one : other;
    },
  );
}

function detect(): Lang {
  const langs = typeof navigator === 'undefined' ? [] : (navigator.languages ?? [navigator.language]);
  for (const l of langs) {
    const base = l.toLowerCase().slice(0, 2);
    if (base === 'de' || base === 'en') return base;
  }
  return 'de'; // the lecture's language
}

let current: Lang = storage.get<Lang>('lang', oneOf(LANGS), detect());
const listeners = new Set<(lang: Lang) => void>();

export function getLang(): Lang {
  return current;
}

export function setLang(lang: Lang): void {
  if (lang === current) return;
  current = lang;
  storage.set('lang', lang);
  if (typeof document !== 'undefined') document.documentElement.lang = lang;
  for (const f of listeners) f(lang);
}

export function onLangChange(f: (lang: Lang) => void): () => void {
  listeners.add(f);
  return () => listeners.delete(f);
}

/**
 * A number for display: fixed decimals with trailing zeros trimmed, "−" as the minus sign, and the
 * decimal point in both languages (so that what is shown can be typed back into a field).
 */
export function fmt(v: number, digits = 3): string {
  if (Number.isNaN(v)) return 'NaN';
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞';
  let s = v.toFixed(digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s.replace('-', '−');
}

/**
 * A vector as "(x, y, z, w)" for a table cell, narrow enough to stay on one line: two decimals below 10, one
 * from 10 on (about three significant digits, and a pixel coordinate keeps its tenths).
 */
export function fmtVec(v: ArrayLike<number>, n = v.length): string {
  const parts: string[] = [];
  for (let i = 0; i < Math.min(n, v.length); i++) {
    const x = v[i] ?? 0;
    parts.push(fmt(x, Math.abs(x) >= 10 ? 1 : 2));
  }
  return `(${parts.join(', ')})`;
}
