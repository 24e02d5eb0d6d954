// The "Antialiased lines" model: the parameter table, the aliased and the Wu line, and the per-column intensity sums.
import { num, type ParamValues } from '../../services/params';
import { bresenhamLine, wuLine, type Pixel, type WuPixel } from '../../core';

export const W = 16;
export const H = 12;

export const params = {
  x0: num(1, 0, W - 1, 'x0', 0.5),
  y0: num(2, 0, H - 1, 'y0', 0.5),
  x1: num(14, 0, W - 1, 'x1', 0.5),
  y1: num(7.5, 0, H - 1, 'y1', 0.5),
} as const;
export type Params = ParamValues<typeof params>;

export interface AaColumn {
  major: number;
  pixels: WuPixel[];
  sum: number;
}

export interface AaModel {
  aliased: Pixel[];
  wu: WuPixel[];
  columns: AaColumn[];
  steep: boolean;
}

/** Both lines: the aliased one is Bresenham between the rounded end points (RangeError from the core). */
export function aaModel(p: Params): AaModel {
  const aliased = bresenhamLine(Math.round(p.x0), Math.round(p.y0), Math.round(p.x1), Math.round(p.y1));
  const wu = wuLine(p.x0, p.y0, p.x1, p.y1);
  const steep = Math.abs(p.y1 - p.y0) > Math.abs(p.x1 - p.x0);
  const byMajor = new Map<number, WuPixel[]>();
  for (const q of wu) {
    const m = steep ? q.y : q.x;
    const list = byMajor.get(m) ?? [];
    list.push(q);
    byMajor.set(m, list);
  }
  const columns = [...byMajor.entries()].map(([major, pixels]) => ({
    major,
    pixels,
    sum: pixels.reduce((s, q) => s + q.intensity, 0),
  }));
  return { aliased, wu, columns, steep };
}
