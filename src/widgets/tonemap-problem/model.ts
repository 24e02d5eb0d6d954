// The "dynamic-range problem" model: an HDR source scaled linearly by k = 2^EV and clipped at 1; derive gives the
// picture, the log10 histogram with the display's range, the clipped and crushed shares and the probe's numbers.
import {
  clipShares,
  displayRange,
  exposureClamp,
  luminanceHistogram,
  srgbEncode,
  tonemapGlobal,
  type GlobalParams,
} from '../../core';
import { fmt } from '../../services/i18n';
import { num, type ParamValues } from '../../services/params';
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
import type { HistogramView, Picture } from '../kit/hdr-view';
import { msg } from './messages';

export const params = {
  source: sourceParams.source,
  sun: sourceParams.sun,
  ev: num(0, -12, 12, 'ev', 0.1),
  pu: sourceParams.pu,
  pv: sourceParams.pv,
} as const;

export type Params = ParamValues<typeof params>;
export interface State extends SourceState {
  ev: number;
}

export type Action = HdrAction<Params>;

const FIELDS: Coercers<State> = {
  ev: rounded(params.ev, 1),
  sun: (v) => params.sun.coerce(v),
  pu: rounded(params.pu, 3),
  pv: rounded(params.pv, 3),
};
export const reduce = hdrReducer<State, Params>(FIELDS);

export interface View {
  picture: Picture;
  hist: HistogramView;
  k: number;
  clipped: number;
  crushed: number;
  sceneLo: number;
  sceneHi: number;
  displayLo: number;
  displayHi: number;
  probe: {
    x: number;
    y: number;
    rgb: [number, number, number];
    L: number;
    kL: number;
    d: number;
    byte: number;
  };
  texL: string;
  texDisplay: string;
  pictureLabel: string;
  probeLabel: string;
  say: string;
}

const SRGB = { encoding: 'srgb', gamma: 2.2 } as const;
let buffer = new Uint8ClampedArray(4);

export function derive(s: State): View {
  const img = sourceImage(s);
  const st = statsOf(img);
  const k = Math.pow(2, s.ev);
  const n = img.width * img.height;
  if (buffer.length !== 4 * n) buffer = new Uint8ClampedArray(4 * n);
  const p: GlobalParams = {
    op: 'clamp',
    k,
    key: 0.18,
    logAverage: st.logAverage,
    Lmax: Math.max(st.max, 1e-9),
    white: 1,
    bias: 0.85,
    ...SRGB,
  };
  tonemapGlobal(buffer, img.data, p, 'channel');
  const range = displayRange(k, SRGB);
  const shares = clipShares(img.data, k, SRGB);
  const sceneLo = st.minPositive;
  const sceneHi = st.max;
  let lo = sceneLo > 0 ? Math.floor(Math.log10(sceneLo)) : -4;
  let hi = sceneHi > 0 ? Math.ceil(Math.log10(sceneHi) + 1e-9) : 1;
  lo = Math.max(-10, Math.min(lo, Math.floor(Math.log10(range.lo))));
  hi = Math.min(10, Math.max(hi, Math.ceil(Math.log10(range.hi))));
  if (hi <= lo) hi = lo + 1;
  const hist = luminanceHistogram(img.data, 80, lo, hi);
  const { x, y, i } = probePixel(img, s.pu, s.pv);
  const rgb = probeRgb(img, i);
  const L = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const kL = k * L;
  const lin = exposureClamp(L, k);
  const d = srgbEncode(lin);
  const byte = Math.round(255 * d);
  const sourceName =
    s.source === 'file' && s.file !== null
      ? s.file.name
      : hdrMsg.t(`source.${s.source === 'file' ? 'room' : s.source}`);
  const pct = (v: number): string => `${fmt(100 * v, 1)} %`;
  const branch =
    lin <= 0.0031308 ? `12.92 \\cdot ${texSig(lin)}` : `1.055 \\cdot ${texSig(lin)}^{1/2.4} - 0.055`;
  return {
    picture: { width: img.width, height: img.height, bytes: buffer },
    hist: {
      lo: hist.lo,
      hi: hist.hi,
      counts: hist.counts,
      dlo: Math.log10(range.lo),
      dhi: Math.log10(range.hi),
      probe: L > 0 ? Math.log10(L) : null,
    },
    k,
    clipped: shares.clipped,
    crushed: shares.crushed,
    sceneLo,
    sceneHi,
    displayLo: range.lo,
    displayHi: range.hi,
    probe: { x, y, rgb, L, kL, d, byte },
    texL:
      `\\begin{aligned} L &= 0.2126\\,R + 0.7152\\,G + 0.0722\\,B \\\\ &= 0.2126 \\cdot ${texSig(rgb[0])} + 0.7152 \\cdot ${texSig(rgb[1])}` +
      ` + 0.0722 \\cdot ${texSig(rgb[2])} \\\\ &= ${texSig(L, 4)} \\end{aligned}`,
    texDisplay:
      `\\begin{aligned} k\\,L &= 2^{${fmt(s.ev, 1).replace('−', '-')}} \\cdot ${texSig(L, 4)} = ${texSig(kL, 4)} \\\\ ` +
      `\\min(1, k L) &= ${texSig(lin, 4)} \\\\ V = \\mathrm{sRGB}(${texSig(lin, 4)}) &= ${branch} = ${texSig(d, 4)}` +
      ` \\;\\to\\; \\text{Byte } ${byte} \\end{aligned}`,
    pictureLabel: msg.t('pictureLabel', { source: sourceName, w: img.width, h: img.height, k: sig(k), x, y }),
    probeLabel: hdrMsg.t('probe', { x, y }),
    say: msg.t('say', {
      ev: fmt(s.ev, 1),
      k: sig(k),
      clipped: pct(shares.clipped),
      crushed: pct(shares.crushed),
      x,
      y,
      L: sig(L),
      d: fmt(d, 3),
      byte,
    }),
  };
}

export const model = hdrModel(params, FIELDS, reduce, derive, {
  step: (s, d) => ({ type: 'set', values: { ev: s.ev + d } }),
  reset: () => ({ type: 'set', values: { ev: 0 } }),
});
