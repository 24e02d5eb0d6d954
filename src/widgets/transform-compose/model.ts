// The "Matrix composition in 2D" model: the operation stack, its strict text form for the link, presets, pure actions
// and derive (the kit's composition model with mat3 and the core's 2D builders).
import { glMatrix, mat3 } from 'gl-matrix';
import {
  applyMat3ToPoint,
  compose2Steps,
  mat3Rows,
  reflect2,
  rotate2,
  scale2,
  shear2,
  translate2,
  type ComposeStep,
  type Reading,
} from '../../core';
import { fmt } from '../../services/i18n';
import { texNum } from '../../services/tex';
import { composeModel, type ComposeView, type MatrixKind } from '../kit/compose-model';
import { clampTo, formatNum, inRange, LINK_NUM } from '../kit/opstack-model';
import { F_SHAPE } from '../kit/fshape';
import { msg } from './messages';

/** One elementary transform; angles in degrees (the UI's unit), converted to radians for the core. */
export type Op =
  | { k: 'T'; x: number; y: number }
  | { k: 'S'; x: number; y: number }
  | { k: 'R'; deg: number }
  | { k: 'M'; axis: 'x' | 'y' }
  | { k: 'H'; dir: 'x' | 'y'; n: number };

type OpKind = 'T' | 'S' | 'R' | 'Mx' | 'My' | 'Hx' | 'Hy';
const OP_KINDS: readonly OpKind[] = ['T', 'S', 'R', 'Mx', 'My', 'Hx', 'Hy'];

export const MAX_OPS = 10;
/** The allowed ranges (the sliders' ranges and the parser's limits). */
export const LIMITS = {
  T: [-10, 10],
  S: [-5, 5],
  R: [-360, 360],
  H: [-5, 5],
} as const;

export function opMatrix(op: Op): mat3 {
  switch (op.k) {
    case 'T':
      return translate2(op.x, op.y);
    case 'S':
      return scale2(op.x, op.y);
    case 'R':
      return rotate2(glMatrix.toRadian(op.deg));
    case 'M':
      return reflect2(op.axis);
    case 'H':
      return shear2(op.dir, op.n);
  }
}

/**
 * The operation a fraction t of the way from the identity (t = 1: opMatrix), for the step animation. A mirror
 * cannot be reached by turning: the F flips through its axis (a scaling by 1 − 2t).
 */
export function opAt(op: Op, t: number): mat3 {
  switch (op.k) {
    case 'T':
      return translate2(t * op.x, t * op.y);
    case 'S':
      return scale2(1 + t * (op.x - 1), 1 + t * (op.y - 1));
    case 'R':
      return rotate2(glMatrix.toRadian(t * op.deg));
    case 'M':
      return op.axis === 'x' ? scale2(1, 1 - 2 * t) : scale2(1 - 2 * t, 1);
    case 'H':
      return shear2(op.dir, t * op.n);
  }
}

function kindOf(op: Op): OpKind {
  if (op.k === 'M') return op.axis === 'x' ? 'Mx' : 'My';
  if (op.k === 'H') return op.dir === 'x' ? 'Hx' : 'Hy';
  return op.k;
}

/** A fresh operation of a kind, with values that show something. */
function newOp(kind: OpKind): Op {
  switch (kind) {
    case 'T':
      return { k: 'T', x: 2, y: 1 };
    case 'S':
      return { k: 'S', x: 1.5, y: 1 };
    case 'R':
      return { k: 'R', deg: 30 };
    case 'Mx':
      return { k: 'M', axis: 'x' };
    case 'My':
      return { k: 'M', axis: 'y' };
    case 'Hx':
      return { k: 'H', dir: 'x', n: 0.5 };
    case 'Hy':
      return { k: 'H', dir: 'y', n: 0.5 };
  }
}

function formatOp(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${formatNum(op.x)},${formatNum(op.y)})`;
    case 'R':
      return `R(${formatNum(op.deg)})`;
    case 'M':
      return `M${op.axis}`;
    case 'H':
      return `H${op.dir}(${formatNum(op.n)})`;
  }
}

/** "T(2,1);R(45);S(1,2)": the product M1·M2·M3 written left to right. */
const NUM = LINK_NUM;
const OP_RE = new RegExp(`^(?:([TS])\\((${NUM}),(${NUM})\\)|R\\((${NUM})\\)|M([xy])|H([xy])\\((${NUM})\\))$`);

/** Parses one operation; the whole text must match, numbers must lie in LIMITS. */
function parseOp(text: string): { ok: true; op: Op } | { ok: false; reason: string } {
  const m = OP_RE.exec(text);
  if (m === null)
    return {
      ok: false,
      reason: `"${text.slice(0, 20)}" is no operation (T(x,y), S(x,y), R(deg), Mx, My, Hx(n), Hy(n))`,
    };
  const [, ts, a, b, deg, maxis, hdir, n] = m;
  if (ts === 'T' || ts === 'S') {
    const x = Number(a);
    const y = Number(b);
    if (!inRange(x, LIMITS[ts]) || !inRange(y, LIMITS[ts]))
      return { ok: false, reason: `${ts} values must lie in [${LIMITS[ts].join(', ')}]` };
    return { ok: true, op: { k: ts, x, y } };
  }
  if (deg !== undefined) {
    const d = Number(deg);
    if (!inRange(d, LIMITS.R)) return { ok: false, reason: 'R angles must lie in [-360, 360]' };
    return { ok: true, op: { k: 'R', deg: d } };
  }
  if (maxis === 'x' || maxis === 'y') return { ok: true, op: { k: 'M', axis: maxis } };
  if (hdir === 'x' || hdir === 'y') {
    const v = Number(n);
    if (!inRange(v, LIMITS.H)) return { ok: false, reason: 'H values must lie in [-5, 5]' };
    return { ok: true, op: { k: 'H', dir: hdir, n: v } };
  }
  return { ok: false, reason: 'no operation' };
}

export const PRESETS = {
  pivot: 'T(2,1);R(60);T(-2,-1)',
  corner: 'T(1.2,2);S(1.5,1.5);T(-1.2,-2)',
  line: 'T(0,1);R(30);Mx;R(-30);T(0,-1)',
  tr: 'T(3,0);R(90)',
  rt: 'R(90);T(3,0)',
  // The summary's examples: the translation x++ by 2, the scaling by 2, the shear in x by 0.5.
  lecT: 'T(2,0)',
  lecS: 'S(2,2)',
  lecH: 'Hx(0.5)',
} as const;

const DEFAULT_STACK = 'T(3,1);R(45);S(1.5,1)';

/** The operation as TeX, e.g. T(3, 1) or R(45°). */
function opTex(op: Op): string {
  switch (op.k) {
    case 'T':
    case 'S':
      return `${op.k}(${texNum(op.x)}, ${texNum(op.y)})`;
    case 'R':
      return `R(${texNum(op.deg)}^\\circ)`;
    case 'M':
      return `M_${op.axis}`;
    case 'H':
      return `H_${op.dir}(${texNum(op.n)})`;
  }
}

/** The operation in words, e.g. "Rotation 90°". */
function opText(op: Op): string {
  const name = msg.t(`k_${kindOf(op)}`);
  switch (op.k) {
    case 'T':
    case 'S':
      return `${name} (${fmt(op.x)}, ${fmt(op.y)})`;
    case 'R':
      return `${name} ${fmt(op.deg)}°`;
    case 'M':
      return name;
    case 'H':
      return `${name} n = ${fmt(op.n)}`;
  }
}

/** The world box the scene shows. */
export interface Box {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

const FRAME: ReadonlyArray<readonly [number, number]> = [
  [0, 0],
  [1, 0],
  [0, 1],
];

/**
 * The box that shows every step whole (the F, and in the axes reading the moved frame too): at least a fixed
 * box, so that small moves do not rescale the picture, at most ±60 so that a huge scaling stays readable.
 */
function sceneBox(steps: readonly ComposeStep<mat3>[], read: Reading): Box {
  let xmin = -4,
    xmax = 5,
    ymin = -3,
    ymax = 4;
  const pts = read === 'axes' ? [...F_SHAPE, ...FRAME] : F_SHAPE;
  for (const s of steps) {
    for (const p of pts) {
      const [x = NaN, y = NaN] = applyMat3ToPoint(s.product, [p[0], p[1]]);
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      xmin = Math.min(xmin, x);
      xmax = Math.max(xmax, x);
      ymin = Math.min(ymin, y);
      ymax = Math.max(ymax, y);
    }
  }
  const cap = (v: number): number => Math.max(-60, Math.min(60, v));
  return { xmin: cap(xmin - 0.7), xmax: cap(xmax + 0.7), ymin: cap(ymin - 0.7), ymax: cap(ymax + 0.7) };
}

/** mat3 for the shell: the core's trace and rows, gl-matrix's determinant and product. */
const MAT3: MatrixKind<mat3> = {
  steps: compose2Steps,
  rows: mat3Rows,
  determinant: (m) => mat3.determinant(m),
  point: (m, x, y) => Array.from(applyMat3ToPoint(m, [x, y])),
  create: () => new Float64Array(9),
  multiply: (out, a, b) => mat3.multiply(out, a, b),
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
    // A link opens on the identity, so that → applies the first factor (issue 21.11).
    openAt: 'start',
  },
  matrix: MAT3,
  opMatrix,
  opAt,
  opTex,
  opText,
  t: (k, v) => msg.t(k, v),
  label: (k) => msg.t(k as Parameters<typeof msg.t>[0]),
  kinds: OP_KINDS,
  figure: sceneBox,
});

/** The stack's strict text form for the link ("" is the empty stack; at most MAX_OPS operations). */
export const { parseStack, formatStack, params, reduce, init, defaultsState, derive, model, shell } = compose;
export type State = ReturnType<typeof defaultsState>;
export type View = ComposeView<Op, mat3, Box>;

const clamp = clampTo;

/** An edited operation brought into range (a slider or a field may not go beyond the link's limits). */
function coerceOp(op: Op): Op {
  switch (op.k) {
    case 'T':
    case 'S':
      return { k: op.k, x: clamp(op.x, LIMITS[op.k]), y: clamp(op.y, LIMITS[op.k]) };
    case 'R':
      return { k: 'R', deg: clamp(op.deg, LIMITS.R) };
    case 'M':
      return op;
    case 'H':
      return { k: 'H', dir: op.dir, n: clamp(op.n, LIMITS.H) };
  }
}
