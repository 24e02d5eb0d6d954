// The VR exercises against hand-worked answers: the parallax formula, the latency sum and the lag, the glasses.
import { describe, expect, it } from 'vitest';
import { checkExercise } from '../../src/quiz';
import { glassesEx, latencyErrorEx, screenParallaxEx } from '../../src/quiz/exercises/vr';

/** Reads the numbers out of the English question: the givens, in order. */
const numbers = (text: string): number[] => (text.match(/\d+(\.\d+)?/g) ?? []).map(Number);

describe('vr exercises', () => {
  it('screen parallax: p = IPD·(1 − D_s/D_o) from the numbers in the question; the sign by level', () => {
    for (let seed = 0; seed < 40; seed++) {
      for (const level of [1, 2] as const) {
        const ex = screenParallaxEx.generate(seed, level);
        const [ipd = 0, ds = 0, dobj = 0] = numbers(ex.question.en);
        const p = ipd * (1 - ds / dobj);
        expect(checkExercise(ex, { p: p.toFixed(2) }).correct).toBe(true);
        if (level === 1) expect(p).toBeGreaterThan(0);
        else expect(p).toBeLessThan(0);
      }
    }
  });

  it('latency: the three times add up, the lag is ω times the sum', () => {
    for (let seed = 0; seed < 40; seed++) {
      const ex = latencyErrorEx.generate(seed, 3);
      const [track = 0, rend = 0, disp = 0, omega = 0] = numbers(ex.question.en);
      const total = track + rend + disp;
      const answer = { L: String(total), e: ((omega * total) / 1000).toFixed(3), e2: '0' };
      expect(checkExercise(ex, answer).correct).toBe(true);
    }
  });

  it('glasses: shutter alternates, at double the rate', () => {
    const ex = glassesEx.generate(7, 2);
    const [hz = 0] = numbers(ex.question.en);
    expect(checkExercise(ex, { alt: '1', hz: String(2 * hz) }).correct).toBe(true);
    expect(checkExercise(ex, { alt: '0', hz: String(2 * hz) }).correct).toBe(false);
  });
});
