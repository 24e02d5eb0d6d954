// Colour models of the lecture (RGB, HSV, CMY, CMYK), their conversions, interpolation in each, and hex strings.
import { requireFinite } from './errors';

/** Additive primaries, each in [0, 1]. */
export interface RGB {
  r: number;
  g: number;
  b: number;
}
/** Hue in degrees [0, 360), saturation and value in [0, 1]. */
export interface HSV {
  h: number;
  s: number;
  v: number;
}
/** Subtractive primaries, each in [0, 1]. */
export interface CMY {
  c: number;
  m: number;
  y: number;
}
/** CMY plus the black share k, each in [0, 1]. */
export interface CMYK {
  c: number;
  m: number;
  y: number;
  k: number;
}

export type ColorSpace = 'rgb' | 'hsv' | 'cmy';

/**
 * Every colour component is a finite float: non-finite throws a RangeError. A finite value outside [0, 1]
 * is clamped into it, so a slider that overshoots or a computed colour with rounding error still converts.
 */
function unit(name: string, v: number): number {
  requireFinite(name, v);
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/** Hue reduced modulo 360 into [0, 360); negative hues and 720 too. */
export function wrapHue(h: number): number {
  requireFinite('h', h);
  // The outer % catches -1e-20 + 360, which rounds to exactly 360.
  return (((h % 360) + 360) % 360) % 360;
}

/** Which of the three hue formulas applies: the one for the largest channel, or none for a grey. */
type HueSector = 'grey' | 'max=r' | 'max=g' | 'max=b';

/** The intermediate values of RGB -> HSV, in the order a widget shows them. */
interface HsvSteps {
  /** The input after clamping to [0, 1]. */
  rgb: RGB;
  max: number;
  min: number;
  /** max - min: the chroma. */
  delta: number;
  sector: HueSector;
  /** The hue formula of that sector, in the variables of the widget (Δ = delta). */
  formula: string;
  /** The hue the formula gives before wrapping into [0, 360) (only the max=r formula can go negative). */
  hRaw: number;
  h: number;
  s: number;
  v: number;
}

const HUE_FORMULA: Record<HueSector, string> = {
  grey: 'Δ = 0: h = 0',
  'max=r': 'h = 60° · (g − b) / Δ',
  'max=g': 'h = 60° · ((b − r) / Δ + 2)',
  'max=b': 'h = 60° · ((r − g) / Δ + 4)',
};

/** RGB -> HSV step by step; `rgbToHsv` returns the last three fields of this. */
export function rgbToHsvSteps(c: RGB): HsvSteps {
  const r = unit('r', c.r);
  const g = unit('g', c.g);
  const b = unit('b', c.b);
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  const delta = max - min;
  let sector: HueSector;
  let hRaw: number;
  // Ties between channels give the same hue from either formula, so the order of the tests does not matter.
  if (delta === 0) {
    sector = 'grey';
    hRaw = 0;
  } else if (max === r) {
    sector = 'max=r';
    hRaw = (60 * (g - b)) / delta;
  } else if (max === g) {
    sector = 'max=g';
    hRaw = 60 * ((b - r) / delta + 2);
  } else {
    sector = 'max=b';
    hRaw = 60 * ((r - g) / delta + 4);
  }
  return {
    rgb: { r, g, b },
    max,
    min,
    delta,
    sector,
    formula: HUE_FORMULA[sector],
    hRaw,
    h: wrapHue(hRaw),
    // Black (max = 0) has no defined saturation: 0 by convention, as CORE_API says.
    s: max === 0 ? 0 : delta / max,
    v: max,
  };
}

/** RGB -> HSV. Greys (s = 0) get h = 0, black gets s = 0 and h = 0. Components are clamped to [0, 1]. */
export function rgbToHsv(c: RGB): HSV {
  const st = rgbToHsvSteps(c);
  return { h: st.h, s: st.s, v: st.v };
}

/** HSV -> RGB by the six 60° sectors. h is taken modulo 360; s and v are clamped to [0, 1]. */
export function hsvToRgb(c: HSV): RGB {
  const h = wrapHue(c.h);
  const s = unit('s', c.s);
  const v = unit('v', c.v);
  const hi = h / 60;
  const sector = Math.min(5, Math.floor(hi));
  const f = hi - sector;
  const p = v * (1 - s);
  const q = v * (1 - s * f);
  const t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0:
      return { r: v, g: t, b: p };
    case 1:
      return { r: q, g: v, b: p };
    case 2:
      return { r: p, g: v, b: t };
    case 3:
      return { r: p, g: q, b: v };
    case 4:
      return { r: t, g: p, b: v };
    default:
      return { r: v, g: p, b: q };
  }
}

/** RGB -> CMY: c = 1 - r, m = 1 - g, y = 1 - b. */
export function rgbToCmy(c: RGB): CMY {
  return { c: 1 - unit('r', c.r), m: 1 - unit('g', c.g), y: 1 - unit('b', c.b) };
}

/** CMY -> RGB: r = 1 - c, g = 1 - m, b = 1 - y. */
export function cmyToRgb(c: CMY): RGB {
  return { r: 1 - unit('c', c.c), g: 1 - unit('m', c.m), b: 1 - unit('y', c.y) };
}

/** The lecture's CMY -> CMYK: k = min(c, m, y), then c - k, m - k, y - k. */
export function cmyToCmyk(c: CMY): CMYK {
  const cc = unit('c', c.c);
  const mm = unit('m', c.m);
  const yy = unit('y', c.y);
  const k = Math.min(cc, mm, yy);
  return { c: cc - k, m: mm - k, y: yy - k, k };
}

/** Inverse of the lecture's form: c + k, m + k, y + k (clamped to 1 when the input was not such a result). */
export function cmykToCmy(c: CMYK): CMY {
  const k = unit('k', c.k);
  return {
    c: Math.min(1, unit('c', c.c) + k),
    m: Math.min(1, unit('m', c.m) + k),
    y: Math.min(1, unit('y', c.y) + k),
  };
}

/**
 * The print form of CMY -> CMYK: k = min(c, m, y), C' = (C - K) / (1 - K), ...; pure black (k = 1) gives
 * (0, 0, 0, 1) since the division is undefined there. Unlike the lecture's form, a dark colour keeps its full ink ratios.
 */
export function cmyToCmykNormalised(c: CMY): CMYK {
  const cc = unit('c', c.c);
  const mm = unit('m', c.m);
  const yy = unit('y', c.y);
  const k = Math.min(cc, mm, yy);
  if (k === 1) return { c: 0, m: 0, y: 0, k: 1 };
  return { c: (cc - k) / (1 - k), m: (mm - k) / (1 - k), y: (yy - k) / (1 - k), k };
}

/** Inverse of the print form: C = C' (1 - K) + K. */
export function cmykNormalisedToCmy(c: CMYK): CMY {
  const k = unit('k', c.k);
  return {
    c: unit('c', c.c) * (1 - k) + k,
    m: unit('m', c.m) * (1 - k) + k,
    y: unit('y', c.y) * (1 - k) + k,
  };
}

function lerp(a: number, b: number, t: number): number {
  return a + (b - a) * t;
}

/**
 * Interpolates between two RGB colours in the given space and returns RGB; t is clamped to [0, 1].
 * 'cmy' is an affine image of RGB, so it gives the same colours as 'rgb' (the widget shows that);
 * 'hsv' goes the shorter way round the hue circle, exactly 180° apart goes towards increasing hue from a,
 * and a grey end (s = 0, whose hue means nothing) takes the other end's hue so the path does not sweep hues.
 */
export function lerpColor(a: RGB, b: RGB, t: number, space: ColorSpace): RGB {
  requireFinite('t', t);
  const tt = t < 0 ? 0 : t > 1 ? 1 : t;
  switch (space) {
    case 'rgb': {
      const ca = clampRgb(a);
      const cb = clampRgb(b);
      return { r: lerp(ca.r, cb.r, tt), g: lerp(ca.g, cb.g, tt), b: lerp(ca.b, cb.b, tt) };
    }
    case 'cmy': {
      const ca = rgbToCmy(a);
      const cb = rgbToCmy(b);
      return cmyToRgb({ c: lerp(ca.c, cb.c, tt), m: lerp(ca.m, cb.m, tt), y: lerp(ca.y, cb.y, tt) });
    }
    case 'hsv': {
      const ha = rgbToHsv(a);
      const hb = rgbToHsv(b);
      const hueA = ha.s === 0 ? hb.h : ha.h;
      const hueB = hb.s === 0 ? hueA : hb.h;
      let d = hueB - hueA;
      if (d > 180) d -= 360;
      else if (d <= -180) d += 360;
      return hsvToRgb({ h: wrapHue(hueA + d * tt), s: lerp(ha.s, hb.s, tt), v: lerp(ha.v, hb.v, tt) });
    }
    default:
      throw new RangeError(`space must be 'rgb', 'hsv' or 'cmy', got ${String(space)}`);
  }
}

function clampRgb(c: RGB): RGB {
  return { r: unit('r', c.r), g: unit('g', c.g), b: unit('b', c.b) };
}

const HEX = /^#?([0-9a-f]{3}|[0-9a-f]{6})$/i;

/**
 * Parses '#rrggbb' or '#rgb' (the '#' optional, any case) into RGB with components k/255.
 * Anything else throws a RangeError.
 */
export function parseHex(s: string): RGB {
  const m = typeof s === 'string' ? HEX.exec(s.trim()) : null;
  const digits = m?.[1];
  if (digits === undefined) {
    throw new RangeError(`colour must be '#rrggbb' or '#rgb' with hex digits, got ${JSON.stringify(s)}`);
  }
  // '#f80' means '#ff8800': each short digit is doubled.
  const full = digits.length === 3 ? [...digits].map((d) => d + d).join('') : digits;
  const byte = (i: number): number => parseInt(full.slice(2 * i, 2 * i + 2), 16) / 255;
  return { r: byte(0), g: byte(1), b: byte(2) };
}

/** Formats RGB as '#rrggbb' (lower case), each component clamped to [0, 1] and rounded to 8 bits. */
export function toHex(c: RGB): string {
  const hex = (name: string, v: number): string =>
    Math.round(unit(name, v) * 255)
      .toString(16)
      .padStart(2, '0');
  return `#${hex('r', c.r)}${hex('g', c.g)}${hex('b', c.b)}`;
}
