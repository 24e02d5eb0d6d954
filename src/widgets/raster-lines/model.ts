// The "Brute force vs Bresenham" model: the parameter table, the per-column comparison of the two lines, the
// pure state machine (init, reduce) and derive, which computes what both grids, the formula and the table show.
import { choice, int, type ParamValues } from '../../services/params';
import { bresenhamLine, lineColumns, type LineColumn, type Pixel } from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { moveEnds, type EndsAction } from '../kit/ends';
import { paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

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
function compareLines(p: Params): Comparison {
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

/** The state is the link's parameters: the two end points and the tie rule. */
export type State = Params;

/** An end point moved (drag, keys, fields) or the tie rule changed. */
export type Action = EndsAction | { type: 'rounding'; rounding: Rounding };

export function reduce(state: State, a: Action): State {
  switch (a.type) {
    case 'ends':
      return moveEnds(params, state, a);
    case 'rounding': {
      const rounding = params.rounding.coerce(a.rounding);
      return rounding === state.rounding ? state : { ...state, rounding };
    }
  }
}

function gcd(a: number, b: number): number {
  a = Math.abs(a);
  b = Math.abs(b);
  while (b !== 0) [a, b] = [b, a % b];
  return a || 1;
}

/** The ideal minor coordinate as a reduced fraction and a decimal: "−5/2 = −2.5". */
function fracText(c: LineColumn): string {
  const g = gcd(c.num, c.den);
  return c.den / g === 1 ? fmt(c.ideal) : `${fmt(c.num / g)}/${c.den / g} = ${fmt(c.ideal)}`;
}

/** One row of the column table: the major coordinate, the ideal minor one and both lines' choices. */
export interface ColumnRow {
  major: number;
  ideal: string;
  tie: boolean;
  brute: number;
  bres: number;
  same: boolean;
}

/** What the view writes. */
export interface View {
  cmp: Comparison;
  major: 'x' | 'y';
  minor: 'x' | 'y';
  rows: ColumnRow[];
  ruleText: string;
  tex: string;
  tieText: string;
  verdict: string;
  differ: boolean;
  gridBrute: string;
  gridBres: string;
  say: string;
}

function lineTex(p: State, major: 'x' | 'y', minor: 'x' | 'y'): string {
  const [a0, b0, a1, b1] = major === 'y' ? [p.y0, p.x0, p.y1, p.x1] : [p.x0, p.y0, p.x1, p.y1];
  if (a1 === a0) return `${minor} = ${texNum(b0)}`;
  const rule =
    p.rounding === 'toStart'
      ? `\\text{${msg.t('texRound')}}(v),\\ \\text{${msg.t('tie')}} \\to ${minor}_${a0 <= a1 ? 0 : 1}`
      : `\\lfloor v + \\tfrac{1}{2} \\rfloor`;
  return (
    `${minor} = ${minor}_0 + m\\,(${major} - ${major}_0),\\quad m = \\frac{${texNum(b1 - b0)}}{${texNum(a1 - a0)}} = ` +
    `${texNum((b1 - b0) / (a1 - a0))},\\quad ${rule}`
  );
}

/** Both lines, the table rows and the texts (RangeError from the core for end points it refuses). */
export function derive(p: State): View {
  const cmp = compareLines(p);
  const steep = Math.abs(p.y1 - p.y0) > Math.abs(p.x1 - p.x0);
  const major = steep ? 'y' : 'x';
  const minor = steep ? 'x' : 'y';
  const minorOf = (q: Pixel, st: boolean): number => (st ? q[0] : q[1]);
  const rows = cmp.columns.map((c): ColumnRow => {
    const q = p.rounding === 'toStart' ? c.toStart : c.halfUp;
    const b = cmp.bresenham.find((r) => (c.steep ? r[1] : r[0]) === c.major) ?? [NaN, NaN];
    return {
      major: c.major,
      ideal: fracText(c),
      tie: c.tie,
      brute: minorOf(q, c.steep),
      bres: minorOf(b, c.steep),
      same: q[0] === b[0] && q[1] === b[1],
    };
  });
  const nDiff = cmp.onlyBrute.length;
  const verdict = nDiff === 0 ? msg.t('same', { n: cmp.bresenham.length }) : msg.t('differ', { n: nDiff });
  return {
    cmp,
    major,
    minor,
    rows,
    ruleText: msg.t('ruleBrute', { major, minor }),
    tex: lineTex(p, major, minor),
    tieText: cmp.ties === 0 ? msg.t('noTies') : msg.t('tieNote', { n: cmp.ties }),
    verdict,
    differ: nDiff > 0,
    gridBrute: msg.t('gridBrute', { ...p }),
    gridBres: msg.t('gridBres', { ...p }),
    say: msg.t('say', { x0: fmt(p.x0), y0: fmt(p.y0), x1: fmt(p.x1), y1: fmt(p.y1), verdict }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
});
