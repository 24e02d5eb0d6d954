// The "Ray tracer" model: the parameter table, the pure state machine (orbit, zoom, picked pixel, display size, cancel) and derive, which gives the render the workers are asked for and the numbers the panels show.
import { bool, choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { fresnelAmplitudes, reflect, refract, schlick } from '../../core';
import { fmt } from '../../services/i18n';
import { DEFAULT_OPTIONS, type RayNode, type TraceOptions, type V3 } from '../../render/raytracer';
import type { SceneSpec } from '../../render/rtjob';
import type { RenderPlan } from '../kit/rtpool';
import type { WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const TRIS = ['0', '1000', '10000', '100000', '300000'] as const;
/** 'display': the canvas's displayed size × devicePixelRatio; the others show the pixels, for teaching. */
const RES = ['display', '16', '32', '64', '128', '256'] as const;
/** The longest side the display resolution is capped at. */
export const MAX_SIDE = 1024;
/** Samples per pixel accumulated while nothing changes (the first image is sample 1). */
const SAMPLES = 8;

export const params = {
  res: choice(RES, 'display', 'res'),
  tris: choice(TRIS, '1000', 'tris'),
  accel: choice(['brute', 'bvh', 'kd'] as const, 'bvh', 'accel'),
  shadows: bool(true, 'shadows'),
  offset: num(0.0001, 0, 0.01, 'offset', 0.0001),
  reflection: bool(true, 'reflection'),
  kr: num(1, 0, 1, 'kr', 0.05),
  depth: int(4, 0, 8, 'depth'),
  refraction: bool(true, 'refraction'),
  ior: num(1.5, 1, 2.5, 'ior', 0.01),
  fresnel: choice(['off', 'schlick', 'exact'] as const, 'schlick', 'fresnel'),
  light: choice(['point', 'area'] as const, 'point', 'light'),
  lightSize: num(0.8, 0.1, 2, 'lightSize', 0.05),
  lightSamples: int(3, 1, 8, 'lightSamples'),
  spp: choice(['1', '4', '9'] as const, '1', 'spp'),
  // The camera's orbit around the scene's centre (degrees, scene units): dragging the picture moves it.
  yaw: num(0, -180, 180, 'yaw', 1),
  pitch: num(12, -5, 80, 'pitch', 1),
  dist: num(6.6, 2.5, 14, 'dist', 0.1),
  // The pixel whose ray tree is shown (image coordinates, y down; clamped into the image).
  tx: int(100, 0, MAX_SIDE - 1, 'tx'),
  ty: int(130, 0, MAX_SIDE - 1, 'ty'),
} as const;
export type Params = ParamValues<typeof params>;

export interface State extends Params {
  /** The canvas's backing size for res = 'display' (0 until the view has measured it). */
  display: number;
  /** A drag is orbiting the camera: coarse passes only. */
  dragging: boolean;
  /** Counts Cancel presses (and Esc): each one stops the render that runs. */
  cancels: number;
  /** The picked pixel's ray tree from the workers, for the tree key it was asked for (null: none yet). */
  tree: { key: string; nodes: readonly RayNode[] } | null;
}

export type Action =
  | { type: 'set'; key: keyof Params; value: unknown }
  | { type: 'pick'; x: number; y: number }
  | { type: 'orbit'; dyaw: number; dpitch: number }
  | { type: 'zoom'; factor: number }
  | { type: 'drag'; on: boolean }
  | { type: 'display'; px: number }
  | { type: 'cancel' }
  | { type: 'tree'; key: string; nodes: readonly RayNode[] };

/** Image side in pixels: the display's (capped), or the chosen teaching resolution. */
export function sideOf(s: Pick<State, 'res' | 'display'>): number {
  if (s.res !== 'display') return Number(s.res);
  return Math.max(16, Math.min(MAX_SIDE, Math.round(s.display) || 256));
}

const wrapYaw = (y: number): number => ((((y + 180) % 360) + 360) % 360) - 180;

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const spec = params[a.key];
      const value = (spec.coerce as (v: unknown) => unknown)(a.value);
      if (Object.is(value, s[a.key])) return s;
      return { ...s, [a.key]: value };
    }
    case 'pick': {
      const tx = params.tx.coerce(a.x);
      const ty = params.ty.coerce(a.y);
      return tx === s.tx && ty === s.ty ? s : { ...s, tx, ty };
    }
    case 'orbit': {
      if (!Number.isFinite(a.dyaw) || !Number.isFinite(a.dpitch) || (a.dyaw === 0 && a.dpitch === 0))
        return s;
      const yaw = params.yaw.coerce(wrapYaw(s.yaw + a.dyaw));
      const pitch = params.pitch.coerce(s.pitch + a.dpitch);
      return yaw === s.yaw && pitch === s.pitch ? s : { ...s, yaw, pitch };
    }
    case 'zoom': {
      if (!(a.factor > 0) || !Number.isFinite(a.factor)) return s;
      const dist = params.dist.coerce(s.dist * a.factor);
      return dist === s.dist ? s : { ...s, dist };
    }
    case 'drag':
      return a.on === s.dragging ? s : { ...s, dragging: a.on };
    case 'display': {
      const px = Number.isFinite(a.px) ? Math.max(0, Math.min(MAX_SIDE, Math.round(a.px))) : 0;
      return px === s.display ? s : { ...s, display: px };
    }
    case 'cancel':
      return { ...s, cancels: s.cancels + 1 };
    case 'tree':
      return { ...s, tree: { key: a.key, nodes: a.nodes } };
  }
}

export function specOf(p: Params): SceneSpec {
  return {
    preset: 'classic',
    triangles: Number(p.tris),
    areaLight: p.light === 'area',
    lightSize: p.lightSize,
    orbit: { yaw: p.yaw, pitch: p.pitch, dist: p.dist },
  };
}

export function optionsOf(p: Params): TraceOptions {
  return {
    ...DEFAULT_OPTIONS,
    accel: p.accel,
    strategy: 'sah',
    shadows: p.shadows,
    shadowOffset: p.offset,
    lightSamples: p.light === 'area' ? p.lightSamples : 1,
    reflection: p.reflection,
    reflectScale: p.kr,
    refraction: p.refraction,
    ior: p.ior,
    maxDepth: p.depth,
    fresnel: p.fresnel,
    spp: Number(p.spp),
  };
}

/** Snell's law numbers for the glass: critical angle and Schlick's R0 (entering from air). */
function snellNumbers(ior: number): { critical: number; r0: number } {
  return { critical: (Math.asin(1 / ior) * 180) / Math.PI, r0: ((1 - ior) / (1 + ior)) ** 2 };
}

/** What the view does with the workers and shows beside the picture. */
export interface View {
  side: number;
  spec: SceneSpec;
  opts: TraceOptions;
  plan: RenderPlan;
  /** A new value means a new render (the picture changes). */
  renderKey: string;
  /** A new value means another ray tree (the picture or the picked pixel changed). */
  treeKey: string;
  /** The picked pixel, inside the image. */
  tx: number;
  ty: number;
  cancels: number;
  /** Snell's and Schlick's numbers for the glass, one formula per line (so that nothing is cut off). */
  snellTex: string[];
  /** The picked pixel's ray tree with a sentence per ray (null until it has arrived for this picture). */
  tree: { nodes: readonly RayNode[]; texts: string[] } | null;
  /** Reflection and refraction vectors, Snell and the exact Fresnel r_s, r_p at the tree's first such hit. */
  optics: { intro: string; tex: string[]; note: string };
}

/** An object of the scene in the current language ("trifft die Glaskugel", "hits the glass sphere"). */
function objectName(name: string): string {
  const mesh = /^mesh#(\d+)$/.exec(name);
  if (mesh !== null) return msg.t('o_mesh', { i: mesh[1] ?? '' });
  const known = ['mirror', 'glass', 'red', 'floor', 'wall'] as const;
  const k = known.find((x) => x === name);
  return k === undefined ? name : msg.t(`o_${k}`);
}

/** One ray of the tree in words: its kind, what it hits, its weight, its colour, a note. */
export function describeRay(n: RayNode): string {
  const parts: string[] = [msg.t(`k_${n.kind}`)];
  if (n.kind === 'shadow')
    parts.push(n.t === null ? msg.t('lightFree') : msg.t('blocked', { obj: objectName(n.object) }));
  else
    parts.push(n.t === null ? msg.t('missRay') : msg.t('hit', { obj: objectName(n.object), t: fmt(n.t, 3) }));
  if (n.kind !== 'camera') parts.push(msg.t('weight', { w: fmt(n.weight, 3) }));
  parts.push(msg.t('colour', { r: fmt(n.color[0], 3), g: fmt(n.color[1], 3), b: fmt(n.color[2], 3) }));
  if (n.note === 'tir' || n.note === 'maxDepth' || n.note === 'acne') parts.push(msg.t(`n_${n.note}`));
  return parts.join(', ');
}

const t3 = (v: number): string => texNum(v, 3);
const vec = (v: readonly number[]): string => `\\begin{pmatrix}${v.map(t3).join('\\\\')}\\end{pmatrix}`;
const deg = (c: number): number => (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;

/**
 * The first hit of the tree that spawned a reflection or refraction ray: r = d − 2(d·n) n, Snell's
 * sin θ₂ = (n₁/n₂) sin θ₁, t = (n₁/n₂) d + ((n₁/n₂) cos θ₁ − cos θ₂) n, and the exact Fresnel r_s, r_p (core).
 */
export function opticsOf(nodes: readonly RayNode[], x: number, y: number): View['optics'] {
  const hitNode = nodes.find((n) => n.surface !== undefined);
  if (hitNode?.surface === undefined) return { intro: msg.t('opticsNone'), tex: [], note: '' };
  const { normal, n1, n2 } = hitNode.surface;
  const l = Math.hypot(...hitNode.dir);
  const d: V3 = [hitNode.dir[0] / l, hitNode.dir[1] / l, hitNode.dir[2] / l];
  const dn = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
  const cos1 = Math.min(1, -dn);
  const intro = msg.t('opticsAt', {
    x,
    y,
    kind: msg.t(`k_${hitNode.kind}`),
    obj: objectName(hitNode.object),
  });
  const tex = [
    `d = ${vec(d)},\\quad n = ${vec(normal)},\\quad d\\cdot n = ${t3(dn)}`,
    `r = d - 2\\,(d\\cdot n)\\,n = ${vec(reflect(d, normal))}`,
  ];
  if (n1 === n2) return { intro, tex, note: msg.t('opticsMirror') };
  const eta = n1 / n2;
  const sin2 = eta * Math.sqrt(Math.max(0, 1 - cos1 * cos1));
  tex.push(
    `\\theta_1 = \\arccos(-d\\cdot n) = ${texNum(deg(cos1), 1)}^\\circ`,
    `\\sin\\theta_2 = \\tfrac{n_1}{n_2}\\sin\\theta_1 = \\tfrac{${texNum(n1, 2)}}{${texNum(n2, 2)}}\\cdot ${t3(Math.sqrt(Math.max(0, 1 - cos1 * cos1)))} = ${t3(sin2)}`,
  );
  const t = refract(d, normal, eta);
  const amp = fresnelAmplitudes(cos1, n1, n2);
  if (t === null || amp === null) return { intro, tex, note: msg.t('opticsTir') };
  tex.push(
    `\\theta_2 = \\arccos\\sqrt{1 - \\sin^2\\theta_2} = ${texNum(deg(amp.cosT), 1)}^\\circ`,
    `t = \\tfrac{n_1}{n_2}\\,d + \\left(\\tfrac{n_1}{n_2}\\cos\\theta_1 - \\cos\\theta_2\\right) n = ${vec(t)}`,
    `r_s = \\frac{n_1\\cos\\theta_1 - n_2\\cos\\theta_2}{n_1\\cos\\theta_1 + n_2\\cos\\theta_2} = ${t3(amp.rs)}`,
    `r_p = \\frac{n_2\\cos\\theta_1 - n_1\\cos\\theta_2}{n_2\\cos\\theta_1 + n_1\\cos\\theta_2} = ${t3(amp.rp)}`,
    `F = \\tfrac{1}{2}\\left(r_s^2 + r_p^2\\right) = ${texNum((amp.rs ** 2 + amp.rp ** 2) / 2, 4)},\\quad F_{\\text{Schlick}} = ${texNum(schlick(cos1, n1, n2), 4)}`,
  );
  return { intro, tex, note: '' };
}

export function derive(s: State): View {
  const side = sideOf(s);
  const spec = specOf(s);
  const opts = optionsOf(s);
  // While dragging only the coarse pass (1 ray per 8 × 8 block); at rest every pixel, then more samples.
  const plan: RenderPlan = s.dragging ? { steps: [8], samples: 1 } : { steps: [8, 1], samples: SAMPLES };
  const renderKey = JSON.stringify([side, spec, opts, plan]);
  const tx = Math.min(s.tx, side - 1);
  const ty = Math.min(s.ty, side - 1);
  const { critical, r0 } = snellNumbers(s.ior);
  const n = texNum(s.ior, 2);
  const treeKey = JSON.stringify([side, spec, opts, tx, ty]);
  const tree = s.tree !== null && s.tree.key === treeKey ? s.tree.nodes : null;
  return {
    side,
    spec,
    opts,
    plan,
    renderKey,
    treeKey,
    tx,
    ty,
    cancels: s.cancels,
    snellTex: [
      `n_1 \\sin\\theta_1 = n_2 \\sin\\theta_2,\\quad \\theta_c = \\arcsin\\tfrac{1}{${n}} = ${texNum(critical, 1)}^\\circ`,
      `R_0 = \\left(\\tfrac{1-${n}}{1+${n}}\\right)^2 = ${texNum(r0, 4)}`,
      `F_{\\text{Schlick}} = R_0 + (1-R_0)(1-\\cos\\theta)^5`,
    ],
    tree: tree === null ? null : { nodes: tree, texts: tree.map(describeRay) },
    optics: tree === null ? { intro: '', tex: [], note: '' } : opticsOf(tree, tx, ty),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, display: 0, dragging: false, cancels: 0, tree: null }),
  reduce,
  toParams: (s) => {
    const { display, dragging, cancels, tree, ...p } = s;
    void display;
    void dragging;
    void cancels;
    void tree;
    return p;
  },
  derive,
  // Presenter keys turn the camera around the scene; Home goes back to the first view.
  presenter: {
    step: (_s, d) => ({ type: 'orbit', dyaw: 15 * d, dpitch: 0 }),
    reset: (s) => ({
      type: 'orbit',
      dyaw: params.yaw.default - s.yaw,
      dpitch: params.pitch.default - s.pitch,
    }),
  },
};
