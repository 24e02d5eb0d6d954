// The "depth precision" model: near, far and the depth format; a wall and a poster on it, nearly coplanar,
// drawn through a small z-buffer (the core's depthFight) with the fighting pixels counted; the stored depth
// and the smallest resolvable step against the eye distance for the chart, and the numbers at the marker.
import {
  bufferDepth,
  DEPTH_FORMATS,
  degToRad,
  depthBits,
  depthCode,
  depthFight,
  depthNeighbour,
  depthStep,
  fightCentreGap,
  isReversedDepth,
  windowDepth,
  type DepthFormat,
  type FightImage,
} from '../../core';
import { bool, choice, defaults, logNum, num, type ParamValues } from '../../services/params';
import { sig, texSig } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** The small z-buffer's size (pixels, enlarged on screen so each one shows). */
export const IMG_W = 192;
export const IMG_H = 120;
/** Samples of the curves over [near, far] (log-spaced). */
const SAMPLES = 200;

export const params = {
  format: choice(DEPTH_FORMATS, 'unorm24', 'format'),
  near: logNum(0.1, 0.001, 10, 'near', 0.001),
  far: logNum(1000, 1, 100000, 'far', 1),
  dist: logNum(50, 0.5, 5000, 'dist', 0.1),
  sep: logNum(0.001, 0.00001, 1, 'sep', 0.00001),
  tilt: num(0, -5, 5, 'tilt', 0.1),
  mark: bool(false, 'mark'),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  /** The next or previous depth format (the presenter's arrow keys). */
  | { type: 'format'; by: 1 | -1 }
  | { type: 'reset' };

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      next = coerceParams(params, { ...s, ...a.values });
      break;
    case 'format': {
      const i = DEPTH_FORMATS.indexOf(s.format);
      const n = DEPTH_FORMATS.length;
      next = { ...s, format: DEPTH_FORMATS[(i + a.by + n) % n] ?? s.format };
      break;
    }
    case 'reset':
      next = defaults(params);
      break;
  }
  return sameParams(params, next, s) ? s : next;
}

/** One curve per format: the smallest resolvable step at each sampled distance. */
export type Steps = Record<DepthFormat, Float64Array>;

export interface Marker {
  d: number;
  /** The window depth (standard or reversed as the format stores it) and the stored value. */
  z: number;
  stored: number;
  /** The fixed-point integer, or null for float. */
  code: number | null;
  /** The spacing of stored values there, towards larger d. */
  dz: number;
  step: number;
  /** First-order step d² (f − n)/(f n) · Δz. */
  approx: number;
  gap: number;
}

export interface View {
  image: FightImage;
  format: DepthFormat;
  reversed: boolean;
  near: number;
  far: number;
  /** The curves: sampled distances, stored depth of the chosen format, steps of every format. */
  ds: Float64Array;
  stored: Float64Array;
  steps: Steps;
  marker: Marker | null;
  share: number;
  texDepth: string;
  texStored: string;
  texStep: string;
  countText: string;
  verdict: string;
  say: string;
}

/** The marker's numbers at d (inside [near, far]). */
function markerAt(s: State, d: number): Marker {
  const range = { near: s.near, far: s.far };
  const rev = isReversedDepth(s.format);
  const z = windowDepth(d, range, rev);
  const stored = bufferDepth(d, range, s.format);
  const q2 = depthNeighbour(stored, s.format, rev ? -1 : 1);
  const dz = Math.abs(q2 - stored);
  return {
    d,
    z,
    stored,
    code: depthBits(s.format) > 0 ? depthCode(z, s.format) : null,
    dz,
    step: depthStep(d, range, s.format),
    approx: ((d * d * (s.far - s.near)) / (s.far * s.near)) * dz,
    gap: fightCentreGap(s.sep, degToRad(s.tilt)),
  };
}

let cache: { key: string; image: FightImage } | null = null;

function imageOf(s: State): FightImage {
  const key = `${s.format}/${s.near}/${s.far}/${s.dist}/${s.sep}/${s.tilt}`;
  if (cache?.key === key) return cache.image;
  const image = depthFight({
    range: { near: s.near, far: s.far },
    format: s.format,
    dist: s.dist,
    sep: s.sep,
    tilt: degToRad(s.tilt),
    width: IMG_W,
    height: IMG_H,
  });
  cache = { key, image };
  return image;
}

function curves(s: State): { ds: Float64Array; stored: Float64Array; steps: Steps } {
  const range = { near: s.near, far: s.far };
  const ds = new Float64Array(SAMPLES);
  const stored = new Float64Array(SAMPLES);
  const steps = Object.fromEntries(DEPTH_FORMATS.map((f) => [f, new Float64Array(SAMPLES)])) as Steps;
  const l0 = Math.log(s.near);
  const l1 = Math.log(s.far);
  for (let i = 0; i < SAMPLES; i++) {
    const d = i === SAMPLES - 1 ? s.far : Math.exp(l0 + ((l1 - l0) * i) / (SAMPLES - 1));
    ds[i] = d;
    stored[i] = bufferDepth(d, range, s.format);
    for (const f of DEPTH_FORMATS) steps[f][i] = depthStep(d, range, f);
  }
  return { ds, stored, steps };
}

/** A parameter in a formula: integers as they are, else four significant digits. */
const N = (v: number): string => (Number.isInteger(v) && v < 1e6 ? `{${v}}` : texSig(v, 4));

function texts(s: State, m: Marker | null): { texDepth: string; texStored: string; texStep: string } {
  const rev = isReversedDepth(s.format);
  const n = N(s.near);
  const f = N(s.far);
  const general = rev
    ? '1 - z_w = \\frac{n}{f-n}\\left(\\frac{f}{d}-1\\right)'
    : 'z_w = \\frac{f}{f-n}\\left(1-\\frac{n}{d}\\right)';
  if (m === null) return { texDepth: general, texStored: '', texStep: '' };
  const d = N(m.d);
  const texDepth = rev
    ? `${general} = \\frac{${n}}{${f}-${n}}\\left(\\frac{${f}}{${d}}-1\\right) = ${texSig(m.z, 7)}`
    : `${general} = \\frac{${f}}{${f}-${n}}\\left(1-\\frac{${n}}{${d}}\\right) = ${texSig(m.z, 7)}`;
  const bits = depthBits(s.format);
  const texStored =
    m.code !== null
      ? `\\operatorname{round}\\!\\left(z_w\\,(2^{${bits}}-1)\\right) = ${m.code},\\quad \\Delta z = \\frac{1}{2^{${bits}}-1} = ${texSig(m.dz)}`
      : `\\operatorname{fl}_{32}(${rev ? '1 - z_w' : 'z_w'}) = ${texSig(m.stored, 8)},\\quad \\Delta z = 2^{${Math.round(Math.log2(m.dz))}} = ${texSig(m.dz)}`;
  const texStep = `\\Delta d \\approx \\frac{d^2\\,(f-n)}{f\\,n}\\,\\Delta z = \\frac{${d}^2\\cdot(${f}-${n})}{${f}\\cdot ${n}}\\cdot ${texSig(m.dz)} = ${texSig(m.approx)}`;
  return { texDepth, texStored, texStep };
}

export function derive(s: State): View {
  if (!(s.far > s.near)) throw new RangeError(msg.t('errRange', { n: sig(s.near), f: sig(s.far) }));
  const image = imageOf(s);
  const { ds, stored, steps } = curves(s);
  const inside = s.dist >= s.near && s.dist <= s.far;
  const marker = inside ? markerAt(s, s.dist) : null;
  const share = image.overlap === 0 ? 0 : image.fights / image.overlap;
  const fmtName = msg.t(s.format);
  const countText = msg.t('count', {
    k: image.fights,
    n: image.overlap,
    p: Math.round(share * 100),
    w: image.wrong,
  });
  const verdict =
    marker === null
      ? msg.t('outside', { d: sig(s.dist), n: sig(s.near), f: sig(s.far) })
      : msg.t(marker.step < marker.gap ? 'resolved' : 'unresolved', {
          d: sig(marker.d),
          step: sig(marker.step),
          gap: sig(marker.gap),
        });
  return {
    image,
    format: s.format,
    reversed: isReversedDepth(s.format),
    near: s.near,
    far: s.far,
    ds,
    stored,
    steps,
    marker,
    share,
    ...texts(s, marker),
    countText,
    verdict,
    say: msg.t('say', { format: fmtName, n: sig(s.near), f: sig(s.far), count: countText, verdict }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerceParams(params, values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'format', by: d }),
    reset: () => ({ type: 'reset' }),
  },
};
