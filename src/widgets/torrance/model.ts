// The Torrance-Sparrow model widget: roughness, index of refraction, light and probe angles, the factor curves, and derive
// (both spheres rendered, the factors at the probe, the formulas and the labels).
import { bool, defaults, int, num, type ParamValues } from '../../services/params';
import {
  beckmannD,
  degToRad,
  f0FromIor,
  fresnelDielectric,
  geometricAttenuation,
  radToDeg,
  schlickFresnel,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { Framebuffer } from '../../render/framebuffer';
import {
  matchedPhongKs,
  matchedShininess,
  renderMicrofacetSphere,
  sphereToPixel,
} from '../../render/spheres';
import { rgbParam } from '../kit/colourfield';
import { coerceParams, paramsModel, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  m: num(0.2, 0.05, 1, 'roughness', 0.01),
  ior: num(1.5, 1.05, 3, 'ior', 0.01),
  light: int(40, 0, 85, 'lightAngle'),
  probe: int(60, 0, 89, 'probeAngle'),
  il: num(2, 0, 5, 'il', 0.1),
  kd: rgbParam('1e3a8a', 'kd'),
  specOnly: bool(false, 'specOnly'),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  { type: 'set'; p: Partial<Params> } | { type: 'light'; delta: number } | { type: 'reset' };

/** The state is the link's parameters. */
export type State = Params;

export function reduce(p: State, a: Action): State {
  switch (a.type) {
    case 'set':
      return coerceParams(params, { ...p, ...a.p });
    case 'light':
      return { ...p, light: Math.max(0, Math.min(85, Math.round(p.light + a.delta))) };
    case 'reset':
      return defaults(params);
  }
}

/**
 * The factors at a point of the sphere's equator at `probeDeg` from the viewer, lit from `lightDeg` in the same
 * plane (l = (sin θl, 0, cos θl), v = (0, 0, 1), n = (sin θp, 0, cos θp)), through the core's D, F, G.
 */
export function factorsAt(p: Params, probeDeg = p.probe) {
  const l = [Math.sin(degToRad(p.light)), 0, Math.cos(degToRad(p.light))] as const;
  const n = [Math.sin(degToRad(probeDeg)), 0, Math.cos(degToRad(probeDeg))] as const;
  const hx = l[0];
  const hz = l[2] + 1;
  const hl = Math.hypot(hx, hz);
  const h = [hx / hl, 0, hz / hl] as const;
  const nl = n[0] * l[0] + n[2] * l[2];
  const nv = n[2];
  const nh = n[0] * h[0] + n[2] * h[2];
  const vh = h[2];
  const D = beckmannD(nh, p.m);
  const F = fresnelDielectric(vh, p.ior);
  const G = geometricAttenuation(nh, nv, nl, vh);
  const brdf = nl > 0 && nv > 0 ? (D * F * G) / (4 * nl * nv) : 0;
  // Phong with the matched lobe at the same point: ks·max(0, r·v)^ns, r·v = 2(n·l)n_z − l_z.
  const rv = 2 * nl * n[2] - l[2];
  const phong = nl > 0 && rv > 0 ? matchedPhongKs(p.m, p.ior) * rv ** matchedShininess(p.m) : 0;
  return {
    nl,
    nv,
    nh,
    vh,
    D,
    F,
    G,
    brdf,
    ct: Math.PI * brdf * Math.max(0, nl),
    phong,
    alphaDeg: radToDeg(Math.acos(Math.min(1, nh))),
  };
}

export interface Curves {
  deg: Float64Array;
  D: Float64Array;
  Fexact: Float64Array;
  Fschlick: Float64Array;
  /** G over the viewer angle θv for the mirror set-up: l at θv on the other side of n. */
  G: Float64Array;
}

/** The factor curves over 0°…90° in one-degree steps (written into `out`, which is reused). */
export function curves(p: Params, out: Curves): Curves {
  const f0 = f0FromIor(p.ior);
  for (let k = 0; k <= 90; k++) {
    const t = degToRad(k);
    const c = Math.cos(t);
    out.deg[k] = k;
    out.D[k] = beckmannD(c, p.m);
    out.Fexact[k] = fresnelDielectric(c, p.ior);
    out.Fschlick[k] = schlickFresnel(c, f0);
    // G for the current light and a viewer at k degrees on the opposite side, with n the macro normal.
    const lx = Math.sin(degToRad(p.light));
    const lz = Math.cos(degToRad(p.light));
    const vx = -Math.sin(t);
    const vz = c;
    const hx = lx + vx;
    const hz = lz + vz;
    const hl = Math.hypot(hx, hz);
    const nh = hl > 0 ? hz / hl : 1;
    const vh = hl > 0 ? (vx * hx + vz * hz) / hl : 1;
    out.G[k] = vh > 0 ? geometricAttenuation(nh, vz, lz, vh) : 0;
  }
  return out;
}

export function newCurves(): Curves {
  return {
    deg: new Float64Array(91),
    D: new Float64Array(91),
    Fexact: new Float64Array(91),
    Fschlick: new Float64Array(91),
    G: new Float64Array(91),
  };
}

/** The side of each sphere view in pixels, and the visible half-width in sphere radii. */
export const SIZE = 240;
const VIEW = { extent: 1.08 };

export interface View {
  /** Cook-Torrance and the matched Phong sphere (framebuffers reused from one derive to the next). */
  ct: Framebuffer;
  ph: Framebuffer;
  ctLabel: string;
  phLabel: string;
  phCaption: string;
  /** The probe point and the light's tick above the sphere, in framebuffer pixels. */
  probe: [number, number];
  lightX: number;
  curves: Curves;
  plots: {
    D: { label: string; top: number; marker: number };
    F: { label: string; marker: number };
    G: { label: string; marker: number };
  };
  formula: string;
  values: string;
  f0Note: string;
  say: string;
}

const scratch = { ct: new Framebuffer(SIZE, SIZE), ph: new Framebuffer(SIZE, SIZE), curves: newCurves() };

const FORMULA =
  '\\begin{aligned}f_s &= \\frac{D\\,F\\,G}{4\\,(n\\cdot l)(n\\cdot v)},\\quad D = \\frac{e^{-\\tan^2\\alpha/m^2}}{\\pi m^2\\cos^4\\alpha}\\\\ G &= \\min\\Big(1, \\frac{2(n\\cdot h)(n\\cdot v)}{v\\cdot h}, \\frac{2(n\\cdot h)(n\\cdot l)}{v\\cdot h}\\Big)\\end{aligned}';

export function derive(p: State): View {
  const white = { r: 1, g: 1, b: 1 };
  const mat = { kd: p.kd, ks: white, ka: p.kd, ia: 0.08, il: p.il, roughness: p.m, ior: p.ior };
  const light = {
    kind: 'directional' as const,
    x: Math.sin(degToRad(p.light)),
    y: 0,
    z: Math.cos(degToRad(p.light)),
  };
  renderMicrofacetSphere(scratch.ct, VIEW, light, mat, 'cook-torrance', p.specOnly);
  renderMicrofacetSphere(scratch.ph, VIEW, light, mat, 'phong', p.specOnly);
  const data = curves(p, scratch.curves);
  const f = factorsAt(p);
  const ns = matchedShininess(p.m);
  const ks = matchedPhongKs(p.m, p.ior);
  const f0 = f0FromIor(p.ior);
  const phName = msg.t('phong', { ns: fmt(ns, 1), ks: fmt(ks, 3) });
  const labelVars = { light: p.light, m: fmt(p.m, 2), ior: fmt(p.ior, 2) };
  const [px, py] = sphereToPixel(scratch.ct, VIEW, Math.sin(degToRad(p.probe)), 0);
  const [lx] = sphereToPixel(scratch.ct, VIEW, Math.sin(degToRad(p.light)) * 1.06, 0);
  return {
    ct: scratch.ct,
    ph: scratch.ph,
    ctLabel: msg.t('sphereLabel', { model: msg.t('ct'), ...labelVars }),
    phLabel: msg.t('sphereLabel', { model: phName, ...labelVars }),
    phCaption: phName,
    probe: [px, py],
    lightX: lx,
    curves: data,
    plots: {
      D: {
        label: msg.t('plotDLabel', { d0: fmt(data.D[0] ?? 0, 2) }),
        top: data.D[0] ?? 1,
        marker: f.alphaDeg,
      },
      F: { label: msg.t('plotFLabel', { f0: fmt(f0, 3) }), marker: radToDeg(Math.acos(Math.min(1, f.vh))) },
      G: { label: msg.t('plotGLabel'), marker: p.probe },
    },
    formula: FORMULA,
    values: `\\begin{aligned}\\alpha &= ${texNum(f.alphaDeg, 1)}^\\circ,\\ n\\cdot l = ${texNum(f.nl)},\\ n\\cdot v = ${texNum(f.nv)},\\ v\\cdot h = ${texNum(f.vh)}\\\\ D &= ${texNum(f.D)},\\quad F = ${texNum(f.F, 4)},\\quad G = ${texNum(f.G)}\\\\ f_s &= ${texNum(f.brdf, 4)},\\quad \\pi f_s (n\\cdot l) = ${texNum(f.ct, 4)}\\ \\text{vs. Phong}\\ ${texNum(f.phong, 4)}\\end{aligned}`,
    f0Note: msg.t('f0Note', { f0: fmt(f0, 4) }),
    say: msg.t('say', {
      m: fmt(p.m, 2),
      ior: fmt(p.ior, 2),
      light: p.light,
      D: fmt(f.D),
      F: fmt(f.F),
      G: fmt(f.G),
      ct: fmt(f.ct),
      ph: fmt(f.phong),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'light', delta: 5 * d }),
    reset: () => ({ type: 'reset' }),
  },
});
