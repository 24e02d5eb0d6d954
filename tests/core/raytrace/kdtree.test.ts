// The k-d tree against the brute force on random soups (same triangle, same t), its cells and its input checks.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildKdTree, intersectBruteForce, type Hit, type KdTree } from '../../../src/core';
import { nthSmallest } from '../../../src/core/raytrace/kdtree';

const SEED = 8080;

// As in bvh.test.ts: small integers make shared planes, edges and origins exactly on split planes common.
const coord = fc.oneof(
  fc.integer({ min: -3, max: 3 }),
  fc.integer({ min: -400_000, max: 400_000 }).map((i) => i / 100_000),
);
const point = fc.tuple(coord, coord, coord);
const triangle = fc.tuple(point, point, point);
const axisDir = fc.constantFrom<[number, number, number]>(
  [1, 0, 0],
  [-1, 0, 0],
  [0, 1, 0],
  [0, -1, 0],
  [0, 0, 1],
  [0, 0, -1],
);
const anyDir = fc.tuple(coord, coord, coord).filter(([x, y, z]) => x !== 0 || y !== 0 || z !== 0);
const ray = fc.record({
  o: point,
  d: fc.oneof(axisDir, anyDir),
  tMax: fc.oneof(
    fc.constant(Infinity),
    fc.integer({ min: 1, max: 80 }).map((i) => i / 10),
  ),
});
type Ray = { o: [number, number, number]; d: [number, number, number]; tMax: number };

function soup(
  tris: ReadonlyArray<readonly [readonly number[], readonly number[], readonly number[]]>,
): Float32Array {
  const p = new Float32Array(tris.length * 9);
  tris.forEach(([a, b, c], i) => p.set([...a, ...b, ...c], i * 9));
  return p;
}

function expectSame(kd: KdTree, positions: Float32Array, r: Ray): void {
  const a: Hit = { t: -1, triangle: -1 };
  const b: Hit = { t: -1, triangle: -1 };
  const { o, d, tMax } = r;
  const ha = kd.intersect(o[0], o[1], o[2], d[0], d[1], d[2], tMax, a);
  const hb = intersectBruteForce(positions, o[0], o[1], o[2], d[0], d[1], d[2], tMax, b);
  expect(ha).toBe(hb);
  expect(a).toEqual(b);
}

// Property tests over many soups: generous timeouts, since the machine may be busy.
describe('k-d tree equals brute force', { timeout: 60_000 }, () => {
  for (const maxLeafSize of [1, 4]) {
    it(`random soups and rays (max leaf ${maxLeafSize})`, () => {
      fc.assert(
        fc.property(
          fc.array(triangle, { minLength: 0, maxLength: 60 }),
          fc.array(ray, { minLength: 1, maxLength: 30 }),
          (tris, rays) => {
            const positions = soup(tris);
            const kd = buildKdTree(positions, { maxLeafSize });
            for (const r of rays) expectSame(kd, positions, r);
          },
        ),
        { seed: SEED, numRuns: 300 },
      );
    });
  }

  it('rays aimed at vertices, edge midpoints and centroids', () => {
    fc.assert(
      fc.property(fc.array(triangle, { minLength: 1, maxLength: 40 }), point, (tris, o) => {
        const positions = soup(tris);
        const kd = buildKdTree(positions, { maxLeafSize: 1 });
        for (const [a, b, c] of tris) {
          for (const p of [
            a,
            b,
            c,
            a.map((x, k) => (x + b[k]!) / 2),
            a.map((x, k) => (x + b[k]! + c[k]!) / 3),
          ]) {
            const d: [number, number, number] = [p[0]! - o[0], p[1]! - o[1], p[2]! - o[2]];
            if (d[0] === 0 && d[1] === 0 && d[2] === 0) continue;
            expectSame(kd, positions, { o, d, tMax: Infinity });
          }
        }
      }),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('a triangulated grid hit on shared edges and vertices, and rays lying in split planes', () => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let y = 0; y < 8; y++) {
      for (let x = 0; x < 8; x++) {
        tris.push([
          [x, y, x % 3],
          [x + 1, y, 0],
          [x + 1, y + 1, 1],
        ]);
        tris.push([
          [x, y, x % 3],
          [x + 1, y + 1, 1],
          [x, y + 1, y % 2],
        ]);
      }
    }
    const positions = soup(tris);
    const kd = buildKdTree(positions, { maxLeafSize: 1 });
    for (let i = 0; i <= 16; i++) {
      for (let j = 0; j <= 16; j++) {
        expectSame(kd, positions, { o: [i / 2, j / 2, 5], d: [0, 0, -1], tMax: Infinity });
        expectSame(kd, positions, { o: [i / 2, j / 2, -3], d: [0.25, -0.125, 1], tMax: Infinity });
        expectSame(kd, positions, { o: [i / 2, -1, j / 8], d: [0, 1, 0], tMax: Infinity });
        expectSame(kd, positions, { o: [-1, i / 2, j / 8], d: [1, 0, 0], tMax: Infinity });
      }
    }
  });

  it('empty, one triangle, degenerate triangles', () => {
    const hit: Hit = { t: 7, triangle: 7 };
    const empty = buildKdTree(new Float32Array(0));
    expect(empty.nodeCount).toBe(0);
    expect(empty.intersect(0, 0, 0, 1, 0, 0, Infinity, hit)).toBe(false);
    expect(hit).toEqual({ t: 7, triangle: 7 });
    const one = buildKdTree(
      soup([
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
        ],
      ]),
    );
    expect(one.intersect(0.25, 0.25, 2, 0, 0, -1, Infinity, hit)).toBe(true);
    expect(hit).toEqual({ t: 2, triangle: 0 });
    const degenerate = soup([
      [
        [0, 0, 0],
        [1, 1, 1],
        [2, 2, 2],
      ],
      [
        [3, 3, 3],
        [3, 3, 3],
        [3, 3, 3],
      ],
    ]);
    expect(buildKdTree(degenerate).intersect(1, 1, 5, 0, 0, -1, Infinity, hit)).toBe(false);
  });
});

describe('k-d tree cells', () => {
  it('cells of one level tile the scene box without overlap; straddling triangles are referenced twice', () => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let i = 0; i < 32; i++)
      tris.push([
        [i, 0, 0],
        [i + 1.5, 1, 0],
        [i, 0, 1],
      ]);
    const kd = buildKdTree(soup(tris), { maxLeafSize: 2 });
    expect(kd.triangleCount).toBe(32);
    expect(kd.referenceCount).toBeGreaterThan(32);
    const [root] = kd.nodeBounds(0);
    expect(root).toMatchObject({ min: [0, 0, 0], max: [32.5, 1, 1], triangleCount: 32, leaf: false });
    const level1 = kd.nodeBounds(1);
    expect(level1).toHaveLength(2);
    const [a, b] = level1;
    // The two halves share exactly the split plane on x.
    expect(a!.max[0]).toBe(b!.min[0]);
    expect(a!.min[0]).toBe(0);
    expect(b!.max[0]).toBe(32.5);
    expect(a!.triangleCount + b!.triangleCount).toBeGreaterThan(32);
  });

  it('counts visits and tests, and far fewer tests than brute force', () => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let i = 0; i < 1024; i++)
      tris.push([
        [i, 0, 0],
        [i + 0.5, 1, 0],
        [i, 0, 1],
      ]);
    const kd = buildKdTree(soup(tris));
    const hit: Hit = { t: 0, triangle: -1 };
    for (let i = 0; i < 100; i++) kd.intersect(i * 10.25 + 0.1, 0.2, 5, 0, 0, -1, Infinity, hit);
    expect(kd.stats.rays).toBe(100);
    expect(kd.stats.triangleTests / 100).toBeLessThan(30);
    kd.resetStats();
    expect(kd.stats).toEqual({ rays: 0, nodeVisits: 0, triangleTests: 0 });
  });

  it('rejects bad input', () => {
    expect(() => buildKdTree(new Float32Array(10))).toThrow(/9 floats per triangle/);
    const p = new Float32Array(9);
    p[4] = NaN;
    expect(() => buildKdTree(p)).toThrow(/positions\[4\]/);
    expect(() => buildKdTree(new Float32Array(9), { maxLeafSize: 0 })).toThrow(/maxLeafSize/);
    expect(() => buildKdTree(new Float32Array(9), { maxDepth: -1 })).toThrow(/maxDepth/);
    expect(() =>
      buildKdTree(new Float32Array(9)).intersect(0, 0, 0, 0, 0, 0, 1, { t: 0, triangle: 0 }),
    ).toThrow(/zero vector/);
  });
});

describe('nthSmallest (the k-d build median)', () => {
  it('is the k-th value of the sorted array, with duplicates and negative zeros', () => {
    fc.assert(
      fc.property(
        fc.array(fc.oneof(fc.integer({ min: -5, max: 5 }), fc.double({ min: -1e6, max: 1e6, noNaN: true })), {
          minLength: 1,
          maxLength: 60,
        }),
        fc.nat(),
        (xs, k0) => {
          const k = k0 % xs.length;
          const sorted = [...xs].sort((a, b) => a - b);
          expect(nthSmallest(Float64Array.from(xs), k)).toBe(sorted[k]! + 0);
        },
      ),
      { seed: SEED, numRuns: 500 },
    );
  });
});

describe('k-d tree leaves', () => {
  it('takes a leaf of more triangles than a call takes arguments (150k identical triangles)', () => {
    const n = 150_000;
    const soup = new Float32Array(n * 9);
    for (let t = 0; t < n; t++) soup.set([0, 0, 0, 1, 0, 0, 0, 1, 0], t * 9);
    const kd = buildKdTree(soup);
    const hit: Hit = { t: 0, triangle: -1 };
    expect(kd.intersect(0.25, 0.25, 1, 0, 0, -1, Infinity, hit)).toBe(true);
    expect(hit).toEqual({ t: 1, triangle: 0 });
  });
});
