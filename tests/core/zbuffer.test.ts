// The z-buffer against a per-pixel brute force (nearest fragment wins, the first drawn keeps a tie), a worked
// example by hand, and the two depth conventions giving the same picture.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  depthClearValue,
  rasterizeTriangle,
  storedDepth,
  zBuffer,
  zBufferAfter,
  zBufferSteps,
  type DepthTriangle,
} from '../../src/core';

const SEED = { seed: 15 };
const RANGE = { near: 0, far: 10 };
const W = 16;
const H = 12;

/** Per pixel: every triangle covering it and its distance there (plane through the three vertices). */
function bruteForce(tris: readonly DepthTriangle[], w: number, h: number): Int32Array {
  const best = new Float64Array(w * h).fill(Infinity);
  const owner = new Int32Array(w * h).fill(-1);
  tris.forEach((t, i) => {
    // The distance at (x, y) from the plane's equation, solved with Cramer's rule (not barycentric weights).
    const [ax, ay, az] = t.a;
    const [bx, by, bz] = t.b;
    const [cx, cy, cz] = t.c;
    const det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    const gx = ((bz - az) * (cy - ay) - (cz - az) * (by - ay)) / det;
    const gy = ((bx - ax) * (cz - az) - (cx - ax) * (bz - az)) / det;
    for (const [x, y] of rasterizeTriangle(t.a, t.b, t.c)) {
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      const d = az + gx * (x - ax) + gy * (y - ay);
      const p = y * w + x;
      // Strictly nearer (with a little slack for rounding): on a tie the earlier triangle stays.
      if (d < (best[p] ?? 0) - 1e-9) {
        best[p] = d;
        owner[p] = i;
      }
    }
  });
  return owner;
}

const coord = fc.integer({ min: -2, max: 18 });
const dist = fc.double({ min: 0.5, max: 9.5, noNaN: true });
const vertex = fc.tuple(coord, coord, dist).map(([x, y, d]) => [x, y, d] as const);
const triangle = fc.record({ a: vertex, b: vertex, c: vertex });

describe('zBuffer', () => {
  it('a worked example: a near square half over a far one', () => {
    // Far triangle at distance 8 (x + y < 12), near one at 2 (x, y ≥ 4, x + y < 16).
    const far: DepthTriangle = { a: [0, 0, 8], b: [12, 0, 8], c: [0, 12, 8] };
    const near: DepthTriangle = { a: [4, 4, 2], b: [12, 4, 2], c: [4, 12, 2] };
    for (const conv of ['summary', 'opengl'] as const) {
      const r = zBuffer([far, near], W, H, conv, RANGE);
      // (1, 1): only the far one; (4, 4): both, near wins; (5, 2): only the far; (15, 11): none.
      expect(r.owner[1 * W + 1]).toBe(0);
      expect(r.owner[4 * W + 4]).toBe(1);
      expect(r.owner[2 * W + 5]).toBe(0);
      expect(r.owner[11 * W + 15]).toBe(-1);
      expect(r.depth[4 * W + 4]).toBe(conv === 'summary' ? -2 : 0.2);
      expect(r.depth[1 * W + 1]).toBe(conv === 'summary' ? -8 : 0.8);
      expect(r.depth[11 * W + 15]).toBe(conv === 'summary' ? -Infinity : 1);
    }
    // Drawn the other way round the picture is the same, but the far triangle's fragments fail there.
    const steps = [...zBufferSteps([near, far], W, H, 'summary', RANGE)];
    const at44 = steps.filter((s) => s.x === 4 && s.y === 4);
    expect(at44.map((s) => [s.tri, s.incoming, s.stored, s.pass])).toEqual([
      [0, -2, -Infinity, true],
      [1, -8, -2, false],
    ]);
  });

  it('equals the per-pixel nearest fragment (brute force), in both conventions', () => {
    fc.assert(
      fc.property(fc.array(triangle, { minLength: 1, maxLength: 5 }), (tris) => {
        const ref = bruteForce(tris, W, H);
        for (const conv of ['summary', 'opengl'] as const) {
          const r = zBuffer(tris, W, H, conv, RANGE);
          const diff: number[] = [];
          r.owner.forEach((o, p) => {
            if (o !== ref[p]) diff.push(p);
          });
          expect(diff).toEqual([]);
        }
      }),
      { ...SEED, numRuns: 150 },
    );
  });

  it('stores −distance in the summary form and the [0, 1] depth in OpenGL form; clear values −∞ and 1', () => {
    expect(depthClearValue('summary')).toBe(-Infinity);
    expect(depthClearValue('opengl')).toBe(1);
    expect(storedDepth(3, 'summary', RANGE)).toBe(-3);
    expect(storedDepth(3, 'opengl', { near: 1, far: 5 })).toBe(0.5);
    fc.assert(
      fc.property(fc.array(triangle, { minLength: 1, maxLength: 4 }), (tris) => {
        const a = zBuffer(tris, W, H, 'summary', RANGE);
        const b = zBuffer(tris, W, H, 'opengl', RANGE);
        a.depth.forEach((z, p) => {
          if (z === -Infinity) expect(b.depth[p]).toBe(1);
          else expect(b.depth[p]).toBeCloseTo(-z / 10, 12);
        });
      }),
      SEED,
    );
  });

  it('the trace: one step per covered pixel, a pass exactly where the fragment is nearer than the stored one', () => {
    fc.assert(
      fc.property(fc.array(triangle, { minLength: 1, maxLength: 4 }), (tris) => {
        const steps = [...zBufferSteps(tris, W, H, 'opengl', RANGE)];
        const covered = tris.reduce(
          (n, t) =>
            n +
            rasterizeTriangle(t.a, t.b, t.c).filter(([x, y]) => x >= 0 && y >= 0 && x < W && y < H).length,
          0,
        );
        expect(steps.length).toBe(covered);
        steps.forEach((s, i) => {
          expect(s.index).toBe(i);
          // The stored value is what the buffer held after the steps before.
          const before = zBufferAfter(steps, W, H, 'opengl', i);
          expect(s.stored).toBe(before.depth[s.y * W + s.x]);
          expect(s.pass).toBe(s.incoming < s.stored);
        });
      }),
      { ...SEED, numRuns: 30 },
    );
  });

  it('refuses distances outside (near, far), a bad grid and an empty range', () => {
    const t: DepthTriangle = { a: [0, 0, 12], b: [4, 0, 2], c: [0, 4, 2] };
    expect(() => zBuffer([t], W, H, 'summary', RANGE)).toThrow(/between near 0 and far 10/);
    expect(() => zBuffer([], 0, H, 'summary', RANGE)).toThrow(RangeError);
    expect(() => zBuffer([], W, H, 'summary', { near: 3, far: 3 })).toThrow(/near must be less than far/);
    expect(() => zBuffer([{ ...t, a: [0, 0, Number.NaN] }], W, H, 'opengl', RANGE)).toThrow(RangeError);
  });
});
