// The "Matrix composition in 3D" model: the 4×4 operation stack, its strict text form for the link, presets, pure actions
// and derive (the kit's composition model with mat4 and the core's 3D builders).
import { glMatrix, mat4 } from 'gl-matrix';
import {
  applyMat4ToPoint,
  compose3Steps,
  mat4Rows,
  reflect3,
  rotate3,
  scale3,
  shear3,
  translate3,
  type Axis3,
  type Plane3,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { composeModel, type ComposeView, type MatrixKind } from '../kit/compose-model';
import { clampTo, formatNum, inRange, LINK_NUM } from '../kit/opstack-model';
import { msg } from './messages';

/**
 * One elementary transform; angles in degrees (the UI's unit). A shear H_axis tilts the named axis's column:
 * its two numbers are the lecture's n for the other two axes in x, y, z order (Hx: n_y, n_z; Hy: n_x, n_z; Hz: n_x, n_y).
 */
export type Op =
  | { k: 'T'; x: number; y: number; z: number }
  | { k: 'S'; x: number; y: number; z: number }
  | { k: 'R'; axis: Axis3; deg: number }
  | { k: 'M'; plane: Plane3 }
  | { k: 'H'; axis: Axis3; a: number; b: number };

type OpKind = 'T' | 'S' | 'Rx' | 'Ry' | 'Rz' | 'Mxy' | 'Myz' | 'Mxz' | 'Hx' | 'Hy' | 'Hz';
export const OP_KINDS: readonly OpKind[] = [
  'T',
  'S',
  'Rx',
  'Ry',
  'Rz',
  'Mxy',
  'Myz',
  'Mxz',
  'Hx',
  'Hy',
  'Hz',
];

export const MAX_OPS = 10;
/** The allowed ranges (the sliders' ranges and the parser's limits). */
export const LIMITS = {
  T: [-10, 10],
  S: [-5, 5],
  R: [-360, 360],
  H: [-5, 5],
} as const;

/** The two axes whose coordinates a shear H_axis changes, in x, y, z order (the names of its two numbers). */
export function shearTargets(axis: Axis3): [Axis3, Axis3] {
  if (axis === 'x') return ['y', 'z'];
  if (axis === 'y') return ['x', 'z'];
  return ['x', 'y'];
}

export function opMatrix(op: Op): mat4 {
  switch (op.k) {
    case 'T':
      return translate3(op.x, op.y, op.z);
    case 'S':
      return scale3(op.x, op.y, op.z);
    case 'R':
      return rotate3(op.axis, glMatrix.toRadian(op.deg));
    case 'M':
      return reflect3(op.plane);
    case 'H':
      return shear3(op.axis, op.a, op.b);
  }
}

/**
 * The operation a fraction t of the way from the identity (t = 1: opMatrix), for the step animation. A mirror
 * cannot be reached by turning: the F flips through the plane (a scaling by 1 − 2t across it).
 */
export function opAt(op: Op, t: number): mat4 {
  switch (op.k) {
    case 'T':
      return translate3(t * op.x, t * op.y, t * op.z);
    case 'S':
      return scale3(1 + t * (op.x - 1), 1 + t * (op.y - 1), 1 + t * (op.z - 1));
    case 'R':
      return rotate3(op.axis, glMatrix.toRadian(t * op.deg));
    case 'M': {
      const f = 1 - 2 * t;
      return op.plane === 'xy' ? scale3(1, 1, f) : op.plane === 'yz' ? scale3(f, 1, 1) : scale3(1, f, 1);
    }
    case 'H':
      return shear3(op.axis, t * op.a, t * op.b);
  }
}

function kindOf(op: Op): OpKind {
  switch (op.k) {
    case 'T':
    case 'S':
      return op.k;
    case 'R':
      return `R${op.axis}`;
    case 'M':
      return `M${op.plane}`;
    case 'H':
      return `H${op.axis}`;
  }
}

/** A fresh operation of a kind, with values that show something. */
function newOp(kind: OpKind): Op {
  switch (kind) {
    case 'T':
      return { k: 'T', x: 2, y: 0, z: 1 };
    case 'S':
      return { k: 'S', x: 1.5, y: 1, z: 1 };
    case 'Rx':
    case 'Ry':
    case 'Rz':
      return { k: 'R', axis: axisOf(kind[1]), deg: 30 };
    case 'Mxy':
    case 'Myz':
    case 'Mxz':
      return { k: 'M', plane: kind.slice(1) as Plane3 };
    case 'Hx':
    case 'Hy':
    case 'Hz':
      return { k: 'H', axis: axisOf(kind[1]), a: 0.5, b: 0 };
  }
}

function axisOf(c: string | undefined): Axis3 {
  return c === 'y' ? 'y' : c === 'z' ? 'z' : 'x';
}

function formatOp(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${formatNum(op.x)},${formatNum(op.y)},${formatNum(op.z)})`;
    case 'R':
      return `R${op.axis}(${formatNum(op.deg)})`;
    case 'M':
      return `M${op.plane}`;
    case 'H':
      return `H${op.axis}(${formatNum(op.a)},${formatNum(op.b)})`;
  }
}

/** "T(2,0,1);Ry(45);S(1,2,1)": the product M1·M2·M3 written left to right. */
const NUM = LINK_NUM;
const OP_RE = new RegExp(
  `^(?:([TS])\\((${NUM}),(${NUM}),(${NUM})\\)|R([xyz])\\((${NUM})\\)|M(xy|yz|xz)|H([xyz])\\((${NUM}),(${NUM})\\))$`,
);

/** Parses one operation; the whole text must match, numbers must lie in LIMITS. */
function parseOp(text: string): { ok: true; op: Op } | { ok: false; reason: string } {
  const m = OP_RE.exec(text);
  if (m === null)
    return {
      ok: false,
      reason: `"${text.slice(0, 20)}" is no operation (T(x,y,z), S(x,y,z), Rx(deg), Ry, Rz, Mxy, Myz, Mxz, Hx(a,b), Hy, Hz)`,
    };
  const [, ts, a, b, c, raxis, deg, plane, haxis, ha, hb] = m;
  if (ts === 'T' || ts === 'S') {
    const v = [Number(a), Number(b), Number(c)] as const;
    if (!v.every((x) => inRange(x, LIMITS[ts])))
      return { ok: false, reason: `${ts} values must lie in [${LIMITS[ts].join(', ')}]` };
    return { ok: true, op: { k: ts, x: v[0], y: v[1], z: v[2] } };
  }
  if (raxis !== undefined) {
    const d = Number(deg);
    if (!inRange(d, LIMITS.R)) return { ok: false, reason: 'R angles must lie in [-360, 360]' };
    return { ok: true, op: { k: 'R', axis: axisOf(raxis), deg: d } };
  }
  if (plane === 'xy' || plane === 'yz' || plane === 'xz') return { ok: true, op: { k: 'M', plane } };
  if (haxis !== undefined) {
    const x = Number(ha);
    const y = Number(hb);
    if (!inRange(x, LIMITS.H) || !inRange(y, LIMITS.H))
      return { ok: false, reason: 'H values must lie in [-5, 5]' };
    return { ok: true, op: { k: 'H', axis: axisOf(haxis), a: x, b: y } };
  }
  return { ok: false, reason: 'no operation' };
}

export const PRESETS = {
  // Rotation about the vertical line through (1, 0, 1): carry the pivot to the origin, turn, carry it back.
  pivot: 'T(1,0,1);Ry(90);T(-1,0,-1)',
  // Scaling about the F's top corner (1.2, 2, 0.4): that corner stays where it is.
  corner: 'T(1.2,2,0.4);S(1.5,1.5,1.5);T(-1.2,-2,-0.4)',
  // Reflection across the plane x = y: turn the plane onto the xz-plane, mirror there, turn back.
  plane: 'Rz(45);Mxz;Rz(-45)',
  tr: 'T(3,0,0);Rz(90)',
  rt: 'Rz(90);T(3,0,0)',
  // The summary's examples: the translation by (3, 0, −2) and the scaling by 0.5.
  lecT: 'T(3,0,-2)',
  lecS: 'S(0.5,0.5,0.5)',
} as const;

const DEFAULT_STACK = 'T(2,0,1);Ry(45);S(1.5,1,1)';

/** The operation as TeX, e.g. T(2, 0, 1), R_y(45°), M_{xy}, H_x(0.5, 0). */
function opTex(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${texNum(op.x)}, ${texNum(op.y)}, ${texNum(op.z)})`;
    case 'R':
      return `R_${op.axis}(${texNum(op.deg)}^\\circ)`;
    case 'M':
      return `M_{${op.plane}}`;
    case 'H':
      return `H_${op.axis}(${texNum(op.a)}, ${texNum(op.b)})`;
  }
}

/** The operation in words, e.g. "Rotation about the y-axis 45°". */
function opText(op: Op): string {
  const name = msg.t(`k_${kindOf(op)}`);
  switch (op.k) {
    case 'T':
    case 'S':
      return `${name} (${fmt(op.x)}, ${fmt(op.y)}, ${fmt(op.z)})`;
    case 'R':
      return `${name} ${fmt(op.deg)}°`;
    case 'M':
      return name;
    case 'H': {
      const [u, v] = shearTargets(op.axis);
      return `${name} n_${u} = ${fmt(op.a)}, n_${v} = ${fmt(op.b)}`;
    }
  }
}

/** mat4 for the shell: the core's trace and rows, gl-matrix's determinant (of the linear part) and product. */
const MAT4: MatrixKind<mat4> = {
  steps: compose3Steps,
  rows: mat4Rows,
  determinant: (m) => mat4.determinant(m),
  point: (m, x, y) => Array.from(applyMat4ToPoint(m, [x, y, 0])),
  create: () => new Float64Array(16),
  multiply: (out, a, b) => mat4.multiply(out, a, b),
};

const compose = composeModel({
  stack: {
    parseOp,
    formatOp,
    newOp,
    coerceOp,
    maxOps: MAX_OPS,
    presets: PRESETS,
    defaultStack: DEFAULT_STACK,
  },
  matrix: MAT4,
  opMatrix,
  opAt,
  opTex,
  opText,
  t: (k, v) => msg.t(k, v),
  label: (k) => msg.t(k as Parameters<typeof msg.t>[0]),
  kinds: OP_KINDS,
  // The 3D view fits its camera to the steps itself (the fit depends on the user's orbit).
  figure: () => null,
});

/** The stack's strict text form for the link ("" is the empty stack; at most MAX_OPS operations). */
export const { parseStack, formatStack, params, reduce, init, defaultsState, derive, model, shell } = compose;
export type State = ReturnType<typeof defaultsState>;
export type View = ComposeView<Op, mat4, null>;

/** An edited operation brought into range (a slider or a field may not go beyond the link's limits). */
function coerceOp(op: Op): Op {
  switch (op.k) {
    case 'T':
    case 'S': {
      const l = LIMITS[op.k];
      return { k: op.k, x: clampTo(op.x, l), y: clampTo(op.y, l), z: clampTo(op.z, l) };
    }
    case 'R':
      return { k: 'R', axis: op.axis, deg: clampTo(op.deg, LIMITS.R) };
    case 'M':
      return op;
    case 'H':
      return { k: 'H', axis: op.axis, a: clampTo(op.a, LIMITS.H), b: clampTo(op.b, LIMITS.H) };
  }
}

/**
 * The letter F as three boxes [x0, x1] × [y0, y1] × [z0, z1] (the 2D widget's F, 0.4 deep): its front
 * face (z = 0.4) and its reading direction show every rotation and reflection.
 */
export const F_BOXES: ReadonlyArray<readonly [number, number, number, number, number, number]> = [
  [0, 0.4, 0, 2, 0, 0.4],
  [0.4, 0.9, 0.8, 1.2, 0, 0.4],
  [0.4, 1.2, 1.6, 2, 0, 0.4],
];
