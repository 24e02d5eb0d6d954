import { describe, expect, it } from 'vitest';
import { decodeParams, encodeParams } from '../../src/services/params';
import {
  candidateOf,
  defaultsState,
  mapOf,
  matrixOf,
  params,
  reduce,
} from '../../src/widgets/transform-homogeneous/model';
import { applyMat3ToPoint } from '../../src/core';

describe('homogeneous-coordinates model', () => {
  it('the default matrix is the lecture form [[1, 0.5, 2], [0, 1, 1], [0, 0, 1]]; its map is A·x + t', () => {
    const p = defaultsState().p;
    expect(Array.from(matrixOf(p))).toEqual([1, 0, 0, 0.5, 1, 0, 2, 1, 1]);
    // (1.5, 1) → (1·1.5 + 0.5·1 + 2, 0·1.5 + 1·1 + 1) = (4, 2), by hand.
    expect(mapOf(p)(1.5, 1)).toEqual([4, 2]);
    expect(Array.from(applyMat3ToPoint(matrixOf(p), [1.5, 1]))).toEqual([4, 2]);
  });

  it('for an affine map the candidate matrix is the matrix itself; for (x², y²) it is the identity', () => {
    const p = defaultsState().p;
    expect(Array.from(candidateOf(p))).toEqual(Array.from(matrixOf(p)));
    const sq = reduce(defaultsState(), { type: 'map', map: 'square' }).p;
    expect(Array.from(candidateOf(sq))).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('matrix edits are clamped to the table; points snap to a tenth and stay in range', () => {
    let s = reduce(defaultsState(), { type: 'matrix', values: [9, 0, -99, 0, 1, 0] });
    expect([s.p.a11, s.p.t1]).toEqual([3, -5]);
    s = reduce(s, { type: 'point', x: 1.234, y: 17 });
    expect([s.p.px, s.p.py]).toEqual([1.2, 4]);
    s = reduce(s, { type: 'point', x: NaN, y: 0 });
    expect(s.p.px).toBe(params.px.default);
  });

  it('a link carries every setting; a bad value falls back with a notice', () => {
    const s = reduce(reduce(defaultsState(), { type: 'point', x: -2, y: 3 }), { type: 'map', map: 'square' });
    const q = encodeParams(params, s.p);
    expect(q).toBe('px=-2&py=3&map=square');
    expect(decodeParams(params, q).values).toEqual(s.p);
    const bad = decodeParams(params, 'a11=1e999&map=cube');
    expect(bad.values).toEqual(defaultsState().p);
    expect(bad.notices).toHaveLength(2);
  });
});
