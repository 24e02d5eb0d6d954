// The "projections" model: fov, aspect, near, far and a point; both projection matrices and the point's coordinates
// in every space; the pure actions (fields, the dragged point, the presenter's switch) and derive.
import { vec4 } from 'gl-matrix';
import { choice, num, type ParamValues } from '../../services/params';
import { fmt } from '../../services/i18n';
import { texMatrix } from '../../services/tex';
import {
  clipToNdc,
  insideNdc,
  ndcToViewport,
  ortho,
  perspective,
  transformPoint4,
  degToRad,
} from '../../core';
import { paramsModel, settleParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

export const PROJECTIONS = ['perspective', 'orthographic'] as const;
export type Projection = (typeof PROJECTIONS)[number];
/** The scene's centre lies this far in front of the camera; the orthographic box matches the frustum there. */
export const SCENE_DIST = 5;
const SCREEN_W = 640;
const SCREEN_H = 480;

export const params = {
  proj: choice(PROJECTIONS, 'perspective', 'proj'),
  fov: num(50, 5, 170, 'fov', 1),
  aspect: num(1.33, 0.25, 4, 'aspect', 0.01),
  near: num(3.5, 0.1, 20, 'near', 0.1),
  far: num(7.5, 0.2, 50, 'far', 0.1),
  px: num(1, -10, 10, 'px', 0.01),
  py: num(0.5, -10, 10, 'py', 0.01),
  pz: num(-4, -30, 10, 'pz', 0.01),
} as const;

export type Params = ParamValues<typeof params>;

/** The projection matrix of the chosen kind (throws the core's RangeError for near >= far). */
export function projectionMatrix(p: Params, kind: Projection): Float64Array | Float32Array {
  const fovY = degToRad(p.fov);
  if (kind === 'perspective') return perspective(fovY, p.aspect, p.near, p.far) as Float64Array;
  const t = SCENE_DIST * Math.tan(fovY / 2);
  const r = t * p.aspect;
  return ortho(-r, r, -t, t, p.near, p.far) as Float64Array;
}

function rowsOf(m: ArrayLike<number>): number[][] {
  return [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r] ?? 0));
}

interface PointSpaces {
  camera: [number, number, number, number];
  clip: [number, number, number, number];
  /** null when w <= 0 (behind the camera: no divide). */
  ndc: [number, number, number] | null;
  screen: [number, number, number] | null;
  inside: boolean;
}

/** The point (camera space) through clip, NDC and screen for the given projection. */
export function pointSpaces(p: Params, kind: Projection): PointSpaces {
  const P = projectionMatrix(p, kind);
  const c = transformPoint4(P, [p.px, p.py, p.pz]);
  const clip: [number, number, number, number] = [c[0] ?? 0, c[1] ?? 0, c[2] ?? 0, c[3] ?? 0];
  if (!(clip[3] > 0)) return { camera: [p.px, p.py, p.pz, 1], clip, ndc: null, screen: null, inside: false };
  const n = clipToNdc(clip);
  const ndc: [number, number, number] = [n[0] ?? 0, n[1] ?? 0, n[2] ?? 0];
  const s = ndcToViewport(ndc, SCREEN_W, SCREEN_H);
  return {
    camera: [p.px, p.py, p.pz, 1],
    clip,
    ndc,
    screen: [s[0] ?? 0, s[1] ?? 0, s[2] ?? 0],
    inside: insideNdc(ndc),
  };
}

/** The eight corners of the view volume in camera space: near face then far face (bl, br, tr, tl). */
export function volumeCorners(p: Params, kind: Projection): [number, number, number][] {
  const fovY = degToRad(p.fov);
  const out: [number, number, number][] = [];
  for (const d of [p.near, p.far]) {
    const t = kind === 'perspective' ? d * Math.tan(fovY / 2) : SCENE_DIST * Math.tan(fovY / 2);
    const r = t * p.aspect;
    out.push([-r, -t, -d], [r, -t, -d], [r, t, -d], [-r, t, -d]);
  }
  return out;
}

export type V3 = [number, number, number];
/** The world view's eye: the camera sits at (0, 0, SCENE_DIST) looking down −z, so camera z = world z − SCENE_DIST. */
export const EYE: V3 = [0, 0, SCENE_DIST];
export const toWorld = (c: readonly number[]): V3 => [c[0] ?? 0, c[1] ?? 0, (c[2] ?? 0) + SCENE_DIST];

type State = Params;
export type Action =
  | { type: 'set'; key: keyof Params; value: number | string }
  /** The point's handle dragged to a world position. */
  | { type: 'point'; pos: V3 }
  /** The presenter's step: the other projection. */
  | { type: 'toggle' };

export function reduce(p: Params, a: Action): Params {
  let next: Params;
  switch (a.type) {
    case 'set':
      next = { ...p, [a.key]: a.value };
      break;
    case 'point':
      next = { ...p, px: a.pos[0], py: a.pos[1], pz: Math.round((a.pos[2] - SCENE_DIST) * 100) / 100 };
      break;
    case 'toggle':
      next = { ...p, proj: p.proj === 'perspective' ? 'orthographic' : 'perspective' };
      break;
  }
  return settleParams(params, next, p);
}

const clipScratch: vec4 = new Float64Array(4);
const pointScratch: vec4 = new Float64Array(4);

/** Whether world point (x, y, z) lies in the view volume of P: camera z = z − SCENE_DIST, then −w ≤ x, y, z ≤ w. */
export function insideVolume(P: ArrayLike<number>, x: number, y: number, z: number): boolean {
  vec4.set(pointScratch, x, y, z - SCENE_DIST, 1);
  vec4.transformMat4(clipScratch, pointScratch, P as Float32Array);
  const cw = clipScratch[3] ?? 0;
  return (
    cw > 0 &&
    Math.abs(clipScratch[0] ?? 0) <= cw &&
    Math.abs(clipScratch[1] ?? 0) <= cw &&
    Math.abs(clipScratch[2] ?? 0) <= cw
  );
}

const TEX_PERS =
  'P_{\\text{persp}} = \\begin{bmatrix} \\frac{2n}{r-l} & 0 & \\frac{r+l}{r-l} & 0 \\\\ 0 & \\frac{2n}{t-b} & \\frac{t+b}{t-b} & 0 \\\\ 0 & 0 & -\\frac{f+n}{f-n} & -\\frac{2fn}{f-n} \\\\ 0 & 0 & -1 & 0 \\end{bmatrix}';
const TEX_ORTHO =
  'P_{\\text{ortho}} = \\begin{bmatrix} \\frac{2}{r-l} & 0 & 0 & -\\frac{r+l}{r-l} \\\\ 0 & \\frac{2}{t-b} & 0 & -\\frac{t+b}{t-b} \\\\ 0 & 0 & -\\frac{2}{f-n} & -\\frac{f+n}{f-n} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}';

const list = (v: readonly number[] | null): string => (v === null ? '—' : v.map((x) => fmt(x, 3)).join(', '));

export interface Row {
  space: string;
  value: string;
}

export interface View {
  /** The chosen projection's matrix, and both for the two images. */
  P: Float64Array | Float32Array;
  persp: Float64Array | Float32Array;
  orthoM: Float64Array | Float32Array;
  /** The view volume's corners in the world (near face, then far face). */
  corners: V3[];
  /** The point in the world, and whether it is in the volume. */
  pointWorld: V3;
  inside: boolean;
  tex: string;
  rows: Row[];
  status: 'inside' | 'outside' | 'behind';
  statusText: string;
  say: string;
}

export function pointLabel(p: Params): string {
  return msg.t('point', { x: fmt(p.px), y: fmt(p.py), z: fmt(p.pz) });
}

/** Everything the widget shows (the core's RangeError for near ≥ far becomes the message). */
export function derive(p: Params): View {
  const P = projectionMatrix(p, p.proj);
  const pt = pointSpaces(p, p.proj);
  const fovY = degToRad(p.fov);
  const t = p.proj === 'perspective' ? p.near * Math.tan(fovY / 2) : SCENE_DIST * Math.tan(fovY / 2);
  const r = t * p.aspect;
  const status = pt.ndc === null ? 'behind' : pt.inside ? 'inside' : 'outside';
  const statusText = msg.t(status);
  return {
    P,
    persp: projectionMatrix(p, 'perspective'),
    orthoM: projectionMatrix(p, 'orthographic'),
    corners: volumeCorners(p, p.proj).map(toWorld),
    pointWorld: toWorld([p.px, p.py, p.pz]),
    inside: pt.inside,
    tex: `\\begin{gathered} ${p.proj === 'perspective' ? TEX_PERS : TEX_ORTHO} \\\\ l = ${fmt(-r)},\\; r = ${fmt(r)},\\; b = ${fmt(-t)},\\; t = ${fmt(t)},\\; n = ${fmt(p.near)},\\; f = ${fmt(p.far)} \\\\ P = ${texMatrix(rowsOf(P))}\\end{gathered}`,
    rows: [
      { space: msg.t('camera'), value: list(pt.camera) },
      { space: msg.t('clip'), value: list(pt.clip) },
      { space: msg.t('ndc'), value: list(pt.ndc) },
      { space: msg.t('screen', { w: SCREEN_W, h: SCREEN_H }), value: list(pt.screen) },
    ],
    status,
    statusText,
    say: msg.t('say', {
      proj: msg.t(p.proj),
      p: list(pt.camera.slice(0, 3)),
      c: list(pt.clip),
      n: list(pt.ndc),
      s: list(pt.screen),
      status: statusText,
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = paramsModel({
  params,
  reduce,
  derive,
  // Presenter: → and ← switch between the two projections, Home goes back to the perspective one.
  presenter: {
    step: () => ({ type: 'toggle' }),
    reset: () => ({ type: 'set', key: 'proj', value: 'perspective' }),
  },
});
