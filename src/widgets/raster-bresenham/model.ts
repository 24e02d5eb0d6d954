// The "Bresenham step by step" model: the parameter table, the trace (setup frame + one frame per loop step),
// the pure state machine (init, reduce) and derive, which computes everything a frame shows.
import { custom, int, type ParamValues } from '../../services/params';
import { bresenhamSetup, bresenhamSteps, type BresenhamSetup, type LineStep } from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { moveEnds, type EndsAction } from '../kit/ends';
import type { WidgetModel } from '../kit/runtime';
import { seekPresenter } from '../kit/seek';
import { msg } from './messages';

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
function minorAxis(t: LineTrace): { axis: 'x' | 'y'; step: 1 | -1 } {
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

/** Everything that changes the widget: an end point moved (drag, keys, fields) or the stepper moved. */
export type Action = EndsAction | { type: 'seek'; to: number };

/** The state is the link's parameters: the two end points and the frame shown. */
export type State = Params;

/** The frame shown: the cursor clamped into the line's trace (frame 0 for a line the core refuses). */
function clampedFrame(p: State, s: number): number {
  try {
    return clampFrame(lineTrace(p), s);
  } catch {
    return 0;
  }
}

export function reduce(state: State, a: Action): State {
  switch (a.type) {
    case 'ends': {
      const next = moveEnds(params, state, a);
      return next === state ? state : { ...next, s: clampedFrame(next, state.s) };
    }
    case 'seek': {
      const s = clampedFrame(state, a.to);
      return s === state.s ? state : { ...state, s };
    }
  }
}

/** One rule of the normalisation and whether it applies to this line. */
export interface NormRule {
  text: string;
  applied: boolean | null;
}

/** A pixel of the grid: set already (solid) or still to come (faint). */
export interface GridPixel {
  x: number;
  y: number;
  set: boolean;
}

/** What the view writes for one frame. */
export interface View {
  trace: LineTrace;
  frame: number;
  count: number;
  /** The loop step this frame shows; undefined for frame 0, the normalisation. */
  step: LineStep | undefined;
  pixels: GridPixel[];
  current: [number, number] | null;
  candidates: { E: [number, number]; NE: [number, number] } | null;
  midpoint: [number, number] | null;
  octant: { k: number; title: string; text: string; dx: number; dy: number };
  rules: NormRule[];
  afterNorm: string;
  countText: string;
  countOk: boolean;
  zeroLength: boolean;
  texSetup: string;
  texStep: string;
  /** Pseudo-code lines this frame ran and the current one. */
  ran: readonly number[];
  codeLine: number;
  /** The sentence under the grid, also what the live region says. */
  say: string;
  gridLabel: string;
}

/** "E" or "NE (y +1)": the choice with the original axis the minor step moves along. */
export function choiceLabel(t: LineTrace, s: LineStep): string {
  const { axis, step } = minorAxis(t);
  const c = s.move === 'E' ? msg.t('choiceE') : msg.t('choiceNE', { axis, sign: step > 0 ? '+' : '−' });
  return s.last ? msg.t('choiceLast', { c }) : c;
}

function stepTex(step: LineStep | undefined, S: BresenhamSetup): string {
  if (step === undefined) {
    return `\\text{step} = ${texNum(S.yStep)},\\quad (x, y) = (${texNum(S.start.x)}, ${texNum(S.start.y)})`;
  }
  if (step.move === 'NE') {
    return (
      `D = ${texNum(step.D)} < 0 \\Rightarrow \\text{NE}:\\; y \\leftarrow y + \\text{step},\\; ` +
      `D \\leftarrow D + dD_{NE} = ${texNum(step.D)} + ${texNum(step.dDNE)} = ${texNum(step.DNext)}`
    );
  }
  return `D = ${texNum(step.D)} \\ge 0 \\Rightarrow \\text{E}:\\; D \\leftarrow D + dD_E = ${texNum(step.D)} + (${texNum(step.dDE)}) = ${texNum(step.DNext)}`;
}

function sayFrame(t: LineTrace, step: LineStep | undefined): string {
  const S = t.setup;
  if (step === undefined) {
    return msg.t('setupSay', {
      k: S.octant,
      swap: S.swappedXY ? msg.t('swapYes') : msg.t('swapNo'),
      ends: S.swappedEnds ? msg.t('endsYes') : msg.t('endsNo'),
      step: fmt(S.yStep),
      dx: fmt(S.dx),
      dy: fmt(S.dy),
      D: fmt(S.D0),
      n: S.pixelCount,
    });
  }
  return msg.t('stepSay', {
    i: step.index + 1,
    n: t.steps.length,
    x: fmt(step.x),
    y: fmt(step.y),
    D: fmt(step.D),
    c: choiceLabel(t, step),
    Dn: fmt(step.DNext),
  });
}

/** Everything a frame shows (RangeError from the core for end points it refuses). */
export function derive(p: State): View {
  const t = lineTrace(p);
  const S = t.setup;
  const frame = clampFrame(t, p.s);
  const step = frame >= 1 ? t.steps[frame - 1] : undefined;
  const [a, b] = octantRange(S.octant);
  const rawDx = S.x1 - S.x0;
  const rawDy = S.y1 - S.y0;
  const countOk = t.steps.length === S.pixelCount;
  return {
    trace: t,
    frame,
    count: frameCount(t),
    step,
    pixels: t.steps.map((s, i) => ({ x: s.x, y: s.y, set: i < frame })),
    current: step === undefined ? null : [step.x, step.y],
    candidates: step === undefined ? null : candidatesOf(t, step),
    midpoint: step === undefined ? null : midpointOf(t, step),
    octant: {
      k: S.octant,
      title: msg.t('octant', { k: S.octant }),
      text: msg.t('octantRange', { k: S.octant, a, b }),
      dx: rawDx,
      dy: rawDy,
    },
    rules: [
      { text: msg.t('ruleM', { dy: fmt(rawDy), dx: fmt(rawDx), m: fmt(S.m) }), applied: null },
      { text: msg.t('ruleSteep'), applied: S.swappedXY },
      { text: msg.t('ruleEnds'), applied: S.swappedEnds },
      { text: msg.t('ruleStep'), applied: S.yStep < 0 },
      { text: msg.t('ruleDeltas', { dx: fmt(S.dx), dy: fmt(S.dy) }), applied: null },
    ],
    afterNorm: msg.t('afterNorm', { ax: fmt(S.start.x), ay: fmt(S.start.y), bx: fmt(S.end.x) }),
    countText: `${msg.t('pixelCount', { adx: Math.abs(rawDx), ady: Math.abs(rawDy), n: S.pixelCount })}. ${
      countOk
        ? msg.t('pixelCountOk', { n: t.steps.length })
        : msg.t('pixelCountBad', { n: t.steps.length, m: S.pixelCount })
    }`,
    countOk,
    zeroLength: rawDx === 0 && rawDy === 0,
    texSetup:
      `\\begin{aligned} D_0 &= dx - 2\\,dy = ${texNum(S.dx)} - 2\\cdot ${texNum(S.dy)} = ${texNum(S.D0)} \\\\ ` +
      `dD_E &= -2\\,dy = ${texNum(S.dDE)} \\\\ dD_{NE} &= 2\\,(dx - dy) = 2\\cdot(${texNum(S.dx)} - ${texNum(S.dy)}) = ${texNum(S.dDNE)} \\end{aligned}`,
    texStep: stepTex(step, S),
    ran: step === undefined ? S.pseudoCodeLines : step.pseudoCodeLines,
    codeLine:
      step === undefined ? (S.pseudoCodeLines[S.pseudoCodeLines.length - 1] ?? -1) : step.pseudoCodeLine,
    say: sayFrame(t, step),
    gridLabel: msg.t('gridLabel', { x0: p.x0, y0: p.y0, x1: p.x1, y1: p.y1 }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, s: clampedFrame(values, values.s) }),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: seekPresenter,
};
