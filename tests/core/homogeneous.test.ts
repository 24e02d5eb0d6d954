import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  affineParts,
  affineThrough,
  applyMat3ToPoint,
  compose2,
  fromHomogeneous2,
  rotate2,
  scale2,
  shear2,
  squareMap,
  toHomogeneous2,
  translate2,
} from '../../src/core';

const small = fc.double({ min: -5, max: 5, noNaN: true });

describe('homogeneous coordinates', () => {
  it('(x, y) → (x, y, 1) and back; w = 0 is a direction and throws', () => {
    expect(toHomogeneous2([2, -3])).toEqual([2, -3, 1]);
    expect(fromHomogeneous2([4, 6, 2])).toEqual([2, 3]);
    expect(() => fromHomogeneous2([1, 0, 0])).toThrow(RangeError);
    expect(() => toHomogeneous2([NaN, 0])).toThrow(RangeError);
  });

  it('reads A and t off the lecture matrix [[A11 A12 t1], [A21 A22 t2], [0 0 1]]', () => {
    const m = compose2(translate2(2, 1), shear2('x', 0.5));
    expect(affineParts(m)).toEqual({
      A: [
        [1, 0.5],
        [0, 1],
      ],
      t: [2, 1],
      affine: true,
    });
    expect(affineParts(Float64Array.from([1, 0, 1, 0, 1, 0, 0, 0, 1])).affine).toBe(false);
  });

  it('every affine map is recovered from the images of (0,0), (1,0), (0,1)', () => {
    fc.assert(
      fc.property(small, small, small, small, small, (tx, ty, phi, sx, n) => {
        const m = compose2(translate2(tx, ty), rotate2(phi), scale2(sx, 1), shear2('y', n));
        const img = (x: number, y: number) => applyMat3ToPoint(m, [x, y]);
        const back = affineThrough(img(0, 0), img(1, 0), img(0, 1));
        for (let i = 0; i < 9; i++) expect(Math.abs((back[i] ?? 0) - (m[i] ?? 0))).toBeLessThan(1e-9);
      }),
      { seed: 31 },
    );
  });

  it('(x², y²) is no matrix: its only affine candidate is the identity, which misses f(p) off 0 and 1', () => {
    const cand = affineThrough(squareMap([0, 0]), squareMap([1, 0]), squareMap([0, 1]));
    expect(Array.from(cand)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(squareMap([2, 3])).toEqual([4, 9]);
    expect(Array.from(applyMat3ToPoint(cand, [2, 3]))).toEqual([2, 3]);
    // Not linear either: f(2p) = 4 f(p), not 2 f(p).
    const [a, b] = squareMap([3, -1]);
    expect(squareMap([6, -2])).toEqual([4 * a, 4 * b]);
  });
});
