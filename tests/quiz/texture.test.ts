// The texture exercises against hand computations read back from their questions (not the core's samplers), and
// the perspective exercise's worked solution with the lecture's intermediate rows.
import { describe, expect, it } from 'vitest';
import { EXERCISE_TYPES, type Exercise, type Level } from '../../src/quiz';
import { toMoodleXml } from '../../src/quiz/moodle';

const type = (id: string) => {
  const t = EXERCISE_TYPES.find((x) => x.id === id);
  if (t === undefined) throw new Error(`no exercise ${id}`);
  return t;
};
const expected = (ex: Exercise, id: string): number => {
  const f = ex.fields.find((x) => x.id === id);
  return f?.kind === 'number' ? f.expected : NaN;
};
const LEVELS: Level[] = [1, 2, 3];

/** The rows "j = 3: a, b, c, d; j = 2: …" of a question as grid[j][i] (one number or an RGB triple per cell). */
function grid(q: string): number[][][] {
  const out: number[][][] = [];
  for (const m of q.matchAll(/j = (\d): ((?:\(?[\d.]+(?:, [\d.]+)*\)?(?:, )?)+)/g)) {
    const j = Number(m[1]);
    const cells = (m[2] ?? '').match(/\([^)]*\)|[\d.]+/g) ?? [];
    out[j] = cells.map((c) =>
      c
        .replace(/[()]|\.$/g, '')
        .split(', ')
        .map(Number),
    );
  }
  return out;
}

describe('texture exercises', () => {
  it('nearest texel: ⌊u·W⌋, ⌊v·H⌋ and the wrap mode by hand', () => {
    for (const level of LEVELS) {
      for (let seed = 0; seed < 40; seed++) {
        const ex = type('texture-nearest').generate(seed, level);
        const [, W, H] = /A (\d+)×(\d+) texture/.exec(ex.question.en)!.map(Number);
        const [, u, v] = /\(u, v\) = \((-?[\d.]+), (-?[\d.]+)\)/.exec(ex.question.en)!.map(Number);
        const wrap = /wrap mode (\w+)/.exec(ex.question.en)?.[1] ?? 'clamp';
        const by = (k: number, n: number): number => {
          if (wrap === 'repeat') return k - n * Math.floor(k / n);
          if (wrap === 'mirror') {
            const period = k - 2 * n * Math.floor(k / (2 * n));
            return period < n ? period : 2 * n - 1 - period;
          }
          return Math.min(n - 1, Math.max(0, k));
        };
        expect(expected(ex, 'i')).toBe(by(Math.floor(u! * W!), W!));
        expect(expected(ex, 'j')).toBe(by(Math.floor(v! * H!), H!));
      }
    }
  });

  it("bilinear: the lecture's example at level 1 (all ¼), and the hand formula on the given grid", () => {
    for (const level of LEVELS) {
      for (let seed = 0; seed < 40; seed++) {
        const ex = type('texture-bilinear').generate(seed, level);
        const g = grid(ex.question.en);
        const [, u, v] = /\(u, v\) = \(([\d.]+), ([\d.]+)\)/.exec(ex.question.en)!.map(Number);
        // Texel centres at (i + ½)/4: the four around the point and the distances to them.
        const x = u! * 4 - 0.5;
        const y = v! * 4 - 0.5;
        const i0 = Math.floor(x);
        const j0 = Math.floor(y);
        const at = (i: number, j: number): number =>
          g[Math.min(3, Math.max(0, j))]?.[Math.min(3, Math.max(0, i))]?.[0] ?? NaN;
        const a = x - i0;
        const b = y - j0;
        const c =
          (1 - a) * (1 - b) * at(i0, j0) +
          a * (1 - b) * at(i0 + 1, j0) +
          (1 - a) * b * at(i0, j0 + 1) +
          a * b * at(i0 + 1, j0 + 1);
        // The texture stores float32: tenths are exact to about 1e-8.
        expect(expected(ex, 'c')).toBeCloseTo(c, 6);
        expect(expected(ex, 'w11')).toBeCloseTo(a * b, 12);
        if (level === 1) for (const w of ['w00', 'w10', 'w01', 'w11']) expect(expected(ex, w)).toBe(0.25);
      }
    }
  });

  it('box filter: the mean of the 2×2 block under the texel', () => {
    for (const level of LEVELS) {
      for (let seed = 0; seed < 30; seed++) {
        const ex = type('texture-boxfilter').generate(seed, level);
        const g = grid(ex.question.en);
        const [, i, j] = /texel \((\d), (\d)\) of the 2×2/.exec(ex.question.en)!.map(Number);
        const ch = level === 1 ? ['p'] : ['r', 'g', 'b'];
        ch.forEach((name, k) => {
          let sum = 0;
          for (const [di, dj] of [
            [0, 0],
            [1, 0],
            [0, 1],
            [1, 1],
          ])
            sum += g[2 * j! + dj!]?.[2 * i! + di!]?.[k] ?? NaN;
          expect(expected(ex, name)).toBeCloseTo(sum / 4, 9);
        });
      }
    }
  });

  it('mip level: ρ the longer footprint side in texels, λ = log₂ ρ, L₀ = ⌊λ⌋; integer at level 1', () => {
    for (const level of LEVELS) {
      for (let seed = 0; seed < 30; seed++) {
        const ex = type('texture-miplevel').generate(seed, level);
        const size = Number(/A (\d+)×/.exec(ex.question.en)![1]);
        const d = [...ex.question.en.matchAll(/= (-?[\d.]+)(?=[,.] )/g)].map((m) => Number(m[1]));
        const [a = 0, b = 0, c = 0, e = 0] = d;
        const rho = Math.max(
          Math.sqrt((a * size) ** 2 + (b * size) ** 2),
          Math.sqrt((c * size) ** 2 + (e * size) ** 2),
        );
        expect(expected(ex, 'rho')).toBeCloseTo(rho, 2);
        expect(expected(ex, 'lambda')).toBeCloseTo(Math.log2(rho), 3);
        expect(expected(ex, 'l0')).toBe(Math.floor(expected(ex, 'lambda')));
        if (level === 1) expect(Number.isInteger(expected(ex, 'lambda'))).toBe(true);
      }
    }
  });

  it("perspective-correct: the worked solution has the lecture's four steps with their rows", () => {
    const ex = type('texture-perspective').generate(1, 1);
    const text = ex.solution.map((s) => s.text.en).join('\n');
    expect(ex.solution).toHaveLength(4);
    expect(text).toContain('A′ = (0, 0, 1), B′ = (0, 0.5, 0.5), C′ = (0.5, 0, 0.5)');
    expect(text).toContain('(0.1667, 0.1667, 0.6667)');
    expect(text).toContain('(u, v) = (0.25, 0.25)');
    expect(ex.solution[0]?.text.de).toContain('1. Schritt');
    // Into Moodle with its rows as feedback.
    expect(toMoodleXml([ex], 'en', 'x')).toContain('B′ = (0, 0.5, 0.5)');
  });
});
