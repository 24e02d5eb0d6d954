// The "Interpolation depends on the colour model" model: two end colours, a probe t, the gradients and paths in RGB,
// CMY, HSV, the pure actions and derive (the strips' colours, the probe rows, the formulas and the sentences).
import { num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { lerpColor, parseHex, rgbToHsv, toHex, type ColorSpace, type HSV, type RGB } from '../../core';
import { rgbParam } from '../kit/colourfield';
import { paramsModel, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** Column x of a strip is t = x / (W − 1): W odd puts t = 0.5 exactly on a column. */
export const STRIP_W = 401;
/** Segments of the paths drawn through the disc and the cube. */
export const PATH_N = 64;
/** The stepper walks t in twentieths: frames 0 … 20. */
export const T_STEPS = 20;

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

export function reduce(p: Params, a: Action, parse: (hex: string) => RGB = parseHex): Params {
  const next = step(p, a, parse);
  return sameParams(params, next, p) ? p : next;
}

function step(p: Params, a: Action, parse: (hex: string) => RGB): Params {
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

/** The gradients between two end colours: each strip's column colours and the paths sampled from them. */
export interface Gradients {
  /** Per space (SPACES' order) 3·STRIP_W floats: column x is lerpColor at t = x / (STRIP_W − 1). */
  strips: Float64Array[];
  /** PATH_N + 1 colours (3 floats each) along the RGB and the HSV gradient, every (STRIP_W − 1)/PATH_N-th column. */
  pathRgb: Float64Array;
  pathHsv: Float64Array;
}

// The gradients depend on the end colours only: a change of t (the stepper, the slider) reuses them.
let lastKey = '';
let lastGradients: Gradients | null = null;

export function gradients(a: RGB, b: RGB): Gradients {
  const key = `${a.r},${a.g},${a.b}|${b.r},${b.g},${b.b}`;
  if (lastGradients !== null && key === lastKey) return lastGradients;
  const strips = SPACES.map((space) => stripColours(new Float64Array(3 * STRIP_W), a, b, space, STRIP_W));
  const sample = (buf: Float64Array | undefined): Float64Array => {
    const out = new Float64Array(3 * (PATH_N + 1));
    for (let k = 0; k <= PATH_N; k++) {
      const x = Math.round((k * (STRIP_W - 1)) / PATH_N);
      for (let c = 0; c < 3; c++) out[3 * k + c] = buf?.[3 * x + c] ?? 0;
    }
    return out;
  };
  lastKey = key;
  lastGradients = { strips, pathRgb: sample(strips[0]), pathHsv: sample(strips[2]) };
  return lastGradients;
}

export function spaceLabel(s: ColorSpace): string {
  return msg.t(s === 'rgb' ? 's_rgb' : s === 'cmy' ? 's_cmy' : 's_hsv');
}

export function hsvText(r: ProbeRow): string {
  return `(${fmt(r.hsv.h, 1)}°, ${fmt(r.hsv.s * 100, 1)} %, ${fmt(r.hsv.v * 100, 1)} %)`;
}

export interface View {
  gradients: Gradients;
  rows: ProbeRow[];
  /** The probe's column in the strips. */
  notch: number;
  /** The stepper's frame, or null when t lies between two twentieths (typed in the field). */
  frame: number | null;
  stripLabels: string[];
  caption: string;
  texRgb: string;
  texHsv: string;
  /** The note under the HSV formula ('' for none): a grey end, or ends half a turn apart. */
  arcNote: string;
  say: string;
  file: string;
}

const n = (v: number): string => texNum(v, 3);

function formulas(p: Params, rows: ProbeRow[]): { texRgb: string; texHsv: string } {
  const t = p.t;
  const rgb = rows[0];
  const arc = hueArc(p.a, p.b);
  const ha = rgbToHsv(p.a);
  const hb = rgbToHsv(p.b);
  const hsvRow = rows[2];
  return {
    texRgb:
      `\\begin{gathered}c(t)=(1-t)\\,a+t\\,b\\\\=(1-${n(t)})\\begin{pmatrix}${n(p.a.r)}\\\\${n(p.a.g)}\\\\${n(p.a.b)}\\end{pmatrix}+${n(t)}\\begin{pmatrix}${n(p.b.r)}\\\\${n(p.b.g)}\\\\${n(p.b.b)}\\end{pmatrix}=\\begin{pmatrix}${n(rgb?.rgb.r ?? 0)}\\\\${n(rgb?.rgb.g ?? 0)}\\\\${n(rgb?.rgb.b ?? 0)}\\end{pmatrix}` +
      `\\\\[0.4em]\\text{CMY: }\\;(1-t)(1-a)+t\\,(1-b)\\\\=1-\\big((1-t)\\,a+t\\,b\\big)=1-c(t)\\end{gathered}`,
    texHsv: `\\begin{aligned}&h(t)=h_a+t\\,\\Delta h=${n(arc.h0)}^\\circ+${n(t)}\\cdot(${n(arc.dh)}^\\circ)\\equiv${n(hsvRow?.hsv.h ?? 0)}^\\circ\\\\&s(t)=(1-t)\\cdot${n(ha.s)}+t\\cdot${n(hb.s)}=${n(hsvRow?.hsv.s ?? 0)},\\quad v(t)=(1-t)\\cdot${n(ha.v)}+t\\cdot${n(hb.v)}=${n(hsvRow?.hsv.v ?? 0)}\\end{aligned}`,
  };
}

export function derive(p: Params): View {
  const rows = probe(p);
  const arc = hueArc(p.a, p.b);
  const notes: string[] = [];
  if (arc.greyA || arc.greyB) notes.push(msg.t('greyEnd'));
  if (Math.abs(Math.abs(arc.dh) - 180) < 1e-9) notes.push(msg.t('half'));
  const k = Math.round(p.t * T_STEPS);
  const ta = fmt(p.t, 2);
  return {
    gradients: gradients(p.a, p.b),
    rows,
    notch: Math.round(p.t * (STRIP_W - 1)),
    frame: Math.abs(k / T_STEPS - p.t) < 1e-9 ? k : null,
    stripLabels: SPACES.map((space) =>
      msg.t('stripLabel', { a: toHex(p.a), b: toHex(p.b), space: spaceLabel(space), t: ta }),
    ),
    caption: msg.t('tableCaption', { t: ta }),
    ...formulas(p, rows),
    arcNote: notes.join(' '),
    say: msg.t('say', {
      t: ta,
      rgb: `${rows[0]?.hex ?? ''} (${rows[0]?.rgb8.join(', ') ?? ''})`,
      cmy: `${rows[1]?.hex ?? ''}`,
      hsv: `${rows[2]?.hex ?? ''} ${rows[2] !== undefined ? hsvText(rows[2]) : ''}`,
    }),
    file: `rgb-cube-paths-${toHex(p.a).slice(1)}-${toHex(p.b).slice(1)}.png`,
  };
}

export const model: WidgetModel<typeof params, Params, Action, View> = paramsModel({
  params,
  reduce: (s, a) => reduce(s, a),
  derive,
  // Presenter keys walk t in twentieths, like the stepper; Home goes back to t = 0.
  presenter: {
    step: (s, d) => ({
      type: 't',
      t: Math.max(0, Math.min(T_STEPS, Math.round(s.t * T_STEPS) + d)) / T_STEPS,
    }),
    reset: () => ({ type: 't', t: 0 }),
    start: () => ({ type: 't', t: 0 }),
  },
});
