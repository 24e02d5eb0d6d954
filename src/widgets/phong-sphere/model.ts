// The "three terms on a sphere" model: light type and position, material, pure actions (move, orbit, reset) and
// derive, which renders the four spheres and finds the brightest pixel, the predicted highlight and the sentence.
import { degToRad } from '../../core';
import { fmt } from '../../services/i18n';
import { choice, defaults, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { Framebuffer } from '../../render/framebuffer';
import {
  renderPhongSphere,
  sphereToPixel,
  type PhongMaterial,
  type PhongTerm,
  type SphereLight,
} from '../../render/spheres';
import { rgbParam } from '../kit/colourfield';
import { coerceParams, paramsModel, type WidgetModel } from '../kit/runtime';
import { brightestPixel } from '../kit/spherefigure';
import { msg } from './messages';

/** Half the view's width in sphere radii: the light can sit a little outside the sphere's silhouette. */
export const EXTENT = 1.6;

export const params = {
  kind: choice(['point', 'directional'], 'point', 'lightKind'),
  lx: num(0.9, -EXTENT, EXTENT, 'lightX', 0.01),
  ly: num(0.8, -EXTENT, EXTENT, 'lightY', 0.01),
  lz: num(2, -3, 3, 'lightZ', 0.05),
  ns: int(30, 1, 256, 'ns'),
  ka: rgbParam('b91c1c', 'ka'),
  kd: rgbParam('dc2626', 'kd'),
  ks: rgbParam('ffffff', 'ks'),
  ia: num(0.2, 0, 1, 'ia', 0.05),
  il: num(1, 0, 2, 'il', 0.05),
} as const;

export type Params = ParamValues<typeof params>;

export type Action =
  | { type: 'moveLight'; x: number; y: number }
  | { type: 'nudge'; dx: number; dy: number }
  | { type: 'orbit'; deg: number }
  | { type: 'set'; p: Partial<Params> }
  | { type: 'reset' };

const clamp = (v: number, lo: number, hi: number): number =>
  Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : 0;
const round2 = (v: number): number => Math.round(v * 100) / 100;

export function reduce(p: Params, a: Action): Params {
  switch (a.type) {
    case 'moveLight':
      return { ...p, lx: round2(clamp(a.x, -EXTENT, EXTENT)), ly: round2(clamp(a.y, -EXTENT, EXTENT)) };
    case 'nudge':
      return reduce(p, { type: 'moveLight', x: p.lx + a.dx, y: p.ly + a.dy });
    case 'orbit': {
      // Turns the light about the viewing axis: the highlight travels around the sphere.
      const t = degToRad(a.deg);
      const c = Math.cos(t);
      const s = Math.sin(t);
      return reduce(p, { type: 'moveLight', x: c * p.lx - s * p.ly, y: s * p.lx + c * p.ly });
    }
    case 'set':
      // Brought into the table's ranges: a value from a field is a valid link value.
      return coerceParams(params, { ...p, ...a.p });
    case 'reset':
      return defaults(params);
  }
}

function lightOf(p: Params): SphereLight {
  return { kind: p.kind, x: p.lx, y: p.ly, z: p.lz };
}

export function materialOf(p: Params): PhongMaterial {
  return { ka: p.ka, kd: p.kd, ks: p.ks, shininess: p.ns, ia: p.ia, il: p.il };
}

/**
 * Where a directional light's highlight centre lies: r = v exactly where n is the half vector
 * h = (l + v)/|l + v| with v = (0, 0, 1). Undefined for l = −v.
 */
export function highlightNormal(lx: number, ly: number, lz: number): [number, number, number] | undefined {
  const len = Math.hypot(lx, ly, lz);
  if (!(len > 0)) return undefined;
  const hx = lx / len;
  const hy = ly / len;
  const hz = lz / len + 1;
  const hl = Math.hypot(hx, hy, hz);
  if (!(hl > 1e-9)) return undefined;
  return [hx / hl, hy / hl, hz / hl];
}

/** Each sphere view is SIZE × SIZE pixels. */
export const SIZE = 200;
const VIEW = { extent: EXTENT };
export const TERMS: readonly PhongTerm[] = ['ambient', 'diffuse', 'specular', 'sum'];
// The four pictures, reused from frame to frame (no allocation per drag).
const frames = TERMS.map(() => new Framebuffer(SIZE, SIZE));

/** What the view writes: the four pictures, the light's marker and handle, the highlight facts and the formula. */
export interface View {
  /** Ambient, diffuse, specular, sum (framebuffers owned by the model, valid until the next derive). */
  frames: readonly Framebuffer[];
  labels: string[];
  /** The light's marker in framebuffer pixels (centre of its pixel), drawn faint when behind the sphere. */
  marker: [number, number];
  behind: boolean;
  handleLabel: string;
  /** The brightest pixel of the sum (its centre in pixels), or null when the sum is all dark. */
  bright: [number, number] | null;
  brightText: string;
  /** The predicted highlight n = h as an SVG cross (path), or null for a point light. */
  predicted: string | null;
  predictedText: string;
  kindNote: string;
  tex: string;
  say: string;
}

function formulaTex(p: Params): string {
  const l = `${texNum(p.lx, 2)},\\,${texNum(p.ly, 2)},\\,${texNum(p.lz, 2)}`;
  return p.kind === 'directional'
    ? `l = \\frac{(${l})}{\\lVert\\cdot\\rVert},\\quad L = k_a I_a + k_d I \\max(0, n\\cdot l) + k_s I \\max(0, r\\cdot v)^{${p.ns}}`
    : `l(p) = \\frac{L_{pos} - p}{\\lVert L_{pos} - p\\rVert},\\ L_{pos} = (${l}),\\quad n_s = ${p.ns}`;
}

/** Where a directional light's highlight should be: a small cross at n = h (null for a point light or l = −v). */
function predictedCross(p: Params, fb: Framebuffer): { d: string | null; text: string } {
  const hn = p.kind === 'directional' ? highlightNormal(p.lx, p.ly, p.lz) : undefined;
  if (hn === undefined) return { d: null, text: msg.t('none') };
  const [hx, hy] = sphereToPixel(fb, VIEW, hn[0], hn[1]);
  const cx = hx + 0.5;
  const cy = hy + 0.5;
  return {
    d: `M${cx - 7} ${cy}L${cx + 7} ${cy}M${cx} ${cy - 7}L${cx} ${cy + 7}`,
    text: `h = (${fmt(hn[0], 2)}, ${fmt(hn[1], 2)}, ${fmt(hn[2], 2)})`,
  };
}

/** Renders the four terms and reads off the highlight (RangeError from the renderer for bad input). */
export function derive(p: Params): View {
  const light = lightOf(p);
  const mat = materialOf(p);
  frames.forEach((fb, i) => renderPhongSphere(fb, VIEW, light, mat, TERMS[i] ?? 'sum', 0));
  const sum = frames[3] ?? new Framebuffer(SIZE, SIZE);
  const kind = msg.t(p.kind === 'point' ? 'k_point' : 'k_directional');
  const where = { kind, x: fmt(p.lx, 2), y: fmt(p.ly, 2), z: fmt(p.lz, 2) };
  const [mx, my] = sphereToPixel(sum, VIEW, p.lx, p.ly);
  const b = brightestPixel(sum);
  // The brightest pixel's centre in sphere coordinates (x right, y up, radius 1).
  const s = (2 * EXTENT) / SIZE;
  const bx = (b.col + 0.5 - SIZE / 2) * s;
  const by = (SIZE / 2 - (b.row + 0.5)) * s;
  const pred = predictedCross(p, sum);
  return {
    frames,
    labels: TERMS.map((t) => msg.t('viewLabel', { term: msg.t(t), ...where })),
    marker: [mx + 0.5, my + 0.5],
    behind: p.lz < 0,
    handleLabel: msg.t('lightHandle', where),
    bright: b.col < 0 ? null : [b.col + 0.5, b.row + 0.5],
    brightText:
      b.col < 0
        ? msg.t('none')
        : msg.t('highlightAt', { col: b.col, row: b.row, x: fmt(bx, 2), y: fmt(by, 2) }),
    predicted: pred.d,
    predictedText: pred.text,
    kindNote: msg.t(p.kind) + (p.lz < 0 ? ` ${msg.t('behindNote')}` : ''),
    tex: formulaTex(p),
    say: msg.t('say', { ...where, hx: fmt(bx, 2), hy: fmt(by, 2) }),
  };
}

export const model: WidgetModel<typeof params, Params, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  presenter: {
    // → / ← turn the light about the viewing axis by 30°, Home resets everything.
    step: (_p, d) => ({ type: 'orbit', deg: 30 * d }),
    reset: () => ({ type: 'reset' }),
  },
});
