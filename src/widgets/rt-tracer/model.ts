// The "Ray tracer" model: the parameter table, the pure state machine (orbit, zoom, picked pixel, display size, cancel) and derive, which gives the render the workers are asked for and the numbers the panels show.
import { bool, choice, int, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { DEFAULT_OPTIONS, type TraceOptions } from '../../render/raytracer';
import type { SceneSpec } from '../../render/rtjob';
import type { RenderPlan } from '../kit/rtpool';
import type { WidgetModel } from '../kit/runtime';

export const TRIS = ['0', '1000', '10000', '100000', '300000'] as const;
/** 'display': the canvas's displayed size × devicePixelRatio; the others show the pixels, for teaching. */
export const RES = ['display', '16', '32', '64', '128', '256'] as const;
/** The longest side the display resolution is capped at. */
export const MAX_SIDE = 1024;
/** Samples per pixel accumulated while nothing changes (the first image is sample 1). */
export const SAMPLES = 8;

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
}

export type Action =
  | { type: 'set'; key: keyof Params; value: unknown }
  | { type: 'pick'; x: number; y: number }
  | { type: 'orbit'; dyaw: number; dpitch: number }
  | { type: 'zoom'; factor: number }
  | { type: 'drag'; on: boolean }
  | { type: 'display'; px: number }
  | { type: 'cancel' };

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
export function snellNumbers(ior: number): { critical: number; r0: number } {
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
  snellTex: string;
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
  return {
    side,
    spec,
    opts,
    plan,
    renderKey,
    treeKey: JSON.stringify([side, spec, opts, tx, ty]),
    tx,
    ty,
    cancels: s.cancels,
    snellTex: `n_1 \\sin\\theta_1 = n_2 \\sin\\theta_2,\\quad \\theta_c = \\arcsin\\tfrac{1}{${n}} = ${texNum(critical, 1)}^\\circ,\\quad R_0 = \\left(\\tfrac{1-${n}}{1+${n}}\\right)^2 = ${texNum(r0, 4)},\\quad F_{\\text{Schlick}} = R_0 + (1-R_0)(1-\\cos\\theta)^5`,
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => ({ ...values, display: 0, dragging: false, cancels: 0 }),
  reduce,
  toParams: (s) => {
    const { display, dragging, cancels, ...p } = s;
    void display;
    void dragging;
    void cancels;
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
