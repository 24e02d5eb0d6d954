// The "Bresenham step by step" model: the parameter table, the trace (setup frame + one frame per loop step) and what each frame shows.
import { custom, int, type ParamValues } from '../../services/params';
import { bresenhamSetup, bresenhamSteps, type BresenhamSetup, type LineStep } from '../../core';

/** The grid spans −R … R on both axes so that all eight octants fit around any start point. */
export const R = 9;
/** The longest line has 2R + 1 pixels: frames 0 … 2R + 1. */
const MAX_FRAME = 2 * R + 1;

export const params = {
  x0: int(-3, -R, R, 'x0'),
  y0: int(-2, -R, R, 'y0'),
  x1: int(6, -R, R, 'x1'),
  y1: int(2, -R, R, 'y1'),
  // The frame: 0 is the normalisation, k >= 1 the k-th iteration of the loop.
  // A custom parameter, so that it gets no slider of its own: the stepper is its control.
  s: custom<number, 'step'>(0, 'step', {
    parse(text) {
      if (!/^\d{1,3}$/.test(text)) return { ok: false, reason: 'not a step number' };
      const v = Number(text);
      return v > MAX_FRAME ? { ok: true, value: MAX_FRAME, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
  }),
} as const;

export type Params = ParamValues<typeof params>;

export interface LineTrace {
  setup: BresenhamSetup;
  steps: LineStep[];
}

/** The setup and all loop iterations of the line (RangeError from the core for bad end points). */
export function lineTrace(p: Pick<Params, 'x0' | 'y0' | 'x1' | 'y1'>): LineTrace {
  return {
    setup: bresenhamSetup(p.x0, p.y0, p.x1, p.y1),
    steps: [...bresenhamSteps(p.x0, p.y0, p.x1, p.y1)],
  };
}

/** Frames of the stepper: the normalisation, then one per set pixel. */
export function frameCount(t: LineTrace): number {
  return t.steps.length + 1;
}

/**
 * The midpoint the decision of `step` is about, in the caller's coordinates: in normalised coordinates it
 * is (x + 1, y + step/2), between the E and the NE candidate; null for the last pixel (no next column).
 */
export function midpointOf(t: LineTrace, step: LineStep): [number, number] | null {
  if (step.last) return null;
  const mx = step.xNorm + 1;
  const my = step.yNorm + t.setup.yStep / 2;
  return t.setup.swappedXY ? [my, mx] : [mx, my];
}

/** The two candidate pixels of the next column (E and NE) in the caller's coordinates. */
export function candidatesOf(
  t: LineTrace,
  step: LineStep,
): { E: [number, number]; NE: [number, number] } | null {
  if (step.last) return null;
  const e: [number, number] = [step.xNorm + 1, step.yNorm];
  const ne: [number, number] = [step.xNorm + 1, step.yNorm + t.setup.yStep];
  const back = (q: [number, number]): [number, number] => (t.setup.swappedXY ? [q[1], q[0]] : q);
  return { E: back(e), NE: back(ne) };
}

/** The original axis that the loop's minor axis (its y) stands for, and its step. */
export function minorAxis(t: LineTrace): { axis: 'x' | 'y'; step: 1 | -1 } {
  return { axis: t.setup.swappedXY ? 'x' : 'y', step: t.setup.yStep };
}

/** The octant's direction range in degrees: octant k covers [45(k−1)°, 45k°). */
export function octantRange(octant: number): [number, number] {
  return [45 * (octant - 1), 45 * octant];
}

/** The frame shown for a cursor value, clamped into the trace. */
export function clampFrame(t: LineTrace, s: number): number {
  return Math.max(0, Math.min(frameCount(t) - 1, Math.round(s)));
}
