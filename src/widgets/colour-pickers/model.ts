// The "Linked pickers" model: one colour as RGB plus the HSV the picker shows (keeping the hue of a grey), and pure actions.
import type { ParamValues } from '../../services/params';
import { rgbParam } from '../kit/colourfield';
import {
  cmykToCmy,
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
export type Params = ParamValues<typeof params>;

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
}

export type Action =
  | { type: 'rgb'; rgb: RGB }
  | { type: 'channel'; channel: 'r' | 'g' | 'b'; value: number }
  | { type: 'cmy'; cmy: CMY }
  | { type: 'cmyk'; cmyk: CMYK }
  | { type: 'hsv'; h?: number; s?: number; v?: number }
  | { type: 'example'; name: Example };

function clamp01(v: number): number {
  return Number.isFinite(v) ? (v < 0 ? 0 : v > 1 ? 1 : v) : 0;
}

function fromRgb(prev: State, rgb: RGB): State {
  const c = { r: clamp01(rgb.r), g: clamp01(rgb.g), b: clamp01(rgb.b) };
  const hsv = rgbToHsv(c);
  return { rgb: c, hsv: hsv.s === 0 ? { ...hsv, h: prev.hsv.h } : hsv };
}

function fromHsv(hsv: HSV): State {
  const raw = Number.isFinite(hsv.h) ? hsv.h : 0;
  // wrapHue(0.1) is 0.10000000000002 (it adds 360 first); a hue already in range is kept exactly.
  const h = raw >= 0 && raw < 360 ? raw : wrapHue(raw);
  const next = { h, s: clamp01(hsv.s), v: clamp01(hsv.v) };
  return { rgb: hsvToRgb(next), hsv: next };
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
      return fromHsv({ h: a.h ?? s.hsv.h, s: a.s ?? s.hsv.s, v: a.v ?? s.hsv.v });
    case 'example': {
      const hsv = EXAMPLE_HSV[a.name];
      if (hsv !== null) return fromHsv(hsv);
      // Black is (x, 0 %, 0 %), white (x, 0 %, 100 %): the hue x is whatever it was.
      const v = a.name === 'black' ? 0 : a.name === 'white' ? 1 : 0.5;
      return fromHsv({ h: s.hsv.h, s: 0, v });
    }
  }
}

export function stateFrom(p: Params): State {
  return fromRgb({ rgb: p.c, hsv: { h: 0, s: 0, v: 0 } }, p.c);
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
}

export function derive(s: State): Derived {
  const cmy = rgbToCmy(s.rgb);
  const coreHsv = rgbToHsv(s.rgb);
  return {
    rgb8: [Math.round(s.rgb.r * 255), Math.round(s.rgb.g * 255), Math.round(s.rgb.b * 255)],
    hex: toHex(s.rgb),
    cmy,
    cmyk: cmyToCmyk(cmy),
    cmykPrint: cmyToCmykNormalised(cmy),
    coreHsv,
    grey: coreHsv.s === 0,
    black: coreHsv.v === 0,
  };
}
