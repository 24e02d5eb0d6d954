// The "Interpolating rotations" model: two orientations as Euler angles, the fraction t, and the paths that lerp of
// the angles and slerp of the quaternions take between them; reduce and derive for the widget runtime.
import type { mat4, quat } from 'gl-matrix';
import {
  eulerXYZ,
  lerpEuler,
  quatFromMat4,
  slerp,
  slerpEuler,
  type EulerAngles,
  degToRad,
  radToDeg,
} from '../../core';
import { fmt } from '../../services/i18n';
import { defaults, num, type ParamValues } from '../../services/params';
import { texNum } from '../../services/tex';
import { linkModel } from '../kit/linkmodel';
import { msg } from './messages';

export const params = {
  a1: num(0, -180, 180, 'a1', 1),
  b1: num(0, -90, 90, 'b1', 1),
  c1: num(0, -180, 180, 'c1', 1),
  a2: num(-120, -180, 180, 'a2', 1),
  b2: num(60, -90, 90, 'b2', 1),
  c2: num(-150, -180, 180, 'c2', 1),
  t: num(0.5, 0, 1, 't', 0.01),
} as const;

export type Params = ParamValues<typeof params>;
export type Key = keyof Params;
export interface State {
  p: Params;
}
/** A field changed, the two orientations swapped, or the stepper moved to t = to / T_STEPS. */
export type Action =
  { type: 'set'; key: Key; value: number } | { type: 'swap' } | { type: 'seek'; to: number };

/** The stepper walks t in twentieths. */
export const T_STEPS = 20;

/** The stepper's frame for t (t in twentieths). */
function frameOf(t: number): number {
  return Math.round(t * T_STEPS);
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const v = params[a.key].coerce(a.value);
      return v === s.p[a.key] ? s : { p: { ...s.p, [a.key]: v } };
    }
    case 'seek': {
      const k = Number.isFinite(a.to) ? Math.max(0, Math.min(T_STEPS, Math.round(a.to))) : 0;
      const t = k / T_STEPS;
      return t === s.p.t ? s : { p: { ...s.p, t } };
    }
    case 'swap':
      return { p: { ...s.p, a1: s.p.a2, b1: s.p.b2, c1: s.p.c2, a2: s.p.a1, b2: s.p.b1, c2: s.p.c1 } };
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

function startAngles(p: Params): EulerAngles {
  return [degToRad(p.a1), degToRad(p.b1), degToRad(p.c1)];
}
export function endAngles(p: Params): EulerAngles {
  return [degToRad(p.a2), degToRad(p.b2), degToRad(p.c2)];
}

type Method = 'lerp' | 'slerp';

/** The orientation at t by either method. */
export function orientationAt(p: Params, method: Method, t: number): mat4 {
  return method === 'lerp'
    ? lerpEuler(startAngles(p), endAngles(p), t)
    : slerpEuler(startAngles(p), endAngles(p), t).m;
}

/** The rotation angle (radians) from the start orientation to R: from the trace of R_startᵀ·R. */
export function turnedFromStart(p: Params, R: mat4): number {
  const S = eulerXYZ(...startAngles(p));
  let tr = 0;
  // trace(Sᵀ R) = Σ over the 3×3 entries of S ⊙ R.
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) tr += (S[c * 4 + r] ?? 0) * (R[c * 4 + r] ?? 0);
  return Math.acos(Math.max(-1, Math.min(1, (tr - 1) / 2)));
}

/** The path of the tip of the body's x-axis (length `len`) for t from 0 to 1 in n samples, packed xyz. */
export function tipPath(p: Params, method: Method, n = 65, len = 1.7): Float64Array {
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const m = orientationAt(p, method, i / (n - 1));
    out[3 * i] = (m[0] ?? 0) * len;
    out[3 * i + 1] = (m[1] ?? 0) * len;
    out[3 * i + 2] = (m[2] ?? 0) * len;
  }
  return out;
}

/**
 * The two end quaternions (x, y, z, w) with w ≥ 0, their dot product, and the angle θ between them on the 4D
 * sphere (shorter arc): when q_A·q_B < 0, slerp runs to −q_B instead (the same rotation, the shorter arc), and
 * `qbUsed` is that −q_B. The rotation itself turns by 2θ.
 */
function endQuats(p: Params): {
  qa: quat;
  qb: quat;
  dot: number;
  flipped: boolean;
  qbUsed: quat;
  theta: number;
} {
  const qa = quatFromMat4(eulerXYZ(...startAngles(p)));
  const qb = quatFromMat4(eulerXYZ(...endAngles(p)));
  let d = 0;
  for (let i = 0; i < 4; i++) d += (qa[i] ?? 0) * (qb[i] ?? 0);
  const flipped = d < 0;
  const qbUsed = flipped ? Float64Array.from(qb, (v) => -v) : qb;
  return { qa, qb, dot: d, flipped, qbUsed, theta: Math.acos(Math.min(1, Math.abs(d))) };
}

/** What the two pictures and the panels show for one state. */
export interface View {
  lerpR: mat4;
  slerpR: mat4;
  lerpPath: Float64Array;
  slerpPath: Float64Array;
  /** The start and the end orientation, drawn faintly in both pictures. */
  ghosts: mat4[];
  frame: number;
  turnedLerp: string;
  turnedSlerp: string;
  uniform: string;
  /** The slerp's first step: whether q_B is replaced by −q_B (the shorter arc), in words. */
  flip: string;
  flipped: boolean;
  /** The second step: θ on the 4D sphere and the rotation angle 2θ, in words. */
  angles: string;
  texLerp: string;
  texSlerp: string;
  say: string;
}

/** A quaternion (x, y, z, w) in the lecture's order (w; x, y, z). */
function texQuat(v: ArrayLike<number>): string {
  return `(${texNum(v[3] ?? 0)};\\ ${texNum(v[0] ?? 0)}, ${texNum(v[1] ?? 0)}, ${texNum(v[2] ?? 0)})`;
}

/** A quaternion in words, (w; x, y, z). */
function plainQuat(v: ArrayLike<number>): string {
  return `(${fmt(v[3] ?? 0, 3)}; ${fmt(v[0] ?? 0, 3)}, ${fmt(v[1] ?? 0, 3)}, ${fmt(v[2] ?? 0, 3)})`;
}

/**
 * The slerp in the lecture's form, step by step: the ends, the flip to −q_B where q_A·q_B < 0 (so that the printed
 * numbers give the printed q(t)), θ on the 4D sphere beside the rotation angle 2θ, and q(t).
 */
function slerpTex(
  t: number,
  qa: quat,
  qb: quat,
  q: quat,
  flipped: boolean,
  qbUsed: quat,
  theta: number,
): string {
  const th = radToDeg(theta);
  const d =
    (qa[0] ?? 0) * (qb[0] ?? 0) +
    (qa[1] ?? 0) * (qb[1] ?? 0) +
    (qa[2] ?? 0) * (qb[2] ?? 0) +
    (qa[3] ?? 0) * (qb[3] ?? 0);
  const lines = [`q_A &= ${texQuat(qa)},\\ q_B = ${texQuat(qb)}`];
  if (flipped)
    lines.push(
      `q_A\\cdot q_B &= ${texNum(d)} < 0 \\Rightarrow q_B \\leftarrow -q_B = ${texQuat(qbUsed)}\\ \\text{(${msg.t('shorterArc')})}`,
    );
  lines.push(
    `\\theta &= \\arccos|q_A\\cdot q_B| = ${texNum(th, 1)}^\\circ\\ \\text{(${msg.t('angle4d')})},\\quad 2\\theta = ${texNum(2 * th, 1)}^\\circ\\ \\text{(${msg.t('angleTurn')})}`,
    `q(t) &= \\tfrac{\\sin((1-t)\\theta)}{\\sin\\theta}\\,q_A + \\tfrac{\\sin(t\\theta)}{\\sin\\theta}\\,${flipped ? '(-q_B)' : 'q_B'}`,
    `q(${texNum(t, 2)}) &= ${texQuat(q)}`,
  );
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}

export function derive(s: State): View {
  const p = s.p;
  const lerpR = orientationAt(p, 'lerp', p.t);
  const slerpR = orientationAt(p, 'slerp', p.t);
  const total = radToDeg(turnedFromStart(p, eulerXYZ(...endAngles(p))));
  const l = radToDeg(turnedFromStart(p, lerpR));
  const sl = radToDeg(turnedFromStart(p, slerpR));
  const ang = (a: number, b: number): string => texNum(a + (b - a) * p.t, 1);
  const { qa, qb, dot, flipped, qbUsed, theta } = endQuats(p);
  const q = slerp(qa, qb, p.t);
  const th = radToDeg(theta);
  return {
    lerpR,
    slerpR,
    lerpPath: tipPath(p, 'lerp'),
    slerpPath: tipPath(p, 'slerp'),
    ghosts: [eulerXYZ(...startAngles(p)), eulerXYZ(...endAngles(p))],
    frame: frameOf(p.t),
    turnedLerp: msg.t('turned', { deg: fmt(l, 1) }),
    turnedSlerp: msg.t('turned', { deg: fmt(sl, 1) }),
    uniform: msg.t('uniform', { deg: fmt(p.t * total, 1) }),
    flip: flipped
      ? msg.t('flip', { d: fmt(dot, 3), qb: plainQuat(qbUsed) })
      : msg.t('noFlip', { d: fmt(dot, 3) }),
    flipped,
    angles: msg.t('angles', { theta: fmt(th, 1), turn: fmt(2 * th, 1) }),
    texLerp: `(\\alpha,\\beta,\\gamma)(t) = (1-t)\\,(${texNum(p.a1)}, ${texNum(p.b1)}, ${texNum(p.c1)}) + t\\,(${texNum(p.a2)}, ${texNum(p.b2)}, ${texNum(p.c2)}) = (${ang(p.a1, p.a2)}, ${ang(p.b1, p.b2)}, ${ang(p.c1, p.c2)})^\\circ`,
    texSlerp: slerpTex(p.t, qa, qb, q, flipped, qbUsed, theta),
    say: msg.t('say', { t: fmt(p.t, 2), l: fmt(l, 1), s: fmt(sl, 1), total: fmt(total, 1) }),
  };
}

export const model = linkModel<typeof params, Action, View>(params, reduce, derive, {
  step: (s, d) => ({ type: 'seek', to: frameOf(s.p.t) + d }),
  reset: () => ({ type: 'seek', to: 0 }),
  start: () => ({ type: 'seek', to: 0 }),
});
