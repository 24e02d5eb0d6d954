import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { decodeParams, defaults, encodeParams } from '../../src/services/params';
import { aaModel, derive, model, params, reduce } from '../../src/widgets/raster-antialias/model';

const half = (hi: number): fc.Arbitrary<number> => fc.integer({ min: 0, max: 2 * hi }).map((v) => v / 2);

describe('raster-antialias model', () => {
  it('every Wu column sums to 1 and there is one column per major coordinate between the rounded ends', () => {
    fc.assert(
      fc.property(half(15), half(11), half(15), half(11), (x0, y0, x1, y1) => {
        const m = aaModel({ x0, y0, x1, y1 });
        for (const c of m.columns) expect(c.sum).toBeCloseTo(1, 12);
        const [a0, a1] = m.steep ? [y0, y1] : [x0, x1];
        expect(m.columns.length).toBe(
          Math.abs(Math.round(Math.max(a0, a1)) - Math.round(Math.min(a0, a1))) + 1,
        );
      }),
      { seed: 3 },
    );
  });

  it('a worked column: (0, 0) to (4, 1) at x = 2 splits 0.5 / 0.5', () => {
    const m = aaModel({ x0: 0, y0: 0, x1: 4, y1: 1 });
    expect(m.columns.find((c) => c.major === 2)?.pixels.map((q) => [q.y, q.intensity])).toEqual([
      [0, 0.5],
      [1, 0.5],
    ]);
    expect(m.aliased).toHaveLength(5);
  });
});

describe('raster-antialias reducer and derive', () => {
  const start = model.init(defaults(params));

  it('an end point moves by half pixels and is clamped into the grid; the same point is no change', () => {
    const s = reduce(start, { type: 'ends', x1: 9.5, y1: 40 });
    expect([s.x0, s.y0, s.x1, s.y1]).toEqual([1, 2, 9.5, 11]);
    expect(reduce(s, { type: 'ends', x1: 9.5 })).toBe(s);
    expect(reduce(start, { type: 'ends', x0: NaN }).x0).toBe(params.x0.default);
  });

  it('the link round-trips the state', () => {
    const s = { x0: 0.5, y0: 3, x1: 12, y1: 10.5 };
    expect(model.init(decodeParams(params, encodeParams(params, model.toParams(s))).values)).toEqual(s);
  });

  it('derive: the labels are the Wu intensities, the aliased line runs between the rounded ends', () => {
    const v = derive({ x0: 0, y0: 0, x1: 4, y1: 1 });
    const i = v.wu.findIndex((q) => q.x === 2 && q.y === 0);
    expect(v.labels[i]).toBe('.5');
    expect(v.aliased[0]).toEqual([0, 0]);
    expect(v.aliased[v.aliased.length - 1]).toEqual([4, 1]);
    expect(v.zero).toBe(false);
    expect(derive({ x0: 3, y0: 3, x1: 3, y1: 3 }).zero).toBe(true);
    expect(v.say).toContain(String(v.wu.length));
  });
});
