// The "parallax and the screen" model: the eyes, the screen (convergence) distance and a dragged object;
// derive gives the screen parallax p = IPD·(1 − D_screen/D_object) with its sign and where the two rays meet
// the screen, the comfort range of the 1° rule, and the vergence against the accommodation to the display.
import {
  accommodationConflict,
  comfortRange,
  degToRad,
  radToDeg,
  screenParallax,
  vergenceAngle,
} from '../../core';
import { fmt } from '../../services/i18n';
import { defaults, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  ipd: num(63, 0, 100, 'ipd', 1),
  ds: num(2, 0.3, 6, 'ds', 0.05),
  dobj: num(1, 0.2, 12, 'dobj', 0.05),
  limit: num(1, 0.2, 3, 'limit', 0.1),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'object'; d: number }
  | { type: 'screen'; d: number }
  | { type: 'reset' };

const round20 = (v: number): number => Math.round(v * 20) / 20;

/** Every value into its range (the table's own coercion). */
const coerce = (s: State): State => coerceParams(params, s);

export function reduce(s: State, a: Action): State {
  const next =
    a.type === 'set'
      ? coerce({ ...s, ...a.values })
      : a.type === 'object'
        ? coerce({ ...s, dobj: round20(a.d) })
        : a.type === 'screen'
          ? coerce({ ...s, ds: round20(a.d) })
          : defaults(params);
  return sameParams(params, next, s) ? s : next;
}

export type Sign = 'positive' | 'zero' | 'negative';

export interface View {
  /** Screen parallax in millimetres (x_right − x_left on the screen). */
  p: number;
  sign: Sign;
  /** Where the left and the right eye's ray to the object meet the screen plane (lateral x, mm). */
  xLeft: number;
  xRight: number;
  vergenceObject: number;
  vergenceScreen: number;
  comfort: { near: number; far: number };
  comfortable: boolean;
  /** Dioptres: the vergence demand 1/D_object, the accommodation 1/D_screen and their difference. */
  dioptreObject: number;
  dioptreScreen: number;
  conflict: number;
  /** The curve p(D) for the chart (D in metres, p in mm). */
  curveD: Float64Array;
  curveP: Float64Array;
  texParallax: string;
  texVergence: string;
  say: string;
}

/** Samples of the curve: dense near the eyes, where p changes fastest. */
const CURVE_N = 240;

export function derive(s: State): View {
  const ipdM = s.ipd / 1000;
  const p = screenParallax(s.ipd, s.ds, s.dobj);
  const sign: Sign = Math.abs(p) < 1e-9 ? 'zero' : p > 0 ? 'positive' : 'negative';
  // The ray from the eye at x = ∓IPD/2 to the object on the axis meets the screen at x = ∓(IPD/2)(1 − D_s/D_o).
  const k = 1 - s.ds / s.dobj;
  const xLeft = (-s.ipd / 2) * k;
  const xRight = (s.ipd / 2) * k;
  const vergenceObject = vergenceAngle(ipdM, s.dobj);
  const vergenceScreen = vergenceAngle(ipdM, s.ds);
  const comfort = comfortRange(ipdM, s.ds, degToRad(s.limit));
  const comfortable = s.dobj >= comfort.near && s.dobj <= comfort.far;
  const curveD = new Float64Array(CURVE_N);
  const curveP = new Float64Array(CURVE_N);
  for (let i = 0; i < CURVE_N; i++) {
    const d = 0.2 * Math.pow(12 / 0.2, i / (CURVE_N - 1));
    curveD[i] = d;
    curveP[i] = screenParallax(s.ipd, s.ds, d);
  }
  const deg = (r: number): string => texNum(radToDeg(r), 2);
  const texParallax =
    `p = \\mathrm{IPD}\\,\\Big(1 - \\frac{D_{\\text{${msg.t('screenSub')}}}}{D_{\\text{${msg.t('objectSub')}}}}\\Big) ` +
    `= ${texNum(s.ipd, 1)}\\,\\text{mm}\\cdot\\Big(1 - \\frac{${texNum(s.ds, 2)}}{${texNum(s.dobj, 2)}}\\Big) = ${texNum(p, 1)}\\,\\text{mm}`;
  const texVergence =
    `\\begin{aligned} \\beta &= 2\\arctan\\frac{\\mathrm{IPD}}{2D} \\\\ ` +
    `\\beta_{\\text{${msg.t('objectSub')}}} &= ${deg(vergenceObject)}^\\circ,\\quad ` +
    `\\beta_{\\text{${msg.t('screenSub')}}} = ${deg(vergenceScreen)}^\\circ \\\\ ` +
    `|\\Delta\\beta| &= ${deg(Math.abs(vergenceObject - vergenceScreen))}^\\circ \\end{aligned}`;
  const dioptreObject = 1 / s.dobj;
  const dioptreScreen = 1 / s.ds;
  const conflict = accommodationConflict(s.ds, s.dobj);
  return {
    p,
    sign,
    xLeft,
    xRight,
    vergenceObject,
    vergenceScreen,
    comfort,
    comfortable,
    dioptreObject,
    dioptreScreen,
    conflict,
    curveD,
    curveP,
    texParallax,
    texVergence,
    say: msg.t('say', {
      d: fmt(s.dobj, 2),
      ds: fmt(s.ds, 2),
      p: fmt(p, 1),
      sign: msg.t(sign),
      comfort: msg.t(comfortable ? 'inside' : 'outside'),
      c: fmt(conflict, 2),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    step: (s, d) => ({ type: 'object', d: s.dobj + 0.25 * d }),
    reset: () => ({ type: 'reset' }),
  },
};
