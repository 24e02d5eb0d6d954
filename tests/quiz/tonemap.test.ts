// The tone-mapping exercises against hand formulas: Reinhard at L = L̄ (a / (1 + a)), exposure and the sRGB
// curve written out, and the curve table of the operator the answer names.
import { describe, expect, it } from 'vitest';
import { checkExercise } from '../../src/quiz';
import { exposureEx, reinhardEx, whichCurveEx } from '../../src/quiz/exercises/tonemap';

const numberIn = (text: string, re: RegExp): number => Number(re.exec(text)?.[1]);

describe('tone-mapping exercises', () => {
  it('Reinhard, level 1: the pixel at L = L̄ with a = 0.18 maps to 0.18 / 1.18', () => {
    for (let seed = 0; seed < 20; seed++) {
      const ex = reinhardEx.generate(seed, 1);
      const Ld = ex.fields.find((f) => f.id === 'Ld');
      expect(Ld?.kind === 'number' ? Ld.expected : NaN).toBeCloseTo(0.18 / 1.18, 9);
    }
  });

  it('exposure: V and the byte by the sRGB formula written out', () => {
    for (let seed = 0; seed < 30; seed++) {
      const ex = exposureEx.generate(seed, 2);
      const c = numberIn(ex.question.en, /linear value (\d+(?:\.\d+)?)/);
      const ev = numberIn(ex.question.en, /EV = (-?\d+)/);
      const x = Math.min(1, c * 2 ** ev);
      const V = x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055;
      const got = Object.fromEntries(ex.fields.map((f) => [f.id, f.kind === 'number' ? f.expected : NaN]));
      expect(got.lin).toBeCloseTo(x, 12);
      expect(got.V).toBeCloseTo(V, 9);
      expect(got.byte).toBe(Math.round(255 * V));
      expect(
        checkExercise(ex, { lin: String(x), V: String(V), byte: String(Math.round(255 * V)) }).correct,
      ).toBe(true);
    }
  });

  it('which curve: the table is the named operator’s (Reinhard L/(1 + L), clamp min(1, L), ACES 2.54/3.16 at 1)', () => {
    const seen = new Set<number>();
    for (let seed = 0; seed < 40; seed++) {
      const ex = whichCurveEx.generate(seed, 1);
      const f = ex.fields[0];
      if (f?.kind !== 'choice') throw new Error('a choice field');
      seen.add(f.expected);
      const at1 = numberIn(ex.question.en, /, 1 → ([\d.]+)/);
      const want = [1, 0.5, NaN, 2.54 / 3.16][f.expected]!;
      if (!Number.isNaN(want)) expect(at1).toBeCloseTo(want, 3);
    }
    expect(seen.size).toBe(4);
  });
});
