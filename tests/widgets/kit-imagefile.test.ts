// Own images: the size cap, the byte order into a texture (row 0 at the bottom), the box resampling, and the
// models keeping an image beside (not in) the link.
import { describe, expect, it } from 'vitest';
import { resampleTexture, texel } from '../../src/core';
import { defaults, encodeParams } from '../../src/services/params';
import { fitSize, rgbaToTexture } from '../../src/widgets/kit/imagefile';
import * as magnify from '../../src/widgets/texture-magnify/model';

describe('own images', () => {
  it('scales down to at most 1024 on the longer side, keeping the aspect; small images stay', () => {
    expect(fitSize(4096, 2048)).toEqual({ w: 1024, h: 512, scaled: true });
    expect(fitSize(300, 5000)).toEqual({ w: 61, h: 1024, scaled: true });
    expect(fitSize(640, 480)).toEqual({ w: 640, h: 480, scaled: false });
  });

  it('the top row of the image becomes the texture row at v = 1', () => {
    // 1×2 image: top pixel red, bottom pixel blue.
    const t = rgbaToTexture(1, 2, [255, 0, 0, 255, 0, 0, 255, 255]);
    expect(texel(t, 0, 1)).toEqual([1, 0, 0]);
    expect(texel(t, 0, 0)).toEqual([0, 0, 1]);
  });

  it('resampling is the box filter: each new texel the mean of the old ones in its cell', () => {
    const t = rgbaToTexture(4, 2, [
      ...[0, 0, 0, 255, 255, 255, 255, 255, 51, 51, 51, 255, 102, 102, 102, 255],
      ...[0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255],
    ]);
    const r = resampleTexture(t, 2, 1);
    expect(texel(r, 0, 0)[0]).toBeCloseTo((0 + 1 + 0 + 0) / 4, 6);
    expect(texel(r, 1, 0)[0]).toBeCloseTo((0.2 + 0.4 + 0 + 0) / 4, 6);
    // Enlarging copies the texel under each new centre.
    const big = resampleTexture(r, 4, 2);
    expect(texel(big, 1, 1)[0]).toBeCloseTo(0.25, 6);
    expect(texel(big, 2, 0)[0]).toBeCloseTo(0.15, 6);
  });

  it('a widget shows the own image at its size; a pattern choice puts the pattern back; the link stays', () => {
    const s0 = magnify.model.init(defaults(magnify.params));
    const img = rgbaToTexture(2, 2, [255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255]);
    const s1 = magnify.reduce(s0, { type: 'image', image: img });
    const v = magnify.derive(s1);
    expect(v.tex.width).toBe(s0.n);
    expect(texel(v.tex, 0, 0)).toEqual([1, 0, 0]);
    expect(encodeParams(magnify.params, magnify.model.toParams(s1))).toBe(
      encodeParams(magnify.params, magnify.model.toParams(s0)),
    );
    const s2 = magnify.reduce(s1, { type: 'set', values: { pattern: 'checker' } });
    expect(s2.image).toBeNull();
    expect(magnify.reduce(s1, { type: 'set', values: { n: 8 } }).image).toBe(img);
  });
});
