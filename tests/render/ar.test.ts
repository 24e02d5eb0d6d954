// The AR picture's loops against the core: the display's mix is core arMix per pixel (bytes equal), nothing is
// mixed outside the display's field, and the procedural room has its window where the geometry puts it.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arMix, degToRad, hmdEyeCamera } from '../../src/core';
import { arCompositeInto, drawRoomInto, onBlack } from '../../src/render/ar';
import { Framebuffer, packColor, packRGBA, unpackRGBA } from '../../src/render/framebuffer';
import { drawVrObjects } from '../../src/render/stereo';

describe('arCompositeInto', () => {
  it('gives core arMix’s bytes inside the display’s field and T·B outside', () => {
    fc.assert(
      fc.property(
        fc.array(fc.integer({ min: 0, max: 0xffffffff }), { minLength: 24, maxLength: 24 }),
        fc.array(fc.integer({ min: 0, max: 0xffffff }), { minLength: 24, maxLength: 24 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.constantFrom('additive' as const, 'occlusion' as const),
        (layerPx, worldPx, t, op, mode) => {
          const layer = new Framebuffer(6, 4);
          const world = new Framebuffer(6, 4);
          layerPx.forEach(
            (p, i) => (layer.color[i] = packRGBA(p & 255, (p >>> 8) & 255, (p >>> 16) & 255, p >>> 24)),
          );
          worldPx.forEach((p, i) => (world.color[i] = packRGBA(p & 255, (p >>> 8) & 255, (p >>> 16) & 255)));
          const out = new Framebuffer(6, 4);
          const rect = { x0: 1, y0: 1, x1: 5, y1: 3 };
          arCompositeInto(out, layer, world, t, op, mode, rect);
          for (let row = 0; row < 4; row++)
            for (let x = 0; x < 6; x++) {
              const i = row * 6 + x;
              const [r, g, b, a] = unpackRGBA(layer.color[i]!).map((c) => c / 255) as [
                number,
                number,
                number,
                number,
              ];
              const [br, bg, bb] = unpackRGBA(world.color[i]!).map((c) => c / 255) as [
                number,
                number,
                number,
              ];
              const inside = x >= 1 && x < 5 && row >= 1 && row < 3;
              const m = arMix([r, g, b, inside ? a : 0], [br, bg, bb], t, op, mode);
              expect(out.color[i]).toBe(packColor(m[0], m[1], m[2]) >>> 0);
            }
        },
      ),
      { seed: 42, numRuns: 60 },
    );
  });

  it('refuses images of different sizes', () => {
    const a = new Framebuffer(2, 2);
    expect(() =>
      arCompositeInto(a, a, new Framebuffer(3, 2), 1, 1, 'additive', { x0: 0, y0: 0, x1: 2, y1: 2 }),
    ).toThrow(RangeError);
  });
});

describe('drawRoomInto', () => {
  it('fills every pixel opaque; the window (sky) is left of the centre above the eye, the floor below', () => {
    const fb = new Framebuffer(160, 100);
    fb.clear(0);
    drawRoomInto(fb, degToRad(110));
    for (let i = 0; i < fb.color.length; i++) expect(unpackRGBA(fb.color[i]!)[3]).toBe(255);
    // The window's middle, x = −1 m and y = 1.75 m on the back wall 4 m ahead (a mullion at x = −1).
    const f = 80 / Math.tan(degToRad(55));
    const col = Math.round(80 + (f * -1.3) / 4);
    const row = Math.round(50 - (f * (1.75 - 1.6)) / 4);
    const [r, , b] = unpackRGBA(fb.color[row * 160 + col]!);
    expect(b).toBeGreaterThan(r + 30);
    const [fr, , fbl] = unpackRGBA(fb.color[95 * 160 + 80]!);
    expect(fr).toBeGreaterThan(fbl + 30); // the wooden floor
  });
});

describe('drawVrObjects', () => {
  it('leaves the background transparent and covers the objects opaque', () => {
    const fb = new Framebuffer(64, 64);
    const cam = hmdEyeCamera('left', { ipd: 0.063, fov: degToRad(90), cant: 0, near: 0.05, far: 50 });
    const n = drawVrObjects(fb, cam);
    expect(n).toBeGreaterThan(0);
    let opaque = 0;
    let clear = 0;
    for (const p of fb.color) {
      const a = unpackRGBA(p)[3];
      if (a === 255) opaque++;
      else if (a === 0) clear++;
    }
    expect(opaque + clear).toBe(64 * 64);
    expect(clear).toBeGreaterThan(opaque);
    const before = Array.from(fb.color);
    onBlack(fb);
    fb.color.forEach((p, i) => {
      const [r, g, b, a] = unpackRGBA(p);
      expect(a).toBe(255);
      if (unpackRGBA(before[i]!)[3] === 0) expect([r, g, b]).toEqual([0, 0, 0]);
      else expect(p).toBe(before[i]);
    });
  });
});
