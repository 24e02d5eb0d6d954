// The "RGB cube and HSV cone" model: the colour, the shared camera angles, the cut, where the colour sits in each
// solid, and derive (the marks' world points, the formula, the pictures' labels and the live sentence).
import { bool, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { parseHex, rgbToHsv, toHex, type HSV, type RGB } from '../../core';
import { hsvToConePoint } from '../../render/solids';
import { rgbParam } from '../kit/colourfield';
import { paramsModel, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  c: rgbParam('#e07b39', 'colour'),
  yaw: num(35, -180, 180, 'yaw', 1),
  pitch: num(28, -10, 85, 'pitch', 1),
  cut: bool(true, 'cut'),
} as const;
export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'colour'; rgb: RGB }
  | { type: 'rotate'; dyaw: number; dpitch: number }
  | { type: 'set'; patch: Partial<Params> };

function wrapYaw(y: number): number {
  // Keep the angle in [−180, 180] so the slider and the link stay in range while a drag goes round and round.
  let a = ((((y + 180) % 360) + 360) % 360) - 180;
  if (a === -180 && y > 0) a = 180;
  return a;
}

export function reduce(p: Params, a: Action): Params {
  const next = step(p, a);
  return sameParams(params, next, p) ? p : next;
}

function step(p: Params, a: Action): Params {
  switch (a.type) {
    case 'colour':
      return { ...p, c: a.rgb };
    case 'rotate':
      return {
        ...p,
        yaw: Number.isFinite(a.dyaw) ? wrapYaw(p.yaw + a.dyaw) : p.yaw,
        pitch: Number.isFinite(a.dpitch) ? params.pitch.coerce(p.pitch + a.dpitch) : p.pitch,
      };
    case 'set': {
      const next = { ...p, ...a.patch };
      return {
        ...next,
        yaw: params.yaw.coerce(next.yaw),
        pitch: params.pitch.coerce(next.pitch),
        cut: next.cut === true,
      };
    }
  }
}

/** Where the colour sits: the cube point is (r, g, b); the hexcone point is at height v, hue angle h, hexagonal radius s·v. */
export interface Placement {
  hsv: HSV;
  cube: [number, number, number];
  coneRadius: number;
  /** The cut height (the colour's value v): the cube is cut to [0, v]³, the cone at height v. */
  cutAt: number;
}

export function place(p: Params): Placement {
  const hsv = rgbToHsv(p.c);
  return { hsv, cube: [p.c.r, p.c.g, p.c.b], coneRadius: hsv.s * hsv.v, cutAt: p.cut ? hsv.v : 1 };
}

/** The preset views (degrees): the default three-quarter view, from above, from the side. */
export const VIEWS = [
  { id: 'viewFront', yaw: 35, pitch: 28 },
  { id: 'viewTop', yaw: -90, pitch: 85 },
  { id: 'viewSide', yaw: 0, pitch: 0 },
] as const;

/** A picture's accessible name, with the mark in front and with the mark on the far side. */
export interface SolidLabel {
  front: string;
  hidden: string;
}

export interface View {
  placement: Placement;
  /** The marks' world points: the cube's (r, g, b) and the hexcone's point of (h, s, v). */
  cubePoint: [number, number, number];
  conePoint: [number, number, number];
  cubeLabel: SolidLabel;
  coneLabel: SolidLabel;
  tex: string;
  say: string;
  /** The Save-as-PNG file name. */
  file: string;
}

export function derive(p: Params): View {
  const pl = place(p);
  const cone = hsvToConePoint(new Float64Array(3), pl.hsv.h, pl.hsv.s, pl.hsv.v);
  const hex = toHex(p.c);
  const n = (v: number): string => fmt(v, 3);
  const cut = p.cut ? msg.t('cutText', { v: n(pl.cutAt) }) : '';
  const yaw = fmt(p.yaw, 0);
  const pitch = fmt(p.pitch, 0);
  const both = (f: (hidden: string) => string): SolidLabel => ({
    front: f(''),
    hidden: f(msg.t('hiddenText')),
  });
  const t = (v: number): string => texNum(v, 3);
  return {
    placement: pl,
    cubePoint: pl.cube,
    conePoint: [cone[0] ?? 0, cone[1] ?? 0, cone[2] ?? 0],
    cubeLabel: both((hidden) =>
      msg.t('cubeLabel', { cut, yaw, pitch, hex, r: n(p.c.r), g: n(p.c.g), b: n(p.c.b), hidden }),
    ),
    coneLabel: both((hidden) =>
      msg.t('coneLabel', {
        cut,
        yaw,
        pitch,
        hex,
        v: n(pl.hsv.v),
        h: fmt(pl.hsv.h, 1),
        rho: n(pl.coneRadius),
        hidden,
      }),
    ),
    tex: `\\begin{gathered}p_{\\text{${msg.t('texCube')}}}=(R,G,B)=(${t(p.c.r)},\\,${t(p.c.g)},\\,${t(p.c.b)})\\\\ p_{\\text{${msg.t('texCone')}}}:\\;V=${t(pl.hsv.v)},\\;H=${t(pl.hsv.h)}^\\circ,\\;S\\cdot V=${t(pl.hsv.s)}\\cdot${t(pl.hsv.v)}=${t(pl.coneRadius)}\\end{gathered}`,
    say: msg.t('say', {
      hex,
      r: n(p.c.r),
      g: n(p.c.g),
      b: n(p.c.b),
      v: n(pl.hsv.v),
      h: fmt(pl.hsv.h, 1),
      rho: n(pl.coneRadius),
    }),
    file: `hsv-cone-${hex.slice(1)}.png`,
  };
}

export const model: WidgetModel<typeof params, Params, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    // Presenter steps turn the solids by 15°; Home goes back to the first view and colour.
    step: (_s, d) => ({ type: 'rotate', dyaw: 15 * d, dpitch: 0 }),
    reset: () => ({
      type: 'set',
      patch: { yaw: params.yaw.default, pitch: params.pitch.default, c: parseHex('#e07b39') },
    }),
  },
});
