// The "perspective-correct vs affine" model: a screen triangle with a depth and (u, v) per vertex and a point P;
// derive runs the core's barycentric weights and perspectiveCorrectSteps (the lecture's four steps) and the
// affine interpolation beside it; the tilted quad's pictures are rendered by the view from the same state.
import { affineInterpolate, barycentric, perspectiveCorrectSteps, type Texture } from '../../core';
import { PATTERNS } from '../../render/textures';
import { fmt } from '../../services/i18n';
import { choice, custom, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

/** Frames of the stepper: 0 the givens, then the lecture's steps 1 to 4. */
export const FRAMES = 5;

const coord = (def: number, label: string) => num(def, -2, 8, label, 0.1);
const depth = (def: number, label: string) => num(def, 0.1, 20, label, 0.1);
const tc = (def: number, label: string) => num(def, -4, 4, label, 0.1);

export const params = {
  ax: coord(0, 'ax'),
  ay: coord(0, 'ay'),
  za: depth(1, 'za'),
  ua: tc(0, 'ua'),
  va: tc(0, 'va'),
  bx: coord(2, 'bx'),
  by: coord(5, 'by'),
  zb: depth(2, 'zb'),
  ub: tc(0, 'ub'),
  vb: tc(1, 'vb'),
  cx: coord(4, 'cx'),
  cy: coord(1, 'cy'),
  zc: depth(2, 'zc'),
  uc: tc(1, 'uc'),
  vc: tc(0, 'vc'),
  px: coord(2, 'px'),
  py: coord(2, 'py'),
  s: custom<number, 'step'>(0, 'step', {
    parse(text) {
      if (!/^\d$/.test(text)) return { ok: false, reason: 'not a step number (0–4)' };
      const v = Number(text);
      return v >= FRAMES ? { ok: true, value: FRAMES - 1, clamped: true } : { ok: true, value: v };
    },
    format: (v) => String(v),
    equals: (a, b) => a === b,
    coerce: (v) => (Number.isInteger(v) && v >= 0 ? Math.min(v, FRAMES - 1) : 0),
  }),
  tilt: int(65, 0, 80, 'tilt'),
  pattern: choice(PATTERNS, 'checker', 'pattern'),
} as const;

export type Params = ParamValues<typeof params>;
/** The parameters, and an own image (not in the link) for the quad while it is set. */
export type State = Params & { image: Texture | null };
export type VertexId = 'a' | 'b' | 'c' | 'p';

export type Action =
  | { type: 'set'; values: Partial<Params> }
  | { type: 'move'; id: VertexId; x: number; y: number }
  | { type: 'seek'; to: number }
  | { type: 'image'; image: Texture | null }
  /** The lecture's example: A(0,0,1)(0,0), B(2,5,2)(0,1), C(4,1,2)(1,0), P = (2, 2). */
  | { type: 'lecture' };

const KEYS = Object.keys(params) as (keyof Params)[];

function coerce(s: State): State {
  const out = { image: s.image } as Record<string, unknown>;
  for (const k of KEYS) out[k] = (params[k].coerce as (v: unknown) => unknown)(s[k]);
  return out as State;
}

const same = (a: State, b: State): boolean => a.image === b.image && KEYS.every((k) => a[k] === b[k]);
const r1 = (x: number): number => Math.round(x * 10) / 10;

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
    case 'move': {
      const x = r1(a.x);
      const y = r1(a.y);
      const v: Partial<Params> =
        a.id === 'a'
          ? { ax: x, ay: y }
          : a.id === 'b'
            ? { bx: x, by: y }
            : a.id === 'c'
              ? { cx: x, cy: y }
              : { px: x, py: y };
      next = coerce({ ...s, ...v });
      break;
    }
    case 'seek':
      next = coerce({ ...s, s: Math.max(0, Math.round(a.to)) });
      break;
    case 'lecture': {
      const d = model.init(defaultsOf());
      next = { ...d, s: s.s, tilt: s.tilt, pattern: s.pattern, image: s.image };
      break;
    }
  }
  return same(next, s) ? s : next;
}

function defaultsOf(): Params {
  const out = {} as Record<string, unknown>;
  for (const k of KEYS) out[k] = params[k].default;
  return out as Params;
}

/** A number as a short fraction when it is one (denominator up to 64), else a decimal: "1/6", "−1/2", "0.1234". */
export function fracText(v: number, digits = 4): string {
  const f = asFraction(v);
  if (f === null) return fmt(v, digits);
  const [p, q] = f;
  const sign = p < 0 ? '−' : '';
  return q === 1 ? `${sign}${Math.abs(p)}` : `${sign}${Math.abs(p)}/${q}`;
}

/** The same as TeX: \tfrac{1}{6}. */
function fracTex(v: number, digits = 4): string {
  const f = asFraction(v);
  if (f === null) return texNum(v, digits);
  const [p, q] = f;
  if (q === 1) return texNum(p, 0);
  return `${p < 0 ? '-' : ''}\\tfrac{${Math.abs(p)}}{${q}}`;
}

function asFraction(v: number): [number, number] | null {
  if (!Number.isFinite(v)) return null;
  for (let q = 1; q <= 64; q++) {
    const p = Math.round(v * q);
    if (Math.abs(v - p / q) < 1e-9 * Math.max(1, Math.abs(v))) return [p, q];
  }
  return null;
}

export interface Vertex {
  id: 'A' | 'B' | 'C';
  x: number;
  y: number;
  z: number;
  u: number;
  v: number;
  /** Step 1: (u/z, v/z, 1/z). */
  h: number[];
}

export interface View {
  verts: Vertex[];
  p: [number, number];
  bary: [number, number, number];
  inside: boolean;
  sum: number[];
  result: number[];
  affine: number[];
  frame: number;
  /** The TeX of each step (index 0 the givens). */
  tex: string[];
  tilt: number;
  pattern: State['pattern'];
  image: Texture | null;
  say: string;
}

const names = ['A', 'B', 'C'] as const;

export function derive(s: State): View {
  const pts: Array<[number, number]> = [
    [s.ax, s.ay],
    [s.bx, s.by],
    [s.cx, s.cy],
  ];
  const z: [number, number, number] = [s.za, s.zb, s.zc];
  const uv: [number[], number[], number[]] = [
    [s.ua, s.va],
    [s.ub, s.vb],
    [s.uc, s.vc],
  ];
  const [a, b, c] = pts as [[number, number], [number, number], [number, number]];
  const bary = barycentric(a, b, c, [s.px, s.py]);
  const steps = perspectiveCorrectSteps(bary, uv, z);
  const affine = affineInterpolate(bary, uv);
  const verts: Vertex[] = names.map((id, k) => ({
    id,
    x: pts[k]?.[0] ?? 0,
    y: pts[k]?.[1] ?? 0,
    z: z[k] ?? 1,
    u: uv[k]?.[0] ?? 0,
    v: uv[k]?.[1] ?? 0,
    h: steps.homogenised[k] ?? [],
  }));
  const inside = bary.every((w) => w >= -1e-12);
  const vec = (xs: readonly number[]): string => `\\left(${xs.map((x) => fracTex(x)).join(',\\ ')}\\right)`;
  const [s0 = 0, s1 = 0, s2 = 0] = steps.sum;
  const [ru = 0, rv = 0] = steps.result;
  const tex = [
    `\\begin{aligned} ${verts
      .map(
        (v) =>
          `${v.id} &= (${texNum(v.x, 2)},\\ ${texNum(v.y, 2)},\\ ${texNum(v.z, 2)})\\ (u, v) = (${fracTex(v.u)},\\ ${fracTex(v.v)})`,
      )
      .join(' \\\\ ')} \\\\ P &= (${texNum(s.px, 2)},\\ ${texNum(s.py, 2)}) \\end{aligned}`,
    `\\begin{aligned} ${verts
      .map(
        (v) =>
          `${v.id}\\,(${fracTex(v.u)},\\ ${fracTex(v.v)},\\ 1) &\\;\\xrightarrow{\\ \\div\\, z = ${texNum(v.z, 2)}\\ }\\; ${v.id}' = ${vec(v.h)}`,
      )
      .join(' \\\\ ')} \\end{aligned}`,
    `(\\alpha, \\beta, \\gamma) = \\left(\\tfrac{\\triangle PBC}{\\triangle ABC},\\ \\tfrac{\\triangle APC}{\\triangle ABC},\\ \\tfrac{\\triangle ABP}{\\triangle ABC}\\right) = ${vec(bary)}`,
    `\\alpha A' + \\beta B' + \\gamma C' = ${bary.map((w, k) => `${fracTex(w)}\\cdot ${vec(verts[k]?.h ?? [])}`).join(' + ')} = ${vec(steps.sum)}`,
    `(u, v) = \\left(\\frac{${fracTex(s0)}}{${fracTex(s2)}},\\ \\frac{${fracTex(s1)}}{${fracTex(s2)}}\\right) = ${vec(steps.result)}` +
      `\\qquad \\text{${msg.t('affineTex')}}\\ ${vec(affine)}`,
  ];
  const frame = Math.min(s.s, FRAMES - 1);
  const say =
    frame === 0
      ? msg.t('say0', { x: fmt(s.px, 2), y: fmt(s.py, 2) })
      : frame === 1
        ? msg.t('say1', {
            rows: verts.map((v) => `${v.id}′ = (${v.h.map((x) => fracText(x)).join(', ')})`).join('; '),
          })
        : frame === 2
          ? msg.t('say2', { w: bary.map((x) => fracText(x)).join(', ') })
          : frame === 3
            ? msg.t('say3', { s: steps.sum.map((x) => fracText(x)).join(', ') })
            : msg.t('say4', {
                u: fracText(ru),
                v: fracText(rv),
                au: fracText(affine[0] ?? 0),
                av: fracText(affine[1] ?? 0),
              });
  return {
    verts,
    p: [s.px, s.py],
    bary,
    inside,
    sum: steps.sum,
    result: steps.result,
    affine,
    frame,
    tex,
    tilt: s.tilt,
    pattern: s.pattern,
    image: s.image,
    say,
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
