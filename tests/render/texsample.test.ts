// The renderer's allocation-free samplers against the core's, and a texture drawn enlarged pixel by pixel.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTexture, sampleBilinear, sampleNearest, WRAPS } from '../../src/core';
import { Framebuffer, packColor } from '../../src/render/framebuffer';
import { drawTexture, sampleBilinearInto, sampleNearestInto } from '../../src/render/texsample';
import { makePattern, PATTERNS } from '../../src/render/textures';

const coord = fc.double({ min: -2, max: 3, noNaN: true });

describe('texture samplers for the renderers', () => {
  it('give the core samplers’ values for every wrap mode, one and three channels', () => {
    const grey = createTexture(
      5,
      3,
      1,
      Array.from({ length: 15 }, (_, k) => (k * 7) % 11),
    );
    const rgb = makePattern('noise', 4);
    const out = new Float64Array(4);
    fc.assert(
      fc.property(coord, coord, fc.constantFrom(...WRAPS), (u, v, wrap) => {
        for (const tex of [grey, rgb]) {
          const n = sampleNearestInto(out, tex, u, v, wrap).slice(0, tex.channels);
          expect(Array.from(n)).toEqual(sampleNearest(tex, u, v, wrap));
          const b = Array.from(sampleBilinearInto(out, tex, u, v, wrap).slice(0, tex.channels));
          const ref = sampleBilinear(tex, u, v, wrap);
          b.forEach((x, k) => expect(x).toBeCloseTo(ref[k] ?? NaN, 9));
        }
      }),
      { seed: 21 },
    );
  });

  it('drawTexture with nearest fills each texel’s block of pixels with the texel, v up', () => {
    const tex = createTexture(2, 2, 3, [1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
    const fb = new Framebuffer(4, 4);
    drawTexture(fb, tex, { u0: 0, u1: 1, v0: 0, v1: 1 }, 'nearest', 'clamp');
    // Row 0 of the framebuffer is the top (v near 1): texels (0, 1) blue and (1, 1) white.
    expect(fb.color[0]).toBe(packColor(0, 0, 1) >>> 0);
    expect(fb.color[3]).toBe(packColor(1, 1, 1) >>> 0);
    expect(fb.color[12]).toBe(packColor(1, 0, 0) >>> 0);
    expect(fb.color[15]).toBe(packColor(0, 1, 0) >>> 0);
  });

  it('every pattern is a valid RGB texture of the asked size', () => {
    for (const p of PATTERNS) {
      const t = makePattern(p, 8);
      expect([t.width, t.height, t.channels]).toEqual([8, 8, 3]);
      expect(Array.from(t.data).every((x) => x >= 0 && x <= 1)).toBe(true);
    }
  });
});
