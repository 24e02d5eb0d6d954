import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaults } from '../../src/services/params';
import {
  candidatesOf,
  clampFrame,
  frameCount,
  lineTrace,
  midpointOf,
  octantRange,
  params,
  model,
  reduce,
  derive,
} from '../../src/widgets/raster-bresenham/model';
import { bresenhamLine } from '../../src/core';

describe('raster-bresenham model', () => {
  it('the default line is the link-less state and has its pixel count', () => {
    const p = defaults(params);
    const t = lineTrace(p);
    expect(frameCount(t)).toBe(Math.max(Math.abs(p.x1 - p.x0), Math.abs(p.y1 - p.y0)) + 2);
  });

  it('the midpoint lies half-way between the E and NE candidates, in every octant', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        fc.integer({ min: -9, max: 9 }),
        (x0, y0, x1, y1) => {
          const t = lineTrace({ x0, y0, x1, y1 });
          for (const s of t.steps) {
            const m = midpointOf(t, s);
            const c = candidatesOf(t, s);
            if (s.last) {
              expect(m).toBeNull();
              continue;
            }
            expect(c).not.toBeNull();
            if (m === null || c === null) return;
            expect(m).toEqual([(c.E[0] + c.NE[0]) / 2, (c.E[1] + c.NE[1]) / 2]);
            // The next pixel of the trace is the candidate the decision chose.
            const next = t.steps[s.index + 1];
            expect(next && [next.x, next.y]).toEqual(s.move === 'E' ? c.E : c.NE);
          }
        },
      ),
      { seed: 7 },
    );
  });

  it('a steep line (octant 2) decides along y: the midpoint is (x ± 1/2, y + 1)', () => {
    const t = lineTrace({ x0: 0, y0: 0, x1: 2, y1: 7 });
    expect(t.setup.octant).toBe(2);
    const s0 = t.steps[0];
    expect(s0).toBeDefined();
    if (s0 === undefined) return;
    expect(midpointOf(t, s0)).toEqual([0.5, 1]);
  });

  it('octant k covers 45(k−1)° to 45k°; frames clamp into the trace', () => {
    expect(octantRange(3)).toEqual([90, 135]);
    const t = lineTrace({ x0: 0, y0: 0, x1: 0, y1: 0 });
    expect(frameCount(t)).toBe(2);
    expect(clampFrame(t, 99)).toBe(1);
    expect(clampFrame(t, -3)).toBe(0);
  });

  it('the step parameter parses digits only', () => {
    expect(params.s.parse('5')).toEqual({ ok: true, value: 5 });
    expect(params.s.parse('-1').ok).toBe(false);
    expect(params.s.parse('1e3').ok).toBe(false);
    expect(params.s.parse('999')).toEqual({ ok: true, value: 19, clamped: true });
  });
});

describe('raster-bresenham reducer and derive', () => {
  const start = model.init(defaults(params));

  it('moving an end point keeps the frame where it still fits and clamps it otherwise', () => {
    const atEnd = reduce(start, { type: 'seek', to: 99 });
    expect(atEnd.s).toBe(frameCount(lineTrace(start)) - 1);
    const shorter = reduce(atEnd, { type: 'ends', x1: start.x0 + 1, y1: start.y0 });
    expect(shorter.s).toBe(2); // two pixels: frames 0, 1, 2
    expect(reduce(shorter, { type: 'ends', x1: shorter.x1 })).toBe(shorter);
  });

  it('end points are clamped into the grid, as the link parser clamps them', () => {
    const s = reduce(start, { type: 'ends', x0: 50, y0: -50 });
    expect([s.x0, s.y0]).toEqual([9, -9]);
  });

  it('presenter keys step through the frames and reset to the normalisation', () => {
    const p = model.presenter;
    expect(p).toBeDefined();
    if (p === undefined) return;
    let s = start;
    for (let i = 0; i < 3; i++) s = reduce(s, p.step(s, 1));
    expect(s.s).toBe(3);
    expect(reduce(s, p.reset(s)).s).toBe(0);
    expect(reduce(start, p.step(start, -1))).toBe(start);
  });

  it('derive: frame k shows k pixels set, the current one and the D of the trace', () => {
    const s = reduce(model.init({ x0: 0, y0: 0, x1: 5, y1: 2, s: 0 }), { type: 'seek', to: 3 });
    const v = derive(s);
    const line = bresenhamLine(0, 0, 5, 2);
    expect(v.pixels.map((p) => [p.x, p.y])).toEqual(line);
    expect(v.pixels.filter((p) => p.set)).toHaveLength(3);
    expect(v.current).toEqual(line[2]);
    // D_0 = dx − 2dy = 1 for (5, 2); after E/NE steps the trace's D follows D += dDE or dDNE.
    expect(v.texSetup).toContain('= {1}');
    expect(v.count).toBe(7);
  });
});
