import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { aaModel } from '../../src/widgets/raster-antialias/model';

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
