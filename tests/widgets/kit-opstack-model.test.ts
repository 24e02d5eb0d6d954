// The shared operation-stack helpers: link numbers, bounded parsing and the list actions, checked against small worked cases.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { clampTo, formatNum, parseStackWith, stackAfter } from '../../src/widgets/kit/opstack-model';

const parseDigit = (p: string): { ok: true; op: number } | { ok: false; reason: string } =>
  /^\d$/.test(p) ? { ok: true, op: Number(p) } : { ok: false, reason: `bad ${p}` };
const id = (n: number): number => n;

describe('formatNum', () => {
  it('rounds to four decimals and never writes -0 or an exponent', () => {
    expect(formatNum(-0)).toBe('0');
    expect(formatNum(-0.00001)).toBe('0');
    expect(formatNum(1.23456)).toBe('1.2346');
    expect(formatNum(0.0001)).toBe('0.0001');
    fc.assert(
      fc.property(fc.integer({ min: -3600000, max: 3600000 }), (k) => {
        const text = formatNum(k / 1e4);
        expect(text).toMatch(/^-?\d{1,3}(\.\d{1,4})?$/);
        expect(Number(text)).toBe(k / 1e4 === 0 ? 0 : k / 1e4);
      }),
      { seed: 41 },
    );
  });
});

describe('parseStackWith', () => {
  it('parses, and rejects the first bad part, too many parts or too long a text', () => {
    expect(parseStackWith('', parseDigit, 3)).toEqual({ ok: true, value: [] });
    expect(parseStackWith('1;2;3', parseDigit, 3)).toEqual({ ok: true, value: [1, 2, 3] });
    expect(parseStackWith('1;x;3', parseDigit, 3)).toEqual({ ok: false, reason: 'bad x' });
    expect(parseStackWith('1;2;3;4', parseDigit, 3).ok).toBe(false);
    expect(parseStackWith('1;', parseDigit, 3).ok).toBe(false);
    expect(parseStackWith('1'.repeat(401), parseDigit, 3).ok).toBe(false);
  });
});

describe('stackAfter', () => {
  const ops = [1, 2, 3];
  it('adds on the left up to the limit, removes, moves and edits; no change keeps the same array', () => {
    expect(stackAfter(ops, { type: 'add', op: 9 }, 4, id)).toEqual([9, 1, 2, 3]);
    expect(stackAfter(ops, { type: 'add', op: 9 }, 3, id)).toBe(ops);
    expect(stackAfter(ops, { type: 'remove', index: 0 }, 4, id)).toEqual([2, 3]);
    expect(stackAfter(ops, { type: 'remove', index: -1 }, 4, id)).toBe(ops);
    expect(stackAfter(ops, { type: 'move', from: 0, to: 2 }, 4, id)).toEqual([2, 3, 1]);
    expect(stackAfter(ops, { type: 'move', from: 2, to: 99 }, 4, id)).toBe(ops);
    expect(stackAfter(ops, { type: 'edit', index: 1, op: 50 }, 4, (n) => clampTo(n, [0, 10]))).toEqual([
      1, 10, 3,
    ]);
    expect(ops).toEqual([1, 2, 3]);
  });

  it('clampTo keeps the range and maps NaN and ±∞ to 0', () => {
    expect(clampTo(NaN, [-1, 1])).toBe(0);
    expect(clampTo(Infinity, [-1, 1])).toBe(0);
    expect(clampTo(-5, [-1, 1])).toBe(-1);
  });
});
