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
import { edgeFnEx, gouraudEx, wuEx } from './exercises/rasterplus';
import { eulerEx, hierarchyEx, quaternionEx } from './exercises/transformplus';
import { cameraEx, clipEx } from './exercises/viewingplus';
import { backfaceEx, blendingEx, zbufferEx } from './exercises/visibility';
import { bvhEx, slabEx, snellEx, supersamplingEx, torranceEx } from './exercises/optics';
import { exposureEx, reinhardEx, whichCurveEx } from './exercises/tonemap';
import { glassesEx, latencyErrorEx, screenParallaxEx } from './exercises/vr';
import { bilinearEx, boxFilterEx, mipLevelEx, nearestTexelEx } from './exercises/texture';
import type { ExerciseType } from './types';

/** In the lecture's order of chapters. */
export const EXERCISE_TYPES: readonly ExerciseType[] = [
  rgbToHsvEx,
  hsvToRgbEx,
  cmyToCmykEx,
  composeMatrixEx,
  transformOrder,
  hierarchyEx,
  quaternionEx,
  eulerEx,
  bresenhamPixels,
  bresenhamD,
  scanlineEt,
  scanlineAet,
  wuEx,
  gouraudEx,
  edgeFnEx,
  cameraBasisEx,
  viewingNdc,
  cameraEx,
  clipEx,
  nearestTexelEx,
  bilinearEx,
  perspectiveEx,
  zbufferEx,
  backfaceEx,
  blendingEx,
  reinhardEx,
  exposureEx,
  whichCurveEx,
  screenParallaxEx,
  latencyErrorEx,
  glassesEx,
  boxFilterEx,
  mipLevelEx,
  phongEx,
  whichShading,
  torranceEx,
  raySphereEx,
  rayTriangleEx,
  slabEx,
  snellEx,
  supersamplingEx,
  bvhEx,
];

export const EXERCISE_IDS = EXERCISE_TYPES.map((t) => t.id);

export function exerciseType(id: string): ExerciseType | undefined {
  return EXERCISE_TYPES.find((t) => t.id === id);
}

export { checkExercise, expectedText, parseNumber, parsePixels, stepNumber } from './check';
export type { CheckResult, FieldResult } from './check';
export type {
  Bi,
  Exercise,
  ExerciseType,
  Field,
  Layout,
  Level,
  Mistake,
  ShadingFigure,
  SolutionStep,
} from './types';
