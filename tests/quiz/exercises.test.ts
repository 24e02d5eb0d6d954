import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bresenhamLine, rgbToHsv, scanlineFill } from '../../src/core';
import {
  checkExercise,
  EXERCISE_TYPES,
  expectedText,
  parseNumber,
  parsePixels,
  type Exercise,
  type Level,
} from '../../src/quiz';

const LEVELS: Level[] = [1, 2, 3];

function rightAnswers(ex: Exercise): Record<string, string> {
  return Object.fromEntries(ex.fields.map((f) => [f.id, expectedText(f)]));
}

describe.each(EXERCISE_TYPES.map((t) => [t.id, t] as const))('exercise %s', (_id, type) => {
  it('for many seeds and every level: the expected answer is accepted, a perturbed one rejected', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 2 ** 31 - 1 }), fc.constantFrom(...LEVELS), (seed, level) => {
        const ex = type.generate(seed, level);
        expect(ex.fields.length).toBeGreaterThan(0);
        expect(ex.solution.length).toBeGreaterThan(0);
        for (const f of ex.fields)
          if (f.kind === 'number') expect(Number.isFinite(f.expected), f.id).toBe(true);
        const right = checkExercise(ex, rightAnswers(ex));
        expect(right.correct).toBe(true);
        expect(right.score).toBe(1);
        expect(right.firstWrongStep).toBeNull();
        // Perturb the first field beyond its tolerance.
        const f = ex.fields[0];
        if (f === undefined) return;
        const wrong = { ...rightAnswers(ex) };
        wrong[f.id] =
          f.kind === 'number'
            ? String(f.expected + f.tol + 1)
            : f.kind === 'choice'
              ? String(f.expected + 1)
              : expectedText({ ...f, expected: f.expected.slice(1) });
        const res = checkExercise(ex, wrong);
        expect(res.correct).toBe(false);
        expect(res.score).toBeLessThan(1);
        expect(res.firstWrongStep).not.toBeNull();
        expect(res.firstWrongStep).toBeLessThan(ex.solution.length + 1);
      }),
      { seed: 99, numRuns: 60 },
    );
  });

  it('is deterministic per seed', () => {
    for (const level of LEVELS)
      expect(JSON.stringify(type.generate(1234, level))).toBe(JSON.stringify(type.generate(1234, level)));
    expect(JSON.stringify(type.generate(1, 2))).not.toBe(JSON.stringify(type.generate(2, 2)));
  });

  it('has a question and a title in both languages', () => {
    const ex = type.generate(5, 2);
    for (const s of [ex.title, ex.question, ...ex.solution.map((st) => st.text)]) {
      expect(s.de.trim()).not.toBe('');
      expect(s.en.trim()).not.toBe('');
    }
  });
});

describe('exercises agree with independent computations', () => {
  it('bresenham-pixels expects exactly bresenhamLine of the end points in its question', () => {
    const type = EXERCISE_TYPES.find((t) => t.id === 'bresenham-pixels');
    for (let seed = 0; seed < 50; seed++) {
      const ex = type!.generate(seed, 3);
      const m = /\((-?\d+), (-?\d+)\) (?:nach|to) \((-?\d+), (-?\d+)\)/.exec(ex.question.en);
      expect(m).not.toBeNull();
      const [x0, y0, x1, y1] = (m ?? []).slice(1).map(Number) as [number, number, number, number];
      const f = ex.fields[0];
      expect(f?.kind === 'pixels' ? f.expected : null).toEqual(bresenhamLine(x0, y0, x1, y1));
    }
  });

  it('the scanline exercise x_inters lie on spans of scanlineFill', () => {
    const type = EXERCISE_TYPES.find((t) => t.id === 'scanline-aet');
    for (let seed = 0; seed < 30; seed++) {
      const ex = type!.generate(seed, 3);
      const xs = ex.fields
        .filter((f) => f.id.startsWith('x'))
        .map((f) => (f.kind === 'number' ? f.expected : NaN));
      expect(xs.length % 2).toBe(0);
      expect([...xs].sort((a, b) => a - b)).toEqual(xs);
      const y = Number(/y_scan = (-?\d+)/.exec(ex.question.en)?.[1]);
      // The vertices are named A, B, C, … as the edges AB, BC, … are.
      const pts = [...ex.question.en.matchAll(/\b[A-Z] = \((-?\d+), (-?\d+)\)/g)].map(
        (m) => [Number(m[1]), Number(m[2])] as [number, number],
      );
      expect(pts.length).toBe(5);
      const spans = scanlineFill(pts).filter((s) => s.y === y);
      // Every span starts at the ceiling of a left x_inters.
      for (const s of spans) expect(xs.some((x) => Math.ceil(x) === s.x0)).toBe(true);
    }
  });

  it('the lecture worked example: perspective-correct (0.25, 0.25)', () => {
    const type = EXERCISE_TYPES.find((t) => t.id === 'texture-perspective');
    const ex = type!.generate(3, 1);
    const vals = ex.fields.map((f) => (f.kind === 'number' ? f.expected : NaN));
    expect(vals[0]).toBeCloseTo(0.25, 12);
    expect(vals[1]).toBeCloseTo(0.25, 12);
  });

  it('RGB → HSV expects what an independent hexcone formula gives', () => {
    const type = EXERCISE_TYPES.find((t) => t.id === 'colour-rgb-hsv');
    for (let seed = 0; seed < 40; seed++) {
      const ex = type!.generate(seed, 2);
      const [r, g, b] = (/\((\d+), (\d+), (\d+)\)/.exec(ex.question.en) ?? [])
        .slice(1)
        .map((x) => Number(x) / 255) as [number, number, number];
      const max = Math.max(r, g, b);
      const d = max - Math.min(r, g, b);
      let h =
        d === 0
          ? 0
          : max === r
            ? 60 * (((g - b) / d) % 6)
            : max === g
              ? 60 * ((b - r) / d + 2)
              : 60 * ((r - g) / d + 4);
      if (h < 0) h += 360;
      const f = ex.fields[0];
      expect(f?.kind === 'number' ? f.expected : NaN).toBeCloseTo(h, 6);
      expect(rgbToHsv({ r, g, b }).h).toBeCloseTo(h, 6);
    }
  });
});

describe('answer parsing', () => {
  it('reads decimals, commas, fractions and real minus signs', () => {
    expect(parseNumber('0.5')).toBe(0.5);
    expect(parseNumber('0,5')).toBe(0.5);
    expect(parseNumber('−1/2')).toBe(-0.5);
    expect(parseNumber('-3')).toBe(-3);
    expect(parseNumber('1e-3')).toBe(0.001);
    expect(parseNumber('1/0')).toBeNull();
    expect(parseNumber('abc')).toBeNull();
    expect(parseNumber('')).toBeNull();
  });

  it('reads pixel lists in several notations and rejects junk', () => {
    expect(parsePixels('(1,2) (2,3)')).toEqual([
      [1, 2],
      [2, 3],
    ]);
    expect(parsePixels('1 2; 2 3')).toEqual([
      [1, 2],
      [2, 3],
    ]);
    expect(parsePixels('(−1, 0)')).toEqual([[-1, 0]]);
    expect(parsePixels('(1,2) (3)')).toBeNull();
    expect(parsePixels('(1,2) x')).toBeNull();
    expect(parsePixels('(1.5, 2)')).toBeNull();
  });

  it('gives partial credit on pixel sets and points at the first missing pixel', () => {
    const type = EXERCISE_TYPES.find((t) => t.id === 'bresenham-pixels');
    const ex = type!.generate(11, 1);
    const f = ex.fields[0];
    if (f?.kind !== 'pixels') throw new Error('expected a pixel field');
    const some = f.expected.filter((_p, i) => i !== 2);
    const res = checkExercise(ex, { pixels: some.map(([x, y]) => `(${x},${y})`).join(' ') });
    expect(res.score).toBeCloseTo((f.expected.length - 1) / f.expected.length, 10);
    expect(res.firstWrongStep).toBe(f.steps[2]);
  });
});
