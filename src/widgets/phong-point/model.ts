// The "Phong at one point" model: the parameter table (angles in degrees, colours, n_s, intensities), pure actions,
// and derive: the core's terms, the diagram's arrows, the viewer plot, the TeX with live numbers and the sentence.
import { defaults, int, num, type ParamValues } from '../../services/params';
import { degToRad, phongTerms, type PhongTerms, radToDeg, type RGB } from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { rgbParam } from '../kit/colourfield';
import { coerceParams, paramsModel, type WidgetModel } from '../kit/runtime';
import { points } from '../kit/svg';
import { msg } from './messages';

export const params = {
  // Angles from the normal in the diagram's plane, positive towards the right; beyond ±90° is behind the surface.
  light: int(40, -180, 180, 'lightAngle'),
  viewer: int(-25, -180, 180, 'viewerAngle'),
  ka: rgbParam('3366cc', 'ka'),
  kd: rgbParam('3b82f6', 'kd'),
  ks: rgbParam('ffffff', 'ks'),
  ns: int(20, 1, 256, 'ns'),
  ia: num(0.25, 0, 1, 'ia', 0.05),
  il: num(1, 0, 2, 'il', 0.05),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'light'; deg: number }
  | { type: 'viewer'; deg: number }
  | { type: 'set'; p: Partial<Params> }
  | { type: 'reset' };

/** An angle in degrees wrapped into [−180, 180] and rounded to a whole degree. */
export function wrapDeg(d: number): number {
  if (!Number.isFinite(d)) return 0;
  let a = Math.round(d) % 360;
  if (a > 180) a -= 360;
  if (a < -180) a += 360;
  return a;
}

/** The next state, brought into the table's ranges (a value from a drag or a field is a valid link value). */
export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'light':
      return coerceParams(params, { ...p, light: wrapDeg(a.deg) });
    case 'viewer':
      return coerceParams(params, { ...p, viewer: wrapDeg(a.deg) });
    case 'set':
      return coerceParams(params, { ...p, ...a.p });
    case 'reset':
      return defaults(params);
  }
}

/** The unit vector in the diagram's plane at `deg` from the normal (0, 1, 0), as a 3D vector with z = 0. */
function dirFromAngle(deg: number): [number, number, number] {
  const t = degToRad(deg);
  return [Math.sin(t), Math.cos(t), 0];
}

/** The diagram's angle (degrees from the normal, positive to the right) of a direction (x, y). */
export function angleOf(x: number, y: number): number {
  return radToDeg(Math.atan2(x, y));
}

const GREY = (v: number): { r: number; g: number; b: number } => ({ r: v, g: v, b: v });

/** The core's Phong terms for the widget's setup: the normal is (0, 1, 0). */
export function terms(p: Params, viewerDeg = p.viewer): PhongTerms {
  return phongTerms({
    normal: [0, 1, 0],
    toLight: dirFromAngle(p.light),
    toViewer: dirFromAngle(viewerDeg),
    ka: p.ka,
    kd: p.kd,
    ks: p.ks,
    shininess: p.ns,
    ambient: GREY(p.ia),
    light: GREY(p.il),
  });
}

// Diagram geometry (SVG user units): the surface point at (OX, OY), arrows of length R.
export const DIAGRAM = { W: 400, H: 250, OX: 200, OY: 170, R: 130 } as const;
// The viewer plot: factors over the viewer angle −90° … 90°.
export const PLOT = { W: 400, H: 150 } as const;
export const plotX = (deg: number): number => 40 + ((deg + 90) / 180) * (PLOT.W - 60);
export const plotY = (v: number): number => PLOT.H - 25 - v * (PLOT.H - 45);

const texRgb = (c: RGB): string => `(${texNum(c.r, 2)},\\,${texNum(c.g, 2)},\\,${texNum(c.b, 2)})`;
export const textRgb = (c: RGB): string => `(${fmt(c.r, 2)}, ${fmt(c.g, 2)}, ${fmt(c.b, 2)})`;

/** What the view writes: the core's terms, the arrows, the handles, the plot, the TeX and the sentence. */
export interface View {
  t: PhongTerms;
  /** Unit directions in the diagram's plane (x right, y up). */
  l: [number, number];
  v: [number, number];
  /** The handles' places as fractions of the diagram (0 … 1, y down) and their labels. */
  lightAt: [number, number];
  viewerAt: [number, number];
  lightLabel: string;
  viewerLabel: string;
  /** Light behind the surface: r is drawn faint, diffuse and specular are 0. */
  behind: boolean;
  texDots: string;
  texAmbient: string;
  texDiffuse: string;
  texSpecular: string;
  texSum: string;
  /** Ambient, diffuse, specular, sum. */
  swatches: [RGB, RGB, RGB, RGB];
  swatchLabel: string;
  /** The plot's polylines (SVG points) and the viewer's line (x; hidden when the viewer is past ±90°). */
  plotDiffuse: string;
  plotSpecular: string;
  nowX: number;
  nowShown: boolean;
  say: string;
}

const plotXs = new Float64Array(181);
const plotD = new Float64Array(181);
const plotS = new Float64Array(181);

/** The plot's curves: diffuse is flat in the viewer angle, specular peaks at v = r. */
function plotCurves(p: Params, t: PhongTerms): { d: string; s: string } {
  for (let k = 0; k <= 180; k++) {
    const deg = k - 90;
    const d = t.r[0] * Math.sin(degToRad(deg)) + t.r[1] * Math.cos(degToRad(deg));
    plotXs[k] = plotX(deg);
    plotD[k] = plotY(t.diffuseFactor);
    plotS[k] = plotY(t.nDotL > 0 && d > 0 ? d ** p.ns : 0);
  }
  return { d: points(plotXs, plotD), s: points(plotXs, plotS) };
}

/** The four formulas with the live numbers; the clamping shown where it bites. */
function formulas(
  p: Params,
  t: PhongTerms,
): Pick<View, 'texDots' | 'texAmbient' | 'texDiffuse' | 'texSpecular' | 'texSum'> {
  const nl = t.nDotL;
  const rv = t.rDotV;
  const clampTex = (x: number, what: string): string =>
    x < 0
      ? `\\underbrace{\\max(0,\\,${what})}_{${texNum(x)}\\,<\\,0\\ \\Rightarrow\\ 0}`
      : `\\max(0,\\,${what})`;
  return {
    texDots: `\\begin{aligned}n\\cdot l &= \\cos(${p.light}^\\circ) = ${texNum(nl)}\\\\ r &= 2(n\\cdot l)\\,n - l = (${texNum(t.r[0])},\\,${texNum(t.r[1])})\\\\ r\\cdot v &= ${texNum(rv)}\\end{aligned}`,
    texAmbient: `L_a = k_a\\cdot I_a = ${texRgb(p.ka)}\\cdot ${texNum(p.ia, 2)} = ${texRgb(t.ambient)}`,
    texDiffuse: `\\begin{aligned}L_d &= k_d\\cdot I\\cdot ${clampTex(nl, 'n\\cdot l')}\\\\ &= ${texRgb(p.kd)}\\cdot ${texNum(p.il, 2)}\\cdot ${texNum(t.diffuseFactor)} = ${texRgb(t.diffuse)}\\end{aligned}`,
    texSpecular:
      nl <= 0
        ? `L_s = 0 \\quad (n\\cdot l = ${texNum(nl)} \\le 0:\\ \\text{${msg.t('behind')}})`
        : `\\begin{aligned}L_s &= k_s\\cdot I\\cdot ${clampTex(rv, 'r\\cdot v')}^{${p.ns}}\\\\ &= ${texRgb(p.ks)}\\cdot ${texNum(p.il, 2)}\\cdot ${texNum(t.specularFactor, 4)} = ${texRgb(t.specular)}\\end{aligned}`,
    texSum: `L = L_a + L_d + L_s = ${texRgb(t.color)}`,
  };
}

export function derive(p: Params): View {
  const t = terms(p);
  const [lx, ly] = dirFromAngle(p.light);
  const [vx, vy] = dirFromAngle(p.viewer);
  const { W, H, OX, OY, R } = DIAGRAM;
  const curves = plotCurves(p, t);
  const swatches: View['swatches'] = [t.ambient, t.diffuse, t.specular, t.color];
  return {
    t,
    l: [lx, ly],
    v: [vx, vy],
    lightAt: [(OX + lx * R) / W, (OY - ly * R) / H],
    viewerAt: [(OX + vx * R) / W, (OY - vy * R) / H],
    lightLabel: msg.t('lightHandle', { deg: p.light }),
    viewerLabel: msg.t('viewerHandle', { deg: p.viewer }),
    behind: t.nDotL <= 0,
    ...formulas(p, t),
    swatches,
    swatchLabel: `${msg.t('terms')}: ${swatches.map(textRgb).join(', ')}`,
    plotDiffuse: curves.d,
    plotSpecular: curves.s,
    nowX: plotX(Math.max(-90, Math.min(90, p.viewer))),
    nowShown: Math.abs(p.viewer) <= 90,
    say:
      msg.t('say', {
        l: p.light,
        v: p.viewer,
        nl: fmt(t.nDotL),
        rv: fmt(t.rDotV),
        a: textRgb(t.ambient),
        d: textRgb(t.diffuse),
        s: textRgb(t.specular),
        sum: textRgb(t.color),
      }) + (t.nDotL <= 0 ? msg.t('sayClamped') : ''),
  };
}

export const model: WidgetModel<typeof params, Params, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    // → / ← turn the viewer by 10°, Home resets everything.
    step: (p, d) => ({ type: 'viewer', deg: p.viewer + 10 * d }),
    reset: () => ({ type: 'reset' }),
  },
});
