// The "Interpolation depends on the colour model" model: two end colours, a probe t, the gradients and paths in RGB, CMY, HSV.
import { num, type ParamValues } from '../../services/params';
import { lerpColor, rgbToHsv, toHex, type ColorSpace, type HSV, type RGB } from '../../core';
import { rgbParam } from '../kit/colourfield';

export const params = {
  a: rgbParam('#ff0000', 'start'),
  b: rgbParam('#0000ff', 'end'),
  t: num(0.5, 0, 1, 'probe', 0.01),
} as const;
export type Params = ParamValues<typeof params>;

/** The order the strips are drawn in, one under the other. */
export const SPACES: readonly ColorSpace[] = ['rgb', 'cmy', 'hsv'];

/** End-colour pairs that show the lecture's warning well. */
export const PRESETS = [
  { id: 'redBlue', a: '#ff0000', b: '#0000ff' },
  { id: 'blueYellow', a: '#0000ff', b: '#ffff00' },
  { id: 'redGreen', a: '#ff0000', b: '#00ff00' },
  { id: 'whiteRed', a: '#ffffff', b: '#ff0000' },
  { id: 'magentaGreen', a: '#ff00ff', b: '#00ff00' },
] as const;
export type PresetId = (typeof PRESETS)[number]['id'];

export type Action =
  | { type: 'a'; rgb: RGB }
  | { type: 'b'; rgb: RGB }
  | { type: 't'; t: number }
  | { type: 'swap' }
  | { type: 'preset'; id: PresetId };

export function reduce(p: Params, a: Action, parse: (hex: string) => RGB): Params {
  switch (a.type) {
    case 'a':
      return { ...p, a: a.rgb };
    case 'b':
      return { ...p, b: a.rgb };
    case 't':
      return { ...p, t: Number.isFinite(a.t) ? Math.min(1, Math.max(0, a.t)) : p.t };
    case 'swap':
      return { ...p, a: p.b, b: p.a };
    case 'preset': {
      const pr = PRESETS.find((x) => x.id === a.id) ?? PRESETS[0];
      return { ...p, a: parse(pr.a), b: parse(pr.b) };
    }
  }
}

/** One row of the probe table: the colour the core gives at t in that space. */
export interface ProbeRow {
  space: ColorSpace;
  rgb: RGB;
  rgb8: [number, number, number];
  hex: string;
  hsv: HSV;
}

export function probe(p: Params): ProbeRow[] {
  return SPACES.map((space) => {
    const rgb = lerpColor(p.a, p.b, p.t, space);
    return {
      space,
      rgb,
      rgb8: [Math.round(rgb.r * 255), Math.round(rgb.g * 255), Math.round(rgb.b * 255)],
      hex: toHex(rgb),
      hsv: rgbToHsv(rgb),
    };
  });
}

/**
 * The hue path of the HSV interpolation as the widget explains it: start hue, signed change along the shorter
 * arc (a grey end takes the other end's hue). Tests check that it reproduces lerpColor's colours.
 */
export function hueArc(a: RGB, b: RGB): { h0: number; dh: number; greyA: boolean; greyB: boolean } {
  const ha = rgbToHsv(a);
  const hb = rgbToHsv(b);
  const h0 = ha.s === 0 ? hb.h : ha.h;
  const h1 = hb.s === 0 ? h0 : hb.h;
  let dh = h1 - h0;
  if (dh > 180) dh -= 360;
  else if (dh <= -180) dh += 360;
  return { h0, dh, greyA: ha.s === 0, greyB: hb.s === 0 };
}

/** Column colours of a strip `width` pixels wide: column x is t = x / (width − 1), through the core's lerpColor. */
export function stripColours(
  out: Float64Array,
  a: RGB,
  b: RGB,
  space: ColorSpace,
  width: number,
): Float64Array {
  for (let x = 0; x < width; x++) {
    const c = lerpColor(a, b, width === 1 ? 0 : x / (width - 1), space);
    out[3 * x] = c.r;
    out[3 * x + 1] = c.g;
    out[3 * x + 2] = c.b;
  }
  return out;
}
