// The "BRDF" model: the light and the viewer in the plane of incidence, a BRDF chosen from the lecture's models,
// its lobe over every outgoing direction, f_s with numbers at the viewer and the reciprocity check.
import { choice, int, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { brdfValue, degToRad, type BrdfKind } from '../../core';
import { cycle, paramsModel, settleParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const KINDS = ['lambert', 'phong', 'mphong', 'torrance'] as const satisfies readonly BrdfKind[];

export const params = {
  kind: choice(KINDS, 'mphong', 'kind'),
  light: int(-40, -89, 89, 'light'),
  viewer: int(40, -89, 89, 'viewer'),
  kd: num(0.5, 0, 1, 'kd', 0.01),
  ks: num(0.5, 0, 1, 'ks', 0.01),
  ns: int(20, 1, 256, 'ns'),
  rough: num(0.3, 0.05, 1, 'rough', 0.01),
  ior: num(1.5, 1.01, 3, 'ior', 0.01),
} as const;
export type Params = ParamValues<typeof params>;
type State = Params;

export type Action =
  | { type: 'set'; key: keyof Params; value: number | string }
  /** A handle (the light's or the viewer's) dragged to (x, y): its angle from the normal. */
  | { type: 'drag'; id: 'light' | 'viewer'; x: number; y: number }
  /** The presenter's step: the next BRDF. */
  | { type: 'cycle'; delta: 1 | -1 };

export function reduce(p: Params, a: Action): Params {
  let next: Params;
  switch (a.type) {
    case 'set':
      next = { ...p, [a.key]: a.value };
      break;
    case 'drag':
      next = { ...p, [a.id]: Math.round((Math.atan2(a.x, Math.max(0, a.y)) * 180) / Math.PI) };
      break;
    case 'cycle':
      next = { ...p, kind: cycle(KINDS, p.kind, a.delta) };
      break;
  }
  return settleParams(params, next, p);
}

type V3 = [number, number, number];
const N: V3 = [0, 1, 0];
/** The unit direction at `deg` from the normal in the plane of incidence (positive to the right). */
export const dirOf = (deg: number): V3 => [Math.sin(degToRad(deg)), Math.cos(degToRad(deg)), 0];

/** The lobe is sampled every LOBE_STEP degrees from −90° to 90°. */
const LOBE_STEP = 2;

export interface View {
  kind: BrdfKind;
  /** f_s(l → v) · cos θ_l (the reflected radiance per unit light intensity) at −90°, −88°, …, 90°. */
  lobe: number[];
  /** The largest lobe value (the plot is scaled to it). */
  peak: number;
  f: number;
  /** f_s(v → l): the light and the viewer swapped. */
  swapped: number;
  reciprocal: boolean;
  out: number;
  texF: string;
  texOut: string;
  say: string;
}

const TEX: Record<BrdfKind, string> = {
  lambert: 'f_s = \\frac{\\rho_d}{\\pi}',
  phong:
    'f_s = \\frac{\\rho_d\\,(\\mathbf n\\cdot\\mathbf l) + k_s\\,(\\mathbf r\\cdot\\mathbf v)^{n_s}}{\\pi\\,(\\mathbf n\\cdot\\mathbf l)}',
  mphong: 'f_s = \\frac{\\rho_d}{\\pi} + k_s\\,\\frac{n_s + 2}{2\\pi}\\,(\\mathbf r\\cdot\\mathbf v)^{n_s}',
  torrance:
    'f_s = \\frac{\\rho_d}{\\pi} + k_s\\,\\frac{D\\,F\\,G}{4\\,(\\mathbf n\\cdot\\mathbf l)(\\mathbf n\\cdot\\mathbf v)}',
};

export function derive(p: Params): View {
  const bp = { kd: p.kd, ks: p.ks, shininess: p.ns, roughness: p.rough, ior: p.ior };
  const l = dirOf(p.light);
  const cosL = Math.cos(degToRad(p.light));
  const lobe: number[] = [];
  let peak = 0;
  for (let deg = -90; deg <= 90; deg += LOBE_STEP) {
    const x = brdfValue(p.kind, N, l, dirOf(deg), bp) * cosL;
    lobe.push(x);
    peak = Math.max(peak, x);
  }
  const v = dirOf(p.viewer);
  const f = brdfValue(p.kind, N, l, v, bp);
  const swapped = brdfValue(p.kind, N, v, l, bp);
  const reciprocal = Math.abs(f - swapped) <= 1e-9 * Math.max(1, f);
  const out = f * cosL;
  const name = msg.t(p.kind);
  return {
    kind: p.kind,
    lobe,
    peak,
    f,
    swapped,
    reciprocal,
    out,
    texF: `\\begin{gathered} ${TEX[p.kind]} \\\\ f_s(\\mathbf l \\to \\mathbf v) = ${texNum(f, 4)}\\ \\mathrm{sr}^{-1} \\qquad f_s(\\mathbf v \\to \\mathbf l) = ${texNum(swapped, 4)}\\ \\mathrm{sr}^{-1} \\end{gathered}`,
    texOut: `\\frac{L_{\\text{out}}}{I} = f_s \\cos\\theta_l = ${texNum(f, 4)} \\cdot \\cos ${texNum(Math.abs(p.light), 0)}^\\circ = ${texNum(out, 4)}`,
    say: msg.t('say', {
      kind: name,
      l: fmt(p.light, 0),
      v: fmt(p.viewer, 0),
      f: fmt(f, 4),
      s: fmt(swapped, 4),
      rec: msg.t(reciprocal ? 'reciprocal' : 'notReciprocal'),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'cycle', delta: d }),
    reset: () => ({ type: 'set', key: 'kind', value: 'lambert' }),
  },
});
