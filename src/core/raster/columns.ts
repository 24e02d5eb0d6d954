// The brute-force line column by column: the exact ideal minor coordinate, whether it is a tie, and two rounding rules.
import { requireIntCoord, type Pixel } from './exact';

/** One column (major-axis coordinate) of a line with integer end points. */
export interface LineColumn {
  /** True when |y1 − y0| > |x1 − x0|: the major axis is y, the columns are rows. */
  steep: boolean;
  /** The major-axis coordinate of this column. */
  major: number;
  /** The ideal line's minor coordinate here, exactly: num / den (den > 0). */
  num: number;
  den: number;
  /** The same as a double. */
  ideal: number;
  /** The ideal coordinate lies exactly half-way between two pixel centres. */
  tie: boolean;
  /** Nearest pixel, a tie toward the start point's minor coordinate (the rule bruteForceLine and Bresenham follow). */
  toStart: Pixel;
  /** Nearest pixel, a tie rounded up (Math.round's rule, floor(v + 1/2)). */
  halfUp: Pixel;
}

function floorDiv(a: number, b: number): number {
  return Math.floor(a / b);
}

/**
 * The columns of the line from the end point with the smaller major coordinate to the other one, with
 * exact integer arithmetic (no float rounding decides a tie). Integer end points only (RangeError otherwise).
 */
export function lineColumns(x0: number, y0: number, x1: number, y1: number): LineColumn[] {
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
  const den = n === 0 ? 1 : n;
  const out: LineColumn[] = [];
  for (let t = 0; t <= n; t++) {
    const num = b0 * den + t * (b1 - b0);
    const rem = num - floorDiv(num, den) * den;
    const tie = 2 * rem === den;
    const up = floorDiv(2 * num + den, 2 * den);
    // A tie toward the start: down when the line rises along the major axis, up when it falls.
    const near = tie && b1 > b0 ? up - 1 : up;
    const a = a0 + t;
    const px = (m: number): Pixel => (steep ? [m + 0, a] : [a, m + 0]);
    out.push({ steep, major: a, num, den, ideal: num / den, tie, toStart: px(near), halfUp: px(up) });
  }
  return out;
}
