// The one triangle set-up: fillTriangle, the pipeline's Gouraud path and its per-pixel (Phong) path give identical pixels, those of the core's rasterizeTriangle.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { ortho, rasterizeTriangle } from '../../src/core';
import { Framebuffer } from '../../src/render/framebuffer';
import { render, type Mesh } from '../../src/render/pipeline';
import { fillTriangle, setupTriangle, TRI, TRI_SWAPPED } from '../../src/render/triangles';

vi.setConfig({ testTimeout: 60_000 });

// 64×64 and an orthographic camera of the same size: world (x, y) lands on pixel (x + 31.5, 31.5 − y),
// exact in doubles and floats for vertices on the 1/256 grid (the set-up's snap).
const N = 64;
const camera = {
  view: new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
  projection: ortho(-32, 32, -32, 32, 1, 3),
};
const model = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const COLOUR = [0.4, 0.6, 0.2];

const coord = fc.integer({ min: -8 * 256, max: (N + 8) * 256 }).map((k) => k / 256);
const vertex = fc.tuple(coord, coord);

function pixels(fb: Framebuffer): Map<number, number> {
  const out = new Map<number, number>();
  fb.depth.forEach((d, i) => {
    if (d !== Infinity) out.set(i, fb.color[i] ?? 0);
  });
  return out;
}

function viaPipeline(tri: Array<[number, number]>, perPixel: boolean): { fb: Framebuffer; n: number } {
  const mesh: Mesh = {
    positions: Float32Array.from(tri.flatMap(([x, y]) => [x - 31.5, 31.5 - y, -2])),
    normals: Float32Array.from([0, 0, 1, 0, 0, 1, 0, 0, 1]),
    indices: Uint32Array.from([0, 1, 2]),
  };
  const fb = new Framebuffer(N, N);
  const keep = (_p: Float32Array, _n: Float32Array, c: Float32Array): void => {
    c.set(COLOUR);
  };
  const s = render(fb, mesh, model, camera, {
    cull: 'none',
    color: [0.4, 0.6, 0.2],
    ...(perPixel ? { shadePixel: keep } : {}),
  });
  return { fb, n: s.pixels };
}

describe('one triangle set-up', () => {
  it('fillTriangle, the pipeline and the per-pixel path cover the same pixels with the same colour, those of rasterizeTriangle', () => {
    fc.assert(
      fc.property(vertex, vertex, vertex, (a, b, c) => {
        const direct = new Framebuffer(N, N);
        const n = fillTriangle(
          direct,
          [...a, 0.5, ...COLOUR, ...b, 0.5, ...COLOUR, ...c, 0.5, ...COLOUR],
          0,
          1,
          2,
        );
        const want = rasterizeTriangle(a, b, c)
          .filter(([x, y]) => x >= 0 && y >= 0 && x < N && y < N)
          .map(([x, y]) => (y * N + x) | 0)
          .sort((p, q) => p - q);
        const got = pixels(direct);
        expect([...got.keys()].sort((p, q) => p - q)).toEqual(want);
        expect(n).toBe(want.length);
        for (const perPixel of [false, true]) {
          const p = viaPipeline([a, b, c], perPixel);
          expect(p.n).toBe(n);
          expect(pixels(p.fb)).toEqual(got);
        }
      }),
      { seed: 13, numRuns: 300 },
    );
  });

  it('sets up either winding alike: the swap makes the doubled area positive and the same', () => {
    const v = [0, 0, 10, 0, 0, 10];
    expect(setupTriangle(v, 0, 2, 4, 32, 32)).toBe(1);
    expect(TRI[TRI_SWAPPED]).toBe(0);
    const ccw = [...TRI];
    expect(setupTriangle(v, 0, 4, 2, 32, 32)).toBe(1);
    expect(TRI[TRI_SWAPPED]).toBe(1);
    expect([...TRI].slice(0, 5)).toEqual(ccw.slice(0, 5));
    expect(ccw[4]).toBe(100 * 256 * 256);
    expect(setupTriangle([0, 0, 5, 5, 10, 10], 0, 2, 4, 32, 32)).toBe(0);
    expect(setupTriangle([NaN, 0, 5, 0, 0, 5], 0, 2, 4, 32, 32)).toBe(0);
  });
});
