import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Framebuffer, packColor, packRGBA, unpackRGBA } from '../../src/render/framebuffer';

describe('Framebuffer', () => {
  it('stores pixels in ImageData byte order: r, g, b, a at 4·(row·width + x)', () => {
    const fb = new Framebuffer(5, 3);
    fb.set(2, 1, packRGBA(10, 20, 30, 40));
    const i = 4 * (1 * 5 + 2);
    expect([...fb.bytes.slice(i, i + 4)]).toEqual([10, 20, 30, 40]);
    expect(unpackRGBA(fb.get(2, 1))).toEqual([10, 20, 30, 40]);
  });

  it('pack and unpack are inverse on every byte pattern', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 255 }),
        fc.integer({ min: 0, max: 255 }),
        (r, g, b, a) => {
          expect(unpackRGBA(packRGBA(r, g, b, a))).toEqual([r, g, b, a]);
        },
      ),
      { seed: 1 },
    );
  });

  it('ignores writes outside, reads 0 outside, and starts with depth +∞', () => {
    const fb = new Framebuffer(4, 4);
    fb.set(-1, 0, 123);
    fb.set(4, 0, 123);
    fb.set(1.5, 1, 123);
    expect([...fb.color].every((p) => p === 0)).toBe(true);
    expect(fb.get(9, 9)).toBe(0);
    expect([...fb.depth].every((d) => d === Infinity)).toBe(true);
  });

  it('clear sets colour and depth everywhere', () => {
    const fb = new Framebuffer(3, 2);
    fb.clear(packRGBA(1, 2, 3, 4), 0.5);
    expect(new Set(fb.color)).toEqual(new Set([packRGBA(1, 2, 3, 4)]));
    expect(new Set(fb.depth)).toEqual(new Set([0.5]));
  });

  it('blends "over": a·src + (1 − a)·dst, and the order of two blends matters', () => {
    const fb = new Framebuffer(1, 1);
    fb.clear(packRGBA(0, 0, 255, 255));
    fb.blend(0, 0, 1, 0, 0, 0.5);
    expect(unpackRGBA(fb.get(0, 0))).toEqual([128, 0, 128, 255]);
    const a = new Framebuffer(1, 1);
    const b = new Framebuffer(1, 1);
    a.clear(packRGBA(255, 255, 255, 255));
    b.clear(packRGBA(255, 255, 255, 255));
    a.blend(0, 0, 1, 0, 0, 0.5);
    a.blend(0, 0, 0, 0, 1, 0.5);
    b.blend(0, 0, 0, 0, 1, 0.5);
    b.blend(0, 0, 1, 0, 0, 0.5);
    expect(unpackRGBA(a.get(0, 0))).not.toEqual(unpackRGBA(b.get(0, 0)));
  });

  it('never stores NaN-derived garbage: NaN and out-of-range floats clamp', () => {
    expect(unpackRGBA(packColor(NaN, 2, -1, 0.5))).toEqual([0, 255, 0, 128]);
  });

  it('rejects impossible sizes with a RangeError', () => {
    expect(() => new Framebuffer(0, 4)).toThrow(RangeError);
    expect(() => new Framebuffer(2.5, 4)).toThrow(RangeError);
    expect(() => new Framebuffer(1e5, 1e5)).toThrow(RangeError);
  });
});
