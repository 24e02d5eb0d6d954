// fillTriangle, the framebuffer fast path: the coverage of rasterizeTriangle, the depth test and Gouraud colour.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { rasterizeTriangle } from '../../src/core';
import { Framebuffer, packColor, unpackRGBA } from '../../src/render/framebuffer';
import { fillTriangle, TRIANGLE_VERTEX_STRIDE } from '../../src/render/triangles';

// Exhaustive boxes and property runs: generous on a machine shared with other jobs.
vi.setConfig({ testTimeout: 60_000 });

const W = 24;
const H = 18;

function covered(fb: Framebuffer): string[] {
  const out: string[] = [];
  for (let i = 0; i < fb.depth.length; i++)
    if (fb.depth[i] !== Infinity) out.push(`${i % fb.width},${Math.floor(i / fb.width)}`);
  return out.sort();
}

/** Vertices on the 1/256 subpixel grid (fillTriangle snaps to it), some outside the framebuffer. */
const sub = (lo: number, hi: number) => fc.integer({ min: lo * 256, max: hi * 256 }).map((k) => k / 256);
const coarse = fc.integer({ min: -4 * 4, max: 28 * 4 }).map((k) => k / 4);
const vx = fc.oneof(sub(-6, W + 6), coarse);
const vy = fc.oneof(sub(-6, H + 6), coarse);
const vertex = fc.tuple(vx, vy);

function verts(...ps: Array<[number, number, number?, number?, number?, number?]>): Float32Array {
  const v = new Float32Array(ps.length * TRIANGLE_VERTEX_STRIDE);
  ps.forEach((p, i) =>
    v.set([p[0], p[1], p[2] ?? 0, p[3] ?? 1, p[4] ?? 1, p[5] ?? 1], i * TRIANGLE_VERTEX_STRIDE),
  );
  return v;
}

describe('fillTriangle', () => {
  it('covers exactly rasterizeTriangle on the same (x, row) numbers, clipped to the framebuffer, either winding', () => {
    const fb = new Framebuffer(W, H);
    fc.assert(
      fc.property(vertex, vertex, vertex, fc.boolean(), (a, b, c, flip) => {
        fb.clear();
        const n = flip
          ? fillTriangle(fb, verts(a, c, b), 0, 1, 2)
          : fillTriangle(fb, verts(a, b, c), 0, 1, 2);
        const want = rasterizeTriangle(a, b, c)
          .filter(([x, y]) => x >= 0 && y >= 0 && x < W && y < H)
          .map(([x, y]) => `${x},${y}`)
          .sort();
        expect(covered(fb)).toEqual(want);
        expect(n).toBe(want.length);
      }),
      { seed: 2026, numRuns: 400 },
    );
  });

  it('keeps the nearer surface whatever the drawing order (smaller z wins)', () => {
    const fb = new Framebuffer(W, H);
    const near = verts([0, 0, 0.2, 1, 0, 0], [W, 0, 0.2, 1, 0, 0], [0, H, 0.2, 1, 0, 0]);
    const far = verts([0, 0, 0.7, 0, 0, 1], [W, 0, 0.7, 0, 0, 1], [0, H, 0.7, 0, 0, 1]);
    for (const order of [
      [near, far],
      [far, near],
    ]) {
      fb.clear();
      for (const v of order) fillTriangle(fb, v, 0, 1, 2);
      expect(unpackRGBA(fb.color[fb.index(2, 2)] ?? 0)).toEqual([255, 0, 0, 255]);
      expect(fb.depth[fb.index(2, 2)]).toBeCloseTo(0.2, 6);
    }
  });

  it('interpolates colour and depth linearly (Gouraud): vertex colours at the vertices, the mean at the centroid', () => {
    const fb = new Framebuffer(W, H);
    // Vertices on pixel centres; the centroid (4, 4) is a pixel centre too.
    const v = verts([0, 0, 0, 1, 0, 0], [12, 0, 0.3, 0, 1, 0], [0, 12, 0.6, 0, 0, 1]);
    fillTriangle(fb, v, 0, 1, 2);
    // Within one step of 8 bits: 127.5 may round either way after the float interpolation.
    const near = (x: number, row: number, rgb: [number, number, number]): void => {
      const got = unpackRGBA(fb.color[fb.index(x, row)] ?? 0);
      const want = unpackRGBA(packColor(...rgb));
      got.forEach((c, k) => expect(Math.abs(c - (want[k] ?? 0))).toBeLessThanOrEqual(1));
    };
    expect(fb.color[fb.index(0, 0)]).toBe(packColor(1, 0, 0) >>> 0);
    near(4, 4, [1 / 3, 1 / 3, 1 / 3]);
    expect(fb.depth[fb.index(4, 4)]).toBeCloseTo(0.3, 6);
    near(6, 0, [0.5, 0.5, 0]);
    near(3, 6, [0.25, 0.25, 0.5]);
  });

  it('rejects vertices outside the guard band or non-finite with a RangeError, and draws nothing for zero area', () => {
    const fb = new Framebuffer(4, 4);
    expect(() => fillTriangle(fb, verts([0, 0], [NaN, 0], [0, 1]), 0, 1, 2)).toThrow(RangeError);
    expect(() => fillTriangle(fb, verts([0, 0], [1e6, 0], [0, 1]), 0, 1, 2)).toThrow(RangeError);
    expect(() => fillTriangle(fb, verts([0, 0], [1, 0]), 0, 1, 2)).toThrow(RangeError);
    expect(fillTriangle(fb, verts([0, 0], [1, 1], [3, 3]), 0, 1, 2)).toBe(0);
  });
});
