// The exercise registry: every exercise type, looked up by id (a whitelist for ids that come from links).
import { bresenhamD, bresenhamPixels, scanlineAet } from './exercises/raster';
import {
  cameraBasisEx,
  cmyToCmykEx,
  composeMatrixEx,
  hsvToRgbEx,
  perspectiveEx,
  phongEx,
  raySphereEx,
  rayTriangleEx,
  rgbToHsvEx,
} from './exercises/maths';
import { scanlineEt, transformOrder, viewingNdc, whichShading } from './exercises/more';
import type { ExerciseType } from './types';

/** In the lecture's order of chapters. */
export const EXERCISE_TYPES: readonly ExerciseType[] = [
  rgbToHsvEx,
  hsvToRgbEx,
  cmyToCmykEx,
  composeMatrixEx,
  transformOrder,
  bresenhamPixels,
  bresenhamD,
  scanlineEt,
  scanlineAet,
  cameraBasisEx,
  viewingNdc,
  perspectiveEx,
  phongEx,
  whichShading,
  raySphereEx,
  rayTriangleEx,
];

export const EXERCISE_IDS = EXERCISE_TYPES.map((t) => t.id);

export function exerciseType(id: string): ExerciseType | undefined {
  return EXERCISE_TYPES.find((t) => t.id === id);
}

export { checkExercise, expectedText, parseNumber, parsePixels } from './check';
export type { CheckResult, FieldResult } from './check';
export type { Bi, Exercise, ExerciseType, Field, Layout, Level, ShadingFigure, SolutionStep } from './types';
