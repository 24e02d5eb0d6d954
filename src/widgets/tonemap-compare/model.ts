// The "global against local" model: Reinhard's global operator beside a local one on the same working image,
// with the local contrast (mean |log L − its neighbourhood mean|) of the input and of each output, and the times.
import {
  applyLuminance,
  baseDetail,
  dodgeBurn,
  downscaleHdr,
  localContrast,
  logAverageLuminance,
  logLuminance,
  reinhardGlobal,
  type HdrImage,
} from '../../core';
import { fmt } from '../../services/i18n';
import { choice, int, num, type ParamValues } from '../../services/params';
import {
  hdrModel,
  hdrReducer,
  rounded,
  probePixel,
  sourceImage,
  sourceParams,
  type Coercers,
  type HdrAction,
  type SourceState,
} from '../kit/hdr';
import { hdrMsg } from '../kit/hdr-messages';
import type { Picture } from '../kit/hdr-view';
import { msg } from './messages';

export const LOCALS = ['bilateral', 'dodge'] as const;

export const params = {
  source: sourceParams.source,
  sun: sourceParams.sun,
  local: choice(LOCALS, 'bilateral', 'local'),
  key: num(0.18, 0.01, 1, 'key', 0.01),
  contrast: num(20, 2, 200, 'contrast', 1),
  radius: int(2, 1, 8, 'radius'),
  pu: sourceParams.pu,
  pv: sourceParams.pv,
} as const;

export type Params = ParamValues<typeof params>;
export type State = SourceState & Omit<Params, 'source' | 'sun' | 'pu' | 'pv'>;
export type Action = HdrAction<Params>;

export const WORK_SIDE = 320;
const FIELDS: Coercers<State> = {
  local: (v) => params.local.coerce(v),
  key: rounded(params.key, 2),
  contrast: rounded(params.contrast, 0),
  radius: (v) => params.radius.coerce(v),
  sun: (v) => params.sun.coerce(v),
  pu: rounded(params.pu, 3),
  pv: rounded(params.pv, 3),
};
export const reduce = hdrReducer<State, Params>(FIELDS);

export interface Row {
  row: 'input' | 'global' | 'local';
  contrast: number;
  kept: number | null;
  ms: number | null;
}

export interface View {
  global: Picture;
  local: Picture;
  rows: Row[];
  width: number;
  height: number;
  localName: string;
  labels: [string, string];
  probeLabel: string;
  say: string;
}

const now = (): number => (typeof performance !== 'undefined' ? performance.now() : Date.now());
const SRGB = { encoding: 'srgb', gamma: 2.2 } as const;
const workCache = new WeakMap<HdrImage, HdrImage>();

let last: { key: string; img: HdrImage; view: Omit<View, 'labels' | 'probeLabel'> } | null = null;

/** The two mappings, the contrast measures and the times (kept until the image or a setting changes). */
function compute(img: HdrImage, s: State): Omit<View, 'labels' | 'probeLabel'> {
  const key = `${s.local}/${s.key}/${s.contrast}/${s.radius}`;
  if (last !== null && last.img === img && last.key === key) return last.view;
  const { width: w, height: h } = img;
  const n = w * h;
  const t0 = now();
  const avg = logAverageLuminance(img.data);
  const LdG = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const L = 0.2126 * img.data[3 * i]! + 0.7152 * img.data[3 * i + 1]! + 0.0722 * img.data[3 * i + 2]!;
    LdG[i] = reinhardGlobal(L, s.key, avg);
  }
  const gBytes = new Uint8ClampedArray(4 * n);
  const shownG = new Float32Array(n);
  applyLuminance(gBytes, img.data, LdG, SRGB, shownG);
  const t1 = now();
  const LdL =
    s.local === 'bilateral'
      ? baseDetail(img.data, w, h, {
          sigmaS: Math.max(2, Math.min(w, h) / 40),
          sigmaR: 0.4,
          contrast: s.contrast,
          filter: 'bilateral',
        }).Ld
      : dodgeBurn(img.data, w, h, { key: s.key, logAverage: avg, phi: 8, eps: 0.05, scales: 8 }).Ld;
  const lBytes = new Uint8ClampedArray(4 * n);
  const shownL = new Float32Array(n);
  applyLuminance(lBytes, img.data, LdL, SRGB, shownL);
  const t2 = now();
  const toLog = (a: Float32Array): Float32Array => a.map((v) => Math.log10(1e-4 + v));
  const cIn = localContrast(logLuminance(img.data), w, h, s.radius);
  const cG = localContrast(toLog(shownG), w, h, s.radius);
  const cL = localContrast(toLog(shownL), w, h, s.radius);
  const kept = (c: number): number => (cIn > 0 ? c / cIn : 0);
  const localName = msg.t(`local.${s.local}`);
  const view = {
    global: { width: w, height: h, bytes: gBytes },
    local: { width: w, height: h, bytes: lBytes },
    rows: [
      { row: 'input', contrast: cIn, kept: null, ms: null },
      { row: 'global', contrast: cG, kept: kept(cG), ms: t1 - t0 },
      { row: 'local', contrast: cL, kept: kept(cL), ms: t2 - t1 },
    ] as Row[],
    width: w,
    height: h,
    localName,
    say: msg.t('say', {
      in: fmt(cIn, 3),
      g: fmt(cG, 3),
      gk: `${fmt(100 * kept(cG), 0)} %`,
      l: fmt(cL, 3),
      lk: `${fmt(100 * kept(cL), 0)} %`,
      tg: fmt(t1 - t0, 0),
      tl: fmt(t2 - t1, 0),
    }),
  };
  last = { key, img, view };
  return view;
}

export function derive(s: State): View {
  const full = sourceImage(s);
  let img = workCache.get(full);
  if (img === undefined) {
    img = downscaleHdr(full, WORK_SIDE);
    workCache.set(full, img);
  }
  const v = compute(img, s);
  const { x, y } = probePixel(img, s.pu, s.pv);
  const label = (title: string): string => msg.t('pictureLabel', { title, w: v.width, h: v.height, x, y });
  return {
    ...v,
    labels: [label(msg.t('globalTitle')), label(msg.t('localTitle', { name: v.localName }))],
    probeLabel: hdrMsg.t('probe', { x, y }),
  };
}

export const model = hdrModel(params, FIELDS, reduce, derive, {
  step: (s) => ({ type: 'set', values: { local: s.local === 'bilateral' ? 'dodge' : 'bilateral' } }),
  reset: () => ({ type: 'set', values: { local: 'bilateral' } }),
});
