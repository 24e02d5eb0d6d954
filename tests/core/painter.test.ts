// The painter's algorithm: right where the depth ranges are apart, wrong on the classic failures (measured
// against the z-buffer), and right again after splitting along the planes (BSP order).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bspOrder,
  depthKey,
  paintOwners,
  paintSteps,
  painterOrder,
  polygonPlane,
  polygonTriangles,
  splitPolygon,
  zBuffer,
  type DepthPolygon,
} from '../../src/core';

const W = 24;
const H = 18;
const RANGE = { near: 0, far: 10 };

/** The z-buffer's picture of the polygons (each polygon's fan, owners mapped back to the polygon). */
function zPicture(polys: readonly DepthPolygon[]): Int32Array {
  const tris = polys.flatMap((p) => polygonTriangles(p));
  const src = polys.flatMap((p, i) => polygonTriangles(p).map(() => i));
  const r = zBuffer(tris, W, H, 'opengl', RANGE);
  return r.owner.map((o) => (o < 0 ? -1 : (src[o] ?? -1)));
}

const wrong = (a: Int32Array, b: Int32Array): number => a.reduce((n, v, i) => n + (v !== b[i] ? 1 : 0), 0);

function painted(polys: readonly DepthPolygon[], key: 'farthest' | 'nearest' | 'centroid'): Int32Array {
  return paintOwners(paintSteps(polys, painterOrder(polys, key), key, W, H), W, H);
}

function bspPainted(polys: readonly DepthPolygon[]): Int32Array {
  const b = bspOrder(polys);
  return paintOwners(paintSteps(b.pieces, b.order, 'centroid', W, H), W, H, b.source);
}

// Vertices off the pixel centres (x + 0.13, y + 0.27): no pixel centre lies exactly on an edge, where the
// cut points' rounding would decide the fill rule's tie.
const off = (ps: ReadonlyArray<readonly [number, number, number]>): DepthPolygon =>
  ps.map(([x, y, d]) => [x + 0.13, y + 0.27, d] as const);
// Three sticks, each over the next and under the one after (cyclic overlap).
const sticks: DepthPolygon[] = [
  off([
    [2, 3, 3],
    [22, 3, 7],
    [22, 7, 7],
    [2, 7, 3],
  ]),
  off([
    [16, 1, 3],
    [20, 1, 3],
    [12, 17, 7],
    [8, 17, 7],
  ]),
  off([
    [4, 17, 3],
    [8, 17, 3],
    [12, 1, 7],
    [8, 1, 7],
  ]),
];
// Two triangles that pierce each other.
const pierce: DepthPolygon[] = [
  off([
    [2, 2, 2],
    [20, 4, 8],
    [6, 16, 2],
  ]),
  off([
    [4, 4, 8],
    [22, 8, 2],
    [8, 15, 8],
  ]),
];

describe("painter's algorithm", () => {
  it('sorts back to front by the chosen key, n log n, stable on ties', () => {
    const polys: DepthPolygon[] = [
      [
        [0, 0, 2],
        [4, 0, 2],
        [0, 4, 6],
      ],
      [
        [0, 0, 5],
        [4, 0, 5],
        [0, 4, 5],
      ],
    ];
    expect(depthKey(polys[0]!, 'farthest')).toBe(6);
    expect(depthKey(polys[0]!, 'nearest')).toBe(2);
    expect(depthKey(polys[0]!, 'centroid')).toBeCloseTo(10 / 3, 12);
    expect(painterOrder(polys, 'farthest')).toEqual([0, 1]);
    expect(painterOrder(polys, 'nearest')).toEqual([1, 0]);
    expect(painterOrder(polys, 'centroid')).toEqual([1, 0]);
    expect(painterOrder([polys[1]!, polys[1]!], 'centroid')).toEqual([0, 1]);
  });

  it('equals the z-buffer when the polygons lie in separate depth layers (any key)', () => {
    const rect = fc.tuple(
      fc.integer({ min: 0, max: 20 }),
      fc.integer({ min: 0, max: 14 }),
      fc.integer({ min: 2, max: 10 }),
    );
    fc.assert(
      fc.property(fc.array(rect, { minLength: 1, maxLength: 5 }), (rs) => {
        // Polygon i is a tilted quad whose distances lie in [1 + 1.5 i, 2 + 1.5 i]: the layers never overlap.
        const polys: DepthPolygon[] = rs.map(([x, y, s], i) => [
          [x, y, 1 + 1.5 * i],
          [x + s, y, 1.5 + 1.5 * i],
          [x + s, y + s, 2 + 1.5 * i],
          [x, y + s, 1.5 + 1.5 * i],
        ]);
        const z = zPicture(polys);
        for (const key of ['farthest', 'nearest', 'centroid'] as const)
          expect(wrong(painted(polys, key), z)).toBe(0);
      }),
      { seed: 15, numRuns: 60 },
    );
  });

  it('fails on cyclic overlap and on piercing for every key; splitting (BSP) puts it right', () => {
    for (const scene of [sticks, pierce]) {
      const z = zPicture(scene);
      for (const key of ['farthest', 'nearest', 'centroid'] as const)
        expect(wrong(painted(scene, key), z)).toBeGreaterThan(0);
      const b = bspOrder(scene);
      expect(b.splits).toBeGreaterThan(0);
      expect(wrong(bspPainted(scene), z)).toBe(0);
    }
  });

  it('splitting: both parts lie on their side of the plane and tile the original', () => {
    const plane = polygonPlane(pierce[0]!);
    const { positive, negative } = splitPolygon(pierce[1]!, plane);
    expect(positive).not.toBeNull();
    expect(negative).not.toBeNull();
    const side = (v: readonly number[]): number =>
      plane[0] * v[0]! + plane[1] * v[1]! + plane[2] * v[2]! + plane[3];
    for (const v of positive!) expect(side(v)).toBeGreaterThanOrEqual(-1e-9);
    for (const v of negative!) expect(side(v)).toBeLessThanOrEqual(1e-9);
    const area = (p: readonly (readonly number[])[]): number =>
      p.reduce((s, v, i) => {
        const w = p[(i + 1) % p.length]!;
        return s + v[0]! * w[1]! - w[0]! * v[1]!;
      }, 0) / 2;
    expect(area(positive!) + area(negative!)).toBeCloseTo(area(pierce[1]!), 9);
    // The plane goes through its polygon's vertices.
    for (const v of pierce[0]!) expect(side(v)).toBeCloseTo(0, 9);
  });

  it('refuses polygons with fewer than 3 vertices or no plane', () => {
    expect(() => depthKey([[0, 0, 1]], 'centroid')).toThrow(/at least 3 vertices/);
    expect(() =>
      polygonPlane([
        [0, 0, 1],
        [1, 1, 1],
        [2, 2, 1],
      ]),
    ).toThrow(/collinear/);
  });
});
