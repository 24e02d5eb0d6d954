// The "light meeting matter" model: the shares of a ray hitting a slab (reflected, scattered, refracted and passed
// on, absorbed), the refraction angle, and the summary's "normalise the vectors first" on a sphere with numbers.
import { int, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { degToRad, diffuseFactor, matterShares, refract } from '../../core';
import { cycle, paramsModel, settleParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  angle: int(35, -85, 85, 'angle'),
  refl: num(0.1, 0, 1, 'refl', 0.01),
  scat: num(0.5, 0, 1, 'scat', 0.01),
  trans: num(0.2, 0, 1, 'trans', 0.01),
  ior: num(1.5, 1, 2.5, 'ior', 0.01),
  radius: num(2, 0.25, 3, 'radius', 0.05),
  dist: num(5, 1.5, 10, 'dist', 0.1),
} as const;
export type Params = ParamValues<typeof params>;
type State = Params;

/** Materials as the lecture would name them: [reflected, scattered, transmitted]; absorbed is the rest. */
export const PRESETS = {
  mirror: [0.9, 0.05, 0],
  chalk: [0.03, 0.85, 0],
  glass: [0.04, 0, 0.92],
  tinted: [0.04, 0, 0.5],
  velvet: [0.01, 0.03, 0],
} as const;
export type Preset = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as [Preset, ...Preset[]];

export type Action =
  | { type: 'set'; key: keyof Params; value: number }
  /** The light's handle dragged to (x, y) in the cross-section: the angle from the normal. */
  | { type: 'light'; x: number; y: number }
  | { type: 'preset'; name: Preset }
  /** The presenter's step: the next (or previous) material. */
  | { type: 'cycle'; delta: 1 | -1 };

/** The preset whose shares the state holds, if any. */
export function presetOf(p: Params): Preset | null {
  for (const name of PRESET_NAMES) {
    const [r, s, t] = PRESETS[name];
    if (r === p.refl && s === p.scat && t === p.trans) return name;
  }
  return null;
}

export function reduce(p: Params, a: Action): Params {
  let next: Params;
  switch (a.type) {
    case 'set':
      next = { ...p, [a.key]: a.value };
      break;
    case 'light':
      next = { ...p, angle: Math.round((Math.atan2(-a.x, a.y) * 180) / Math.PI) };
      break;
    case 'preset': {
      const [refl, scat, trans] = PRESETS[a.name];
      next = { ...p, refl, scat, trans };
      break;
    }
    case 'cycle':
      // From shares that are no preset, → starts at the first preset and ← at the last but one.
      return reduce(p, { type: 'preset', name: cycle(PRESET_NAMES, presetOf(p), a.delta) });
  }
  return settleParams(params, next, p);
}

type V3 = [number, number, number];

/** The direction towards the light for the normalise panel (fixed, up, left and towards the viewer). */
const LIGHT_DIR: V3 = (() => {
  const d: V3 = [-0.45, 0.55, 0.7];
  const l = Math.hypot(...d);
  return [d[0] / l, d[1] / l, d[2] / l];
})();

/** The light's position for a sphere at the origin: `dist` along LIGHT_DIR. */
export const lightPos = (dist: number): V3 => [LIGHT_DIR[0] * dist, LIGHT_DIR[1] * dist, LIGHT_DIR[2] * dist];

export interface View {
  shares: { reflected: number; scattered: number; transmitted: number; absorbed: number };
  /** Incoming direction (towards the surface), in the cross-section's plane (z = 0). */
  incoming: V3;
  reflectedDir: V3;
  /** The refracted direction inside the slab (null never happens entering a denser medium, n ≥ 1). */
  refractedDir: V3 | null;
  thetaT: number;
  texEnergy: string;
  texSnell: string;
  /** The normalise panel: the probe point facing the viewer, its raw and normalised diffuse factors. */
  probe: { n: V3; l: V3; raw: number; cos: number; lenN: number; lenL: number };
  texNormalise: string;
  light: V3;
  say: string;
}

const pct = (x: number): string => `${fmt(x * 100, 0)} %`;
const vec = (v: readonly number[]): string => `(${v.map((x) => fmt(x, 2)).join(', ')})`;

/** Everything the widget shows; shares over 100 % throw the core's RangeError, which becomes the message. */
export function derive(p: Params): View {
  const sum = p.refl + p.scat + p.trans;
  // The core refuses it too; the widget says it in the reader's language.
  if (sum > 1 + 1e-9) throw new RangeError(msg.t('tooMuch', { sum: pct(sum) }));
  const shares = matterShares(p.refl, p.scat, p.trans);
  const th = degToRad(p.angle);
  const incoming: V3 = [Math.sin(th), -Math.cos(th), 0];
  const reflectedDir: V3 = [Math.sin(th), Math.cos(th), 0];
  const t = refract(incoming, [0, 1, 0], 1 / p.ior);
  const refractedDir: V3 | null = t === null ? null : [t[0], t[1], t[2]];
  const thetaT = refractedDir === null ? Number.NaN : (Math.asin(Math.abs(refractedDir[0])) * 180) / Math.PI;
  const sinT = Math.sin(Math.abs(th)) / p.ior;
  const light = lightPos(p.dist);
  // The probe: the sphere's point facing the viewer, p = (0, 0, r); n = p − c unnormalised, l = L − p.
  const n: V3 = [0, 0, p.radius];
  const l: V3 = [light[0], light[1], light[2] - p.radius];
  const raw = diffuseFactor(n, l, false);
  const cos = diffuseFactor(n, l, true);
  const lenN = p.radius;
  const lenL = Math.hypot(...l);
  const { reflected: r, scattered: s, transmitted: tr, absorbed: a } = shares;
  return {
    shares,
    incoming,
    reflectedDir,
    refractedDir,
    thetaT,
    texEnergy: `1 = \\rho_r + \\rho_s + \\tau + \\alpha = ${texNum(r, 2)} + ${texNum(s, 2)} + ${texNum(tr, 2)} + ${texNum(a, 2)}`,
    texSnell: `\\theta_r = \\theta_i = ${texNum(Math.abs(p.angle), 0)}^\\circ \\qquad \\sin\\theta_t = \\frac{n_1}{n_2}\\sin\\theta_i = \\frac{1}{${texNum(p.ior, 2)}} \\sin ${texNum(Math.abs(p.angle), 0)}^\\circ = ${texNum(sinT, 3)} \\;\\Rightarrow\\; \\theta_t = ${texNum(thetaT, 1)}^\\circ`,
    probe: { n, l, raw, cos, lenN, lenL },
    texNormalise: `\\begin{aligned} \\mathbf{n} \\cdot \\mathbf{l} &= ${texNum(raw, 2)} \\quad (|\\mathbf{n}| = ${texNum(lenN, 2)},\\ |\\mathbf{l}| = ${texNum(lenL, 2)}) \\\\ \\frac{\\mathbf{n}}{|\\mathbf{n}|} \\cdot \\frac{\\mathbf{l}}{|\\mathbf{l}|} &= \\frac{${texNum(raw, 2)}}{${texNum(lenN, 2)} \\cdot ${texNum(lenL, 2)}} = ${texNum(cos, 3)} = \\cos\\varphi \\end{aligned}`,
    light,
    say: msg.t('say', {
      angle: p.angle,
      r: pct(r),
      s: pct(s),
      t: pct(tr),
      a: pct(a),
      tt: fmt(thetaT, 1),
      raw: fmt(raw, 2),
      cos: fmt(cos, 3),
      n: vec(n),
      l: vec(l),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    step: (_s, d) => ({ type: 'cycle', delta: d }),
    reset: () => ({ type: 'preset', name: 'mirror' }),
  },
});
