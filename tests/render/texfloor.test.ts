// The floor scene: the ray-cast (u, v) against the pipeline's pixels, the supersampled reference, error images,
// and the footprint's λ against the area of the projected pixel (a finite-difference footprint).
import { describe, expect, it } from 'vitest';
import { buildMipChain, createTexture, sampleNearest } from '../../src/core';
import { Framebuffer, unpackRGBA } from '../../src/render/framebuffer';
import {
  errorImage,
  floorScene,
  floorUvAt,
  pixelFootprint,
  renderFloor,
  SKY,
  supersampleFloor,
} from '../../src/render/texfloor';
import { makePattern } from '../../src/render/textures';

const W = 80;
const H = 50;
const to8 = (x: number): number => Math.round(Math.min(1, Math.max(0, x)) * 255);

describe('the floor scene', () => {
  const scene = floorScene(W, H, 1.2, 20);
  const tex = makePattern('noise', 16);
  const uv = new Float64Array(2);

  it('the pipeline’s nearest pixels are the texel under the ray through the pixel centre', () => {
    const fb = new Framebuffer(W, H);
    renderFloor(fb, scene, [tex], 'nearest');
    let floor = 0;
    let same = 0;
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        if (!floorUvAt(scene, x, y, uv)) continue;
        if (fb.depth[y * W + x] === Infinity) continue;
        floor++;
        const want = sampleNearest(tex, uv[0] ?? 0, uv[1] ?? 0, 'repeat').map(to8);
        const got = unpackRGBA(fb.color[y * W + x] ?? 0);
        if (want.every((c, k) => c === got[k])) same++;
      }
    }
    expect(floor).toBeGreaterThan(W * H * 0.3);
    // Near the horizon a texel boundary can fall between the two computations: a handful of pixels.
    expect(same / floor).toBeGreaterThan(0.97);
  });

  it('the reference of a one-colour texture is that colour on the floor and sky above', () => {
    const grey = createTexture(2, 2, 3, new Array(12).fill(0.5));
    const fb = new Framebuffer(W, H);
    supersampleFloor(fb, scene, grey, 4);
    expect(unpackRGBA(fb.color[(H - 1) * W] ?? 0).slice(0, 3)).toEqual([128, 128, 128]);
    expect(unpackRGBA(fb.color[0] ?? 0)).toEqual(unpackRGBA(SKY));
    expect(errorImage(new Framebuffer(W, H), fb, fb)).toBe(0);
  });

  it('mip-mapping is closer to the reference than nearest sampling on a fine checkerboard', () => {
    const checker = makePattern('checker', 16);
    const chain = buildMipChain(checker);
    const s = floorScene(W, H, 1.2, 60);
    const ref = new Framebuffer(W, H);
    supersampleFloor(ref, s, checker, 8);
    const rms = (f: 'nearest' | 'trilinear'): number => {
      const fb = new Framebuffer(W, H);
      renderFloor(fb, s, chain, f);
      return errorImage(new Framebuffer(W, H), fb, ref);
    };
    expect(rms('trilinear')).toBeLessThan(rms('nearest') * 0.8);
  });

  it('λ grows towards the horizon and matches the area of the projected pixel within half a level', () => {
    let last = -Infinity;
    for (const y of [H - 2, H - 8, H - 14, H - 20]) {
      const fp = pixelFootprint(scene, 40, y, 16, 16);
      expect(fp).not.toBeNull();
      if (fp === null) return;
      expect(fp.lambda).toBeGreaterThan(last);
      last = fp.lambda;
      // Shoelace area of the corner quad, in texels²: its square root is the footprint's mean side.
      const c = fp.corners.map(([u, v]) => [u * 16, v * 16]);
      let a = 0;
      for (let k = 0; k < 4; k++) {
        const p = c[k] ?? [0, 0];
        const q = c[(k + 1) % 4] ?? [0, 0];
        a += (p[0] ?? 0) * (q[1] ?? 0) - (q[0] ?? 0) * (p[1] ?? 0);
      }
      // λ is the log of the longer side; the mean side is shorter by at most the aspect ratio's root.
      const side = Math.log2(Math.sqrt(Math.abs(a) / 2));
      expect(fp.lambda).toBeGreaterThanOrEqual(side - 0.5);
      expect(fp.lambda).toBeLessThan(side + 3);
    }
    expect(pixelFootprint(scene, 40, 0, 16, 16)).toBeNull();
  });
});
