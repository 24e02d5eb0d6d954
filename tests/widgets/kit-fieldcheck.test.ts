// Typed values in every number control of every widget: read as the link reads them, never a value the link refuses.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { checkCell, checkTyped, rangeSpec } from '../../src/widgets/kit/fieldcheck';
import { decodeParams, defaults, encodeParams, int, num, type Spec } from '../../src/services/params';

import type { WidgetDef } from '../../src/widgets/types';

// Every chapter module (a new chapter is in the test without editing it), as the shell loads them.
const modules = import.meta.glob<{ widgets: Readonly<Record<string, WidgetDef>> }>(
  '../../src/chapters/*.ts',
  {
    eager: true,
  },
);
const chapters = Object.fromEntries(
  Object.entries(modules)
    // The catalogue's files (titles, texts) hold no widgets.
    .filter(([, m]) => (m as { widgets?: unknown }).widgets !== undefined)
    .map(([path, m]) => [/([^/]+)\.ts$/.exec(path)?.[1] ?? path, m.widgets]),
);

/** Every int and number parameter of every widget, named by its route and key. */
const fields: [string, string, Spec<number>, Parameters<typeof encodeParams>[0]][] = [];
for (const [chapter, ws] of Object.entries(chapters)) {
  for (const [id, w] of Object.entries(ws)) {
    for (const [key, spec] of Object.entries(w.params)) {
      if (spec.kind === 'int' || spec.kind === 'number')
        fields.push([`${chapter}/${id}`, key, spec as Spec<number>, w.params]);
    }
  }
}

// What a user types: fractions, tiny and huge exponents, signs, blanks, junk, and what fast-check finds.
const typed = fc.oneof(
  fc.constantFrom(
    '0.5',
    '1e-320',
    '48.5',
    '32.5',
    '47.5',
    '-0',
    '1e308',
    '-1e308',
    '',
    ' ',
    '1e',
    '-',
    '.',
    '5.',
  ),
  fc.double({ noNaN: false }).map(String),
  fc.integer({ min: -1000, max: 1000 }).map(String),
  fc.tuple(fc.integer({ min: -300, max: 300 }), fc.nat(99)).map(([a, b]) => `${a}.${b}`),
  fc.stringMatching(/^[-+]?\d{0,4}(\.\d{0,6})?([eE][-+]?\d{1,3})?$/),
  fc.string(),
);

function messageOf(r: ReturnType<typeof checkTyped>): string {
  return r.ok ? '' : r.message;
}

describe('typed values in the number fields', () => {
  it('covers the widgets of every chapter', () => {
    expect(Object.keys(chapters).length).toBeGreaterThanOrEqual(8);
    expect(new Set(fields.map((f) => f[0].split('/')[0]))).toEqual(new Set(Object.keys(chapters)));
    expect(fields.filter((f) => f[2].kind === 'int').length).toBeGreaterThan(10);
  });

  it('passes on only values whose link opens without a notice and gives the same value', () => {
    fc.assert(
      fc.property(fc.constantFrom(...fields), typed, ([, key, spec, table], text) => {
        const r = checkTyped(spec, text);
        if (!r.ok) {
          expect(r.message.length).toBeGreaterThan(0);
          return;
        }
        expect(r.value).toBeGreaterThanOrEqual(spec.min ?? -Infinity);
        expect(r.value).toBeLessThanOrEqual(spec.max ?? Infinity);
        if (spec.kind === 'int') expect(Number.isInteger(r.value)).toBe(true);
        const values = { ...defaults(table), [key]: r.value };
        const back = decodeParams(table, encodeParams(table, values));
        expect(back.notices).toEqual([]);
        expect(back.values[key]).toBe(r.value);
      }),
      { numRuns: 3000, seed: 22 },
    );
  });

  it('refuses the fractions that reached the link or threw (issue 22)', () => {
    const res = int(48, 8, 160, 'res');
    for (const t of ['0.5', '1e-320', '48.5', '1e2', '']) {
      const r = checkTyped(res, t);
      expect(r.ok, t).toBe(false);
    }
    expect(messageOf(checkTyped(res, '48.5'))).toMatch(/whole|ganze/);
    expect(checkTyped(res, ' 64 ')).toEqual({ ok: true, value: 64 });
    expect(messageOf(checkTyped(res, '-0'))).toMatch(/8.*160/);
  });

  it('says the range instead of clamping, and passes on the value the link keeps', () => {
    const a = num(0.5, 0, 1, 'a');
    expect(messageOf(checkTyped(a, '7'))).toMatch(/0.*1/);
    expect(checkTyped(a, '1e308').ok).toBe(false);
    // Twelve significant digits travel in a link: the widget gets exactly those.
    expect(checkTyped(a, '0.12345678901234567')).toEqual({ ok: true, value: 0.123456789012 });
    expect(checkTyped(rangeSpec(0, 255, 1), 'abc').ok).toBe(false);
  });
});

describe('matrix cells', () => {
  const a11 = num(1, -3, 3, 'a11', 0.1);

  it('says a clamped value with the cell, the value it holds and the range (issue 22: 7 and 1e308)', () => {
    const seven = checkCell(a11, '7', 'M row 1, column 1');
    expect(seven).toMatchObject({ kind: 'clamped', value: 3 });
    expect(seven.kind === 'clamped' && seven.message).toMatch(/^M row 1, column 1: .*\b3\b.*−3.*3/);
    expect(checkCell(a11, '1e308', 'c')).toMatchObject({ kind: 'clamped', value: 3 });
    expect(checkCell(a11, '-1e308', 'c')).toMatchObject({ kind: 'clamped', value: -3 });
  });

  it('passes a value in range as the link keeps it, and refuses text that is no number', () => {
    expect(checkCell(a11, ' 0.5 ', 'c')).toEqual({ kind: 'ok', value: 0.5 });
    for (const t of ['', '-', 'abc', 'NaN', 'Infinity']) expect(checkCell(a11, t, 'c').kind, t).toBe('bad');
  });

  it('never passes on a value the link would refuse or clamp', () => {
    fc.assert(
      fc.property(typed, (text) => {
        const r = checkCell(a11, text, 'c');
        if (r.kind === 'bad') return;
        const back = decodeParams({ a11 }, encodeParams({ a11 }, { a11: r.value }));
        expect(back.notices).toEqual([]);
        expect(back.values.a11).toBe(r.value);
      }),
      { numRuns: 2000, seed: 22 },
    );
  });
});
