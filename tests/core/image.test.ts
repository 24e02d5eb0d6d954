import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { pixelAddress, pixelAtByte } from '../../src/core';

describe('pixelAddress', () => {
  it("the lecture grid's bottom-left pixel is the array's last row", () => {
    expect(pixelAddress(0, 0, 16, 12)).toEqual({ row: 11, pixel: 176, byte: 704 });
    expect(pixelAddress(0, 11, 16, 12)).toEqual({ row: 0, pixel: 0, byte: 0 });
    expect(pixelAddress(3, 2, 16, 12, false)).toEqual({ row: 2, pixel: 35, byte: 140 });
  });

  it('every pixel has its own 4-byte slot, and pixelAtByte inverts it', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 40 }),
        fc.integer({ min: 1, max: 40 }),
        fc.boolean(),
        (w, h, yUp) => {
          const seen = new Set<number>();
          for (let y = 0; y < h; y++) {
            for (let x = 0; x < w; x++) {
              const a = pixelAddress(x, y, w, h, yUp);
              expect(a.byte % 4).toBe(0);
              seen.add(a.byte);
              expect(pixelAtByte(a.byte, w, h, yUp)).toEqual([x, y]);
            }
          }
          expect(seen.size).toBe(w * h);
          expect(Math.max(...seen)).toBe(4 * (w * h - 1));
        },
      ),
      { seed: 3, numRuns: 60 },
    );
  });

  it('says what is wrong for bad input', () => {
    expect(() => pixelAddress(16, 0, 16, 12)).toThrow(/outside the image: x must be 0…15/);
    expect(() => pixelAddress(0.5, 0, 16, 12)).toThrow(RangeError);
    expect(() => pixelAddress(NaN, 0, 16, 12)).toThrow(/x must be an integer/);
    expect(() => pixelAtByte(6, 4, 4)).toThrow(/multiple of 4/);
  });
});
