// The "Magnification: nearest vs bilinear" model: a small texture, a probe point (u, v) and the wrap mode; derive
// runs the core's samplers and returns the four texels, their weights and the sums the panel shows.
import {
  bilinearWeights,
  resampleTexture,
  sampleBilinear,
  sampleNearest,
  texel,
  wrapIndex,
  WRAPS,
  type Texture,
  type Wrap,
} from '../../core';
import { imageKey, makePattern, PATTERNS, type Pattern } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const VIEWS = ['unit', 'wide'] as const;
export type ViewWindow = (typeof VIEWS)[number];

export const params = {
  pattern: choice(PATTERNS, 'noise', 'pattern'),
  n: int(4, 4, 16, 'size'),
  wrap: choice(WRAPS, 'repeat', 'wrap'),
  view: choice(VIEWS, 'unit', 'view'),
  pu: num(0.5, -0.5, 1.5, 'pu', 0.01),
  pv: num(0.5, -0.5, 1.5, 'pv', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
/** The parameters, and an own image (not in the link) that replaces the pattern while it is set. */
export type State = Params & { image: Texture | null };

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'probe'; u: number; v: number }
  | { type: 'image'; image: Texture | null }
  /** The lecture's example: the probe halfway between four texel centres (every weight ¼). */
  | { type: 'lecture' };

/** The (u, v) window a view shows. */
export function windowOf(view: ViewWindow): { u0: number; u1: number; v0: number; v1: number } {
  return view === 'wide' ? { u0: -0.5, u1: 1.5, v0: -0.5, v1: 1.5 } : { u0: 0, u1: 1, v0: 0, v1: 1 };
}

/** The probe kept inside the shown window, on the 0.01 grid of the controls. */
function clampProbe(s: State): State {
  const w = windowOf(s.view);
  const c = (x: number, lo: number, hi: number): number =>
    Math.round(Math.min(hi, Math.max(lo, x)) * 100) / 100;
  const pu = c(s.pu, w.u0, w.u1);
  const pv = c(s.pv, w.v0, w.v1);
  return pu === s.pu && pv === s.pv ? s : { ...s, pu, pv };
}

function coerce(s: State): State {
  return clampProbe({
    image: s.image,
    pattern: params.pattern.coerce(s.pattern),
    n: params.n.coerce(s.n),
    wrap: params.wrap.coerce(s.wrap),
    view: params.view.coerce(s.view),
    pu: params.pu.coerce(s.pu),
    pv: params.pv.coerce(s.pv),
  });
}

function same(a: State, b: State): boolean {
  return a.image === b.image && (Object.keys(params) as (keyof Params)[]).every((k) => a[k] === b[k]);
}

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      // Choosing a pattern puts the pattern back in place of an own image.
      next = coerce({ ...s, ...a.values, image: a.values.pattern !== undefined ? null : s.image });
      break;
    case 'image':
      next = { ...s, image: a.image };
      break;
    case 'probe':
      next = coerce({ ...s, pu: a.u, pv: a.v });
      break;
    case 'lecture': {
      // Texel centres k − ½ and k + ½ (in texel units) around k = ⌊W/2⌋: their midpoint is u = k / W.
      const k = Math.floor(s.n / 2);
      next = coerce({ ...s, pu: k / s.n, pv: k / s.n });
      break;
    }
  }
  return same(next, s) ? s : next;
}

/** One of the four texels a bilinear lookup reads. */
export interface Tap {
  /** The texel index before wrapping, and the one read after it. */
  i: number;
  j: number;
  readI: number;
  readJ: number;
  weight: number;
  value: number[];
}

export interface View {
  tex: Texture;
  pattern: Pattern;
  /** Which texture is shown (the pattern, or an own image's key): the pictures redraw when it changes. */
  texKey: string;
  wrap: Wrap;
  win: { u0: number; u1: number; v0: number; v1: number };
  u: number;
  v: number;
  x: number;
  y: number;
  fx: number;
  fy: number;
  taps: Tap[];
  bilinear: number[];
  /** Σ weight · value computed from the table's rows (equal to the core's bilinear sample). */
  sum: number[];
  nearest: { i: number; j: number; readI: number; readJ: number; value: number[] };
  allQuarter: boolean;
  texX: string;
  texWeights: string;
  texSum: string;
  texNearest: string;
  say: string;
}

let cache: { key: string; tex: Texture } | null = null;

/** The pattern texture, or the own image box-filtered to n × n (kept while they and the size stay the same). */
function textureOf(p: Pattern, n: number, image: Texture | null): Texture {
  const key = `${image === null ? p : imageKey(image)}/${n}`;
  if (cache?.key !== key)
    cache = { key, tex: image === null ? makePattern(p, n) : resampleTexture(image, n, n) };
  return cache.tex;
}

const rgbText = (c: readonly number[]): string => c.map((x) => fmt(x, 2)).join(', ');
const texRgb = (c: readonly number[]): string => `(${c.map((x) => texNum(x, 2)).join(',\\,')})`;

export function derive(s: State): View {
  const tex = textureOf(s.pattern, s.n, s.image);
  const bw = bilinearWeights(tex.width, tex.height, s.pu, s.pv);
  const taps: Tap[] = bw.taps.map((t) => ({
    i: t.i,
    j: t.j,
    readI: wrapIndex(t.i, tex.width, s.wrap),
    readJ: wrapIndex(t.j, tex.height, s.wrap),
    weight: t.weight,
    value: texel(tex, t.i, t.j, s.wrap),
  }));
  const sum = [0, 0, 0].map((_, k) => taps.reduce((acc, t) => acc + t.weight * (t.value[k] ?? 0), 0));
  const bilinear = sampleBilinear(tex, s.pu, s.pv, s.wrap);
  const ni = Math.floor(s.pu * tex.width);
  const nj = Math.floor(s.pv * tex.height);
  const nearest = {
    i: ni,
    j: nj,
    readI: wrapIndex(ni, tex.width, s.wrap),
    readJ: wrapIndex(nj, tex.height, s.wrap),
    value: sampleNearest(tex, s.pu, s.pv, s.wrap),
  };
  const x = s.pu * tex.width - 0.5;
  const y = s.pv * tex.height - 0.5;
  const allQuarter = taps.every((t) => Math.abs(t.weight - 0.25) < 1e-12);
  const names = ['w_{00}', 'w_{10}', 'w_{01}', 'w_{11}'];
  const forms = ['(1-f_x)(1-f_y)', 'f_x\\,(1-f_y)', '(1-f_x)\\,f_y', 'f_x\\,f_y'];
  return {
    tex,
    pattern: s.pattern,
    texKey: s.image === null ? s.pattern : imageKey(s.image),
    wrap: s.wrap,
    win: windowOf(s.view),
    u: s.pu,
    v: s.pv,
    x,
    y,
    fx: bw.fx,
    fy: bw.fy,
    taps,
    bilinear,
    sum,
    nearest,
    allQuarter,
    texX:
      `\\begin{aligned} x &= u\\cdot W - \\tfrac12 = ${texNum(s.pu)}\\cdot ${tex.width} - \\tfrac12 = ${texNum(x)}, & ` +
      `i_0 &= \\lfloor x \\rfloor = ${texNum(bw.i0)}, & f_x &= x - i_0 = ${texNum(bw.fx)} \\\\ ` +
      `y &= v\\cdot H - \\tfrac12 = ${texNum(s.pv)}\\cdot ${tex.height} - \\tfrac12 = ${texNum(y)}, & ` +
      `j_0 &= \\lfloor y \\rfloor = ${texNum(bw.j0)}, & f_y &= y - j_0 = ${texNum(bw.fy)} \\end{aligned}`,
    texWeights: `\\begin{aligned} ${taps
      .map((t, k) => `${names[k] ?? ''} &= ${forms[k] ?? ''} = ${texNum(t.weight, 4)}`)
      .join(' \\\\ ')} \\end{aligned}`,
    texSum:
      `c = \\sum w\\,t = ${taps.map((t) => `${texNum(t.weight, 4)}\\cdot t_{${t.readI},${t.readJ}}`).join(' + ')} ` +
      `= ${texRgb(sum)}`,
    texNearest:
      `(\\lfloor u\\cdot W \\rfloor, \\lfloor v\\cdot H \\rfloor) = (${texNum(ni)}, ${texNum(nj)})` +
      (ni !== nearest.readI || nj !== nearest.readJ ? ` \\to (${nearest.readI}, ${nearest.readJ})` : '') +
      `,\\quad t = ${texRgb(nearest.value)}`,
    say: [
      msg.t('probeSay', { u: fmt(s.pu, 2), v: fmt(s.pv, 2) }),
      msg.t('nearestSay', {
        i: nearest.readI,
        j: nearest.readJ,
        r: fmt(nearest.value[0] ?? 0, 2),
        g: fmt(nearest.value[1] ?? 0, 2),
        b: fmt(nearest.value[2] ?? 0, 2),
      }),
      msg.t('bilinearSay', {
        taps: taps.map((t) => `(${t.readI}, ${t.readJ})`).join(', '),
        weights: taps.map((t) => fmt(t.weight, 4)).join(', '),
        r: fmt(bilinear[0] ?? 0, 2),
        g: fmt(bilinear[1] ?? 0, 2),
        b: fmt(bilinear[2] ?? 0, 2),
      }),
    ].join(' '),
  };
}

export { rgbText };

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce({ ...values, image: null }),
  reduce,
  toParams: ({ image: _image, ...p }) => p,
  derive,
};
