import { describe, expect, it } from 'vitest';
import { decodeParams, encodeParams } from '../../src/services/params';
import fc from 'fast-check';
import {
  candidateOf,
  defaultsState,
  derive,
  diagonalCurves,
  gridCurves,
  mapOf,
  matrixOf,
  model,
  params,
  PRESET_NAMES,
  reduce,
  type Curve,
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

  it('the presets are the summary’s examples, as 3×3 matrices with the last row 0 0 1', () => {
    const rows = (name: (typeof PRESET_NAMES)[number]): number[] =>
      Array.from(matrixOf(reduce(defaultsState(), { type: 'preset', name }).p));
    // Column-major: translation x++ by 2 puts t = (2, 0) in m[6], m[7].
    expect(rows('translate')).toEqual([1, 0, 0, 0, 1, 0, 2, 0, 1]);
    expect(rows('scale2')).toEqual([2, 0, 0, 0, 2, 0, 0, 0, 1]);
    expect(rows('scaleHalf')).toEqual([0.5, 0, 0, 0, 0.5, 0, 0, 0, 1]);
    // The shear in x by 0.5: the y column becomes (0.5, 1, 0), as the summary says.
    expect(rows('shearX')).toEqual([1, 0, 0, 0.5, 1, 0, 0, 0, 1]);
    // A preset brings back the affine map, and derive names it (the shear's watch-out is emphasised).
    const sq = reduce(defaultsState(), { type: 'map', map: 'square' });
    const sh = reduce(sq, { type: 'preset', name: 'shearX' });
    expect(sh.p.map).toBe('affine');
    expect(derive(sh).preset).toBe('shearX');
    expect(derive(defaultsState()).preset).toBeNull();
    // (1.5, 1) under the shear: (1.5 + 0.5·1, 1) = (2, 1), by hand.
    expect(derive(sh).image).toEqual([2, 1]);
  });

  it('an action that changes nothing returns the same state (nothing is redrawn)', () => {
    const s = defaultsState();
    expect(reduce(s, { type: 'point', x: s.p.px, y: s.p.py })).toBe(s);
    expect(reduce(s, { type: 'map', map: 'affine' })).toBe(s);
    expect(reduce(s, { type: 'linear', on: true })).toBe(s);
    expect(reduce(s, { type: 'matrix', values: [1, 0.5, 2, 0, 1, 1] })).toBe(s);
  });

  it('derive: p′ = M·p for the default, and the candidate misses f(p) for (x², y²)', () => {
    const v = derive(defaultsState());
    expect(v.image).toEqual([4, 2]);
    expect(v.candidate).toEqual([4, 2]);
    expect(v.say).toContain('(4, 2)');
    const sq = derive(
      reduce(reduce(defaultsState(), { type: 'point', x: 2, y: 1.5 }), { type: 'map', map: 'square' }),
    );
    expect(sq.image).toEqual([4, 2.25]);
    expect(sq.candidate).toEqual([2, 1.5]);
    expect(sq.linearity).toContain('(16, 9)');
  });

  /** The largest distance of a curve's points from the chord between its ends. */
  function bend(c: Curve): number {
    const n = c.xs.length - 1;
    const [ax, ay, bx, by] = [c.xs[0] ?? 0, c.ys[0] ?? 0, c.xs[n] ?? 0, c.ys[n] ?? 0];
    const len = Math.hypot(bx - ax, by - ay);
    let most = 0;
    for (let i = 0; i <= n; i++) {
      const cross = (bx - ax) * ((c.ys[i] ?? 0) - ay) - (by - ay) * ((c.xs[i] ?? 0) - ax);
      most = Math.max(most, Math.abs(cross) / Math.max(len, 1e-12));
    }
    return most;
  }

  it('(x², y²) bends the diagonals but keeps the axis-parallel grid lines straight; a matrix bends nothing', () => {
    const sq = reduce(defaultsState(), { type: 'map', map: 'square' }).p;
    const v = derive({ p: sq });
    expect(v.diagonals.length).toBeGreaterThanOrEqual(4);
    // y = x + 2 from (−3, −1) to (1, 3) goes to (s², (s + 2)²): clearly curved.
    for (const d of v.diagonals) expect(bend(d)).toBeGreaterThan(0.5);
    for (const g of gridCurves(mapOf(sq))) expect(bend(g)).toBeLessThan(1e-9);
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        (a11, a12, t1) => {
          const p = { ...defaultsState().p, a11, a12, t1 };
          for (const d of diagonalCurves(mapOf(p))) expect(bend(d)).toBeLessThan(1e-6);
        },
      ),
      { seed: 13 },
    );
  });

  it('the link round-trips through init', () => {
    const s = reduce(reduce(defaultsState(), { type: 'preset', name: 'scaleHalf' }), {
      type: 'point',
      x: -1,
      y: 2,
    });
    const back = model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values);
    expect(back).toEqual(s);
  });
});
