// The "Antialiased lines" model: the parameter table, the aliased and the Wu line, the per-column intensity sums,
// the pure state machine (init, reduce) and derive.
import { num, type ParamValues } from '../../services/params';
import { bresenhamLine, wuLine, type Pixel, type WuPixel } from '../../core';
import { fmt } from '../../services/i18n';
import { moveEnds, type EndsAction } from '../kit/ends';
import { paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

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

interface AaModel {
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

/** The state is the link's parameters: the two end points (in half pixels). */
export type State = Params;

/** An end point moved: dragged, by the keys, or typed. */
export type Action = EndsAction;

export function reduce(state: State, a: Action): State {
  return moveEnds(params, state, a);
}

/** What the view writes: both lines, the intensity labels, the column table and the texts. */
export interface View extends AaModel {
  /** The intensity written into each Wu pixel ("0.25" as ".25"), in the order of `wu`. */
  labels: string[];
  rounded: string;
  zero: boolean;
  gridAliased: string;
  gridWu: string;
  say: string;
}

/** Both lines and their texts (RangeError from the core for end points it refuses). */
export function derive(p: State): View {
  const m = aaModel(p);
  const vals = { x0: fmt(p.x0), y0: fmt(p.y0), x1: fmt(p.x1), y1: fmt(p.y1) };
  return {
    ...m,
    labels: m.wu.map((q) => fmt(q.intensity, 2).replace(/^0\./, '.')),
    rounded: msg.t('rounded', {
      x0: fmt(Math.round(p.x0)),
      y0: fmt(Math.round(p.y0)),
      x1: fmt(Math.round(p.x1)),
      y1: fmt(Math.round(p.y1)),
    }),
    zero: p.x0 === p.x1 && p.y0 === p.y1,
    gridAliased: msg.t('gridAliased', vals),
    gridWu: msg.t('gridWu', vals),
    say: msg.t('say', { n: m.wu.length, c: m.columns.length, m: m.aliased.length }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
});
