// The "HMD and AR" model: two eyes behind two lenses (the field given, or from the display's half-width, the
// lens's focal length, its rim and the eye relief), canted outwards; derive gives the inner and outer
// half-angles, the binocular overlap, the total field and where the overlap begins, where the overlap lies in
// each eye's image, and for AR the see-through display's mix and its field inside the eye's view.
import {
  binocularFov,
  degToRad,
  lensFov,
  overlapInImage,
  overlapWidth,
  radToDeg,
  type BinocularFov,
  type LensFov,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, defaults, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { coerceParams, paramsModel, sameParams } from '../kit/runtime';
import { msg } from './messages';

const MODES = ['hmd', 'ar'] as const;
const SOURCES = ['fov', 'lens'] as const;
const MIXES = ['additive', 'occlusion'] as const;

export const params = {
  mode: choice(MODES, 'hmd', 'mode'),
  ipd: num(63, 50, 80, 'ipd', 0.5),
  cant: num(0, 0, 30, 'cant', 0.5),
  src: choice(SOURCES, 'fov', 'src'),
  fov: num(100, 30, 150, 'fov', 1),
  half: num(35, 5, 80, 'half', 0.5),
  focal: num(35, 10, 80, 'focal', 0.5),
  lensR: num(20, 5, 40, 'lensR', 0.5),
  relief: num(15, 5, 40, 'relief', 0.5),
  mix: choice(MIXES, 'additive', 'mix'),
  trans: num(0.7, 0, 1, 'trans', 0.01),
  alpha: num(1, 0, 1, 'alpha', 0.01),
} as const;

/** The state is the link's parameters. */
export type State = ParamValues<typeof params>;

export type Action =
  /** The right eye's handle in the top view: x is half the IPD (centimetres). */
  | { type: 'eye'; x: number }
  /** The right eye's axis handle: where it was dragged to (centimetres, x across and depth). */
  | { type: 'axis'; x: number; y: number }
  | { type: 'set'; values: Partial<State> }
  | { type: 'reset' };

/** The eye's natural horizontal view in the AR picture (the display's field sits inside it). */
export const AR_VIEW_DEG = 110;
/** Where the canting handle sits on the right eye's axis (cm in front of the eye). */
export const AXIS_HANDLE = 25;

const half = (v: number): number => Math.round(v * 2) / 2;

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      next = coerceParams(params, { ...s, ...a.values });
      break;
    case 'eye':
      next = coerceParams(params, { ...s, ipd: half(2 * a.x * 10) });
      break;
    case 'axis':
      // The angle of the dragged point from straight ahead, seen from the right eye (outwards is positive).
      next = coerceParams(params, {
        ...s,
        cant: half(radToDeg(Math.atan2(a.x - s.ipd / 20, Math.max(1e-6, a.y)))),
      });
      break;
    case 'reset':
      next = defaults(params);
      break;
  }
  return sameParams(params, next, s) ? s : next;
}

export interface View {
  /** Each eye's horizontal field (radians) and, from the lens, what limits it. */
  fov: number;
  lens: LensFov | null;
  /** Outward canting (radians). */
  cant: number;
  b: BinocularFov;
  /** The overlap's width 1 m in front of the eyes (mm). */
  width1m: number;
  /** Where the far overlap lies across each eye's image (NDC x), null when there is none. */
  inLeft: [number, number] | null;
  inRight: [number, number] | null;
  /** AR: the display's field inside the eye's 110° view, in fractions of the picture's width and height. */
  arWindow: { x0: number; x1: number; y0: number; y1: number };
  texLens: string;
  texAngles: string;
  texStart: string;
  texMix: string;
  say: string;
}

const deg = (r: number, d = 1): string => texNum(radToDeg(r), d);

function lensTex(s: State, l: LensFov): string {
  return (
    `\\mathrm{FOV} = 2\\min\\Big(\\arctan\\frac{w}{f},\\ \\arctan\\frac{r}{e}\\Big) = ` +
    `2\\min\\Big(\\arctan\\frac{${texNum(s.half, 1)}}{${texNum(s.focal, 1)}},\\ ` +
    `\\arctan\\frac{${texNum(s.lensR, 1)}}{${texNum(s.relief, 1)}}\\Big) = ` +
    `\\min(${deg(l.displayFov)}^\\circ,\\ ${deg(l.rimFov)}^\\circ) = ${deg(l.fov)}^\\circ`
  );
}

function anglesTex(fov: number, cant: number, b: BinocularFov): string {
  const total =
    b.gap > 0
      ? `2\\,\\theta_{\\text{out}} - ${deg(b.gap)}^\\circ = ${deg(b.total)}^\\circ`
      : `2\\,\\theta_{\\text{out}} = ${deg(b.total)}^\\circ`;
  return (
    `\\begin{aligned}\\theta_{\\text{in}} &= \\tfrac{\\mathrm{FOV}}{2} - \\kappa = ${deg(fov / 2)}^\\circ - ${deg(cant)}^\\circ = ${deg(b.inner)}^\\circ \\\\ ` +
    `\\theta_{\\text{out}} &= \\tfrac{\\mathrm{FOV}}{2} + \\kappa = ${deg(b.outer)}^\\circ \\\\ ` +
    `\\text{${msg.t('overlapSub')}} &= 2\\,\\max(\\theta_{\\text{in}}, 0) = ${deg(b.overlap)}^\\circ \\\\ ` +
    `\\text{${msg.t('totalSub')}} &= ${total}\\end{aligned}`
  );
}

function startTex(ipd: number, b: BinocularFov): string {
  const head = `d_0 = \\frac{\\mathrm{IPD}/2}{\\tan\\theta_{\\text{in}}} = \\frac{${texNum(ipd / 2, 2)}\\,\\text{mm}}{\\tan ${deg(b.inner)}^\\circ}`;
  return Number.isFinite(b.overlapStart)
    ? `${head} = ${texNum(b.overlapStart, 1)}\\,\\text{mm}`
    : `${head}:\\ \\text{${msg.t('never')}}`;
}

function mixTex(s: State): string {
  const t = texNum(s.trans, 2);
  return s.mix === 'additive'
    ? `c = T\\,B + a\\,C,\\quad a = ${texNum(s.alpha, 2)}\\,\\alpha,\\ T = ${t}`
    : `c = a\\,C + (1 - a)\\,T\\,B,\\quad a = ${texNum(s.alpha, 2)}\\,\\alpha,\\ T = ${t}`;
}

/** The display's field (square) inside the eye's 110° view, the left eye's display turned out by the cant. */
function arWindow(fov: number, cant: number): View['arWindow'] {
  const tv = Math.tan(degToRad(AR_VIEW_DEG) / 2);
  const x = (a: number): number => 0.5 + Math.tan(Math.max(-1.5, Math.min(1.5, a))) / tv / 2;
  // The picture is 16:10, so its half-height is 0.625 of the half-width in the same tangent units.
  const yh = Math.tan(Math.min(fov / 2, 1.5)) / (tv * 0.625) / 2;
  const c = (v: number): number => Math.max(0, Math.min(1, v));
  return { x0: c(x(-cant - fov / 2)), x1: c(x(-cant + fov / 2)), y0: c(0.5 - yh), y1: c(0.5 + yh) };
}

export function derive(s: State): View {
  const lens = s.src === 'lens' ? lensFov(s.half, s.focal, s.lensR, s.relief) : null;
  const fov = lens?.fov ?? degToRad(s.fov);
  const cant = degToRad(s.cant);
  const b = binocularFov(fov, cant, s.ipd);
  const start = Number.isFinite(b.overlapStart) ? fmt(b.overlapStart, 1) : msg.t('never');
  const say =
    b.overlap > 0
      ? msg.t('say', {
          fov: fmt(radToDeg(fov), 1),
          k: fmt(s.cant, 1),
          o: fmt(radToDeg(b.overlap), 1),
          t: fmt(radToDeg(b.total), 1),
          d: start,
        })
      : msg.t('sayGap', { fov: fmt(radToDeg(fov), 1), k: fmt(s.cant, 1), g: fmt(radToDeg(b.gap), 1) });
  return {
    fov,
    lens,
    cant,
    b,
    width1m: overlapWidth(fov, cant, s.ipd, 1000),
    inLeft: overlapInImage('left', fov, cant),
    inRight: overlapInImage('right', fov, cant),
    arWindow: arWindow(fov, cant),
    texLens: lens === null ? '' : lensTex(s, lens),
    texAngles: anglesTex(fov, cant, b),
    texStart: startTex(s.ipd, b),
    texMix: mixTex(s),
    say:
      s.mode === 'ar'
        ? `${say} ${msg.t(s.mix === 'additive' ? 'sayAdd' : 'sayOcc', { t: fmt(s.trans, 2) })}`
        : say,
  };
}

export const model = paramsModel<typeof params, Action, View>({
  params,
  reduce,
  derive,
  presenter: {
    // → cants the eyes 5° further out (the overlap shrinks, the total grows), ← back in.
    step: (s, d) => ({ type: 'set', values: { cant: s.cant + 5 * d } }),
    reset: () => ({ type: 'reset' }),
  },
});
