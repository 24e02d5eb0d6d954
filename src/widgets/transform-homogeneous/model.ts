// The "Homogeneous coordinates" model: the 3×3 matrix's entries, the point, and which map is shown (affine or
// (x², y²)); the lecture's numeric examples as presets; reduce and derive (the curves and formulas) for the runtime.
import { vec2, type mat3 } from 'gl-matrix';
import { affineThrough, mat3Rows, squareMap } from '../../core';
import { fmt } from '../../services/i18n';
import { bool, choice, defaults, num, type ParamValues } from '../../services/params';
import { texMatrix, texNum } from '../../services/tex';
import { F_SHAPE } from '../kit/fshape';
import { linkModel } from '../kit/linkmodel';
import { msg } from './messages';

export const params = {
  a11: num(1, -3, 3, 'a11', 0.1),
  a12: num(0.5, -3, 3, 'a12', 0.1),
  t1: num(2, -5, 5, 't1', 0.1),
  a21: num(0, -3, 3, 'a21', 0.1),
  a22: num(1, -3, 3, 'a22', 0.1),
  t2: num(1, -5, 5, 't2', 0.1),
  px: num(1.5, -4, 4, 'px', 0.1),
  py: num(1, -4, 4, 'py', 0.1),
  map: choice(['affine', 'square'], 'affine', 'map'),
  linear: bool(true, 'linear'),
} as const;

export type Params = ParamValues<typeof params>;
export interface State {
  p: Params;
}

type MatrixKey = 'a11' | 'a12' | 't1' | 'a21' | 'a22' | 't2';
/** The editable entries, row by row as the lecture prints the matrix (the last row is always 0 0 1). */
export const MATRIX_KEYS: readonly MatrixKey[] = ['a11', 'a12', 't1', 'a21', 'a22', 't2'];

/** The summary's numeric examples (translation x++ by 2, scaling by 2 and by 0.5, shear in x by 0.5), row by row. */
export const PRESETS = {
  translate: [1, 0, 2, 0, 1, 0],
  scale2: [2, 0, 0, 0, 2, 0],
  scaleHalf: [0.5, 0, 0, 0, 0.5, 0],
  shearX: [1, 0.5, 0, 0, 1, 0],
} as const satisfies Record<string, readonly number[]>;
export type PresetName = keyof typeof PRESETS;
export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

export type Action =
  | { type: 'matrix'; values: readonly number[] }
  | { type: 'point'; x: number; y: number }
  | { type: 'map'; map: 'affine' | 'square' }
  | { type: 'linear'; on: boolean }
  | { type: 'preset'; name: PresetName };

type NumKey = MatrixKey | 'px' | 'py';

function fit(key: NumKey, v: number): number {
  return params[key].coerce(v);
}

/** Points snap to a tenth, as the sliders step. */
function snap(v: number): number {
  return Math.round(v * 10) / 10;
}

/** The state with the matrix entries set (clamped), or the same state when nothing changes. */
function withMatrix(s: State, values: readonly number[], extra: Partial<Params> = {}): State {
  const next = { ...s.p, ...extra };
  MATRIX_KEYS.forEach((k, i) => {
    const v = values[i];
    if (v !== undefined) next[k] = fit(k, v);
  });
  const same = (Object.keys(next) as Array<keyof Params>).every((k) => next[k] === s.p[k]);
  return same ? s : { p: next };
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'matrix':
      return withMatrix(s, a.values);
    case 'preset':
      return Object.hasOwn(PRESETS, a.name) ? withMatrix(s, PRESETS[a.name], { map: 'affine' }) : s;
    case 'point': {
      const px = fit('px', snap(a.x));
      const py = fit('py', snap(a.y));
      return px === s.p.px && py === s.p.py ? s : { p: { ...s.p, px, py } };
    }
    case 'map':
      return a.map === s.p.map ? s : { p: { ...s.p, map: a.map } };
    case 'linear':
      return a.on === s.p.linear ? s : { p: { ...s.p, linear: a.on } };
  }
}

export function defaultsState(): State {
  return { p: defaults(params) };
}

/** The matrix M = [A t; 0 0 1] of the parameters (column-major, gl-matrix storage). */
export function matrixOf(p: Params): mat3 {
  return Float64Array.from([p.a11, p.a21, 0, p.a12, p.a22, 0, p.t1, p.t2, 1]);
}

/** The map the widget shows, as a function of the point. */
export function mapOf(p: Params): (x: number, y: number) => [number, number] {
  if (p.map === 'square') return (x, y) => squareMap([x, y]);
  const m = matrixOf(p);
  // Float64 scratch: gl-matrix's own create() is Float32, which would show 3.9999998 for 4.
  const q = new Float64Array(2);
  return (x, y) => {
    vec2.transformMat3(q, vec2.set(q, x, y), m);
    return [q[0] ?? 0, q[1] ?? 0];
  };
}

/**
 * The only affine map that agrees with the shown map at (0,0), (1,0), (0,1). For an affine map it is the
 * map itself; for (x², y²) it is the identity, which is wrong almost everywhere else.
 */
export function candidateOf(p: Params): mat3 {
  const f = mapOf(p);
  return affineThrough(f(0, 0), f(1, 0), f(0, 1));
}

/** True when the matrix is one of the presets (the shear's watch-out is emphasised when it is shown). */
function presetOf(p: Params): PresetName | null {
  const vals = MATRIX_KEYS.map((k) => p[k]);
  return PRESET_NAMES.find((n) => PRESETS[n].every((v, i) => v === vals[i])) ?? null;
}

/** A polyline in world coordinates. */
export interface Curve {
  xs: Float64Array;
  ys: Float64Array;
  /** The image of an axis (drawn thicker). */
  axis: boolean;
}

/** The grid spans −GRID … GRID; each grid line or diagonal is sampled at CURVE points. */
const GRID = 3;
const CURVE = 49;
/** The F's outline subdivided, so that a curved map bends its edges too. */
const SUB = 12;

/** The image under f of the segment a → b, sampled at n points. */
function segment(
  f: (x: number, y: number) => [number, number],
  ax: number,
  ay: number,
  bx: number,
  by: number,
  n: number,
  axis = false,
): Curve {
  const xs = new Float64Array(n);
  const ys = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    const t = k / (n - 1);
    const [x, y] = f(ax + (bx - ax) * t, ay + (by - ay) * t);
    xs[k] = x;
    ys[k] = y;
  }
  return { xs, ys, axis };
}

/** The mapped grid: the lines x = g and y = g for g in −GRID … GRID. */
export function gridCurves(f: (x: number, y: number) => [number, number]): Curve[] {
  const out: Curve[] = [];
  for (let g = -GRID; g <= GRID; g++) {
    out.push(segment(f, g, -GRID, g, GRID, CURVE, g === 0));
    out.push(segment(f, -GRID, g, GRID, g, CURVE, g === 0));
  }
  return out;
}

/**
 * Diagonal lines y = x + c and y = −x + c (c = −2, 2) across the grid, mapped: an affine map keeps them straight,
 * (x², y²) bends them, while it keeps the axis-parallel lines straight (x = g goes to x = g²).
 */
export function diagonalCurves(f: (x: number, y: number) => [number, number]): Curve[] {
  const out: Curve[] = [];
  for (const c of [-2, 2]) {
    // y = x + c and y = −x + c, clipped to the grid square.
    const lo = Math.max(-GRID, -GRID - c);
    const hi = Math.min(GRID, GRID - c);
    out.push(segment(f, lo, lo + c, hi, hi + c, CURVE));
    out.push(segment(f, -lo, lo + c, -hi, hi + c, CURVE));
  }
  return out;
}

/** The F's outline under f. */
function outlineF(f: (x: number, y: number) => [number, number]): Curve {
  const n = F_SHAPE.length;
  const xs = new Float64Array(n * SUB);
  const ys = new Float64Array(n * SUB);
  for (let i = 0; i < n; i++) {
    const a = F_SHAPE[i] ?? [0, 0];
    const b = F_SHAPE[(i + 1) % n] ?? [0, 0];
    for (let k = 0; k < SUB; k++) {
      const [x, y] = f(a[0] + ((b[0] - a[0]) * k) / SUB, a[1] + ((b[1] - a[1]) * k) / SUB);
      xs[i * SUB + k] = x;
      ys[i * SUB + k] = y;
    }
  }
  return { xs, ys, axis: false };
}

export interface Box {
  xmin: number;
  xmax: number;
  ymin: number;
  ymax: number;
}

/** The world box: a fixed one grown to hold p, f(p), the origin and the F's image, capped at ±30. */
function worldBox(p: Params): Box {
  const f = mapOf(p);
  const box = { xmin: -4, xmax: 6, ymin: -3.5, ymax: 5 };
  const pts: Array<[number, number]> = [[p.px, p.py], f(p.px, p.py), [0, 0]];
  for (const [x, y] of [
    [0, 0],
    [1.2, 0],
    [0, 2],
    [1.2, 2],
  ] as const)
    pts.push([x, y], f(x, y));
  for (const [x, y] of pts) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    box.xmin = Math.min(box.xmin, x - 0.5);
    box.xmax = Math.max(box.xmax, x + 0.5);
    box.ymin = Math.min(box.ymin, y - 0.5);
    box.ymax = Math.max(box.ymax, y + 0.5);
  }
  const cap = (v: number): number => Math.max(-30, Math.min(30, v));
  return { xmin: cap(box.xmin), xmax: cap(box.xmax), ymin: cap(box.ymin), ymax: cap(box.ymax) };
}

/** Everything the view shows for one state. */
export interface View {
  p: Params;
  affine: boolean;
  box: Box;
  grid: Curve[];
  /** The diagonals before (straight) and after the map. */
  diagonalsBefore: Curve[];
  diagonals: Curve[];
  fBefore: Curve;
  fAfter: Curve;
  /** The F under A alone (affine, "show A alone" on), else null. */
  fLinear: Curve | null;
  origin: [number, number];
  image: [number, number];
  /** M·p with the only fitting matrix (differs from f(p) for (x², y²)). */
  candidate: [number, number];
  texHom: string;
  texRead: string;
  texSquare: string;
  linearity: string;
  legend: string;
  handleLabel: string;
  preset: PresetName | null;
  say: string;
}

const vec = (a: number, b: number, c?: number): string =>
  `\\begin{pmatrix}${texNum(a)}\\\\${texNum(b)}${c === undefined ? '' : `\\\\${texNum(c)}`}\\end{pmatrix}`;

function affineTex(p: Params, u: number, v: number): { hom: string; read: string } {
  const M = mat3Rows(matrixOf(p));
  const A = [
    [p.a11, p.a12],
    [p.a21, p.a22],
  ];
  return {
    hom: `${vec(p.px, p.py)} \\mapsto ${vec(p.px, p.py, 1)},\\quad M\\,p = ${texMatrix(M)}${vec(p.px, p.py, 1)} = ${vec(u, v, 1)} \\mapsto ${vec(u, v)}`,
    read: `x \\mapsto \\underbrace{${texMatrix(A)}}_{A}${vec(p.px, p.py)} + \\underbrace{${vec(p.t1, p.t2)}}_{t} = ${vec(u, v)}`,
  };
}

function squareTex(
  f: (x: number, y: number) => [number, number],
  cand: mat3,
  c: [number, number],
  u: number,
  v: number,
): string {
  const [f0, f1, f2] = [f(0, 0), f(1, 0), f(0, 1)];
  const same = Math.abs(c[0] - u) < 1e-9 && Math.abs(c[1] - v) < 1e-9;
  const pt = (q: [number, number]): string => `(${texNum(q[0])}, ${texNum(q[1])})`;
  return `\\begin{aligned} & f(0,0) = ${pt(f0)},\\ f(1,0) = ${pt(f1)},\\ f(0,1) = ${pt(f2)} \\\\ & \\Rightarrow M = ${texMatrix(mat3Rows(cand))} \\\\ & M\\,p = ${vec(c[0], c[1])} ${same ? '=' : '\\neq'} f(p) = ${vec(u, v)} \\end{aligned}`;
}

function sayOf(p: Params, image: [number, number], c: [number, number]): string {
  const [u, v] = image;
  if (p.map === 'affine') {
    const t = { x: fmt(p.px), y: fmt(p.py), u: fmt(u), v: fmt(v), t1: fmt(p.t1), t2: fmt(p.t2) };
    return msg.t('sayAffine', t);
  }
  const same = Math.abs(c[0] - u) < 1e-9 && Math.abs(c[1] - v) < 1e-9;
  return same ? msg.t('sayFits') : msg.t('saySquare', { u: fmt(u), v: fmt(v), cx: fmt(c[0]), cy: fmt(c[1]) });
}

export function derive(s: State): View {
  const p = s.p;
  const f = mapOf(p);
  const id = (x: number, y: number): [number, number] => [x, y];
  const image = f(p.px, p.py);
  const [u, v] = image;
  const cand = candidateOf(p);
  const cq = vec2.transformMat3(new Float64Array(2), [p.px, p.py], cand);
  const candidate: [number, number] = [cq[0] ?? 0, cq[1] ?? 0];
  const affine = p.map === 'affine';
  const [a, b] = f(2 * p.px, 2 * p.py);
  const tex = affineTex(p, u, v);
  return {
    p,
    affine,
    box: worldBox(p),
    grid: gridCurves(f),
    diagonalsBefore: diagonalCurves(id),
    diagonals: diagonalCurves(f),
    fBefore: outlineF(id),
    fAfter: outlineF(f),
    fLinear: affine && p.linear ? outlineF(mapOf({ ...p, t1: 0, t2: 0 })) : null,
    origin: f(0, 0),
    image,
    candidate,
    texHom: affine ? tex.hom : `f${vec(p.px, p.py)} = ${vec(u, v)}\\quad (x^2,\\ y^2)`,
    texRead: affine ? tex.read : `f(p) \\neq M\\,p \\quad \\text{${msg.t('everyMatrix')}}`,
    texSquare: squareTex(f, cand, candidate, u, v),
    linearity: affine ? '' : msg.t('linearity', { a: fmt(a), b: fmt(b), c: fmt(2 * u), d: fmt(2 * v) }),
    legend: msg.t(affine ? 'legendAffine' : 'legendSquare'),
    handleLabel: msg.t('handle', { x: fmt(p.px, 1), y: fmt(p.py, 1) }),
    preset: presetOf(p),
    say: sayOf(p, image, candidate),
  };
}

export const model = linkModel(params, reduce, derive);
