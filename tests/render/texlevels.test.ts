// The textured pipeline's prepared levels: packed texels as the framebuffer rounds them, and the uniform blocks
// whose bilinear lookups may take the texel itself (only where no byte can depend on the last bits).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createTexture, sampleBilinear } from '../../src/core';
import { unpackRGBA } from '../../src/render/framebuffer';
import {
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
});
