// The textured pipeline's prepared levels: packed texels as the framebuffer rounds them, the uniform blocks
// whose bilinear lookups may take the texel itself (only where no byte can depend on the last bits), and the
// block tables (each 2×2 block's bilinear sum as a polynomial in the fractions).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createTexture, sampleBilinear } from '../../src/core';
import { unpackRGBA } from '../../src/render/framebuffer';
import {
  blockTable,
  oneColour,
  packedTexels,
  safelyRounded,
  texLevel,
  to8,
  uniformBlocks,
} from '../../src/render/texlevels';

const ref8 = (x: number): number => Math.round(Math.min(1, Math.max(0, x)) * 255);

describe('prepared texture levels', () => {
  it('packs each texel as the framebuffer rounds it; a grey texture fills all three channels', () => {
    const tex = createTexture(2, 1, 1, [0.25, 1.5]);
    const p = packedTexels(texLevel(tex));
    expect(unpackRGBA(p[0] ?? 0)).toEqual([64, 64, 64, 255]);
    expect(unpackRGBA(p[1] ?? 0)).toEqual([255, 255, 255, 255]);
    expect(texLevel(tex)).toBe(texLevel(tex));
  });

  it('to8 rounds like the reference', () => {
    fc.assert(fc.property(fc.double({ min: -2, max: 2, noNaN: true }), (v) => to8(v) === ref8(v)));
    expect(to8(NaN)).toBe(0);
  });

  it('safelyRounded is false only next to a rounding boundary between two bytes', () => {
    expect(safelyRounded([100.5 / 255], 0)).toBe(false);
    expect(safelyRounded([0.31], 0)).toBe(true);
    expect(safelyRounded([0.5], 0)).toBe(false); // 127.5: between 127 and 128
    expect(safelyRounded([0], 0)).toBe(true);
    expect(safelyRounded([1], 0)).toBe(true);
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -4e-12, max: 4e-12 }),
        (v, d) => (safelyRounded([v], 0) ? to8(v) === to8(v + d) : true),
      ),
    );
  });

  it('a uniform block (repeat neighbours equal, safely rounded) is its texel under any bilinear weights', () => {
    // 4×4, grey blocks of 2×2; the two blocks on a rounding boundary are not uniform, nor are texels whose
    // repeat neighbours lie in another block.
    const v = [0.2, 0.6, 0.5, 0.5]; // 0.5 · 255 + ½ = 128: a boundary, exact in float32
    const data: number[] = [];
    for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) data.push(v[(j >> 1) * 2 + (i >> 1)] ?? 0);
    const tex = createTexture(4, 4, 1, data);
    const u = uniformBlocks(texLevel(tex));
    expect([...u]).toEqual([1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (fx, fy) => {
          // A lookup whose lower-left texel is (0, 0): (u, v) = ((fx + 0.5)/4, (fy + 0.5)/4).
          const s = sampleBilinear(
            tex,
            (Math.min(fx, 0.999) + 0.5) / 4,
            (Math.min(fy, 0.999) + 0.5) / 4,
            'repeat',
          );
          return to8(s[0] ?? 0) === to8(0.2);
        },
      ),
    );
  });

  it('oneColour: the packed colour of a level that is one safely rounded colour, else −1', () => {
    const one = createTexture(2, 2, 3, [0.2, 0.4, 0.6, 0.2, 0.4, 0.6, 0.2, 0.4, 0.6, 0.2, 0.4, 0.6]);
    expect(unpackRGBA(oneColour(texLevel(one)))).toEqual([51, 102, 153, 255]);
    const two = createTexture(2, 1, 1, [0.2, 0.3]);
    expect(oneColour(texLevel(two))).toBe(-1);
    // 127.5 / 255 sits on a rounding boundary: not safely rounded, so not a solid level.
    expect(oneColour(texLevel(createTexture(1, 1, 1, [0.5])))).toBe(-1);
  });

  it('blockTable: the polynomial of each block is the four-weight sum of the core, scaled to bytes', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(1, 2, 4, 8),
        fc.constantFrom(1, 2, 4),
        fc.constantFrom(1, 3, 4),
        fc.array(fc.double({ min: -1, max: 2, noNaN: true }), { minLength: 8 * 4 * 4, maxLength: 8 * 4 * 4 }),
        fc.double({ min: 0, max: 0.999999, noNaN: true }),
        fc.double({ min: 0, max: 0.999999, noNaN: true }),
        (w, h, c, values, fx, fy) => {
          const tex = createTexture(w, h, c, values.slice(0, w * h * c));
          const L = texLevel(tex);
          const tb = blockTable(L);
          if (tb === null) return false;
          for (let j = 0; j < h; j++) {
            for (let i = 0; i < w; i++) {
              // The lookup at texel (i, j) plus the fractions: u·W − ½ = i + fx.
              const u = (i + fx + 0.5) / w;
              const v = (j + fy + 0.5) / h;
              const want = sampleBilinear(tex, u, v, 'repeat');
              for (let k = 0; k < 3; k++) {
                const o = (j * w + i) * 12 + 4 * k;
                const got =
                  (tb[o] ?? NaN) +
                  fx * (tb[o + 1] ?? NaN) +
                  fy * (tb[o + 2] ?? NaN) +
                  fx * fy * (tb[o + 3] ?? NaN);
                // A grey texture: its one channel is red, green and blue.
                const ref = (want[c === 1 ? 0 : k] ?? NaN) * 255 + 0.5;
                if (!(Math.abs(got - ref) <= 1e-11)) return false;
              }
            }
          }
          return true;
        },
      ),
      { seed: 7, numRuns: 200 },
    );
  });

  it('blockTable: none for a level that is not a power of two or larger than 256 × 256; unit flags [0, 1]', () => {
    expect(blockTable(texLevel(createTexture(3, 2, 3, new Array<number>(18).fill(0.5))))).toBeNull();
    expect(blockTable(texLevel(createTexture(512, 256, 1, new Float32Array(512 * 256))))).toBeNull();
    const t = blockTable(texLevel(createTexture(256, 256, 1, new Float32Array(256 * 256))));
    expect(t?.length).toBe(256 * 256 * 12);
    expect(texLevel(createTexture(2, 1, 3, [0, 0.5, 1, 1, 1, 1])).unit).toBe(true);
    expect(texLevel(createTexture(2, 1, 3, [0, 0.5, 1, 1, 1.01, 1])).unit).toBe(false);
  });
});
