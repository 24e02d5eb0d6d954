// The "mip-map pyramid" model: a power-of-two texture, its levels built by the box filter one texel at a time
// (the stepper), the memory the levels cost, and a trilinear lookup at a probe with both bilinear samples.
import {
  buildMipChain,
  resampleTexture,
  sampleBilinear,
  sampleTrilinear,
  texel,
  type Texture,
} from '../../core';
import { imageKey, makePattern, PATTERNS, type Pattern } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { choice, custom, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const SIZES = ['4', '8', '16'] as const;

/** The most construction steps of any size: 8² + 4² + 2² + 1² = 85 for 16. */
const MAX_FRAME = 85;

export const params = {
  pattern: choice(PATTERNS, 'noise', 'pattern'),
  n: choice(SIZES, '4', 'size'),
  // The construction frame: 0 is level 0 alone, k ≥ 1 has k texels of the higher levels built.
  s: custom<number, 'step'>(0, 'step', {
    parse(text) {
      if (!/^\d{1,3}$/.test(text)) return { ok: false, reason: 'not a step number' };
      const v = Number(text);
      return v > MAX_FRAME ? { ok: true, value: MAX_FRAME, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isInteger(v) && v >= 0 ? Math.min(v, MAX_FRAME) : 0),
  }),
  pu: num(0.3, 0, 1, 'pu', 0.01),
  pv: num(0.6, 0, 1, 'pv', 0.01),
  lod: num(0.5, 0, 4, 'lod', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
/** The parameters, and an own image (not in the link) that replaces the pattern while it is set. */
export type State = Params & { image: Texture | null };

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'seek'; to: number }
  | { type: 'probe'; u: number; v: number }
  | { type: 'image'; image: Texture | null };

/** Texels of the levels above 0 for a side n: (n/2)² + (n/4)² + … + 1. */
export function builtTexels(n: number): number {
  let total = 0;
  for (let s = n >> 1; s >= 1; s >>= 1) total += s * s;
  return total;
}

const sizeOf = (s: State): number => Number(s.n);

function coerce(s: State): State {
  const n = params.n.coerce(s.n);
  const side = Number(n);
  return {
    image: s.image,
    pattern: params.pattern.coerce(s.pattern),
    n,
    s: Math.min(params.s.coerce(s.s), builtTexels(side)),
    pu: params.pu.coerce(s.pu),
    pv: params.pv.coerce(s.pv),
    // lod runs over the levels there are: 0 … log2 n.
    lod: Math.min(params.lod.coerce(s.lod), Math.log2(side)),
  };
}

function same(a: State, b: State): boolean {
  return a.image === b.image && (Object.keys(params) as (keyof Params)[]).every((k) => a[k] === b[k]);
}

export function reduce(s: State, a: Action): State {
  const next =
    a.type === 'image'
      ? { ...s, image: a.image }
      : a.type === 'set'
        ? // Choosing a pattern puts the pattern back in place of an own image.
          coerce({ ...s, ...a.values, image: a.values.pattern !== undefined ? null : s.image })
        : a.type === 'seek'
          ? coerce({ ...s, s: Math.max(0, Math.round(a.to)) })
          : coerce({ ...s, pu: Math.round(a.u * 100) / 100, pv: Math.round(a.v * 100) / 100 });
  return same(next, s) ? s : next;
}

/** One texel of a higher level and the four it averages. */
export interface BoxStep {
  level: number;
  i: number;
  j: number;
  /** The 2×2 block of the level below: (2i, 2j), (2i+1, 2j), (2i, 2j+1), (2i+1, 2j+1). */
  sources: Array<{ i: number; j: number; value: number[] }>;
  /** ¼ of the sum of the four, computed here from the sources. */
  value: number[];
}

export interface View {
  chain: Texture[];
  steps: BoxStep[];
  frame: number;
  count: number;
  current: BoxStep | undefined;
  texBox: string;
  texMemory: string;
  memoryRatio: number;
  trilinear: {
    u: number;
    v: number;
    lod: number;
    l0: number;
    l1: number;
    f: number;
    b0: number[];
    b1: number[];
    result: number[];
    core: number[];
  };
  texTrilinear: string;
  say: string;
}

let cache: { key: string; chain: Texture[]; steps: BoxStep[] } | null = null;

/** The chain and its construction steps, level by level, row by row (kept while the texture stays). */
function pyramid(p: Pattern, n: number, image: Texture | null): { chain: Texture[]; steps: BoxStep[] } {
  const key = `${image === null ? p : imageKey(image)}/${n}`;
  if (cache?.key === key) return cache;
  // An own image is box-filtered to n × n first: level 0 stays small enough to follow texel by texel.
  const chain = buildMipChain(image === null ? makePattern(p, n) : resampleTexture(image, n, n));
  const steps: BoxStep[] = [];
  for (let level = 1; level < chain.length; level++) {
    const below = chain[level - 1];
    const here = chain[level];
    if (below === undefined || here === undefined) continue;
    for (let j = 0; j < here.height; j++) {
      for (let i = 0; i < here.width; i++) {
        const sources = [
          [2 * i, 2 * j],
          [2 * i + 1, 2 * j],
          [2 * i, 2 * j + 1],
          [2 * i + 1, 2 * j + 1],
        ].map(([a = 0, b = 0]) => ({ i: a, j: b, value: texel(below, a, b) }));
        const value = [0, 1, 2].map((k) => sources.reduce((acc, src) => acc + (src.value[k] ?? 0), 0) / 4);
        steps.push({ level, i, j, sources, value });
      }
    }
  }
  cache = { key, chain, steps };
  return cache;
}

const texRgb = (c: readonly number[]): string => `(${c.map((x) => texNum(x, 3)).join(',\\,')})`;
const rgb = (c: readonly number[]): string => c.map((x) => fmt(x, 3)).join(', ');

function memoryTex(n: number): { tex: string; ratio: number } {
  const counts: number[] = [];
  for (let s = n; s >= 1; s >>= 1) counts.push(s * s);
  const total = counts.reduce((a, b) => a + b, 0);
  const ratio = total / (n * n);
  return {
    ratio,
    tex:
      `${counts.join(' + ')} = ${total} = ${texNum(ratio, 4)}\\cdot ${n * n}, \\qquad ` +
      `1 + \\tfrac14 + \\tfrac1{16} + \\dots = \\sum_{k\\ge 0} 4^{-k} = \\tfrac43`,
  };
}

export function derive(s: State): View {
  const n = sizeOf(s);
  const { chain, steps } = pyramid(s.pattern, n, s.image);
  const frame = Math.min(s.s, steps.length);
  const current = frame >= 1 ? steps[frame - 1] : undefined;
  const top = chain.length - 1;
  const lod = Math.min(Math.max(0, s.lod), top);
  const l0 = Math.floor(lod);
  const l1 = Math.min(l0 + 1, top);
  const f = lod - l0;
  const t0 = chain[l0] ?? chain[0];
  const t1 = chain[l1] ?? chain[0];
  if (t0 === undefined || t1 === undefined) throw new RangeError('the mip chain is empty');
  const b0 = sampleBilinear(t0, s.pu, s.pv);
  const b1 = sampleBilinear(t1, s.pu, s.pv);
  const result = b0.map((x, k) => (1 - f) * x + f * (b1[k] ?? 0));
  const mem = memoryTex(n);
  const texBox =
    current === undefined
      ? `p^{(L)}_{i,j} = \\tfrac14 \\sum_{k=1}^{4} (r_k, g_k, b_k)`
      : `\\begin{aligned} p^{(${current.level})}_{${current.i},${current.j}} &= \\tfrac14\\big(${current.sources
          .slice(0, 2)
          .map((src) => texRgb(src.value))
          .join(' + ')} \\\\ &\\qquad + ${current.sources
          .slice(2)
          .map((src) => texRgb(src.value))
          .join(' + ')}\\big) \\\\ &= ${texRgb(current.value)} \\end{aligned}`;
  return {
    chain,
    steps,
    frame,
    count: steps.length + 1,
    current,
    texBox,
    texMemory: mem.tex,
    memoryRatio: mem.ratio,
    trilinear: {
      u: s.pu,
      v: s.pv,
      lod,
      l0,
      l1,
      f,
      b0,
      b1,
      result,
      core: sampleTrilinear(chain, s.pu, s.pv, lod),
    },
    texTrilinear:
      `\\begin{aligned} &\\lambda = ${texNum(lod, 2)}:\\ L_0 = \\lfloor\\lambda\\rfloor = ${l0},\\ L_1 = ${l1},\\ f = \\lambda - L_0 = ${texNum(f, 2)} \\\\ ` +
      `&c = (1-f)\\,c_{${l0}} + f\\,c_{${l1}} \\\\ &\\phantom{c} = ${texNum(1 - f, 2)}\\cdot ${texRgb(b0)} + ${texNum(f, 2)}\\cdot ${texRgb(b1)} \\\\ &\\phantom{c} = ${texRgb(result)} \\end{aligned}`,
    say:
      current === undefined
        ? msg.t('saySetup', { n, levels: chain.length, total: steps.length + 1 })
        : msg.t('sayStep', {
            // The stepper counts the frames from 1 and frame 0 is level 0 alone: the same numbers here.
            k: frame + 1,
            total: steps.length + 1,
            level: current.level,
            i: current.i,
            j: current.j,
            below: current.level - 1,
            v: rgb(current.value),
          }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce({ ...values, image: null }),
  reduce,
  toParams: ({ image: _image, ...p }) => p,
  derive,
  presenter: {
    step: (s, d) => ({ type: 'seek', to: s.s + d }),
    reset: () => ({ type: 'seek', to: 0 }),
    start: () => ({ type: 'seek', to: 0 }),
  },
};
