// The depth-cue passes against the core and brute force: aerial perspective per pixel equals core
// aerialPerspective at the depth buffer's distance; depth of field leaves the focus plane sharp and gives the
// box mean over the circle of confusion (summed by hand); the scene's shadows and the size cue change pixels.
import { describe, expect, it } from 'vitest';
import { aerialPerspective, cocAngle, perspective, windowDepth } from '../../src/core';
import { aerialInto, CUE_SKY, depthOfFieldInto, drawCueScene } from '../../src/render/cues';
import { Framebuffer, packRGBA, unpackRGBA } from '../../src/render/framebuffer';
import { makeCamera } from '../../src/render/pipeline';

const RANGE = { near: 0.1, far: 60 };

describe('aerialInto', () => {
  it('mixes each pixel as core aerialPerspective at its distance (within a byte); the sky stays the sky', () => {
    const fb = new Framebuffer(4, 1);
    const dists = [0.5, 3, 12, Infinity];
    fb.color.fill(packRGBA(230, 110, 40) >>> 0);
    dists.forEach((d, i) => (fb.depth[i] = d === Infinity ? Infinity : windowDepth(d, RANGE)));
    fb.color[3] = packRGBA(...CUE_SKY) >>> 0;
    aerialInto(fb, RANGE.near, RANGE.far, 0.15);
    dists.slice(0, 3).forEach((d, i) => {
      const want = aerialPerspective([230, 110, 40], CUE_SKY, 0.15, d);
      const got = unpackRGBA(fb.color[i]!);
      want.forEach((c, k) => expect(Math.abs((got[k] ?? -9) - c)).toBeLessThanOrEqual(1));
    });
    expect(unpackRGBA(fb.color[3]).slice(0, 3)).toEqual([...CUE_SKY]);
  });
});

describe('depthOfFieldInto', () => {
  it('keeps pixels at the focus distance and blurs the others to the box mean over their circle', () => {
    const W = 21;
    const H = 15;
    const fb = new Framebuffer(W, H);
    const col = (x: number, y: number): number => (x * 37 + y * 11) % 256;
    for (let y = 0; y < H; y++)
      for (let x = 0; x < W; x++) fb.set(x, y, packRGBA(col(x, y), 255 - col(x, y), 9));
    const focus = 2;
    const aperture = 0.02;
    const focalPx = 100;
    // The left half at the focus distance, the right half at 1 m: CoC = 100·0.02·|1 − 0.5| = 1 px … radius 1.
    for (let y = 0; y < H; y++)
      for (let x = 0; x < W; x++) fb.depth[y * W + x] = windowDepth(x < 10 ? focus : 1, RANGE);
    const before = Array.from(fb.color);
    depthOfFieldInto(fb, RANGE.near, RANGE.far, focus, aperture, focalPx);
    const r = Math.round((focalPx * cocAngle(aperture, focus, 1)) / 2);
    expect(r).toBe(1);
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const got = unpackRGBA(fb.color[y * W + x]!);
        if (x < 10) {
          expect(fb.color[y * W + x]).toBe(before[y * W + x]);
          continue;
        }
        let sum = 0;
        let n = 0;
        for (let v = Math.max(0, y - r); v <= Math.min(H - 1, y + r); v++)
          for (let u = Math.max(0, x - r); u <= Math.min(W - 1, x + r); u++) {
            sum += unpackRGBA(before[v * W + u]!)[0];
            n++;
          }
        expect(Math.abs((got[0] ?? -9) - sum / n)).toBeLessThanOrEqual(0.5 + 1e-9);
        expect(got[2]).toBe(9);
      }
    }
  });
});

describe('drawCueScene', () => {
  const camera = makeCamera(
    [0, 0, 0],
    [0, 0, -1],
    [0, 1, 0],
    perspective((50 * Math.PI) / 180, 16 / 9, 0.1, 60),
  );
  const draw = (cues: { shading: boolean; size: boolean; shadows: boolean }): Uint32Array => {
    const fb = new Framebuffer(160, 90);
    drawCueScene(fb, camera, cues);
    return fb.color.slice();
  };
  const ball = packRGBA(235, 117, 46) >>> 0;
  const shadow = packRGBA(56, 69, 41) >>> 0;
  const orange = (p: number): boolean => unpackRGBA(p)[0] > 150 && unpackRGBA(p)[2] < 100;
  const count = (img: Uint32Array, f: (p: number) => boolean): number => img.filter(f).length;
  it('without shading the balls are one flat colour; shadows add their colour; no size cue shows more ball', () => {
    const flat = draw({ shading: false, size: true, shadows: false });
    const sized = count(flat, (p) => p === ball);
    expect(sized).toBeGreaterThan(50);
    expect(count(flat, orange)).toBe(sized);
    expect(count(flat, (p) => p === shadow)).toBe(0);
    expect(count(draw({ shading: false, size: true, shadows: true }), (p) => p === shadow)).toBeGreaterThan(
      20,
    );
    // The top rows show only the far balls: scaled by their distance they take many more of them.
    const top = (img: Uint32Array): number => count(img.subarray(0, 160 * 48), orange);
    expect(top(draw({ shading: false, size: false, shadows: false }))).toBeGreaterThan(3 * top(flat) + 20);
    // Shaded, the balls take many tones.
    const shaded = draw({ shading: true, size: true, shadows: false });
    expect(new Set(shaded.filter(orange)).size).toBeGreaterThan(20);
  });
});
