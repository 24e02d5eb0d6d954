// The "Rotations compared" model: Euler angles (with gimbal lock), axis and angle (Rodrigues), and its quaternion;
// reduce and derive for the widget runtime (a zero axis is caught in derive: the Euler half still shows).
import type { mat4 } from 'gl-matrix';
import {
  axisAngle,
  compose3,
  degToRad,
  eulerXYZ,
  gimbalCombined,
  isGimbalLock,
  mat3Rows,
  mat4Rows,
  quatFromAxisAngle,
  quatToMat4,
  rodriguesParts,
  rotate3,
} from '../../core';
import { fmt } from '../../services/i18n';
import { defaults, num, type ParamValues } from '../../services/params';
import { texMatrix, texNum } from '../../services/tex';
import { linkModel } from '../kit/linkmodel';
import { msg } from './messages';

export const params = {
  al: num(30, -180, 180, 'al', 1),
  be: num(20, -90, 90, 'be', 1),
  ga: num(10, -180, 180, 'ga', 1),
  nx: num(1, -1, 1, 'nx', 0.05),
  ny: num(1, -1, 1, 'ny', 0.05),
  nz: num(0, -1, 1, 'nz', 0.05),
  th: num(60, -360, 360, 'th', 1),
} as const;

export type Params = ParamValues<typeof params>;
export type Key = keyof Params;
export interface State {
  p: Params;
}

export type Action =
  { type: 'set'; key: Key; value: number } | { type: 'gimbal'; sign: 1 | -1 } | { type: 'resetEuler' };

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'set': {
      const v = params[a.key].coerce(a.value);
      return v === s.p[a.key] ? s : { p: { ...s.p, [a.key]: v } };
    }
    case 'gimbal':
      return s.p.be === 90 * a.sign ? s : { p: { ...s.p, be: 90 * a.sign } };
    case 'resetEuler':
      return s.p.al === 0 && s.p.be === 0 && s.p.ga === 0 ? s : { p: { ...s.p, al: 0, be: 0, ga: 0 } };
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

export function eulerOf(p: Params): mat4 {
  return eulerXYZ(degToRad(p.al), degToRad(p.be), degToRad(p.ga));
}

/**
 * The three gimbal axes in world coordinates: R = Rx(α)·Ry(β)·Rz(γ) turns about x (outer ring), then about
 * Rx(α)·y (middle ring), then about Rx(α)·Ry(β)·z (inner ring). At β = ±90° the inner axis equals ±x.
 */
export function gimbalAxes(p: Params): Array<[number, number, number]> {
  const rx = rotate3('x', degToRad(p.al));
  const rxy = compose3(rx, rotate3('y', degToRad(p.be)));
  return [
    [1, 0, 0],
    [rx[4] ?? 0, rx[5] ?? 0, rx[6] ?? 0],
    [rxy[8] ?? 0, rxy[9] ?? 0, rxy[10] ?? 0],
  ];
}

/** Gimbal lock at the slider's resolution (β within 0.01° of ±90°), and the one angle that still counts. */
export function gimbalState(p: Params): { locked: boolean; combined: number | null } {
  const tol = Math.sin(degToRad(0.01));
  return {
    locked: isGimbalLock(degToRad(p.be), tol),
    combined: gimbalCombined(p.al, degToRad(p.be), p.ga, tol),
  };
}

/** The axis-and-angle half: Rodrigues' parts, the quaternion and how well the two matrices agree. */
export interface AxisView {
  R: mat4;
  unit: [number, number, number];
  /** (w; x, y, z) as the lecture writes it. */
  q: { w: number; x: number; y: number; z: number };
  texRod: string;
  texQuat: string;
  lecture: string;
  glm: string;
  agree: string;
  say: string;
}

export interface View {
  eulerR: mat4;
  gimbal: Array<[number, number, number]>;
  locked: boolean;
  lockText: string;
  texEuler: string;
  /** Null when the axis is refused (zero length); `axisProblem` says why. */
  axis: AxisView | null;
  axisProblem: unknown;
  say: string;
}

function axisView(p: Params): AxisView {
  const parts = rodriguesParts([p.nx, p.ny, p.nz], degToRad(p.th));
  const [nx = 0, ny = 0, nz = 0] = Array.from(parts.n);
  const R = axisAngle([p.nx, p.ny, p.nz], degToRad(p.th));
  const quat = quatFromAxisAngle([p.nx, p.ny, p.nz], degToRad(p.th));
  const qm = quatToMat4(quat);
  let d = 0;
  for (let i = 0; i < 16; i++) d = Math.max(d, Math.abs((qm[i] ?? 0) - (R[i] ?? 0)));
  const [x = 0, y = 0, z = 0, w = 0] = Array.from(quat);
  const m = (rows: number[][]): string => texMatrix(rows);
  // One matrix per line, so the formula fits a phone's width too.
  const texRod =
    `\\begin{aligned} n &= ${m([[nx], [ny], [nz]])} \\\\ \\cos\\alpha &= ${texNum(parts.cos)},\\ \\sin\\alpha = ${texNum(parts.sin)} \\\\ ` +
    `P &= n\\,n^{\\mathsf T} \\\\ &= ${m(mat3Rows(parts.P))} \\\\ I - P &= ${m(mat3Rows(parts.IminusP))} \\\\ ` +
    `Q &= [n]_\\times \\\\ &= ${m(mat3Rows(parts.Q))} \\\\ R &= P + (I - P)\\cos\\alpha + Q\\sin\\alpha \\\\ &= ${m(mat3Rows(parts.R))} \\end{aligned}`;
  return {
    R,
    unit: [nx, ny, nz],
    q: { w, x, y, z },
    texRod,
    texQuat: `\\begin{aligned} q &= \\left(\\cos\\tfrac{\\alpha}{2},\\ n\\sin\\tfrac{\\alpha}{2}\\right) \\\\ &= (${texNum(w, 4)};\\ ${texNum(x, 4)}, ${texNum(y, 4)}, ${texNum(z, 4)}) \\end{aligned}`,
    lecture: `(${fmt(w, 4)}; ${fmt(x, 4)}, ${fmt(y, 4)}, ${fmt(z, 4)})`,
    glm: `[${fmt(x, 4)}, ${fmt(y, 4)}, ${fmt(z, 4)}, ${fmt(w, 4)}]`,
    agree: msg.t('agree', { d: d < 1e-12 ? '< 10⁻¹²' : d.toExponential(1) }),
    say: msg.t('sayAxis', {
      x: fmt(nx),
      y: fmt(ny),
      z: fmt(nz),
      t: fmt(p.th),
      qw: fmt(w, 4),
      qx: fmt(x, 4),
      qy: fmt(y, 4),
      qz: fmt(z, 4),
    }),
  };
}

export function derive(s: State): View {
  const p = s.p;
  const eulerR = eulerOf(p);
  const g = gimbalState(p);
  const lockText = g.locked
    ? msg.t('locked', { beta: fmt(p.be), combo: p.be > 0 ? 'α + γ' : 'α − γ', value: fmt(g.combined ?? 0) })
    : msg.t('free');
  let axis: AxisView | null = null;
  let axisProblem: unknown = null;
  try {
    axis = axisView(p);
  } catch (problem) {
    // A zero axis: the core refuses it; the Euler half stays, the message says why.
    if (!(problem instanceof RangeError)) throw problem;
    axisProblem = problem;
  }
  const sayEuler = msg.t('sayEuler', { a: fmt(p.al), b: fmt(p.be), c: fmt(p.ga), lock: lockText });
  return {
    eulerR,
    gimbal: gimbalAxes(p),
    locked: g.locked,
    lockText,
    // The product on its own line: the 4×4 matrix would run past the box beside it.
    texEuler: `\\begin{aligned} R &= R_x(${texNum(p.al)}^\\circ)\\,R_y(${texNum(p.be)}^\\circ)\\,R_z(${texNum(p.ga)}^\\circ) \\\\ &= ${texMatrix(mat4Rows(eulerR))} \\end{aligned}`,
    axis,
    axisProblem,
    say: axis === null ? sayEuler : `${sayEuler} ${axis.say}`,
  };
}

export const model = linkModel(params, reduce, derive);
