// The "Matrix composition in 2D" model: the operation stack, its strict text form for the link, presets and pure actions.
import type { mat3 } from 'gl-matrix';
import { reflect2, rotate2, scale2, shear2, translate2 } from '../../core';
import type { ParamValues } from '../../services/params';
import {
  clampTo,
  formatNum,
  inRange,
  LINK_NUM,
  stackModel,
  type StackModelAction,
} from '../kit/opstack-model';

/** One elementary transform; angles in degrees (the UI's unit), converted to radians for the core. */
export type Op =
  | { k: 'T'; x: number; y: number }
  | { k: 'S'; x: number; y: number }
  | { k: 'R'; deg: number }
  | { k: 'M'; axis: 'x' | 'y' }
  | { k: 'H'; dir: 'x' | 'y'; n: number };

export type OpKind = 'T' | 'S' | 'R' | 'Mx' | 'My' | 'Hx' | 'Hy';
export const OP_KINDS: readonly OpKind[] = ['T', 'S', 'R', 'Mx', 'My', 'Hx', 'Hy'];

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
      return rotate2((op.deg * Math.PI) / 180);
    case 'M':
      return reflect2(op.axis);
    case 'H':
      return shear2(op.dir, op.n);
  }
}

export function kindOf(op: Op): OpKind {
  if (op.k === 'M') return op.axis === 'x' ? 'Mx' : 'My';
  if (op.k === 'H') return op.dir === 'x' ? 'Hx' : 'Hy';
  return op.k;
}

/** A fresh operation of a kind, with values that show something. */
export function newOp(kind: OpKind): Op {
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

export { formatNum };

export function formatOp(op: Op): string {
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
export function parseOp(text: string): { ok: true; op: Op } | { ok: false; reason: string } {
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
} as const;
export type PresetName = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

const DEFAULT_STACK = 'T(3,1);R(45);S(1.5,1)';

const model = stackModel({
  parseOp,
  formatOp,
  newOp,
  coerceOp,
  maxOps: MAX_OPS,
  presets: PRESETS,
  defaultStack: DEFAULT_STACK,
});

/** The stack's strict text form for the link ("" is the empty stack; at most MAX_OPS operations). */
export const { parseStack, formatStack, params, reduce, defaultsState } = model;
export type Params = ParamValues<typeof params>;
export type State = ReturnType<typeof defaultsState>;
export type Action = StackModelAction<Op, OpKind, PresetName>;

const clamp = clampTo;

/** An edited operation brought into range (a slider or a field may not go beyond the link's limits). */
export function coerceOp(op: Op): Op {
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
