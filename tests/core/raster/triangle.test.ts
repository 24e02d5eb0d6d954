// Triangle rasterisation: equal to the scanline fill, tiles without gaps or overlaps, and its trace and weights.
import { describe, expect, it, vi } from 'vitest';
import fc from 'fast-check';
import { vec2 } from 'gl-matrix';
import {
  barycentric,
  edgeFunctions,
  rasterizeTriangle,
  scanlineFill,
  triangleSamples,
  type Pixel,
} from '../../../src/core';
import { referenceCoverage, sortedKeys, spanPixels } from './reference';

// Exhaustive boxes and property runs: generous on a machine shared with other jobs.
vi.setConfig({ testTimeout: 60_000 });

const params = { seed: 1337, numRuns: 300 };
type V = [number, number];

const keys = (ps: Pixel[]): string[] => ps.map((p) => `${p[0]},${p[1]}`).sort();
const intV = fc.tuple(fc.integer({ min: -10, max: 10 }), fc.integer({ min: -10, max: 10 }));
const q = fc.integer({ min: -48, max: 48 }).map((k) => k / 4);
const quarterV = fc.tuple(q, q);
const r = fc.double({ min: -12, max: 12, noNaN: true, noDefaultInfinity: true });
const realV = fc.tuple(r, r);
const anyV = fc.oneof(intV, quarterV, realV);
const exactV = fc.oneof(intV, quarterV);

describe('rasterizeTriangle', () => {
  it('covers the same set as scanlineFill and the exact even-odd reference, either winding', () => {
    fc.assert(
      fc.property(anyV, anyV, anyV, (a, b, c) => {
        const got = keys(rasterizeTriangle(a, b, c));
        expect(got).toEqual(sortedKeys(spanPixels(scanlineFill([a, b, c]))));
        expect(got).toEqual(sortedKeys(referenceCoverage([a, b, c])));
        expect(keys(rasterizeTriangle(a, c, b))).toEqual(got);
      }),
      params,
    );
  });

  it('tiles a triangulated, jittered rectangle: every pixel exactly once', () => {
    // Jitter below a quarter cell per coordinate keeps every quad convex, so both diagonals triangulate it.
    const jit = fc.double({ min: -0.2, max: 0.2, noNaN: true });
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 5 }),
        fc.integer({ min: 1, max: 5 }),
        fc.array(fc.tuple(jit, jit), {
          minLength: 36,
          maxLength: 36,
        }),
        fc.array(fc.boolean(), { minLength: 25, maxLength: 25 }),
        (nx, ny, jitter, diagonals) => {
          const cell = 4;
          const grid: V[][] = [];
          for (let j = 0; j <= ny; j++) {
            const row: V[] = [];
            for (let i = 0; i <= nx; i++) {
              const interior = i > 0 && i < nx && j > 0 && j < ny;
              const [jx, jy] = jitter[j * 6 + i] ?? [0, 0];
              row.push(interior ? [i * cell + jx * cell, j * cell + jy * cell] : [i * cell, j * cell]);
            }
            grid.push(row);
          }
          const count = new Map<string, number>();
          const at = (i: number, j: number): V => grid[j]?.[i] ?? [0, 0];
          for (let j = 0; j < ny; j++) {
            for (let i = 0; i < nx; i++) {
              const [p00, p10, p11, p01] = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
              const tris: V[][] = diagonals[j * 5 + i]
                ? [
                    [p00, p10, p11],
                    [p00, p11, p01],
                  ]
                : [
                    [p00, p10, p01],
                    [p10, p11, p01],
                  ];
              for (const [a, b, c] of tris) {
                for (const p of rasterizeTriangle(a ?? [0, 0], b ?? [0, 0], c ?? [0, 0])) {
                  const k = `${p[0]},${p[1]}`;
                  count.set(k, (count.get(k) ?? 0) + 1);
                }
              }
            }
          }
          expect(count.size).toBe(nx * cell * ny * cell);
          for (const [k, n] of count) {
            const [x, y] = k.split(',').map(Number) as [number, number];
            expect(x >= 0 && x < nx * cell && y >= 0 && y < ny * cell && n === 1, k).toBe(true);
          }
        },
      ),
      { seed: 99, numRuns: 60 },
    );
  });

  it('never covers a pixel twice from two triangles that share an edge, and misses none of their union', () => {
    fc.assert(
      fc.property(exactV, exactV, exactV, exactV, (a, b, c, d) => {
        // c and d on opposite sides of ab (exact in these small dyadic numbers): the triangles do not overlap.
        const side = (p: V): number => (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
        fc.pre(side(c) * side(d) < 0);
        const t1 = new Set(keys(rasterizeTriangle(a, b, c)));
        const t2 = keys(rasterizeTriangle(b, a, d));
        for (const k of t2) expect(t1.has(k), k).toBe(false);
        // The quad a-c-b-d is simple, and its even-odd fill is the union of the two.
        expect([...t1, ...t2].sort()).toEqual(sortedKeys(referenceCoverage([a, c, b, d])));
      }),
      params,
    );
  });

  it('owns left and bottom edges: the unit-square halves share the diagonal without a gap', () => {
    // Square [0, 2]²: pixels (0, 0), (1, 0), (0, 1), (1, 1); the diagonal (0,0)-(2,2) passes through (1, 1).
    const lower = rasterizeTriangle([0, 0], [2, 0], [2, 2]);
    const upper = rasterizeTriangle([0, 0], [2, 2], [0, 2]);
    expect(lower).toEqual([
      [0, 0],
      [1, 0],
      [1, 1],
    ]);
    expect(upper).toEqual([[0, 1]]);
  });

  it('accepts gl-matrix vec2 and gives nothing for a degenerate triangle', () => {
    const px = rasterizeTriangle(vec2.fromValues(0, 0), vec2.fromValues(4, 0), vec2.fromValues(0, 4));
    expect(px.length).toBe(10);
    expect(rasterizeTriangle([0, 0], [2, 2], [5, 5])).toEqual([]);
    expect(rasterizeTriangle([1, 1], [1, 1], [1, 1])).toEqual([]);
  });

  it('rejects non-finite coordinates and non-points with a RangeError', () => {
    expect(() => rasterizeTriangle([0, NaN], [1, 0], [0, 1])).toThrow(RangeError);
    expect(() => rasterizeTriangle([0, 0], [Infinity, 0], [0, 1])).toThrow(RangeError);
    expect(() => rasterizeTriangle([0], [1, 0], [0, 1])).toThrow(RangeError);
    expect(() => barycentric([0, 0], [1, 1], [2, 2], [0, 0])).toThrow(RangeError);
  });
});

describe('edgeFunctions, triangleSamples and barycentric', () => {
  it('marks the inside samples exactly as rasterizeTriangle does, with a reason for each', () => {
    fc.assert(
      fc.property(anyV, anyV, anyV, (a, b, c) => {
        const samples = triangleSamples(a, b, c);
        expect(keys(samples.filter((s) => s.inside).map((s) => [s.x, s.y]))).toEqual(
          keys(rasterizeTriangle(a, b, c)),
        );
        for (const s of samples) {
          const v = s.verdicts;
          if (s.reason === 'interior') expect(v).toEqual(['inside', 'inside', 'inside']);
          if (s.reason === 'outside') expect(v[s.edge ?? -1]).toBe('outside');
          if (s.reason === 'tie-owned')
            expect(v.every((x) => x === 'inside' || x === 'on-edge-owned')).toBe(true);
          if (s.reason === 'tie-not-owned') expect(v[s.edge ?? -1]).toBe('on-edge-not-owned');
        }
      }),
      params,
    );
  });

  it('signs the edge functions positive inside and names the owned edges', () => {
    // Clockwise input: the functions are negated so that the interior stays positive.
    const info = edgeFunctions([0, 0], [0, 4], [4, 0]);
    expect(info.winding).toBe('cw');
    expect(info.area2).toBe(-16);
    expect(info.edges.map((e) => [e.name, e.kind, e.owned])).toEqual([
      ['AB', 'left', true],
      ['BC', 'right', false],
      ['CA', 'bottom', true],
    ]);
    for (const e of info.edges) expect(e.A * 1 + e.B * 1 + e.C).toBeGreaterThan(0);
    const tie = triangleSamples([0, 0], [0, 4], [4, 0]).find((s) => s.x === 2 && s.y === 2);
    expect(tie).toMatchObject({ inside: false, reason: 'tie-not-owned', edge: 1 });
    const corner = triangleSamples([0, 0], [0, 4], [4, 0]).find((s) => s.x === 0 && s.y === 0);
    expect(corner).toMatchObject({ inside: true, reason: 'tie-owned' });
  });

  it('gives barycentric weights that sum to 1 and rebuild the point', () => {
    fc.assert(
      fc.property(intV, intV, intV, realV, (a, b, c, p) => {
        fc.pre((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) !== 0);
        const [al, be, ga] = barycentric(a, b, c, p);
        expect(al + be + ga).toBeCloseTo(1, 9);
        expect(al * a[0] + be * b[0] + ga * c[0]).toBeCloseTo(p[0], 6);
        expect(al * a[1] + be * b[1] + ga * c[1]).toBeCloseTo(p[1], 6);
      }),
      params,
    );
    for (const w of barycentric([0, 0], [3, 0], [0, 3], [1, 1])) expect(w).toBeCloseTo(1 / 3, 12);
  });
});
