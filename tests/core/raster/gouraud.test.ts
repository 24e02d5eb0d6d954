// Gouraud along the scanline against the closed form for triangles: barycentric interpolation of the vertex colours.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { barycentric, gouraudSteps, orientSign, scanlineFill, type VertexColour } from '../../../src/core';

const v = fc.tuple(fc.integer({ min: 0, max: 20 }), fc.integer({ min: 0, max: 20 }));
const col = fc.tuple(
  fc.double({ min: 0, max: 1, noNaN: true }),
  fc.double({ min: 0, max: 1, noNaN: true }),
  fc.double({ min: 0, max: 1, noNaN: true }),
);

describe('gouraudSteps', () => {
  it('on a triangle every pixel gets the barycentric blend of the vertex colours, and the pixels are scanlineFill’s', () => {
    fc.assert(
      fc.property(v, v, v, col, col, col, (a, b, c, ca, cb, cc) => {
        fc.pre(orientSign(a[0], a[1], b[0], b[1], c[0], c[1]) !== 0);
        const px = [...gouraudSteps([a, b, c], [ca, cb, cc])];
        const spans = scanlineFill([a, b, c]);
        expect(px.length).toBe(spans.reduce((n, s) => n + s.x1 - s.x0 + 1, 0));
        for (const p of px) {
          const [al, be, ga] = barycentric(a, b, c, [p.x, p.y]);
          for (let k = 0; k < 3; k++) {
            expect(p.rgb[k]).toBeCloseTo(al * (ca[k] ?? 0) + be * (cb[k] ?? 0) + ga * (cc[k] ?? 0), 9);
          }
        }
      }),
      { seed: 42, numRuns: 80 },
    );
  });

  it('a worked example: red, green, blue corners; the span ends are edge blends', () => {
    const red: VertexColour = [1, 0, 0];
    const green: VertexColour = [0, 1, 0];
    const blue: VertexColour = [0, 0, 1];
    const px = [
      ...gouraudSteps(
        [
          [0, 0],
          [8, 0],
          [0, 8],
        ],
        [red, green, blue],
      ),
    ];
    const p = px.find((q) => q.x === 2 && q.y === 4);
    // Edge CA (vertex 2 → 0) at y = 4 is half-way: purple; edge BC at y = 4 is half-way: cyan.
    expect(p?.left.rgb).toEqual([0.5, 0, 0.5]);
    expect(p?.right.rgb).toEqual([0, 0.5, 0.5]);
    expect(p?.u).toBe(0.5);
    expect(p?.rgb).toEqual([0.25, 0.25, 0.5]);
  });

  it('refuses a colour list that does not fit', () => {
    expect(() => [
      ...gouraudSteps(
        [
          [0, 0],
          [4, 0],
          [0, 4],
        ],
        [[1, 0, 0]],
      ),
    ]).toThrow(RangeError);
    expect(() => [
      ...gouraudSteps(
        [
          [0, 0],
          [4, 0],
          [0, 4],
        ],
        [
          [1, 0, 0],
          [0, 1, 0],
          [0, NaN, 1],
        ],
      ),
    ]).toThrow(RangeError);
  });
});
