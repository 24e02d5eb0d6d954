// drawLine, the framebuffer fast path, sets exactly bresenhamLine's pixels (clipped), in every octant.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { bresenhamLine } from '../../src/core';
import { Framebuffer } from '../../src/render/framebuffer';
import { drawLine } from '../../src/render/lines';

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
            if (got !== want) expect({ line: [x0, y0, x1, y1], got }).toEqual({ line: [x0, y0, x1, y1], got: want });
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
