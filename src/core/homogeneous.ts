// Homogeneous coordinates in 2D: (x, y) ↔ (x, y, 1), the affine map x → A·x + t read off a 3×3 matrix, and the
// one affine map through three point images (the test that shows a non-linear map such as (x², y²) is no matrix).
//
// Convention: column vectors, gl-matrix column-major storage (m[6], m[7] hold t).
import type { mat3, ReadonlyMat3, ReadonlyVec2 } from 'gl-matrix';
import { requireFinite } from './errors';
import { mat3FromRows, readMat3, readVec } from './linalg';

/** (x, y) → (x, y, 1). */
export function toHomogeneous2(p: ReadonlyVec2): [number, number, number] {
  const [x = 0, y = 0] = readVec('p', p, 2);
  return [x, y, 1];
}

/** (x, y, w) → (x/w, y/w); w = 0 (a direction, a point at infinity) throws a RangeError. */
export function fromHomogeneous2(q: readonly [number, number, number]): [number, number] {
  const [x, y, w] = q;
  requireFinite('x', x);
  requireFinite('y', y);
  requireFinite('w', w);
  if (w === 0)
    throw new RangeError('w = 0 is a direction (a point at infinity), not a point: it cannot be divided out');
  return [x / w, y / w];
}

/** The parts of an affine 3×3 matrix: A (2×2, row by row) and t; `affine` is false when the last row is not 0 0 1. */
export function affineParts(m: ReadonlyMat3): {
  A: [[number, number], [number, number]];
  t: [number, number];
  affine: boolean;
} {
  const a = readMat3('m', m);
  const e = (r: number, c: number): number => a[c * 3 + r] ?? 0;
  return {
    A: [
      [e(0, 0), e(0, 1)],
      [e(1, 0), e(1, 1)],
    ],
    t: [e(0, 2), e(1, 2)],
    affine: e(2, 0) === 0 && e(2, 1) === 0 && e(2, 2) === 1,
  };
}

/**
 * The one affine map M with M·(0,0) = o, M·(1,0) = ex, M·(0,1) = ey: its columns are ex − o, ey − o and o.
 * Every affine map is fixed by these three images, so if some map f is a matrix at all, it is this one.
 */
export function affineThrough(o: ReadonlyVec2, ex: ReadonlyVec2, ey: ReadonlyVec2): mat3 {
  const [ox = 0, oy = 0] = readVec('o', o, 2);
  const [ax = 0, ay = 0] = readVec('ex', ex, 2);
  const [bx = 0, by = 0] = readVec('ey', ey, 2);
  return mat3FromRows([
    [ax - ox, bx - ox, ox],
    [ay - oy, by - oy, oy],
    [0, 0, 1],
  ]);
}

/** The lecture's example of a map that is no matrix: (x, y) → (x², y²). */
export function squareMap(p: ReadonlyVec2): [number, number] {
  const [x = 0, y = 0] = readVec('p', p, 2);
  return [x * x, y * y];
}
