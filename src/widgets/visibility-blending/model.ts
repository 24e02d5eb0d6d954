// The "alpha blending" model: three transparent discs over a background, composited back to front in an order
// that can be changed; at a probe the summary's P = (1 − α)·B + α·O step by step, the result for every order,
// and premultiplied "over" grouped both ways.
import {
  blendLayers,
  blendSteps,
  overPremultiplied,
  premultiply,
  type BlendLayer,
  type BlendStep,
  type RGB,
  type RGBA,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { ORDERS_ABC } from '../kit/orders';
import { coerceParams, cycle, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** The orders, back (first letter) to front (last). */
export const ORDERS = ORDERS_ABC;
export type Order = (typeof ORDERS)[number];
const BACKGROUNDS = ['white', 'black', 'grey'] as const;
export type Background = (typeof BACKGROUNDS)[number];
export const NAMES = ['A', 'B', 'C'] as const;
export type Name = (typeof NAMES)[number];

export const COLOURS: Record<Name, RGB> = {
  A: { r: 0.9, g: 0.1, b: 0.1 },
  B: { r: 0.1, g: 0.7, b: 0.2 },
  C: { r: 0.1, g: 0.3, b: 0.9 },
};
const BG: Record<Background, RGB> = {
  white: { r: 1, g: 1, b: 1 },
  black: { r: 0, g: 0, b: 0 },
  grey: { r: 0.5, g: 0.5, b: 0.5 },
};
/** The discs in the unit square (y up): centre and radius. */
export const DISCS: Record<Name, { x: number; y: number; r: number }> = {
  A: { x: 0.37, y: 0.6, r: 0.26 },
  B: { x: 0.63, y: 0.6, r: 0.26 },
  C: { x: 0.5, y: 0.37, r: 0.26 },
};

export const params = {
  order: choice(ORDERS, 'ABC', 'order'),
  bg: choice(BACKGROUNDS, 'white', 'bg'),
  aA: num(0.5, 0, 1, 'aA', 0.05),
  aB: num(0.5, 0, 1, 'aB', 0.05),
  aC: num(0.5, 0, 1, 'aC', 0.05),
  px: num(0.5, 0, 1, 'px', 0.01),
  py: num(0.52, 0, 1, 'py', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'probe'; x: number; y: number }
  /** Moves a layer one place towards the front (+1) or the back (−1). */
  | { type: 'shift'; layer: Name; by: 1 | -1 };

const coerce = (s: State): State => coerceParams(params, s);

const same = (a: State, b: State): boolean => sameParams(params, a, b);

const r2 = (v: number): number => Math.round(v * 100) / 100;

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      next = coerce({ ...s, ...a.values });
      break;
    case 'probe':
      next = coerce({ ...s, px: r2(a.x), py: r2(a.y) });
      break;
    case 'shift': {
      const letters = s.order.split('');
      const i = letters.indexOf(a.layer);
      const j = i + a.by;
      if (i < 0 || j < 0 || j > 2) return s;
      [letters[i], letters[j]] = [letters[j] ?? '', letters[i] ?? ''];
      next = coerce({ ...s, order: letters.join('') as Order });
      break;
    }
  }
  return same(next, s) ? s : next;
}

const alphaOf = (s: State, n: Name): number => (n === 'A' ? s.aA : n === 'B' ? s.aB : s.aC);

/** Which discs cover a point of the unit square. */
export function coverage(x: number, y: number): Name[] {
  return NAMES.filter((n) => Math.hypot(x - DISCS[n].x, y - DISCS[n].y) <= DISCS[n].r);
}

/** The layers over a point in the order's sequence (back to front): only the discs that cover it. */
function layersAt(s: State, order: Order, covering: readonly Name[]): Array<BlendLayer & { name: Name }> {
  return (order.split('') as Name[])
    .filter((n) => covering.includes(n))
    .map((n) => ({ name: n, color: COLOURS[n], alpha: alphaOf(s, n) }));
}

export interface OrderResult {
  order: Order;
  colour: RGB;
  current: boolean;
}

export interface View {
  bg: RGB;
  /** Back to front, all three, for the layer list. */
  stack: Array<{ name: Name; alpha: number; colour: RGB }>;
  /** The colour of each of the eight coverage masks (bit k = disc NAMES[k]) in the current order. */
  regionColours: RGB[];
  probe: { x: number; y: number; covering: Name[]; steps: Array<BlendStep & { name: Name }>; colour: RGB };
  orders: OrderResult[];
  /** How many different colours the six orders give at the probe. */
  distinct: number;
  premul: { left: RGBA; right: RGBA; straight: RGB };
  texSteps: string;
  texPremul: string;
  say: string;
}

/** Rounds away the last bits, so that equal sums computed two ways read the same at three decimals. */
const tidy = (v: number): number => Math.round(v * 1e9) / 1e9;
const texRgb = (c: RGB): string => `(${[c.r, c.g, c.b].map((v) => texNum(tidy(v), 3)).join(',\\,')})`;
export const rgbText = (c: RGB): string => [c.r, c.g, c.b].map((v) => fmt(tidy(v), 3)).join(', ');
const key = (c: RGB): string => [c.r, c.g, c.b].map((v) => v.toFixed(6)).join('/');

export function derive(s: State): View {
  const bg = BG[s.bg];
  const regionColours: RGB[] = [];
  for (let mask = 0; mask < 8; mask++) {
    const cov = NAMES.filter((_, k) => (mask & (1 << k)) !== 0);
    regionColours.push(blendLayers(bg, layersAt(s, s.order, cov)));
  }
  const covering = coverage(s.px, s.py);
  const layers = layersAt(s, s.order, covering);
  const steps = [...blendSteps(bg, layers)].map((st) => ({ ...st, name: layers[st.layer]?.name ?? 'A' }));
  const colour = blendLayers(bg, layers);
  const orders = ORDERS.map((o) => ({
    order: o,
    colour: blendLayers(bg, layersAt(s, o, covering)),
    current: o === s.order,
  }));
  const distinct = new Set(orders.map((o) => key(o.colour))).size;
  // Premultiplied: the layers (front first) and the opaque background, grouped from the front and from the back.
  const pre = [...layers].reverse().map((l) => premultiply(l.color, l.alpha));
  const bgPre = premultiply(bg, 1);
  const empty = premultiply({ r: 0, g: 0, b: 0 }, 0);
  // ((L_front over L_mid) over L_back) over B
  let left = empty;
  for (const p of pre) left = overPremultiplied(left, p);
  left = overPremultiplied(left, bgPre);
  // L_front over (L_mid over (L_back over B))
  let right = bgPre;
  for (const p of [...pre].reverse()) right = overPremultiplied(p, right);
  const texSteps =
    steps.length === 0
      ? `P = B = ${texRgb(bg)}`
      : `\\begin{aligned} P_0 &= B = ${texRgb(bg)} \\\\ ${steps
          .map(
            (st, i) =>
              `P_{${i + 1}} &= (1 - \\alpha_{${st.name}})\\,P_{${i}} + \\alpha_{${st.name}}\\,O_{${st.name}} \\\\ &= ${texNum(1 - st.alpha, 2)}\\cdot ${texRgb(st.before)} + ${texNum(st.alpha, 2)}\\cdot ${texRgb(COLOURS[st.name])} \\\\ &= ${texRgb(st.after)}`,
          )
          .join(' \\\\ ')} \\end{aligned}`;
  const names = [...layers].reverse().map((l) => l.name);
  const texPre = (c: RGBA): string =>
    `(${[c.r, c.g, c.b].map((v) => texNum(tidy(v), 3)).join(',\\,')};\\ ${texNum(tidy(c.a), 3)})`;
  const texPremul =
    names.length < 2
      ? `C' = \\alpha C:\\quad ${texPre(left)}`
      : `\\begin{aligned} &${names.length === 3 ? `((${names[0]} \\text{ over } ${names[1]}) \\text{ over } ${names[2]}) \\text{ over } B` : `(${names[0]} \\text{ over } ${names[1]}) \\text{ over } B`} \\\\ &\\quad = ${texPre(left)} \\\\ &${names.length === 3 ? `${names[0]} \\text{ over } (${names[1]} \\text{ over } (${names[2]} \\text{ over } B))` : `${names[0]} \\text{ over } (${names[1]} \\text{ over } B)`} \\\\ &\\quad = ${texPre(right)} \\end{aligned}`;
  return {
    bg,
    stack: (s.order.split('') as Name[]).map((n) => ({ name: n, alpha: alphaOf(s, n), colour: COLOURS[n] })),
    regionColours,
    probe: { x: s.px, y: s.py, covering, steps, colour },
    orders,
    distinct,
    premul: { left, right, straight: colour },
    texSteps,
    texPremul,
    say: msg.t('say', {
      x: fmt(s.px, 2),
      y: fmt(s.py, 2),
      layers: covering.length === 0 ? msg.t('none') : layers.map((l) => l.name).join(', '),
      c: rgbText(colour),
      d: distinct,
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
    step: (s, d) => ({
      type: 'set',
      values: { order: cycle(ORDERS, s.order, d) },
    }),
    reset: () => ({ type: 'set', values: { order: 'ABC' } }),
  },
};
