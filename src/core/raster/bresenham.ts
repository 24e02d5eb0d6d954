// Line rasterisation as the lecture teaches it: Bresenham in all eight octants (with a step trace), brute force, Wu.
import { requireCoord, requireIntCoord, type Pixel } from './exact';

/**
 * The lecture's "Resultierender Code" for all octants, as the widget shows it. The summary's swap line is
 * garbled; this is the corrected form (swap x and y of both end points when |m| > 1, dy = |y1 - y0|).
 */
export const bresenhamPseudoCode: readonly string[] = [
  'm = (y1 - y0) / (x1 - x0);',
  'if (Math.abs(m) > 1) {',
  '  swap(x0, y0); swap(x1, y1);',
  '}',
  'if (x0 > x1) {',
  '  swap(x0, x1);',
  '  swap(y0, y1);',
  '}',
  'step = 1;',
  'if (m < 0) step = -1;',
  'x, y = x0, y0;',
  'dx, dy = x1 - x0, Math.abs(y1 - y0);',
  'D, dDE, dDNE = dx - 2*dy, -2*dy, 2*(dx - dy);',
  'while (x <= x1) {',
  '  if (Math.abs(m) > 1) setPixel(y, x);',
  '  else setPixel(x, y);',
  '  x = x + 1;',
  '  if (D < 0) {',
  '    y = y + step;',
  '    D = D + dDNE;',
  '  } else {',
  '    D = D + dDE;',
  '  }',
  '}',
];

/** Indices into bresenhamPseudoCode, so that code and trace cannot drift apart silently. */
export const BRESENHAM_LINE = {
  m: 0,
  ifSteep: 1,
  swapXY: 2,
  ifReversed: 4,
  swapX: 5,
  swapY: 6,
  stepInit: 8,
  stepNegative: 9,
  init: 10,
  deltas: 11,
  decisionInit: 12,
  loop: 13,
  setPixelSteep: 14,
  setPixel: 15,
  advance: 16,
  decide: 17,
  stepMinor: 18,
  updateNE: 19,
  updateE: 21,
} as const;

/** The normalisation the lecture applies before its first-octant loop, and the loop's constants. */
export interface BresenhamSetup {
  /** The end points as given. */
  x0: number;
  y0: number;
  x1: number;
  y1: number;
  /** Octant of the direction (x1 - x0, y1 - y0), 1..8 counter-clockwise from +x, octant k covering angles [45(k-1)°, 45k°); a zero-length line is octant 1. */
  octant: number;
  /** The lecture's m = (y1 - y0) / (x1 - x0) as JavaScript computes it (±Infinity when vertical, NaN for a single point). */
  m: number;
  /** |m| > 1: x and y of both end points were swapped, pixels are set as (y, x). */
  swappedXY: boolean;
  /** After the x/y swap x0 > x1 held, so the end points were swapped. */
  swappedEnds: boolean;
  /** The minor axis' step: -1 when m < 0. */
  yStep: 1 | -1;
  /** The normalised end points (after both swaps): the loop runs from (start.x, start.y) to end.x. */
  start: { x: number; y: number };
  end: { x: number; y: number };
  /** dx = x1 - x0 and dy = |y1 - y0| in normalised coordinates, 0 <= dy <= dx. */
  dx: number;
  dy: number;
  /** D's start value dx - 2*dy and its two increments. */
  D0: number;
  dDE: number;
  dDNE: number;
  /** max(|x1 - x0|, |y1 - y0|) + 1. */
  pixelCount: number;
  /** The pseudo-code lines the setup executes, in order. */
  pseudoCodeLines: number[];
}

/** One iteration of the lecture's while loop: the pixel it sets and the decision it takes. */
export interface LineStep {
  /** 0-based iteration number. */
  index: number;
  /** The pixel set in this iteration, in the caller's (original) coordinates. */
  x: number;
  y: number;
  /** The same pixel in normalised coordinates (the loop's own x and y). */
  xNorm: number;
  yNorm: number;
  /** D before this iteration's decision. */
  D: number;
  /** 'NE' when D < 0 (major and minor axis step), 'E' otherwise (major axis only; D == 0 gives 'E'). */
  move: 'E' | 'NE';
  /** D after the decision: D + dDNE or D + dDE. */
  DNext: number;
  dDE: number;
  dDNE: number;
  /** Whether x and y were swapped (|m| > 1). */
  swapped: boolean;
  /** True for the iteration that sets the end point; its decision is still taken, as in the lecture's loop. */
  last: boolean;
  /** The line where D is updated in this iteration (the line the widget highlights). */
  pseudoCodeLine: number;
  /** Every line this iteration executes, in order. */
  pseudoCodeLines: number[];
}

function octantOf(dx: number, dy: number): number {
  // Half-open 45° sectors counter-clockwise from +x; exact integer comparisons, no atan2.
  if (dx === 0 && dy === 0) return 1;
  if (dy >= 0 && dx > dy) return 1;
  if (dx > 0 && dy >= dx) return 2;
  if (dx <= 0 && dy > -dx) return 3;
  if (dy > 0 && -dx >= dy) return 4;
  if (dy <= 0 && -dx > -dy) return 5;
  if (dx < 0 && -dy >= -dx) return 6;
  if (dx >= 0 && -dy > dx) return 7;
  return 8;
}

/** The lecture's normalisation of a line with integer end points (RangeError otherwise). */
export function bresenhamSetup(x0: number, y0: number, x1: number, y1: number): BresenhamSetup {
  x0 = requireIntCoord('x0', x0);
  y0 = requireIntCoord('y0', y0);
  x1 = requireIntCoord('x1', x1);
  y1 = requireIntCoord('y1', y1);
  const L = BRESENHAM_LINE;
  const lines: number[] = [L.m, L.ifSteep];
  const m = (y1 - y0) / (x1 - x0);
  const swappedXY = Math.abs(m) > 1;
  let a0 = x0;
  let b0 = y0;
  let a1 = x1;
  let b1 = y1;
  if (swappedXY) {
    lines.push(L.swapXY);
    [a0, b0, a1, b1] = [y0, x0, y1, x1];
  }
  lines.push(L.ifReversed);
  const swappedEnds = a0 > a1;
  if (swappedEnds) {
    lines.push(L.swapX, L.swapY);
    [a0, a1] = [a1, a0];
    [b0, b1] = [b1, b0];
  }
  lines.push(L.stepInit, L.stepNegative, L.init, L.deltas, L.decisionInit);
  const yStep = m < 0 ? -1 : 1;
  const dx = a1 - a0;
  const dy = Math.abs(b1 - b0);
  return {
    x0,
    y0,
    x1,
    y1,
    octant: octantOf(x1 - x0, y1 - y0),
    m,
    swappedXY,
    swappedEnds,
    yStep,
    start: { x: a0, y: b0 },
    end: { x: a1, y: b1 },
    dx,
    dy,
    D0: dx - 2 * dy,
    dDE: -2 * dy,
    dDNE: 2 * (dx - dy),
    pixelCount: Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0)) + 1,
    pseudoCodeLines: lines,
  };
}

/** The lecture's while loop, one fresh LineStep per set pixel, in order along the normalised major axis. */
export function* bresenhamSteps(x0: number, y0: number, x1: number, y1: number): Generator<LineStep> {
  const s = bresenhamSetup(x0, y0, x1, y1);
  const L = BRESENHAM_LINE;
  let x = s.start.x;
  let y = s.start.y;
  let D = s.D0;
  let index = 0;
  while (x <= s.end.x) {
    const ne = D < 0;
    const DNext = ne ? D + s.dDNE : D + s.dDE;
    yield {
      index,
      x: s.swappedXY ? y : x,
      y: s.swappedXY ? x : y,
      xNorm: x,
      yNorm: y,
      D,
      move: ne ? 'NE' : 'E',
      DNext,
      dDE: s.dDE,
      dDNE: s.dDNE,
      swapped: s.swappedXY,
      last: x === s.end.x,
      pseudoCodeLine: ne ? L.updateNE : L.updateE,
      pseudoCodeLines: ne
        ? [L.loop, s.swappedXY ? L.setPixelSteep : L.setPixel, L.advance, L.decide, L.stepMinor, L.updateNE]
        : [L.loop, s.swappedXY ? L.setPixelSteep : L.setPixel, L.advance, L.decide, L.updateE],
    };
    x += 1;
    if (ne) y += s.yStep;
    D = DNext;
    index++;
  }
}

/** bresenhamLine as in CORE_API: the trace's pixels, max(|dx|, |dy|) + 1 of them, both end points included. */
export function bresenhamLine(x0: number, y0: number, x1: number, y1: number): Pixel[] {
  const out: Pixel[] = [];
  for (const s of bresenhamSteps(x0, y0, x1, y1)) out.push([s.x, s.y]);
  return out;
}

/**
 * The lecture's brute force: per major-axis coordinate the pixel whose centre is nearest the ideal line,
 * evaluated exactly in integers. The major axis is x when |dx| >= |dy| (as Bresenham: swap only when
 * |m| > 1). A tie (the line passes exactly half-way between two centres) goes toward the minor coordinate
 * of the start point, the end point with the smaller major coordinate: that is Bresenham's 'E' at D == 0,
 * so both give the same pixels. Integer end points only (RangeError otherwise); in order along the major axis.
 */
export function bruteForceLine(x0: number, y0: number, x1: number, y1: number): Pixel[] {
  x0 = requireIntCoord('x0', x0);
  y0 = requireIntCoord('y0', y0);
  x1 = requireIntCoord('x1', x1);
  y1 = requireIntCoord('y1', y1);
  const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
  let a0 = steep ? y0 : x0;
  let b0 = steep ? x0 : y0;
  let a1 = steep ? y1 : x1;
  let b1 = steep ? x1 : y1;
  if (a0 > a1) {
    [a0, a1] = [a1, a0];
    [b0, b1] = [b1, b0];
  }
  const n = a1 - a0;
  const dMinor = Math.abs(b1 - b0);
  const sign = b1 < b0 ? -1 : 1;
  const out: Pixel[] = [];
  for (let t = 0; t <= n; t++) {
    // The ideal minor offset is q / n; round to nearest, an exact half rounds down (toward the start).
    const q = t * dMinor;
    const j = n === 0 ? 0 : Math.floor(q / n);
    const r = n === 0 ? 0 : q - j * n;
    const offset = 2 * r > n ? j + 1 : j;
    const a = a0 + t;
    const b = b0 + sign * offset;
    out.push(steep ? [b, a] : [a, b]);
  }
  return out;
}

/** One pixel of an antialiased line with its intensity in (0, 1]. */
export interface WuPixel {
  x: number;
  y: number;
  intensity: number;
}

/**
 * Xiaolin Wu's antialiased line for any finite end points. Per major-axis column the ideal line's
 * coordinate c (taken from the start point each column, no accumulation) is split between the two pixels
 * floor(c) and floor(c) + 1 with intensities 1 - frac(c) and frac(c), so every column sums to 1: the
 * lecture's "together as strong as the single pixel". End points: the columns run from round(start) to
 * round(end) along the major axis (start = the end point with the smaller major coordinate; the end
 * columns are not weighted by how much of them the segment covers, unlike Wu's original, so that the
 * sum stays 1). A pixel of intensity 0 is left out; in order along the major axis.
 */
export function wuLine(x0: number, y0: number, x1: number, y1: number): WuPixel[] {
  requireCoord('x0', x0);
  requireCoord('y0', y0);
  requireCoord('x1', x1);
  requireCoord('y1', y1);
  const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
  let a0 = steep ? y0 : x0;
  let b0 = steep ? x0 : y0;
  let a1 = steep ? y1 : x1;
  let b1 = steep ? x1 : y1;
  if (a0 > a1) {
    [a0, a1] = [a1, a0];
    [b0, b1] = [b1, b0];
  }
  const gradient = a1 === a0 ? 0 : (b1 - b0) / (a1 - a0);
  const out: WuPixel[] = [];
  const cEnd = Math.round(a1);
  // + 0: no -0 pixel coordinates (Math.round(-0.2) is -0).
  for (let c = Math.round(a0) + 0; c <= cEnd; c++) {
    const b = b0 + (c - a0) * gradient;
    let low = Math.floor(b) + 0;
    let f = b - low;
    if (f === 1) {
      // b just below an integer (e.g. -5e-324): b - floor(b) rounds to 1, so b is that integer.
      low += 1;
      f = 0;
    }
    // f < 1 always, so the lower pixel always gets a positive share.
    out.push(steep ? { x: low, y: c, intensity: 1 - f } : { x: c, y: low, intensity: 1 - f });
    if (f > 0) out.push(steep ? { x: low + 1, y: c, intensity: f } : { x: c, y: low + 1, intensity: f });
  }
  return out;
}
