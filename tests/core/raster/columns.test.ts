// lineColumns against the core's brute force (tie toward the start) and a float Math.round reference (ties up).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bresenhamLine, bruteForceLine, lineColumns } from '../../../src/core';

const coord = fc.integer({ min: -40, max: 40 });
const sortKey = (p: [number, number]): string => `${p[0]},${p[1]}`;

describe('lineColumns', () => {
  it('its tie-toward-start pixels are bruteForceLine and Bresenham; Math.round of the float ideal gives its half-up pixels', () => {
    fc.assert(
      fc.property(coord, coord, coord, coord, (x0, y0, x1, y1) => {
        const cols = lineColumns(x0, y0, x1, y1);
        expect(cols.map((c) => c.toStart)).toEqual(bruteForceLine(x0, y0, x1, y1));
        expect(cols.map((c) => sortKey(c.toStart)).sort()).toEqual(
          bresenhamLine(x0, y0, x1, y1).map(sortKey).sort(),
        );
        const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
        for (const c of cols) {
          // The ideal minor coordinate from the two-point form, in floats.
          const [a0, b0, a1, b1] = steep ? [y0, x0, y1, x1] : [x0, y0, x1, y1];
          const v = a1 === a0 ? b0 : b0 + ((c.major - a0) * (b1 - b0)) / (a1 - a0);
          expect(c.ideal).toBeCloseTo(v, 12);
          const r = Math.floor(v + 0.5);
          expect(c.halfUp).toEqual(steep ? [r, c.major] : [c.major, r]);
          expect(c.tie).toBe(Math.abs(v - Math.floor(v) - 0.5) < 1e-12);
        }
      }),
      { seed: 314, numRuns: 120 },
    );
  });

  it('the worked tie: (0, 0) to (4, 2) passes half-way at x = 1 and x = 3', () => {
    const cols = lineColumns(0, 0, 4, 2);
    expect(cols.map((c) => c.tie)).toEqual([false, true, false, true, false]);
    expect(cols.map((c) => c.toStart[1])).toEqual([0, 0, 1, 1, 2]);
    expect(cols.map((c) => c.halfUp[1])).toEqual([0, 1, 1, 2, 2]);
    // Falling line: the tie goes up, toward the start's y.
    expect(lineColumns(0, 2, 4, 0).map((c) => c.toStart[1])).toEqual([2, 2, 1, 1, 0]);
  });

  it('refuses non-integer end points and gives one column for a point', () => {
    expect(() => lineColumns(0.5, 0, 1, 1)).toThrow(RangeError);
    expect(() => lineColumns(Number.NaN, 0, 1, 1)).toThrow(RangeError);
    expect(lineColumns(3, 3, 3, 3)).toEqual([
      { steep: false, major: 3, num: 3, den: 1, ideal: 3, tie: false, toStart: [3, 3], halfUp: [3, 3] },
    ]);
  });
});
