// What the practice widgets' models share (pure, no DOM): the language pick of a two-language text, levels,
// the "next exercise" seed, and the marking of a check with its first wrong step as the solution numbers it.
import { getLang } from '../../services/i18n';
import { checkExercise, stepNumber, type Bi, type CheckResult, type Exercise, type Level } from '../../quiz';

export function bi(t: Bi): string {
  return getLang() === 'de' ? t.de : t.en;
}

export function levelOf(v: number): Level {
  return v <= 1 ? 1 : v >= 3 ? 3 : 2;
}

/** The next exercise number for "next exercise": a different seed, the same type and level. */
export function nextSeed(seed: number): number {
  return ((seed * 7919 + 104729) % 999999) + 1;
}

/** A check's outcome as the form shows it: the result and the first wrong step (its shown number and text). */
export interface Marking {
  result: CheckResult;
  firstWrong: { n: number; text: Bi } | null;
}

export function marking(ex: Exercise, answers: Readonly<Record<string, string>>): Marking {
  const result = checkExercise(ex, answers);
  if (result.firstWrongStep === null) return { result, firstWrong: null };
  const k = Math.max(0, Math.min(result.firstWrongStep, ex.solution.length - 1));
  const step = ex.solution[k];
  return { result, firstWrong: step === undefined ? null : { n: stepNumber(ex, k), text: step.text } };
}
