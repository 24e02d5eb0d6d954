// The "two cameras" model: the interocular distance, the convergence (screen) distance, the field of view and
// toe-in against off-axis; derive gives both eyes' cameras and matrices, the window's corners in both images
// with their vertical parallax in pixels, each object's horizontal parallax and the frusta seen from above.
import { mat4 } from 'gl-matrix';
import {
  degToRad,
  screenParallax,
  screenWindow,
  stereoCamera,
  stereoParallaxPx,
  stereoProject,
  type StereoParams,
} from '../../core';
import { VR_OBJECTS } from '../../render/stereo';
import { fmt } from '../../services/i18n';
import { choice, defaults, num, type ParamValues } from '../../services/params';
import { texMatrix } from '../../services/tex';
import { coerceParams, sameParams, type WidgetModel } from '../kit/runtime';
import { msg } from './messages';

const MODES = ['toe-in', 'off-axis'] as const;

export const params = {
  ipd: num(63, 0, 250, 'ipd', 1),
  conv: num(2, 0.5, 8, 'conv', 0.05),
  fov: num(60, 20, 110, 'fov', 1),
  mode: choice(MODES, 'toe-in', 'mode'),
} as const;

export type Params = ParamValues<typeof params>;
export type State = Params;

export type Action =
  | { type: 'set'; values: Partial<Params> }
  /** The right eye's handle in the top view: x is half the IPD (metres). */
  | { type: 'eye'; x: number }
  /** The screen plane's handle: its distance (metres). */
  | { type: 'screen'; d: number }
  | { type: 'reset' };

/** The image both eyes render, the size the pixel numbers refer to. */
const IMAGE_W = 1920;
export const IMAGE_H = 1080;
export const ASPECT = IMAGE_W / IMAGE_H;
const NEAR = 0.1;
const FAR = 50;
/** How far the frusta are drawn in the top view (metres). */
export const TOP_DEPTH = 8;

/** Every value into its range (the table's own coercion). */
const coerce = (s: State): State => coerceParams(params, s);

export function reduce(s: State, a: Action): State {
  let next: State;
  switch (a.type) {
    case 'set':
      next = coerce({ ...s, ...a.values });
      break;
    case 'eye':
      next = coerce({ ...s, ipd: Math.round(2 * a.x * 1000) });
      break;
    case 'screen':
      next = coerce({ ...s, conv: Math.round(a.d * 20) / 20 });
      break;
    case 'reset':
      next = defaults(params);
      break;
  }
  return sameParams(params, next, s) ? s : next;
}

export function stereoParams(s: State): StereoParams {
  return {
    ipd: s.ipd / 1000,
    convergence: s.conv,
    fovY: degToRad(s.fov),
    aspect: ASPECT,
    near: NEAR,
    far: FAR,
    mode: s.mode,
  };
}

export interface EyeView {
  view: mat4;
  projection: mat4;
  /** The eye in the top view (x, depth = −z). */
  at: [number, number];
  /** The frustum's left and right edges in the top view: from the eye to depth TOP_DEPTH. */
  edges: [[number, number], [number, number]];
  /** The shared window's corners in this eye's image, NDC (x, y up); null behind the eye. */
  window: Array<[number, number] | null>;
  texProjection: string;
  texView: string;
}

export interface CornerRow {
  corner: 'bl' | 'br' | 'tr' | 'tl';
  /** Image rows (y up from the centre, pixels of the 1920×1080 image) in the left and right image. */
  yLeft: number;
  yRight: number;
  vertical: number;
}

export interface ObjectRow {
  id: (typeof VR_OBJECTS)[number]['id'];
  distance: number;
  /** x_right − x_left of its centre in pixels of the image, measured by projecting. */
  horizontal: number;
  /** p = IPD·(1 − D_screen/D_object) on the screen plane, in millimetres. */
  formulaMm: number;
  /** The same on the 1920-pixel-wide image. */
  formulaPx: number;
}

export interface View {
  left: EyeView;
  right: EyeView;
  corners: CornerRow[];
  maxVertical: number;
  objects: ObjectRow[];
  /** The window's half-width at the screen distance (metres) and the toe-in angle of each eye (degrees). */
  halfWidth: number;
  toeInDeg: number;
  say: string;
}

const CORNERS = ['bl', 'br', 'tr', 'tl'] as const;

function eyeView(eye: 'left' | 'right', p: StereoParams): EyeView {
  const { view, projection } = stereoCamera(eye, p);
  const pv = mat4.multiply(mat4.create(), projection, view);
  const inv = mat4.invert(mat4.create(), pv);
  if (inv === null) throw new RangeError('the eye’s camera cannot be inverted');
  const ex = eye === 'left' ? -p.ipd / 2 : p.ipd / 2;
  const edge = (ndcX: number): [number, number] => {
    // The near-plane point at NDC (ndcX, 0, −1), then along the ray from the eye to depth TOP_DEPTH.
    const w = inv[3] * ndcX + inv[11] * -1 + inv[15];
    const x = (inv[0] * ndcX + inv[8] * -1 + inv[12]) / w;
    const z = (inv[2] * ndcX + inv[10] * -1 + inv[14]) / w;
    const t = TOP_DEPTH / -z;
    return [ex + (x - ex) * t, TOP_DEPTH];
  };
  const window = screenWindow(p).map((c) => {
    const q = stereoProject(eye, p, c);
    return q === null ? null : ([q.x, q.y] as [number, number]);
  });
  const rows = (m: mat4): number[][] => [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r] ?? 0));
  return {
    view,
    projection,
    at: [ex, 0],
    edges: [edge(-1), edge(1)],
    window,
    texProjection: `P_{\\mathrm{${eye === 'left' ? 'L' : 'R'}}} = ${texMatrix(rows(projection), 3)}`,
    texView: `V_{\\mathrm{${eye === 'left' ? 'L' : 'R'}}} = ${texMatrix(rows(view), 4)}`,
  };
}

export function derive(s: State): View {
  const p = stereoParams(s);
  const left = eyeView('left', p);
  const right = eyeView('right', p);
  const win = screenWindow(p);
  const corners: CornerRow[] = win.map((c, i) => {
    const l = stereoProject('left', p, c);
    const r = stereoProject('right', p, c);
    if (l === null || r === null) throw new RangeError('a corner of the window lies behind an eye');
    const yLeft = (l.y * IMAGE_H) / 2;
    const yRight = (r.y * IMAGE_H) / 2;
    return { corner: CORNERS[i] ?? 'bl', yLeft, yRight, vertical: yLeft - yRight };
  });
  const maxVertical = Math.max(...corners.map((c) => Math.abs(c.vertical)));
  const halfWidth = win[1]?.[0] ?? 1;
  const objects: ObjectRow[] = VR_OBJECTS.map((o) => {
    const d = -o.centre[2];
    const q = stereoParallaxPx(p, o.centre, IMAGE_W, IMAGE_H);
    if (q === null) throw new RangeError('an object lies behind an eye');
    const pm = screenParallax(p.ipd, p.convergence, d);
    return {
      id: o.id,
      distance: d,
      horizontal: q.horizontal,
      formulaMm: pm * 1000,
      formulaPx: (pm / (2 * halfWidth)) * IMAGE_W,
    };
  });
  const toeInDeg = s.mode === 'toe-in' ? (Math.atan(p.ipd / 2 / p.convergence) * 180) / Math.PI : 0;
  const near = objects[0];
  return {
    left,
    right,
    corners,
    maxVertical,
    objects,
    halfWidth,
    toeInDeg,
    say: msg.t(s.mode === 'toe-in' ? 'sayToeIn' : 'sayOffAxis', {
      ipd: fmt(s.ipd, 0),
      d: fmt(s.conv, 2),
      v: fmt(maxVertical, 1),
      p: fmt(near?.horizontal ?? 0, 1),
    }),
  };
}

export const model: WidgetModel<typeof params, State, Action, View> = {
  params,
  init: (values) => coerce(values),
  reduce,
  toParams: (s) => ({ ...s }),
  derive,
  presenter: {
    // → shows off-axis, ← toe-in: the comparison the widget is about.
    step: (_s, d) => ({ type: 'set', values: { mode: d > 0 ? 'off-axis' : 'toe-in' } }),
    reset: () => ({ type: 'reset' }),
  },
};
