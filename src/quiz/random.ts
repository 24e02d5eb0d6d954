// Seeded choices for exercise generators: the same seed always gives the same exercise.
import { mulberry32 } from '../core';

interface Rand {
  /** An integer in [lo, hi]. */
  int(lo: number, hi: number): number;
  pick<T>(items: readonly T[]): T;
  /** A float in [lo, hi) rounded to `digits` decimals (exercises use numbers one can write down). */
  dec(lo: number, hi: number, digits: number): number;
}

export function rand(seed: number): Rand {
  const next = mulberry32(Math.trunc(seed) | 0);
  const int = (lo: number, hi: number): number => lo + Math.floor(next() * (hi - lo + 1));
  return {
    int,
    pick: <T>(items: readonly T[]): T => {
      const v = items[int(0, items.length - 1)];
      if (v === undefined) throw new RangeError('pick needs a non-empty list');
      return v;
    },
    dec: (lo, hi, digits) => Number((lo + next() * (hi - lo)).toFixed(digits)),
  };
}

/** A number for exercise text: up to 4 decimals, trailing zeros trimmed. */
export function n(v: number, digits = 4): string {
  const s = Number(v.toFixed(digits)).toString();
  return s === '-0' ? '0' : s;
}
