// The "Linked pickers" model: one colour as RGB plus the HSV the picker shows (keeping the hue of a grey), pure
// actions, and derive, which computes every representation, the formulas and the sentences the panels show.
import type { ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { rgbParam } from '../kit/colourfield';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';
import {
  cmykToCmy,
  rgbToHsvSteps,
  cmyToCmyk,
  cmyToCmykNormalised,
  cmyToRgb,
  hsvToRgb,
  rgbToCmy,
  rgbToHsv,
  toHex,
  wrapHue,
  type CMY,
  type CMYK,
  type HSV,
  type RGB,
} from '../../core';

export const params = {
  c: rgbParam('#ff0000', 'colour'),
} as const;
type Params = ParamValues<typeof params>;

/** The lecture's examples (and the other corners of the RGB cube), as HSV: black and white with any hue. */
export const EXAMPLES = [
  'black',
  'white',
  'red',
  'green',
  'blue',
  'yellow',
  'cyan',
  'magenta',
  'grey',
] as const;
export type Example = (typeof EXAMPLES)[number];

export interface State {
  /** The colour itself (floats in [0, 1]); the link carries it to 8 bits. */
  rgb: RGB;
  /**
   * The HSV the picker shows. It equals rgbToHsv(rgb) except that a grey (where the hue is undefined and the
   * core says 0) keeps the hue it had, so that dragging saturation to 0 and back does not lose the hue.
   */
  hsv: HSV;
  /** The presenter's place in EXAMPLES (−1: none yet); the presenter keys walk the lecture's examples. */
  ex: number;
}

export type Action =
  | { type: 'rgb'; rgb: RGB }
  | { type: 'channel'; channel: 'r' | 'g' | 'b'; value: number }
  | { type: 'cmy'; cmy: CMY }
  | { type: 'cmyk'; cmyk: CMYK }
  | { type: 'hsv'; h?: number; s?: number; v?: number }
  | { type: 'example'; name: Example }
  /** The presenter keys: the next or previous example of the lecture, or back to red. */
  | { type: 'walk'; delta: 1 | -1 }
  | { type: 'reset' };

function clamp01(v: number): number {
  return Number.isFinite(v) ? (v < 0 ? 0 : v > 1 ? 1 : v) : 0;
}

function fromRgb(prev: State, rgb: RGB): State {
  const c = { r: clamp01(rgb.r), g: clamp01(rgb.g), b: clamp01(rgb.b) };
  const hsv = rgbToHsv(c);
  return { rgb: c, hsv: hsv.s === 0 ? { ...hsv, h: prev.hsv.h } : hsv, ex: prev.ex };
}

function fromHsv(prev: State, hsv: HSV): State {
  const raw = Number.isFinite(hsv.h) ? hsv.h : 0;
  // wrapHue(0.1) is 0.10000000000002 (it adds 360 first); a hue already in range is kept exactly.
  const h = raw >= 0 && raw < 360 ? raw : wrapHue(raw);
  const next = { h, s: clamp01(hsv.s), v: clamp01(hsv.v) };
  return { rgb: hsvToRgb(next), hsv: next, ex: prev.ex };
}

const EXAMPLE_HSV: Record<Example, HSV | null> = {
  black: null,
  white: null,
  grey: null,
  red: { h: 0, s: 1, v: 1 },
  yellow: { h: 60, s: 1, v: 1 },
  green: { h: 120, s: 1, v: 1 },
  cyan: { h: 180, s: 1, v: 1 },
  blue: { h: 240, s: 1, v: 1 },
  magenta: { h: 300, s: 1, v: 1 },
};

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'rgb':
      return fromRgb(s, a.rgb);
    case 'channel':
      return fromRgb(s, { ...s.rgb, [a.channel]: a.value });
    case 'cmy':
      return fromRgb(s, cmyToRgb({ c: clamp01(a.cmy.c), m: clamp01(a.cmy.m), y: clamp01(a.cmy.y) }));
    case 'cmyk':
      return fromRgb(
        s,
        cmyToRgb(
          cmykToCmy({
            c: clamp01(a.cmyk.c),
            m: clamp01(a.cmyk.m),
            y: clamp01(a.cmyk.y),
            k: clamp01(a.cmyk.k),
          }),
        ),
      );
    case 'hsv':
      return fromHsv(s, { h: a.h ?? s.hsv.h, s: a.s ?? s.hsv.s, v: a.v ?? s.hsv.v });
    case 'example':
      return example(s, a.name);
    case 'walk': {
      const ex = (s.ex + a.delta + EXAMPLES.length) % EXAMPLES.length;
      const name = EXAMPLES[ex];
      return name === undefined ? s : example({ ...s, ex }, name);
    }
    case 'reset':
      return example({ ...s, ex: -1 }, 'red');
  }
}

function example(s: State, name: Example): State {
  const hsv = EXAMPLE_HSV[name];
  if (hsv !== null) return fromHsv(s, hsv);
  // Black is (x, 0 %, 0 %), white (x, 0 %, 100 %): the hue x is whatever it was.
  const v = name === 'black' ? 0 : name === 'white' ? 1 : 0.5;
  return fromHsv(s, { h: s.hsv.h, s: 0, v });
}

export function stateFrom(p: Params): State {
  return fromRgb({ rgb: p.c, hsv: { h: 0, s: 0, v: 0 }, ex: -1 }, p.c);
}

/** Everything the panels show, derived from the state in one place. */
export interface Derived {
  rgb8: [number, number, number];
  hex: string;
  cmy: CMY;
  cmyk: CMYK;
  cmykPrint: CMYK;
  /** The core's HSV (h = 0 for greys), beside the picker's. */
  coreHsv: HSV;
  grey: boolean;
  black: boolean;
  /** The fields' values: 0–1 RGB, CMY and CMYK to three decimals, HSV as the picker's h°, s %, v %. */
  rgb1: [number, number, number];
  cmyFields: [number, number, number];
  cmykFields: [number, number, number, number];
  hsvFields: [number, number, number];
  /** The print form's four cells, "0.667 (66.7 %)". */
  printCells: [string, string, string, string];
  texCmy: string;
  texCmyk: string;
  texPrint: string;
  texHsv: string;
  /** HSV → RGB the lecture's way: the sector h_i, f, p, q, t and which of them R, G, B take. */
  texHsvRgb: string;
  swatchLabel: string;
  swatchText: string;
  wheelLabel: string;
  hueHandle: string;
  svHandle: string;
  /** The grey note ('' when the colour has a hue). */
  greyNote: string;
  /** What the live region says. */
  say: string;
}

function r3(v: number): number {
  return Number(v.toFixed(3));
}

function pct(v: number): string {
  return fmt(v * 100, 1);
}

const n = (v: number): string => texNum(v, 3);

/** The hue formula of the sector in TeX, with the current numbers put in. */
function hueFormula(sector: string, r: number, g: number, b: number, delta: number): string {
  switch (sector) {
    case 'max=r':
      return `h=60^\\circ\\cdot\\frac{G-B}{\\Delta}=60^\\circ\\cdot\\frac{${n(g)}-${n(b)}}{${n(delta)}}`;
    case 'max=g':
      return `h=60^\\circ\\cdot\\left(\\frac{B-R}{\\Delta}+2\\right)=60^\\circ\\cdot\\left(\\frac{${n(b)}-${n(r)}}{${n(delta)}}+2\\right)`;
    default:
      return `h=60^\\circ\\cdot\\left(\\frac{R-G}{\\Delta}+4\\right)=60^\\circ\\cdot\\left(\\frac{${n(r)}-${n(g)}}{${n(delta)}}+4\\right)`;
  }
}

/** HSV → RGB with the numbers: h_i = ⌊h/60°⌋, f = h/60° − h_i, p, q, t, and the sector's (R, G, B). */
function hsvRgbFormula(hsv: HSV): string {
  const { h, s, v } = hsv;
  const hi = Math.min(5, Math.floor(h / 60));
  const f = h / 60 - hi;
  const p = v * (1 - s);
  const q = v * (1 - s * f);
  const t = v * (1 - s * (1 - f));
  const order = [
    ['V', 't', 'p'],
    ['q', 'V', 'p'],
    ['p', 'V', 't'],
    ['p', 'q', 'V'],
    ['t', 'p', 'V'],
    ['V', 'p', 'q'],
  ][hi] ?? ['V', 't', 'p'];
  const val: Record<string, number> = { V: v, p, q, t };
  const names = order.join(',');
  const nums = order.map((k) => n(val[k] ?? 0)).join(',\\,');
  return (
    `\\begin{aligned}&h_i=\\lfloor h/60^\\circ\\rfloor=\\lfloor ${n(h)}/60\\rfloor=${hi},\\;f=h/60^\\circ-h_i=${n(f)}\\\\ ` +
    `&p=V(1-S)=${n(p)}\\\\ &q=V(1-Sf)=${n(q)}\\\\ &t=V(1-S(1-f))=${n(t)}\\\\ ` +
    `&h_i=${hi}:\\;(R,G,B)=(${names})=(${nums})\\end{aligned}`
  );
}

/** The four formulas (RGB → CMY, the lecture's CMYK, the print form, RGB → HSV) with the numbers put in. */
function formulas(s: State, cmy: CMY, cmyk: CMYK, p: CMYK, grey: boolean, black: boolean) {
  const { r, g, b } = s.rgb;
  const st = rgbToHsvSteps(s.rgb);
  const hueTex = grey
    ? `\\Delta=0\\;\\Rightarrow\\;h\\;\\text{${msg.t('txtUndef')}}\\;h=0`
    : `${hueFormula(st.sector, st.rgb.r, st.rgb.g, st.rgb.b, st.delta)}=${n(st.hRaw)}^\\circ${st.hRaw !== st.h ? `\\equiv ${n(st.h)}^\\circ` : ''}`;
  return {
    texCmy: `\\begin{pmatrix}C\\\\M\\\\Y\\end{pmatrix}=\\begin{pmatrix}1-R\\\\1-G\\\\1-B\\end{pmatrix}=\\begin{pmatrix}1-${n(r)}\\\\1-${n(g)}\\\\1-${n(b)}\\end{pmatrix}=\\begin{pmatrix}${n(cmy.c)}\\\\${n(cmy.m)}\\\\${n(cmy.y)}\\end{pmatrix}`,
    texCmyk: `\\begin{aligned}&K=\\min(C,M,Y)=\\min(${n(cmy.c)},${n(cmy.m)},${n(cmy.y)})=${n(cmyk.k)}\\\\ &(C-K,\\;M-K,\\;Y-K)=(${n(cmyk.c)},\\;${n(cmyk.m)},\\;${n(cmyk.y)})\\end{aligned}`,
    texPrint:
      cmyk.k === 1
        ? `K=1:\\quad C'=\\tfrac{C-K}{1-K}=\\tfrac{0}{0}\\;\\Rightarrow\\;(C',M',Y',K)=(0,0,0,1)`
        : `C'=\\frac{C-K}{1-K}=\\frac{${n(cmy.c)}-${n(cmyk.k)}}{1-${n(cmyk.k)}}=${n(p.c)},\\quad M'=${n(p.m)},\\quad Y'=${n(p.y)}`,
    texHsvRgb: hsvRgbFormula(s.hsv),
    texHsv: `\\begin{aligned}&\\max=${n(st.max)},\\;\\min=${n(st.min)},\\;\\Delta=\\max-\\min=${n(st.delta)}\\\\ &${hueTex}\\\\ &s=${black ? `0\\;(\\max=0)` : `\\tfrac{\\Delta}{\\max}=${n(st.s)}`},\\;v=\\max=${n(st.v)}\\end{aligned}`,
  };
}

export function derive(s: State): Derived {
  const cmy = rgbToCmy(s.rgb);
  const coreHsv = rgbToHsv(s.rgb);
  const cmyk = cmyToCmyk(cmy);
  const p = cmyToCmykNormalised(cmy);
  const hex = toHex(s.rgb);
  const rgb8: [number, number, number] = [
    Math.round(s.rgb.r * 255),
    Math.round(s.rgb.g * 255),
    Math.round(s.rgb.b * 255),
  ];
  const grey = coreHsv.s === 0;
  const black = coreHsv.v === 0;
  const say = msg.t('say', {
    hex,
    r: rgb8[0],
    g: rgb8[1],
    b: rgb8[2],
    h: grey ? msg.t('hueUndef') : fmt(coreHsv.h, 1),
    s: pct(coreHsv.s),
    v: pct(coreHsv.v),
    c: fmt(cmy.c),
    m: fmt(cmy.m),
    y: fmt(cmy.y),
    kc: fmt(cmyk.c),
    km: fmt(cmyk.m),
    ky: fmt(cmyk.y),
    kk: fmt(cmyk.k),
  });
  const cell = (v: number): string => `${fmt(v, 3)} (${pct(v)} %)`;
  return {
    rgb8,
    hex,
    cmy,
    cmyk,
    cmykPrint: p,
    coreHsv,
    grey,
    black,
    rgb1: [r3(s.rgb.r), r3(s.rgb.g), r3(s.rgb.b)],
    cmyFields: [r3(cmy.c), r3(cmy.m), r3(cmy.y)],
    cmykFields: [r3(cmyk.c), r3(cmyk.m), r3(cmyk.y), r3(cmyk.k)],
    hsvFields: [
      Number(s.hsv.h.toFixed(1)),
      Number((s.hsv.s * 100).toFixed(1)),
      Number((s.hsv.v * 100).toFixed(1)),
    ],
    printCells: [cell(p.c), cell(p.m), cell(p.y), cell(p.k)],
    ...formulas(s, cmy, cmyk, p, grey, black),
    swatchLabel: msg.t('swatch', { hex }),
    swatchText: `${hex}  ·  RGB (${rgb8.join(', ')})`,
    wheelLabel: msg.t('wheelLabel', { h: fmt(s.hsv.h, 1) }),
    hueHandle: msg.t('hueHandle', { h: fmt(s.hsv.h, 1) }),
    svHandle: msg.t('svHandle', { s: pct(s.hsv.s), v: pct(s.hsv.v) }),
    greyNote: grey
      ? `${msg.t('greyNote', { h: fmt(s.hsv.h, 1) })}${black ? ` ${msg.t('blackNote')}` : ''}`
      : '',
    say: grey ? `${say} ${msg.t('sayGrey')}` : say,
  };
}

export const model: WidgetModel<typeof params, State, Action, Derived> = {
  params,
  init: stateFrom,
  reduce,
  toParams: (s) => ({ c: s.rgb }),
  derive,
  presenter: {
    step: (_s, delta) => ({ type: 'walk', delta }),
    reset: () => ({ type: 'reset' }),
  },
};
