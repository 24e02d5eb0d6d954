// The "global operators" model: one operator's curve over the image's luminance range, the image mapped on
// luminance and per channel, and the probe pixel worked through the operator's formula and the display encoding.
import {
  ENCODINGS,
  GLOBAL_OPERATORS,
  displayCurve,
  encodeDisplay,
  operatorCurve,
  rgbToHsv,
  tonemapGlobal,
  type GlobalParams,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, num, type ParamValues } from '../../services/params';
import {
  hdrModel,
  hdrReducer,
  rounded,
  probePixel,
  probeRgb,
  sig,
  sourceImage,
  sourceParams,
  statsOf,
  texSig,
  type Coercers,
  type HdrAction,
  type SourceState,
} from '../kit/hdr';
import { hdrMsg } from '../kit/hdr-messages';
import type { CurveView, Picture } from '../kit/hdr-view';
import { msg } from './messages';

export const params = {
  source: sourceParams.source,
  sun: sourceParams.sun,
  op: choice(GLOBAL_OPERATORS, 'reinhard', 'op'),
  encoding: choice(ENCODINGS, 'srgb', 'encoding'),
  ev: num(0, -12, 12, 'ev', 0.1),
  key: num(0.18, 0.01, 1, 'key', 0.01),
  white: num(2, 0.1, 100, 'white', 0.1),
  bias: num(0.85, 0.5, 0.99, 'bias', 0.01),
  gamma: num(2.2, 1, 3, 'gamma', 0.1),
  pu: sourceParams.pu,
  pv: sourceParams.pv,
} as const;

export type Params = ParamValues<typeof params>;
export type State = SourceState & Omit<Params, 'source' | 'sun' | 'pu' | 'pv'>;

export type Action = HdrAction<Params>;

const FIELDS: Coercers<State> = {
  op: (v) => params.op.coerce(v),
  encoding: (v) => params.encoding.coerce(v),
  ev: rounded(params.ev, 1),
  key: rounded(params.key, 2),
  white: rounded(params.white, 1),
  bias: rounded(params.bias, 2),
  gamma: rounded(params.gamma, 1),
  sun: (v) => params.sun.coerce(v),
  pu: rounded(params.pu, 3),
  pv: rounded(params.pv, 3),
};
export const reduce = hdrReducer<State, Params>(FIELDS);

export interface ModeRow {
  mode: 'input' | 'lum' | 'chan';
  rgb: [number, number, number];
  bytes: [number, number, number] | null;
  hue: number;
  sat: number;
}

export interface View {
  lum: Picture;
  chan: Picture;
  curve: CurveView;
  texOp: string;
  texEncode: string;
  texLum: string;
  rows: ModeRow[];
  probe: { x: number; y: number; L: number; Ld: number; V: number; byte: number };
  isReinhard: boolean;
  lumLabel: string;
  chanLabel: string;
  probeLabel: string;
  say: string;
}

let lumBuf = new Uint8ClampedArray(4);
let chanBuf = new Uint8ClampedArray(4);

/** The parameters of the state for the core, with the image's log-average and maximum. */
export function globalParams(s: State, logAverage: number, Lmax: number): GlobalParams {
  return {
    op: s.op,
    k: Math.pow(2, s.ev),
    key: s.key,
    logAverage,
    Lmax: Math.max(Lmax, 1e-9),
    white: s.white,
    bias: s.bias,
    encoding: s.encoding,
    gamma: s.gamma,
  };
}

function hsvOf(rgb: readonly [number, number, number]): { hue: number; sat: number } {
  const m = Math.max(rgb[0], rgb[1], rgb[2]);
  if (!(m > 0)) return { hue: 0, sat: 0 };
  const c = rgbToHsv({ r: rgb[0] / m, g: rgb[1] / m, b: rgb[2] / m });
  return { hue: c.h, sat: c.s };
}

/** The operator's formula at the probe as TeX (world luminance L in, linear display value L_d out). */
function texOperator(p: GlobalParams, L: number, Ld: number): string {
  const x = p.k * L;
  switch (p.op) {
    case 'clamp':
      return `x = k\\,L = ${texSig(p.k)} \\cdot ${texSig(L, 4)} = ${texSig(x, 4)},\\quad L_d = \\min(1, x) = ${texSig(Ld, 4)}`;
    case 'drago': {
      const xm = p.k * p.Lmax;
      const ex = Math.log(p.bias) / Math.log(0.5);
      return (
        `x = k L = ${texSig(x, 4)},\\; x_{max} = k L_{max} = ${texSig(xm, 4)},\\quad ` +
        `L_d = \\frac{\\ln(x + 1)}{\\log_{10}(x_{max} + 1)\\,\\ln\\!\\big(2 + 8\\,(x/x_{max})^{\\ln b/\\ln 0.5}\\big)} = ` +
        `\\frac{${texSig(Math.log(x + 1), 4)}}{${texSig(Math.log10(xm + 1), 4)} \\cdot \\ln(2 + 8 \\cdot ${texSig(Math.pow(x / xm, ex), 4)})} = ${texSig(Ld, 4)}`
      );
    }
    case 'reinhard':
    case 'reinhardWhite': {
      const Lm = (p.key * L) / p.logAverage;
      const head =
        `\\bar L = \\exp\\!\\Big(\\tfrac1N \\sum \\ln(\\delta + L)\\Big) = ${texSig(p.logAverage, 4)},\\quad ` +
        `L_m = \\frac{a}{\\bar L} L = \\frac{${texSig(p.key)}}{${texSig(p.logAverage, 4)}} \\cdot ${texSig(L, 4)} = ${texSig(Lm, 4)},\\quad `;
      return p.op === 'reinhard'
        ? `${head} L_d = \\frac{L_m}{1 + L_m} = ${texSig(Ld, 4)}`
        : `${head} L_d = \\frac{L_m\\,(1 + L_m / L_{white}^2)}{1 + L_m} = \\frac{${texSig(Lm, 4)}\\,(1 + ${texSig(Lm, 4)} / ${texSig(p.white)}^2)}{1 + ${texSig(Lm, 4)}} = ${texSig(Ld, 4)}` +
            (Ld >= 1 ? '\\;(\\text{clipped at } 1)' : '');
    }
    case 'aces':
      return `x = k L = ${texSig(x, 4)},\\quad L_d = \\frac{x\\,(2.51\\,x + 0.03)}{x\\,(2.43\\,x + 0.59) + 0.14} = ${texSig(Ld, 4)}`;
  }
}

/** Breaks a chain of ",\\quad"-joined equations into centred lines (a narrow column still shows them whole). */
function gathered(tex: string): string {
  return `\\begin{gathered} ${tex.split(',\\quad ').join(' \\\\ ')} \\end{gathered}`;
}

function texEncoding(p: GlobalParams, Ld: number, V: number): string {
  const c = Math.min(1, Math.max(0, Ld));
  if (p.encoding === 'srgb') {
    const f =
      c <= 0.0031308 ? `12.92 \\cdot ${texSig(c, 4)}` : `1.055 \\cdot ${texSig(c, 4)}^{1/2.4} - 0.055`;
    return `V = \\mathrm{sRGB}(L_d) = ${f} = ${texSig(V, 4)} \\;\\to\\; \\text{Byte } ${Math.round(255 * V)}`;
  }
  if (p.encoding === 'gamma') {
    return `V = L_d^{1/\\gamma} = ${texSig(c, 4)}^{1/${texSig(p.gamma)}} = ${texSig(V, 4)} \\;\\to\\; \\text{Byte } ${Math.round(255 * V)}`;
  }
  return `V = L_d = ${texSig(V, 4)} \\;\\to\\; \\text{Byte } ${Math.round(255 * V)}`;
}

export function derive(s: State): View {
  const img = sourceImage(s);
  const st = statsOf(img);
  const p = globalParams(s, st.logAverage, st.max);
  const n = img.width * img.height;
  if (lumBuf.length !== 4 * n) {
    lumBuf = new Uint8ClampedArray(4 * n);
    chanBuf = new Uint8ClampedArray(4 * n);
  }
  tonemapGlobal(lumBuf, img.data, p, 'luminance');
  tonemapGlobal(chanBuf, img.data, p, 'channel');
  const lo = st.minPositive > 0 ? Math.max(-10, Math.floor(Math.log10(st.minPositive))) : -4;
  let hi = st.max > 0 ? Math.min(10, Math.ceil(Math.log10(st.max) + 1e-9)) : 1;
  if (hi <= lo) hi = lo + 1;
  const main: [number, number][] = [];
  const ref: [number, number][] = [];
  const clampP: GlobalParams = { ...p, op: 'clamp' };
  for (let i = 0; i <= 240; i++) {
    const e = lo + ((hi - lo) * i) / 240;
    main.push([e, displayCurve(Math.pow(10, e), p)]);
    ref.push([e, displayCurve(Math.pow(10, e), clampP)]);
  }
  const { x, y, i } = probePixel(img, s.pu, s.pv);
  const rgb = probeRgb(img, i);
  const L = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const Ld = operatorCurve(L, p);
  const V = encodeDisplay(Ld, p);
  const byte = Math.round(255 * V);
  const scale = L > 0 ? Ld / L : 0;
  const lumRgb = rgb.map((c) => Math.min(1, c * scale)) as [number, number, number];
  const chanRgb = rgb.map((c) => operatorCurve(c, p)) as [number, number, number];
  const bytesOf = (c: [number, number, number]): [number, number, number] =>
    c.map((v) => Math.round(255 * encodeDisplay(v, p))) as [number, number, number];
  const rows: ModeRow[] = [
    { mode: 'input', rgb, bytes: null, ...hsvOf(rgb) },
    { mode: 'lum', rgb: lumRgb, bytes: bytesOf(lumRgb), ...hsvOf(lumRgb) },
    { mode: 'chan', rgb: chanRgb, bytes: bytesOf(chanRgb), ...hsvOf(chanRgb) },
  ];
  const opName = msg.t(`op.${s.op}`);
  const probeLabel = hdrMsg.t('probe', { x, y });
  const pic = (title: string): string =>
    msg.t('pictureLabel', { title, op: opName, w: img.width, h: img.height, x, y });
  return {
    lum: { width: img.width, height: img.height, bytes: lumBuf },
    chan: { width: img.width, height: img.height, bytes: chanBuf },
    curve: {
      lo,
      hi,
      lines: [
        { points: ref, ink: 'muted', dashed: true },
        { points: main, ink: 'accent', dashed: false },
      ],
      probe: L > 0 ? [Math.log10(L), V] : null,
      label: msg.t('curveLabel', {
        op: opName,
        enc: msg.t(`encoding.${s.encoding}`),
        x: L > 0 ? fmt(Math.log10(L), 2) : '−∞',
        y: fmt(V, 3),
      }),
    },
    texOp: gathered(texOperator(p, L, Ld)),
    texEncode: texEncoding(p, Ld, V),
    texLum:
      `(R, G, B)\\cdot \\frac{L_d}{L} = (${rgb.map((c) => texSig(c)).join(', ')}) \\cdot ${texSig(scale, 4)} = ` +
      `(${lumRgb.map((c) => texSig(c, 3)).join(', ')})`,
    rows,
    probe: { x, y, L, Ld, V, byte },
    isReinhard: s.op === 'reinhard' || s.op === 'reinhardWhite',
    lumLabel: pic(msg.t('lumTitle')),
    chanLabel: pic(msg.t('chanTitle')),
    probeLabel,
    say: msg.t('say', { op: opName, x, y, L: sig(L), Ld: sig(Ld), V: fmt(V, 3), byte }),
  };
}

export const model = hdrModel(params, FIELDS, reduce, derive, {
  step: (s, d) => {
    const i = GLOBAL_OPERATORS.indexOf(s.op);
    const n = GLOBAL_OPERATORS.length;
    return { type: 'set', values: { op: GLOBAL_OPERATORS[(i + d + n) % n] } };
  },
  reset: () => ({ type: 'set', values: { op: 'reinhard' } }),
});
