import { describe, expect, it } from 'vitest';
import { defineMessages, fmt, fmtVec, type Messages } from '../../src/services/i18n';

// Every catalogue is a module named messages.ts (or the chapter catalogue); each exports Messages objects.
const modules = import.meta.glob<Record<string, unknown>>(
  ['../../src/**/messages.ts', '../../src/**/*-messages.ts', '../../src/chapters/catalog.ts'],
  { eager: true },
);

function catalogues(): Array<[string, Messages<string>]> {
  const out: Array<[string, Messages<string>]> = [];
  for (const [file, mod] of Object.entries(modules)) {
    for (const [name, value] of Object.entries(mod)) {
      if (typeof value === 'object' && value !== null && 'de' in value && 'en' in value && 't' in value) {
        out.push([`${file}:${name}`, value as Messages<string>]);
      }
    }
  }
  return out;
}

describe('message catalogues', () => {
  it('are found (the glob is not empty)', () => {
    expect(catalogues().length).toBeGreaterThanOrEqual(3);
  });

  it.each(catalogues())('%s: German and English have the same keys, none empty', (_name, m) => {
    expect(Object.keys(m.en).sort()).toEqual(Object.keys(m.de).sort());
    for (const lang of ['de', 'en'] as const) {
      for (const [k, v] of Object.entries(m[lang])) expect(v.trim(), `${lang}.${k}`).not.toBe('');
    }
  });

  it.each(catalogues())('%s: both languages use the same placeholders', (_name, m) => {
    // A brace after "_" or "^" is a sub/superscript mark (kit/richtext: "y_{Linie}" / "y_{line}"), not a hole.
    const holes = (s: string): string[] =>
      [...s.matchAll(/(?<![_^])\{(\w+)(?:\|[^|{}]*\|[^|{}]*)?\}/g)].map((x) => x[1] ?? '').sort();
    for (const k of Object.keys(m.de)) expect(holes(m.en[k] ?? ''), k).toEqual(holes(m.de[k] ?? ''));
  });
});

describe('plural words', () => {
  const m = defineMessages(
    { fan: 'ein Fächer aus {t} {t|Dreieck|Dreiecken}' },
    { fan: 'a fan of {t} {t|triangle|triangles}' },
  );
  it('take the word for the number in each language', () => {
    expect(m.in('de', 'fan', { t: 1 })).toBe('ein Fächer aus 1 Dreieck');
    expect(m.in('de', 'fan', { t: 4 })).toBe('ein Fächer aus 4 Dreiecken');
    expect(m.in('en', 'fan', { t: 1 })).toBe('a fan of 1 triangle');
    expect(m.in('en', 'fan', { t: 0 })).toBe('a fan of 0 triangles');
  });
  it('leave a mark whose value is missing as it is', () => {
    expect(m.in('en', 'fan', {})).toBe('a fan of {t} {t|triangle|triangles}');
  });
});

describe('number formatting', () => {
  it('trims zeros, uses a real minus, and names non-finite values', () => {
    expect(fmt(1.5)).toBe('1.5');
    expect(fmt(2)).toBe('2');
    expect(fmt(-0.0001)).toBe('0');
    expect(fmt(-3.25)).toBe('−3.25');
    expect(fmt(NaN)).toBe('NaN');
    expect(fmt(-Infinity)).toBe('−∞');
  });
});

describe('vectors in table cells', () => {
  it('two decimals below 10, one from 10 on, the first n entries, a real minus', () => {
    expect(fmtVec([0.951, 2.514, 11.14, 11.99])).toBe('(0.95, 2.51, 11.1, 12)');
    expect(fmtVec([172.18, -94.35, 0.963], 2)).toBe('(172.2, −94.3)');
    expect(fmtVec(new Float32Array([1, -0.5, 0, 1]))).toBe('(1, −0.5, 0, 1)');
  });
});
