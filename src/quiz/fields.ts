// Small builders the exercise generators share: a numeric answer field and an exercise's identifying header.
import type { Exercise, ExerciseType, Field, Level } from './types';

/** A numeric blank with the same label in both languages (symbols such as x_inters, K, t). */
export function num(
  id: string,
  label: string,
  expected: number,
  tol: number,
  step: number,
  fraction = false,
): Field {
  return { id, label: { de: label, en: label }, kind: 'number', expected, tol, step, fraction };
}

/** type, seed, level and title of an exercise made by `t`. */
export function base(
  t: ExerciseType,
  seed: number,
  level: Level,
): Pick<Exercise, 'type' | 'seed' | 'level' | 'title'> {
  return { type: t.id, seed, level, title: t.title };
}

/** The name of vertex i of a polygon (A, B, C, …), as the core's edge names (AB, BC, …) use it. */
export function vertexLetter(i: number): string {
  return String.fromCharCode(65 + (i % 26));
}
