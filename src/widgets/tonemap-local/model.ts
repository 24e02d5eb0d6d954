// The "local operators" model: Durand and Dorsey's base/detail split with a bilateral base beside a Gaussian base
// (the halos), or Reinhard's dodging and burning with its chosen scale per pixel, on a working copy of the source.
import {
  applyLuminance,
  baseDetail,
  dodgeBurn,
  downscaleHdr,
  logAverageLuminance,
  tonemapGlobal,
  type BaseDetail,
  type DodgeBurn,
  type HdrImage,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, num, type ParamValues } from '../../services/params';
import {
  hdrModel,
  hdrReducer,
  rounded,
  probePixel,
  sig,
  sourceImage,
  sourceParams,
  texSig,
  type Coercers,
  type HdrAction,
  type SourceState,
} from '../kit/hdr';
import { hdrMsg } from '../kit/hdr-messages';
import type { Picture } from '../kit/hdr-view';
import { msg } from './messages';

export const METHODS = ['bilateral', 'dodge'] as const;

export const params = {
  source: sourceParams.source,
  sun: sourceParams.sun,
  method: choice(METHODS, 'bilateral', 'method'),
  sigmaS: num(4, 1, 16, 'sigmaS', 0.5),
  sigmaR: num(0.4, 0.1, 2, 'sigmaR', 0.05),
  contrast: num(20, 2, 200, 'contrast', 1),
  key: num(0.18, 0.01, 1, 'key', 0.01),
  eps: num(0.05, 0.01, 0.5, 'eps', 0.01),
  pu: sourceParams.pu,
  pv: sourceParams.pv,
} as const;

export type Params = ParamValues<typeof params>;
export type State = SourceState & Omit<Params, 'source' | 'sun' | 'pu' | 'pv'>;
export type Action = HdrAction<Params>;

/** The local operators run on at most this many pixels along the longer side (they cost O(n · σ) each). */
export const WORK_SIDE = 320;

const round = (v: number, step: number): number => Math.round(v / step) * step;

const FIELDS: Coercers<State> = {
  method: (v) => params.method.coerce(v),
  sigmaS: (v) => round(params.sigmaS.coerce(v), 0.5),
  sigmaR: (v) => Number(round(params.sigmaR.coerce(v), 0.05).toFixed(2)),
  contrast: rounded(params.contrast, 0),
  key: rounded(params.key, 2),
  eps: rounded(params.eps, 2),
  sun: (v) => params.sun.coerce(v),
  pu: rounded(params.pu, 3),
  pv: rounded(params.pv, 3),
};
export const reduce = hdrReducer<State, Params>(FIELDS);

export interface View {
  method: (typeof METHODS)[number];
  pictures: { title: string; pic: Picture }[];
  working: string;
  tex: string;
  /** At the probe: the detail layer with the bilateral and with the Gaussian base (NaN for dodging). */
  probe: { x: number; y: number; detail: number; detailGauss: number };
  probeLabel: string;
  labels: string[];
  say: string;
}

const workCache = new WeakMap<HdrImage, HdrImage>();
function working(img: HdrImage): HdrImage {
  let w = workCache.get(img);
  if (w === undefined) {
    w = downscaleHdr(img, WORK_SIDE);
    workCache.set(img, w);
  }
  return w;
}

/** A scalar field as grey RGBA bytes, lo → 0 and hi → 255. */
export function greyBytes(values: ArrayLike<number>, lo: number, hi: number): Uint8ClampedArray {
  const out = new Uint8ClampedArray(values.length * 4);
  const s = hi > lo ? 255 / (hi - lo) : 0;
  for (let i = 0; i < values.length; i++) {
    const g = Math.round(((values[i] ?? lo) - lo) * s);
    out[4 * i] = out[4 * i + 1] = out[4 * i + 2] = g;
    out[4 * i + 3] = 255;
  }
  return out;
}

const SRGB = { encoding: 'srgb', gamma: 2.2 } as const;

let last: { key: string; img: HdrImage; bil: BaseDetail; gau: BaseDetail } | null = null;
let lastDodge: { key: string; img: HdrImage; db: DodgeBurn; avg: number } | null = null;

function bilateralOf(img: HdrImage, s: State): { bil: BaseDetail; gau: BaseDetail } {
  const key = `${s.sigmaS}/${s.sigmaR}/${s.contrast}`;
  if (last === null || last.img !== img || last.key !== key) {
    const o = { sigmaS: s.sigmaS, sigmaR: s.sigmaR, contrast: s.contrast };
    last = {
      key,
      img,
      bil: baseDetail(img.data, img.width, img.height, { ...o, filter: 'bilateral' }),
      gau: baseDetail(img.data, img.width, img.height, { ...o, filter: 'gaussian' }),
    };
  }
  return last;
}

function dodgeOf(img: HdrImage, s: State): { db: DodgeBurn; avg: number } {
  const key = `${s.key}/${s.eps}`;
  if (lastDodge === null || lastDodge.img !== img || lastDodge.key !== key) {
    const avg = logAverageLuminance(img.data);
    lastDodge = {
      key,
      img,
      avg,
      db: dodgeBurn(img.data, img.width, img.height, {
        key: s.key,
        logAverage: avg,
        phi: 8,
        eps: s.eps,
        scales: 8,
      }),
    };
  }
  return lastDodge;
}

export function derive(s: State): View {
  const full = sourceImage(s);
  const img = working(full);
  const { width: w, height: h } = img;
  const { x, y, i } = probePixel(img, s.pu, s.pv);
  const pics: { title: string; pic: Picture }[] = [];
  const mapped = (Ld: Float32Array): Uint8ClampedArray => {
    const out = new Uint8ClampedArray(w * h * 4);
    applyLuminance(out, img.data, Ld, SRGB);
    return out;
  };
  let tex: string;
  let say: string;
  let detail = Number.NaN;
  let detailGauss = Number.NaN;
  if (s.method === 'bilateral') {
    const { bil, gau } = bilateralOf(img, s);
    pics.push({ title: msg.t('bilResult'), pic: { width: w, height: h, bytes: mapped(bil.Ld) } });
    pics.push({ title: msg.t('gauResult'), pic: { width: w, height: h, bytes: mapped(gau.Ld) } });
    pics.push({
      title: msg.t('baseTitle'),
      pic: { width: w, height: h, bytes: greyBytes(bil.base, bil.baseMin, bil.baseMax) },
    });
    const dd = bil.detail.map((d) => Math.max(-1, Math.min(1, d)));
    pics.push({ title: msg.t('detailTitle'), pic: { width: w, height: h, bytes: greyBytes(dd, -1, 1) } });
    const l = bil.logL[i] ?? 0;
    const b = bil.base[i] ?? 0;
    const d = bil.detail[i] ?? 0;
    const Ld = bil.Ld[i] ?? 0;
    detail = d;
    detailGauss = gau.detail[i] ?? 0;
    tex =
      `\\begin{aligned} \\log_{10} L &= ${texSig(l, 4)} \\\\ B &= \\mathrm{bilateral}(\\log_{10} L) = ${texSig(b, 4)} \\\\ D &= \\log_{10} L - B = ${texSig(d, 4)} \\\\ ` +
      `c &= \\frac{\\log_{10} ${texSig(s.contrast)}}{B_{max} - B_{min}} = \\frac{${texSig(Math.log10(s.contrast), 4)}}{${texSig(bil.baseMax, 3)} - (${texSig(bil.baseMin, 3)})} = ${texSig(bil.factor, 4)} \\\\ ` +
      `\\log_{10} L_d &= c\\,(B - B_{max}) + D = ${texSig(bil.factor * (b - bil.baseMax) + d, 4)},\\; L_d = ${texSig(Ld, 4)} \\\\ ` +
      `\\text{Gauß: } D &= ${texSig(gau.detail[i] ?? 0, 4)},\\; L_d = ${texSig(gau.Ld[i] ?? 0, 4)} \\end{aligned}`;
    say = msg.t('bilSay', {
      x,
      y,
      l: fmt(l, 2),
      b: fmt(b, 2),
      d: fmt(d, 2),
      Ld: sig(Ld),
      dg: fmt(gau.detail[i] ?? 0, 2),
    });
  } else {
    const { db, avg } = dodgeOf(img, s);
    pics.push({ title: msg.t('dodgeResult'), pic: { width: w, height: h, bytes: mapped(db.Ld) } });
    pics.push({
      title: msg.t('scaleTitle'),
      pic: { width: w, height: h, bytes: greyBytes(db.scale, 0, db.scales.length - 1) },
    });
    const global = new Uint8ClampedArray(w * h * 4);
    tonemapGlobal(
      global,
      img.data,
      { op: 'reinhard', k: 1, key: s.key, logAverage: avg, Lmax: 1, white: 1, bias: 0.85, ...SRGB },
      'luminance',
    );
    pics.push({ title: msg.t('globalTitle'), pic: { width: w, height: h, bytes: global } });
    const L =
      0.2126 * (img.data[3 * i] ?? 0) +
      0.7152 * (img.data[3 * i + 1] ?? 0) +
      0.0722 * (img.data[3 * i + 2] ?? 0);
    const Lm = (s.key * L) / avg;
    const m = db.scale[i] ?? 0;
    const sm = db.scales[m] ?? 1;
    const Ld = db.Ld[i] ?? 0;
    const V1 = Ld > 0 ? Lm / Ld - 1 : 0;
    tex =
      `\\begin{aligned} L_m &= \\frac{a}{\\bar L} L = \\frac{${texSig(s.key)}}{${texSig(avg, 4)}} \\cdot ${texSig(L, 4)} = ${texSig(Lm, 4)} \\\\ ` +
      `s_m &= 1.6^{${m}} = ${texSig(sm, 3)} \\text{ px},\\; V_1(s_m) = ${texSig(V1, 4)} \\\\ ` +
      `L_d &= \\frac{L_m}{1 + V_1(s_m)} = ${texSig(Ld, 4)} \\quad (\\text{global: } \\tfrac{L_m}{1 + L_m} = ${texSig(Lm / (1 + Lm), 4)}) \\end{aligned}`;
    say = msg.t('dodgeSay', { x, y, s: fmt(sm, 2), Ld: sig(Ld), Lg: sig(Lm / (1 + Lm)) });
  }
  const probeLabel = hdrMsg.t('probe', { x, y });
  return {
    method: s.method,
    pictures: pics,
    working:
      img === full
        ? msg.t('working', { w, h })
        : hdrMsg.t('workingSize', { w, h, W: full.width, H: full.height }),
    tex,
    probe: { x, y, detail, detailGauss },
    probeLabel,
    labels: pics.map((p) => msg.t('pictureLabel', { title: p.title, w, h, x, y })),
    say,
  };
}

export const model = hdrModel(params, FIELDS, reduce, derive, {
  step: (s, d) => ({ type: 'set', values: { sigmaS: s.sigmaS + d } }),
  reset: () => ({ type: 'set', values: { sigmaS: 4 } }),
});
