// drawLine, the framebuffer fast path, sets exactly bresenhamLine's pixels (clipped), in every octant.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { bresenhamLine } from '../../src/core';
import { Framebuffer, packRGBA } from '../../src/render/framebuffer';
import { drawLine, drawLineDepth } from '../../src/render/lines';

// Exhaustive boxes and property runs: generous on a machine shared with other jobs.
vi.setConfig({ testTimeout: 60_000 });

function written(fb: Framebuffer): string[] {
  const out: string[] = [];
  for (let row = 0; row < fb.height; row++)
    for (let x = 0; x < fb.width; x++) if (fb.color[row * fb.width + x] === 1) out.push(`${x},${row}`);
  return out.sort();
}

function expected(fb: Framebuffer, x0: number, y0: number, x1: number, y1: number): string[] {
  return bresenhamLine(x0, y0, x1, y1)
    .filter(([x, y]) => x >= 0 && y >= 0 && x < fb.width && y < fb.height)
    .map(([x, y]) => `${x},${y}`)
    .sort();
}

describe('drawLine', () => {
  it('sets the pixels of bresenhamLine for every line with end points in a box around a small framebuffer', () => {
    const fb = new Framebuffer(7, 5);
    for (let x0 = -3; x0 <= 9; x0++)
      for (let y0 = -3; y0 <= 7; y0++)
        for (let x1 = -3; x1 <= 9; x1++)
          for (let y1 = -3; y1 <= 7; y1++) {
            fb.clear();
            drawLine(fb, x0, y0, x1, y1, 1);
            const got = written(fb).join(' ');
            const want = expected(fb, x0, y0, x1, y1).join(' ');
            if (got !== want)
              expect({ line: [x0, y0, x1, y1], got }).toEqual({ line: [x0, y0, x1, y1], got: want });
          }
  });

  it('sets the pixels of bresenhamLine for random long lines, clipped, far end points included', () => {
    const fb = new Framebuffer(64, 48);
    const c = fc.integer({ min: -3000, max: 3000 });
    fc.assert(
      fc.property(c, c, c, c, (x0, y0, x1, y1) => {
        fb.clear();
        drawLine(fb, x0, y0, x1, y1, 1);
        expect(written(fb)).toEqual(expected(fb, x0, y0, x1, y1));
      }),
      { seed: 7, numRuns: 300 },
    );
  });

  it('rejects non-integer or out-of-range coordinates with a RangeError', () => {
    const fb = new Framebuffer(4, 4);
    expect(() => drawLine(fb, 0.5, 0, 1, 1, 1)).toThrow(RangeError);
    expect(() => drawLine(fb, 0, NaN, 1, 1, 1)).toThrow(RangeError);
    expect(() => drawLine(fb, 0, 0, 2 ** 21, 1, 1)).toThrow(RangeError);
  });
});

describe('drawLineDepth', () => {
  const INK = packRGBA(255, 0, 0) >>> 0;
  const lit = (fb: Framebuffer): string[] => {
    const out: string[] = [];
    for (let i = 0; i < fb.color.length; i++)
      if (fb.color[i] === INK) out.push(`${i % fb.width},${Math.floor(i / fb.width)}`);
    return out;
  };

  it('draws a horizontal line where nothing is nearer, hides it behind a nearer block, and leaves depth alone', () => {
    const fb = new Framebuffer(20, 5);
    // A block at depth 0.2 over columns 8..11 of row 2; the line lies at depth 0.5.
    for (let x = 8; x < 12; x++) fb.depth[2 * 20 + x] = 0.2;
    drawLineDepth(fb, 0, 2, 0.5, 19, 2, 0.5, INK);
    const want = Array.from({ length: 20 }, (_, x) => x)
      .filter((x) => x < 8 || x >= 12)
      .map((x) => `${x},2`);
    expect(lit(fb).sort()).toEqual(want.sort());
    expect(fb.depth[2 * 20 + 0]).toBe(Infinity);
    expect(fb.depth[2 * 20 + 9]).toBeCloseTo(0.2, 6);
  });

  it('stays visible on a face at the same depth (bias), interpolates z along the line', () => {
    const fb = new Framebuffer(11, 1);
    fb.depth.fill(0.5);
    // z from 0.4 to 0.6: the first half is in front of (or on) the face at 0.5, the rest behind.
    drawLineDepth(fb, 0, 0, 0.4, 10, 0, 0.6, INK);
    expect(lit(fb)).toEqual(['0,0', '1,0', '2,0', '3,0', '4,0', '5,0']);
  });

  it('dashes (dash on, dash off), widens across the minor axis, clips, and ignores non-finite input', () => {
    const fb = new Framebuffer(12, 4);
    drawLineDepth(fb, 0, 1, 0, 11, 1, 0, INK, 2, 3);
    const xs = [0, 1, 2, 6, 7, 8].flatMap((x) => [`${x},1`, `${x},2`]);
    expect(lit(fb).sort()).toEqual(xs.sort());
    const fb2 = new Framebuffer(4, 4);
    drawLineDepth(fb2, -10, -10, 0, 13, 13, 0, INK);
    expect(lit(fb2).sort()).toEqual(['0,0', '1,1', '2,2', '3,3']);
    const fb3 = new Framebuffer(4, 4);
    drawLineDepth(fb3, 0, 0, 0, NaN, 3, 0, INK);
    drawLineDepth(fb3, 0, 0, 0, 3, 3, Infinity, INK);
    drawLineDepth(fb3, 0, 0, 0, 1e9, 3, 0, INK);
    expect(lit(fb3)).toEqual([]);
  });
});
