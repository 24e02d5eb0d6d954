// The "Homogeneous coordinates" model: the 3×3 matrix's entries, the point, and which map is shown (affine or (x², y²)).
import type { mat3 } from 'gl-matrix';
import { affineThrough, squareMap } from '../../core';
import { bool, choice, defaults, num, type ParamValues } from '../../services/params';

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

export type MatrixKey = 'a11' | 'a12' | 't1' | 'a21' | 'a22' | 't2';
/** The editable entries, row by row as the lecture prints the matrix (the last row is always 0 0 1). */
export const MATRIX_KEYS: readonly MatrixKey[] = ['a11', 'a12', 't1', 'a21', 'a22', 't2'];

export type Action =
  | { type: 'matrix'; values: readonly number[] }
  | { type: 'point'; x: number; y: number }
  | { type: 'map'; map: 'affine' | 'square' }
  | { type: 'linear'; on: boolean };

type NumKey = MatrixKey | 'px' | 'py';

function fit(key: NumKey, v: number): number {
  return params[key].coerce(v);
}

/** Points snap to a tenth, as the sliders step. */
function snap(v: number): number {
  return Math.round(v * 10) / 10;
}

export function reduce(s: State, a: Action): State {
  switch (a.type) {
    case 'matrix': {
      const next = { ...s.p };
      MATRIX_KEYS.forEach((k, i) => {
        const v = a.values[i];
        if (v !== undefined) next[k] = fit(k, v);
      });
      return { p: next };
    }
    case 'point':
      return { p: { ...s.p, px: fit('px', snap(a.x)), py: fit('py', snap(a.y)) } };
    case 'map':
      return { p: { ...s.p, map: a.map } };
    case 'linear':
      return { p: { ...s.p, linear: a.on } };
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
  return (x, y) => [p.a11 * x + p.a12 * y + p.t1, p.a21 * x + p.a22 * y + p.t2];
}

/**
 * The only affine map that agrees with the shown map at (0,0), (1,0), (0,1). For an affine map it is the
 * map itself; for (x², y²) it is the identity, which is wrong almost everywhere else.
 */
export function candidateOf(p: Params): mat3 {
  const f = mapOf(p);
  return affineThrough(f(0, 0), f(1, 0), f(0, 1));
}
