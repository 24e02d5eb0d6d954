// The "camera" model: eye, target and up as parameters, the lecture's basis u, v, w and the viewing matrix; the
// pure actions (handles, fields, reset) and derive (formulas, facts, the camera's pyramid, the image's camera).
import { defaults, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texMatrix, texNum } from '../../services/tex';
import { lookAt, perspective, degToRad } from '../../core';
import { paramsModel, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const params = {
  ex: num(4, -10, 10, 'ex', 0.01),
  ey: num(2.5, -10, 10, 'ey', 0.01),
  ez: num(5, -10, 10, 'ez', 0.01),
  tx: num(0, -10, 10, 'tx', 0.01),
  ty: num(0, -10, 10, 'ty', 0.01),
  tz: num(0, -10, 10, 'tz', 0.01),
  upx: num(0, -5, 5, 'upx', 0.01),
  upy: num(1, -5, 5, 'upy', 0.01),
  upz: num(0, -5, 5, 'upz', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type V3 = [number, number, number];

export type Action =
  | { type: 'eye'; p: V3 }
  | { type: 'target'; p: V3 }
  /** The tip of the up vector drawn at e + t. */
  | { type: 'upTip'; p: V3 }
  | { type: 'set'; key: keyof Params; value: number }
  | { type: 'reset' };

const clamp = (v: number, lo: number, hi: number): number =>
  Number.isFinite(v) ? Math.max(lo, Math.min(hi, v)) : lo;
const r2 = (v: number): number => Math.round(v * 100) / 100;

export function reduce(p: Params, a: Action): Params {
  const next = step(p, a);
  return sameParams(params, next, p) ? p : next;
}

function step(p: Params, a: Action): Params {
  switch (a.type) {
    case 'eye':
      return {
        ...p,
        ex: clamp(r2(a.p[0]), -10, 10),
        ey: clamp(r2(a.p[1]), -10, 10),
        ez: clamp(r2(a.p[2]), -10, 10),
      };
    case 'target':
      return {
        ...p,
        tx: clamp(r2(a.p[0]), -10, 10),
        ty: clamp(r2(a.p[1]), -10, 10),
        tz: clamp(r2(a.p[2]), -10, 10),
      };
    case 'upTip':
      return {
        ...p,
        upx: clamp(r2(a.p[0] - p.ex), -5, 5),
        upy: clamp(r2(a.p[1] - p.ey), -5, 5),
        upz: clamp(r2(a.p[2] - p.ez), -5, 5),
      };
    case 'set': {
      const spec = params[a.key];
      return { ...p, [a.key]: clamp(a.value, spec.min ?? -10, spec.max ?? 10) };
    }
    case 'reset':
      return defaults(params);
  }
}

export const eyeOf = (p: Params): V3 => [p.ex, p.ey, p.ez];
export const targetOf = (p: Params): V3 => [p.tx, p.ty, p.tz];
export const upOf = (p: Params): V3 => [p.upx, p.upy, p.upz];

interface CameraResult {
  ok: true;
  u: V3;
  v: V3;
  w: V3;
  g: V3;
  /** The viewing matrix as rows (the lecture writes it so). */
  rows: number[][];
  view: Float64Array | Float32Array;
}

/** The lecture's camera, or which degenerate case it is. */
export function camera(p: Params): CameraResult | { ok: false; why: 'eye' | 'up' } {
  const e = eyeOf(p);
  const t = targetOf(p);
  const g: V3 = [t[0] - e[0], t[1] - e[1], t[2] - e[2]];
  if (Math.hypot(...g) === 0) return { ok: false, why: 'eye' };
  try {
    const la = lookAt(e, t, upOf(p));
    const u = [...la.u] as V3;
    const v = [...la.v] as V3;
    const w = [...la.w] as V3;
    const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => la.view[c * 4 + r] ?? 0));
    return { ok: true, u, v, w, g, rows, view: la.view as Float64Array };
  } catch {
    return { ok: false, why: 'up' };
  }
}

/** The image's field of view and aspect (the pyramid drawn at the eye has the same). */
const FOV = degToRad(50);
const ASPECT = 4 / 3;
/** How far the drawn pyramid reaches in front of the eye. */
const PYRAMID = 1.2;

export interface View {
  e: V3;
  t: V3;
  /** The tip of the up vector drawn at the eye, e + t_up. */
  upTip: V3;
  u: V3;
  v: V3;
  w: V3;
  /** The arrows' tips: e + 1.3·u, e + 1.3·v, e + 1.3·w. */
  tips: { u: V3; v: V3; w: V3 };
  /** The camera's viewing pyramid up to distance PYRAMID: the four corners (bl, br, tr, tl). */
  pyramid: V3[];
  /** The image's camera. */
  view: Float64Array | Float32Array;
  projection: ReturnType<typeof perspective>;
  /** The facts panel: ‖g‖ and u, v, w as text. */
  gLength: string;
  uText: string;
  vText: string;
  wText: string;
  texVectors: string;
  texMatrix: string;
  eyeLabel: string;
  targetLabel: string;
  say: string;
}

const vec = (v: readonly number[]): string => v.map((x) => fmt(x, 3)).join(', ');
const texVec = (v: readonly number[]): string =>
  `\\begin{pmatrix}${v.map((x) => texNum(x)).join('\\\\')}\\end{pmatrix}`;
const along = (e: V3, d: V3, s: number): V3 => [e[0] + s * d[0], e[1] + s * d[1], e[2] + s * d[2]];

/** The handles' labels (also shown when there is no camera). */
export function handleLabels(p: Params): { eye: string; target: string } {
  return {
    eye: msg.t('eye', { x: fmt(p.ex), y: fmt(p.ey), z: fmt(p.ez) }),
    target: msg.t('target', { x: fmt(p.tx), y: fmt(p.ty), z: fmt(p.tz) }),
  };
}

/** Everything the widget shows; a RangeError names the degenerate case (eye = target, up zero or parallel to g). */
export function derive(p: Params): View {
  const cam = camera(p);
  if (!cam.ok)
    throw new RangeError(msg.t('degenerate', { why: msg.t(cam.why === 'eye' ? 'degEye' : 'degUp') }));
  const e = eyeOf(p);
  const t = targetOf(p);
  const up = upOf(p);
  const th = Math.tan(FOV / 2) * PYRAMID;
  const tw = th * ASPECT;
  const corner = (sx: number, sy: number): V3 =>
    [0, 1, 2].map(
      (k) => (e[k] ?? 0) - PYRAMID * (cam.w[k] ?? 0) + sx * tw * (cam.u[k] ?? 0) + sy * th * (cam.v[k] ?? 0),
    ) as V3;
  const r = cam.rows;
  const tr = (i: number): number => r[i]?.[3] ?? 0;
  const labels = handleLabels(p);
  return {
    e,
    t,
    upTip: along(e, up, 1),
    u: cam.u,
    v: cam.v,
    w: cam.w,
    tips: { u: along(e, cam.u, 1.3), v: along(e, cam.v, 1.3), w: along(e, cam.w, 1.3) },
    pyramid: [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)],
    view: cam.view,
    projection: perspective(FOV, ASPECT, 0.1, 100),
    gLength: fmt(Math.hypot(...cam.g), 3),
    uText: `(${vec(cam.u)})`,
    vText: `(${vec(cam.v)})`,
    wText: `(${vec(cam.w)})`,
    texVectors: `\\begin{gathered} g = ${texVec(cam.g)},\\quad w = -\\frac{g}{\\lVert g\\rVert} = ${texVec(cam.w)} \\\\ u = \\frac{t\\times w}{\\lVert t\\times w\\rVert} = ${texVec(cam.u)},\\quad v = w\\times u = ${texVec(cam.v)}\\end{gathered}`,
    texMatrix:
      `\\begin{gathered} V = \\begin{bmatrix} u_x & u_y & u_z & -u\\cdot e\\\\ v_x & v_y & v_z & -v\\cdot e\\\\ w_x & w_y & w_z & -w\\cdot e\\\\ 0&0&0&1\\end{bmatrix} \\\\ = ${texMatrix(r)} \\\\ ` +
      `-u\\cdot e = ${texNum(tr(0))},\\; -v\\cdot e = ${texNum(tr(1))},\\; -w\\cdot e = ${texNum(tr(2))}\\end{gathered}`,
    eyeLabel: labels.eye,
    targetLabel: labels.target,
    say: msg.t('say', { e: vec(e), t: vec(t), u: vec(cam.u), v: vec(cam.v), w: vec(cam.w) }),
  };
}

export const model: WidgetModel<typeof params, Params, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  // The camera has no steps (→/← change nothing: the same value again); the presenter's Home puts it back.
  presenter: {
    step: (s) => ({ type: 'set', key: 'ex', value: s.ex }),
    reset: () => ({ type: 'reset' }),
  },
});
