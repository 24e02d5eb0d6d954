// Bresenham, brute force and Wu lines against a reference written straight from the lecture's pseudo-code.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import {
  BRESENHAM_LINE,
  bresenhamLine,
  bresenhamPseudoCode,
  bresenhamSetup,
  bresenhamSteps,
  bruteForceLine,
  wuLine,
  type Pixel,
} from '../../../src/core';

// Exhaustive boxes and property runs: generous on a machine shared with other jobs.
vi.setConfig({ testTimeout: 60_000 });

const SEED = 20261214;
const params = { seed: SEED, numRuns: 300 };

/** The lecture's first-octant loop (lines 0-11 of the basic algorithm), from (0, 0) to (dx, dy), 0 <= dy <= dx. */
function lectureFirstOctant(dx: number, dy: number): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  let x = 0;
  let y = 0;
  let D = dx - 2 * dy;
  const dDE = -2 * dy;
  const dDNE = 2 * (dx - dy);
  while (x <= dx) {
    out.push([x, y]);
    x = x + 1;
    if (D < 0) {
      y = y + 1;
      D = D + dDNE;
    } else {
      D = D + dDE;
    }
  }
  return out;
}

/**
 * The eight octants as explicit maps of the first octant: [u-to-x, v-to-x, u-to-y, v-to-y]. The line
 * starts at the end point with the smaller major coordinate (the lecture swaps the end points).
 */
const OCTANT_MAPS: Record<string, [number, number, number, number]> = {
  'flat up': [1, 0, 0, 1], // x = u, y = v
  'flat down': [1, 0, 0, -1], // x = u, y = -v
  'steep right': [0, 1, 1, 0], // x = v, y = u
  'steep left': [0, -1, 1, 0], // x = -v, y = u
};

function referenceLine(x0: number, y0: number, x1: number, y1: number): Pixel[] {
  const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
  if (steep ? y0 > y1 : x0 > x1) [x0, y0, x1, y1] = [x1, y1, x0, y0];
  const dx = x1 - x0;
  const dy = y1 - y0;
  const key = steep ? (dx >= 0 ? 'steep right' : 'steep left') : dy >= 0 ? 'flat up' : 'flat down';
  const map = OCTANT_MAPS[key];
  if (map === undefined) throw new Error('no map');
  const [ux, vx, uy, vy] = map;
  // Invert the map on (dx, dy) to get the first-octant extent (u major, v minor).
  const u = steep ? dy : dx;
  const v = steep ? Math.abs(dx) : Math.abs(dy);
  return lectureFirstOctant(u, v).map(([a, b]) => [x0 + ux * a + vx * b + 0, y0 + uy * a + vy * b + 0]);
}

const key = (p: readonly number[]): string => `${p[0]},${p[1]}`;
const asSet = (ps: ReadonlyArray<readonly number[]>): Set<string> => new Set(ps.map(key));
const intCoord = fc.integer({ min: -5000, max: 5000 });
const midCoord = fc.integer({ min: -1000, max: 1000 });
/** Shorter lines for the tests that look at every step. */
const stepCoord = fc.integer({ min: -300, max: 300 });

/** Throws (with the message) at the first failed check: expect() per pixel would make the property tests slow. */
function check(ok: boolean, what: string): void {
  if (!ok) throw new Error(what);
}

describe('bresenhamLine', () => {
  it('equals the lecture-derived reference for every line with end points in [-6, 6]^2', () => {
    let lines = 0;
    for (let x0 = -6; x0 <= 6; x0++)
      for (let y0 = -6; y0 <= 6; y0++)
        for (let x1 = -6; x1 <= 6; x1++)
          for (let y1 = -6; y1 <= 6; y1++) {
            const got = JSON.stringify(bresenhamLine(x0, y0, x1, y1));
            const want = JSON.stringify(referenceLine(x0, y0, x1, y1));
            if (got !== want)
              expect({ line: [x0, y0, x1, y1], got }).toEqual({ line: [x0, y0, x1, y1], got: want });
            lines++;
          }
    expect(lines).toBe(13 ** 4);
  });

  it('equals the reference on random long lines', () => {
    fc.assert(
      fc.property(intCoord, intCoord, intCoord, intCoord, (x0, y0, x1, y1) => {
        expect(JSON.stringify(bresenhamLine(x0, y0, x1, y1))).toBe(
          JSON.stringify(referenceLine(x0, y0, x1, y1)),
        );
      }),
      params,
    );
  });

  it('has max(|dx|, |dy|) + 1 pixels, both end points, 8-connected steps along the major axis, and the same set both ways', () => {
    fc.assert(
      fc.property(midCoord, midCoord, midCoord, midCoord, (x0, y0, x1, y1) => {
        const line = bresenhamLine(x0, y0, x1, y1);
        const n = Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0)) + 1;
        expect(line.length).toBe(n);
        const s = asSet(line);
        expect(s.size).toBe(n);
        expect(s.has(key([x0, y0]))).toBe(true);
        expect(s.has(key([x1, y1]))).toBe(true);
        const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
        for (let i = 1; i < line.length; i++) {
          const p = line[i - 1] ?? [0, 0];
          const q = line[i] ?? [0, 0];
          check(Math.max(Math.abs(q[0] - p[0]), Math.abs(q[1] - p[1])) === 1, `not 8-connected at ${i}`);
          // In order along the major axis, increasing.
          check((steep ? q[1] - p[1] : q[0] - p[0]) === 1, `not in major-axis order at ${i}`);
        }
        expect(asSet(bresenhamLine(x1, y1, x0, y0))).toEqual(s);
      }),
      params,
    );
  });

  it('sets the worked example (0,0)-(5,2) as the lecture loop does by hand', () => {
    expect(bresenhamLine(0, 0, 5, 2)).toEqual([
      [0, 0],
      [1, 0],
      [2, 1],
      [3, 1],
      [4, 2],
      [5, 2],
    ]);
  });

  it('takes only the major step at D == 0, in every octant', () => {
    // (0,0)-(2,1): D0 = dx - 2dy = 0, so the second pixel stays on the start's row.
    expect(bresenhamLine(0, 0, 2, 1)).toEqual([
      [0, 0],
      [1, 0],
      [2, 1],
    ]);
    expect(bresenhamLine(2, 1, 0, 0)).toEqual([
      [0, 0],
      [1, 0],
      [2, 1],
    ]);
    expect(bresenhamLine(0, 0, 2, -1)).toEqual([
      [0, 0],
      [1, 0],
      [2, -1],
    ]);
    expect(bresenhamLine(0, 0, 1, 2)).toEqual([
      [0, 0],
      [0, 1],
      [1, 2],
    ]);
    expect(bresenhamLine(0, 0, -1, -2)).toEqual([
      [-1, -2],
      [-1, -1],
      [0, 0],
    ]);
    expect(bresenhamSteps(0, 0, 2, 1).next().value).toMatchObject({ D: 0, move: 'E' });
  });

  it('gives one pixel for a zero-length line', () => {
    expect(bresenhamLine(3, -4, 3, -4)).toEqual([[3, -4]]);
    expect(bresenhamSetup(3, -4, 3, -4)).toMatchObject({
      pixelCount: 1,
      octant: 1,
      swappedXY: false,
      dx: 0,
      dy: 0,
    });
  });

  it('rejects non-integer and non-finite end points with a RangeError', () => {
    for (const bad of [0.5, NaN, Infinity, -Infinity, 2 ** 40]) {
      expect(() => bresenhamLine(bad, 0, 1, 1)).toThrow(RangeError);
      expect(() => bresenhamLine(0, 0, 1, bad)).toThrow(RangeError);
      expect(() => [...bresenhamSteps(0, bad, 1, 1)]).toThrow(RangeError);
      expect(() => bruteForceLine(0, 0, bad, 1)).toThrow(RangeError);
    }
    expect(() => bresenhamLine(0.5, 0, 1, 1)).toThrow(/integer/);
  });
});

describe('bresenhamSteps and bresenhamSetup', () => {
  it('the trace sets the same pixels as bresenhamLine, and D follows dDE / dDNE', () => {
    fc.assert(
      fc.property(stepCoord, stepCoord, stepCoord, stepCoord, (x0, y0, x1, y1) => {
        const setup = bresenhamSetup(x0, y0, x1, y1);
        const steps = [...bresenhamSteps(x0, y0, x1, y1)];
        expect(steps.map((s) => [s.x, s.y])).toEqual(bresenhamLine(x0, y0, x1, y1));
        expect(steps.length).toBe(setup.pixelCount);
        expect(steps[0]?.D).toBe(setup.D0);
        steps.forEach((s, i) => {
          check(s.index === i, 'index');
          check(s.move === (s.D < 0 ? 'NE' : 'E'), 'move follows the sign of D');
          check(s.DNext === s.D + (s.move === 'NE' ? setup.dDNE : setup.dDE), 'DNext');
          check(s.xNorm === setup.start.x + i, 'xNorm');
          check(
            s.x === (setup.swappedXY ? s.yNorm : s.xNorm) && s.y === (setup.swappedXY ? s.xNorm : s.yNorm),
            'x, y',
          );
          check(s.last === (i === steps.length - 1), 'last');
          const next = steps[i + 1];
          if (next !== undefined) {
            check(next.D === s.DNext, 'D carries over');
            check(next.yNorm - s.yNorm === (s.move === 'NE' ? setup.yStep : 0), 'minor step');
          }
          const line = bresenhamPseudoCode[s.pseudoCodeLine] ?? '';
          check(s.move === 'NE' ? line.includes('dDNE') : line.includes('dDE;'), 'pseudo-code line');
          check(s.pseudoCodeLines.includes(s.pseudoCodeLine), 'pseudo-code lines');
        });
        expect(setup.dDE).toBe(-2 * setup.dy);
        expect(setup.dDNE).toBe(2 * (setup.dx - setup.dy));
        expect(setup.dy).toBeLessThanOrEqual(setup.dx);
      }),
      params,
    );
  });

  it('numbers the octants counter-clockwise from +x, 45° sectors [45(k-1)°, 45k°)', () => {
    for (let dx = -6; dx <= 6; dx++)
      for (let dy = -6; dy <= 6; dy++) {
        if (dx === 0 && dy === 0) continue;
        const deg = ((Math.atan2(dy, dx) * 180) / Math.PI + 360) % 360;
        // Exact sector boundaries are multiples of 45° (|dx| == |dy| or an axis): round to dodge atan2's last bit.
        const want = Math.floor(Math.round(deg * 1e9) / 1e9 / 45) + 1;
        expect(bresenhamSetup(0, 0, dx, dy).octant, `(${dx}, ${dy})`).toBe(want);
      }
  });

  it('reports the normalisation: swap x/y for |m| > 1, swap the ends when x0 > x1, step -1 for m < 0', () => {
    expect(bresenhamSetup(0, 0, 2, 5)).toMatchObject({
      swappedXY: true,
      swappedEnds: false,
      yStep: 1,
      dx: 5,
      dy: 2,
    });
    expect(bresenhamSetup(4, 1, 0, 0)).toMatchObject({
      swappedXY: false,
      swappedEnds: true,
      yStep: 1,
      dx: 4,
      dy: 1,
    });
    expect(bresenhamSetup(0, 0, 4, -1)).toMatchObject({
      swappedXY: false,
      swappedEnds: false,
      yStep: -1,
      D0: 2,
    });
    expect(bresenhamSetup(0, 0, -1, 4)).toMatchObject({
      swappedXY: true,
      swappedEnds: false,
      yStep: -1,
      start: { x: 0, y: 0 },
      end: { x: 4, y: -1 },
    });
    const steep = bresenhamSetup(0, 0, 1, 3);
    expect(steep.pseudoCodeLines).toContain(BRESENHAM_LINE.swapXY);
    expect(bresenhamPseudoCode[BRESENHAM_LINE.swapXY]).toMatch(/swap\(x0, y0\)/);
    expect([...bresenhamSteps(0, 0, 1, 3)][0]?.pseudoCodeLines).toContain(BRESENHAM_LINE.setPixelSteep);
  });
});

describe('bruteForceLine', () => {
  it('picks the same pixels as Bresenham (ties toward the start) for every line in [-6, 6]^2 and random ones', () => {
    for (let x0 = -6; x0 <= 6; x0++)
      for (let y0 = -6; y0 <= 6; y0++)
        for (let x1 = -6; x1 <= 6; x1++)
          for (let y1 = -6; y1 <= 6; y1++) {
            const got = JSON.stringify(bruteForceLine(x0, y0, x1, y1));
            const want = JSON.stringify(bresenhamLine(x0, y0, x1, y1));
            if (got !== want)
              expect({ line: [x0, y0, x1, y1], got }).toEqual({ line: [x0, y0, x1, y1], got: want });
          }
    fc.assert(
      fc.property(intCoord, intCoord, intCoord, intCoord, (x0, y0, x1, y1) => {
        expect(JSON.stringify(bruteForceLine(x0, y0, x1, y1))).toBe(
          JSON.stringify(bresenhamLine(x0, y0, x1, y1)),
        );
      }),
      params,
    );
  });

  it('is the pixel nearest the ideal line in each column', () => {
    // (0,0)-(7,3): y = 3x/7, so the nearest rows are round(3x/7) (no ties for x = 0..7).
    expect(bruteForceLine(0, 0, 7, 3).map((p) => p[1])).toEqual([0, 0, 1, 1, 2, 2, 3, 3]);
  });
});

describe('wuLine', () => {
  const coord = fc.double({ min: -50, max: 50, noNaN: true, noDefaultInfinity: true });
  it('splits every major-axis column into intensities that sum to 1', () => {
    fc.assert(
      fc.property(coord, coord, coord, coord, (x0, y0, x1, y1) => {
        const px = wuLine(x0, y0, x1, y1);
        const steep = Math.abs(y1 - y0) > Math.abs(x1 - x0);
        const sums = new Map<number, number>();
        for (const p of px) {
          check(p.intensity > 0 && p.intensity <= 1, `intensity ${p.intensity}`);
          const c = steep ? p.y : p.x;
          sums.set(c, (sums.get(c) ?? 0) + p.intensity);
        }
        const lo = Math.round(Math.min(steep ? y0 : x0, steep ? y1 : x1));
        const hi = Math.round(Math.max(steep ? y0 : x0, steep ? y1 : x1));
        expect(sums.size).toBe(hi - lo + 1);
        for (const s of sums.values()) check(Math.abs(s - 1) < 1e-12, `column sum ${s}`);
      }),
      params,
    );
  });

  it('gives full intensity on an axis-aligned or diagonal integer line, and shares a half on (0,0)-(2,1)', () => {
    expect(wuLine(0, 2, 3, 2)).toEqual([0, 1, 2, 3].map((x) => ({ x, y: 2, intensity: 1 })));
    expect(wuLine(0, 0, 2, 2).map((p) => p.intensity)).toEqual([1, 1, 1]);
    expect(wuLine(0, 0, 2, 1)).toEqual([
      { x: 0, y: 0, intensity: 1 },
      { x: 1, y: 0, intensity: 0.5 },
      { x: 1, y: 1, intensity: 0.5 },
      { x: 2, y: 1, intensity: 1 },
    ]);
  });

  it('never gives a pixel of intensity 0 when the coordinate rounds up to an integer (pinned: y = -5e-324)', () => {
    // floor(-5e-324) = -1 and -5e-324 - (-1) rounds to 1: the split must move to the upper pixel.
    expect(wuLine(-5e-324, 0, 0, -5e-324)).toEqual([{ x: 0, y: 0, intensity: 1 }]);
  });

  it('rejects non-finite end points with a RangeError', () => {
    expect(() => wuLine(NaN, 0, 1, 1)).toThrow(RangeError);
    expect(() => wuLine(0, 0, Infinity, 1)).toThrow(RangeError);
  });
});
