// The "Brute force vs Bresenham" model: the parameter table and the per-column comparison of the two lines.
import { choice, int, type ParamValues } from '../../services/params';
import { bresenhamLine, lineColumns, type LineColumn, type Pixel } from '../../core';

export const R = 9;
export const ROUNDINGS = ['toStart', 'halfUp'] as const;
export type Rounding = (typeof ROUNDINGS)[number];

export const params = {
  x0: int(-6, -R, R, 'x0'),
  y0: int(-3, -R, R, 'y0'),
  x1: int(6, -R, R, 'x1'),
  y1: int(3, -R, R, 'y1'),
  rounding: choice(ROUNDINGS, 'toStart', 'rounding'),
} as const;
export type Params = ParamValues<typeof params>;

export interface Comparison {
  columns: LineColumn[];
  brute: Pixel[];
  bresenham: Pixel[];
  /** Pixels in one line but not the other ("x,y" keys), each with the line it belongs to. */
  onlyBrute: Pixel[];
  onlyBresenham: Pixel[];
  ties: number;
}

const key = (p: Pixel): string => `${p[0]},${p[1]}`;

/** Both lines and where they differ (RangeError from the core for bad end points). */
export function compareLines(p: Params): Comparison {
  const columns = lineColumns(p.x0, p.y0, p.x1, p.y1);
  const brute = columns.map((c) => (p.rounding === 'toStart' ? c.toStart : c.halfUp));
  const bresenham = bresenhamLine(p.x0, p.y0, p.x1, p.y1);
  const inB = new Set(bresenham.map(key));
  const inF = new Set(brute.map(key));
  return {
    columns,
    brute,
    bresenham,
    onlyBrute: brute.filter((q) => !inB.has(key(q))),
    onlyBresenham: bresenham.filter((q) => !inF.has(key(q))),
    ties: columns.filter((c) => c.tie).length,
  };
}
