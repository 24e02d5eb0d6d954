// The BVH (both strategies) against the brute force on random soups: the same triangle and the same t, plus its structure and work counters.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildBVH, intersectBruteForce, type BVH, type Hit } from '../../../src/core';

const SEED = 424242;

// Coordinates: often small integers (so that triangles share edges and planes, and ray origins sit exactly
// on box faces, where 0 · Infinity = NaN appears for axis-parallel rays), otherwise a fine grid.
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
const direction = fc.oneof(axisDir, anyDir);
const ray = fc.record({
  o: point,
  d: direction,
  tMax: fc.oneof(
    fc.constant(Infinity),
    fc.integer({ min: 1, max: 80 }).map((i) => i / 10),
  ),
});

function soup(
  tris: ReadonlyArray<readonly [readonly number[], readonly number[], readonly number[]]>,
): Float32Array {
  const p = new Float32Array(tris.length * 9);
  tris.forEach(([a, b, c], i) => p.set([...a, ...b, ...c], i * 9));
  return p;
}

type Ray = { o: [number, number, number]; d: [number, number, number]; tMax: number };

/** BVH and brute force give the same boolean, the same triangle and the same t (bit for bit). */
function expectSame(bvh: BVH, positions: Float32Array, r: Ray): void {
  const a: Hit = { t: -1, triangle: -1 };
  const b: Hit = { t: -1, triangle: -1 };
  const { o, d, tMax } = r;
  const ha = bvh.intersect(o[0], o[1], o[2], d[0], d[1], d[2], tMax, a);
  const hb = intersectBruteForce(positions, o[0], o[1], o[2], d[0], d[1], d[2], tMax, b);
  expect(ha).toBe(hb);
  expect(a).toEqual(b);
  // The binary walk over the same tree (the 4-wide intersect's reference) agrees too.
  const c: Hit = { t: -1, triangle: -1 };
  expect(bvh.intersectBinary(o[0], o[1], o[2], d[0], d[1], d[2], tMax, c)).toBe(hb);
  expect(c).toEqual(b);
  if (ha) {
    expect(a.t).toBeGreaterThan(0);
    expect(a.t).toBeLessThan(tMax);
  }
}

const configs = [
  { strategy: 'sah' as const },
  { strategy: 'median' as const },
  { strategy: 'sah' as const, maxLeafSize: 1 },
  { strategy: 'median' as const, maxLeafSize: 1 },
  { strategy: 'sah' as const, maxLeafSize: 16 },
];

// Property tests over many soups: generous timeouts, since the machine may be busy.
describe('BVH equals brute force', { timeout: 60_000 }, () => {
  for (const options of configs) {
    it(`random soups and rays (${options.strategy}, max leaf ${options.maxLeafSize ?? 'default'})`, () => {
      fc.assert(
        fc.property(
          fc.array(triangle, { minLength: 0, maxLength: 60 }),
          fc.array(ray, { minLength: 1, maxLength: 30 }),
          (tris, rays) => {
            const positions = soup(tris);
            const bvh = buildBVH(positions, options);
            for (const r of rays) expectSame(bvh, positions, r);
          },
        ),
        { seed: SEED, numRuns: 250 },
      );
    });
  }

  it('rays aimed at vertices, edge midpoints and centroids of the soup (shared edges, ties)', () => {
    fc.assert(
      fc.property(
        fc.array(triangle, { minLength: 1, maxLength: 40 }),
        point,
        fc.constantFrom('sah' as const, 'median' as const),
        (tris, o, strategy) => {
          const positions = soup(tris);
          const bvh = buildBVH(positions, { strategy });
          for (const [a, b, c] of tris) {
            const targets = [
              a,
              b,
              c,
              a.map((x, k) => (x + b[k]!) / 2),
              a.map((x, k) => (x + b[k]! + c[k]!) / 3),
            ];
            for (const p of targets) {
              const d: [number, number, number] = [p[0]! - o[0], p[1]! - o[1], p[2]! - o[2]];
              if (d[0] === 0 && d[1] === 0 && d[2] === 0) continue;
              expectSame(bvh, positions, { o, d, tMax: Infinity });
            }
          }
        },
      ),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('a triangulated grid in z = 0 hit exactly on its shared edges and vertices: the lower index wins in both', () => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let y = 0; y < 8; y++) {
      for (let x = 0; x < 8; x++) {
        tris.push([
          [x, y, 0],
          [x + 1, y, 0],
          [x + 1, y + 1, 0],
        ]);
        tris.push([
          [x, y, 0],
          [x + 1, y + 1, 0],
          [x, y + 1, 0],
        ]);
      }
    }
    const positions = soup(tris);
    for (const options of configs) {
      const bvh = buildBVH(positions, options);
      for (let i = 0; i <= 16; i++) {
        for (let j = 0; j <= 16; j++) {
          expectSame(bvh, positions, { o: [i / 2, j / 2, 3], d: [0, 0, -1], tMax: Infinity });
          expectSame(bvh, positions, { o: [i / 2, j / 2, -3], d: [0.25, -0.125, 1], tMax: Infinity });
          // In the grid's plane: parallel to every triangle, never a hit.
          expectSame(bvh, positions, { o: [i / 2, j / 2, 0], d: [1, 0, 0], tMax: Infinity });
        }
      }
    }
    // On a shared diagonal both triangles give the same t: the lower index is the answer.
    const hit: Hit = { t: 0, triangle: -1 };
    expect(buildBVH(positions).intersect(0.5, 0.5, 3, 0, 0, -1, Infinity, hit)).toBe(true);
    expect(hit).toEqual({ t: 3, triangle: 0 });
  });

  it('identical duplicates: the lowest index wins', () => {
    const t: [number[], number[], number[]] = [
      [0, 0, 0],
      [1, 0, 0],
      [0, 1, 0],
    ];
    const positions = soup([
      [
        [5, 5, 5],
        [6, 5, 5],
        [5, 6, 5],
      ],
      t,
      t,
      t,
    ]);
    const hit: Hit = { t: 0, triangle: -1 };
    for (const options of configs) {
      expect(buildBVH(positions, options).intersect(0.2, 0.2, 1, 0, 0, -1, Infinity, hit)).toBe(true);
      expect(hit).toEqual({ t: 1, triangle: 1 });
    }
  });

  it('tMax cuts: a hit at exactly tMax does not count, just beyond it does', () => {
    const positions = soup([
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
      [
        [0, 0, -1],
        [1, 0, -1],
        [0, 1, -1],
      ],
    ]);
    const bvh = buildBVH(positions);
    const hit: Hit = { t: 0, triangle: -1 };
    expect(bvh.intersect(0.2, 0.2, 1, 0, 0, -1, 1, hit)).toBe(false);
    expect(bvh.intersect(0.2, 0.2, 1, 0, 0, -1, 1.5, hit)).toBe(true);
    expect(hit).toEqual({ t: 1, triangle: 0 });
    expect(bvh.intersect(0.2, 0.2, -0.5, 0, 0, -1, Infinity, hit)).toBe(true);
    expect(hit).toEqual({ t: 0.5, triangle: 1 });
  });

  it('zero triangles never hit; one triangle hits from both sides; degenerate triangles never hit', () => {
    const hit: Hit = { t: 7, triangle: 7 };
    const empty = buildBVH(new Float32Array(0));
    expect(empty.nodeCount).toBe(0);
    expect(empty.depth).toBe(0);
    expect(empty.nodeBounds(0)).toEqual([]);
    expect(empty.intersect(0, 0, 0, 1, 0, 0, Infinity, hit)).toBe(false);
    expect(intersectBruteForce(new Float32Array(0), 0, 0, 0, 1, 0, 0, Infinity, hit)).toBe(false);
    expect(hit).toEqual({ t: 7, triangle: 7 }); // a miss leaves hit alone

    const one = buildBVH(
      soup([
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
        ],
      ]),
    );
    expect(one.nodeCount).toBe(1);
    expect(one.intersect(0.25, 0.25, 2, 0, 0, -1, Infinity, hit)).toBe(true);
    expect(hit).toEqual({ t: 2, triangle: 0 });
    expect(one.intersect(0.25, 0.25, -2, 0, 0, 1, Infinity, hit)).toBe(true);
    expect(one.intersect(0.25, 0.25, 2, 0, 0, 1, Infinity, hit)).toBe(false);

    const degenerate = soup([
      [
        [0, 0, 0],
        [1, 1, 1],
        [2, 2, 2],
      ], // collinear
      [
        [0, 0, 0],
        [0, 0, 0],
        [1, 0, 0],
      ], // a repeated vertex
      [
        [3, 3, 3],
        [3, 3, 3],
        [3, 3, 3],
      ], // a point
    ]);
    for (const options of configs) {
      const bvh = buildBVH(degenerate, options);
      for (const [o, d] of [
        [
          [1, 1, 5],
          [0, 0, -1],
        ],
        [
          [1, 1, 1],
          [1, 0, 0],
        ],
        [
          [0.5, 0, 1],
          [0, 0, -1],
        ],
        [
          [3, 3, 5],
          [0, 0, -1],
        ],
        [
          [-1, -1, -1],
          [1, 1, 1],
        ],
      ] as Array<[[number, number, number], [number, number, number]]>) {
        expect(bvh.intersect(o[0], o[1], o[2], d[0], d[1], d[2], Infinity, hit)).toBe(false);
        expectSame(bvh, degenerate, { o, d, tMax: Infinity });
      }
    }
  });

  it('copies the soup: changing positions after the build changes nothing', () => {
    const positions = soup([
      [
        [0, 0, 0],
        [1, 0, 0],
        [0, 1, 0],
      ],
    ]);
    const bvh = buildBVH(positions);
    positions.fill(100);
    const hit: Hit = { t: 0, triangle: -1 };
    expect(bvh.intersect(0.25, 0.25, 2, 0, 0, -1, Infinity, hit)).toBe(true);
  });
});

describe('the 4-wide walk equals the binary walk', { timeout: 60_000 }, () => {
  it('on larger random soups (several 4-wide levels, unused slots), random and axis-parallel rays', () => {
    fc.assert(
      fc.property(
        fc.array(triangle, { minLength: 1, maxLength: 400 }),
        fc.array(ray, { minLength: 1, maxLength: 60 }),
        fc.constantFrom('sah', 'median' as const),
        fc.integer({ min: 1, max: 8 }),
        (tris, rays, strategy, leaf) => {
          const bvh = buildBVH(soup(tris), { strategy, maxLeafSize: leaf });
          const a: Hit = { t: -1, triangle: -1 };
          const b: Hit = { t: -1, triangle: -1 };
          for (const { o, d, tMax } of rays) {
            const ha = bvh.intersect(o[0], o[1], o[2], d[0], d[1], d[2], tMax, a);
            const hb = bvh.intersectBinary(o[0], o[1], o[2], d[0], d[1], d[2], tMax, b);
            expect(ha).toBe(hb);
            expect(a).toEqual(b);
          }
        },
      ),
      { seed: SEED, numRuns: 150 },
    );
  });

  it('on 20,000 rays through a dense closed mesh (a subdivided cube), from inside and outside', () => {
    // A cube of 2 · 6 · 24² triangles: rays from a box around it in every direction.
    const n = 24;
    const faces: number[] = [];
    const corner = (axis: number, side: number, i: number, j: number): number[] => {
      const p = [0, 0, 0];
      p[axis] = side;
      p[(axis + 1) % 3] = -1 + (2 * i) / n;
      p[(axis + 2) % 3] = -1 + (2 * j) / n;
      return p;
    };
    for (let axis = 0; axis < 3; axis++)
      for (const side of [-1, 1])
        for (let i = 0; i < n; i++)
          for (let j = 0; j < n; j++) {
            const [a, b, c, d] = [
              corner(axis, side, i, j),
              corner(axis, side, i + 1, j),
              corner(axis, side, i + 1, j + 1),
              corner(axis, side, i, j + 1),
            ];
            faces.push(...a, ...b, ...c, ...a, ...c, ...d);
          }
    const bvh = buildBVH(new Float32Array(faces));
    let seed = 99;
    const rnd = (): number => {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      return seed / 2147483648;
    };
    const a: Hit = { t: -1, triangle: -1 };
    const b: Hit = { t: -1, triangle: -1 };
    let hits = 0;
    for (let r = 0; r < 20_000; r++) {
      const o = [rnd() * 4 - 2, rnd() * 4 - 2, rnd() * 4 - 2];
      const d = [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1];
      if (r % 7 === 0) d[r % 3] = 0; // some rays parallel to a face
      const ha = bvh.intersect(o[0]!, o[1]!, o[2]!, d[0]!, d[1]!, d[2]!, Infinity, a);
      const hb = bvh.intersectBinary(o[0]!, o[1]!, o[2]!, d[0]!, d[1]!, d[2]!, Infinity, b);
      expect(ha).toBe(hb);
      if (ha) {
        hits++;
        expect(a).toEqual(b);
      }
    }
    expect(hits).toBeGreaterThan(5000);
  });
});

describe('BVH structure and counters', { timeout: 60_000 }, () => {
  const grid = (n: number): Float32Array => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let i = 0; i < n; i++)
      tris.push([
        [i, 0, 0],
        [i + 0.5, 1, 0],
        [i, 0, 1],
      ]);
    return soup(tris);
  };

  it('median with leaves of one: a full binary tree over 2^k triangles', () => {
    const bvh = buildBVH(grid(64), { strategy: 'median', maxLeafSize: 1 });
    expect(bvh.nodeCount).toBe(127);
    expect(bvh.depth).toBe(6);
    expect(bvh.triangleCount).toBe(64);
    for (let level = 0; level <= 6; level++) {
      const nodes = bvh.nodeBounds(level);
      expect(nodes).toHaveLength(2 ** level);
      expect(nodes.reduce((s, n) => s + n.triangleCount, 0)).toBe(64);
      expect(nodes.every((n) => n.leaf === (level === 6))).toBe(true);
    }
    expect(bvh.nodeBounds(7)).toEqual([]);
  });

  it('every box holds its subtree: children inside their parent, the root around every vertex', () => {
    fc.assert(
      fc.property(
        fc.array(triangle, { minLength: 1, maxLength: 80 }),
        fc.constantFrom('sah' as const, 'median' as const),
        (tris, strategy) => {
          const positions = soup(tris);
          const bvh = buildBVH(positions, { strategy, maxLeafSize: 2 });
          const [root] = bvh.nodeBounds(0);
          expect(root).toBeDefined();
          for (let i = 0; i < positions.length; i++) {
            const k = i % 3;
            expect(positions[i]!).toBeGreaterThanOrEqual(root!.min[k]!);
            expect(positions[i]!).toBeLessThanOrEqual(root!.max[k]!);
          }
          let leaves = 0;
          let nodes = 0;
          for (let level = 0; level <= bvh.depth; level++) {
            const here = bvh.nodeBounds(level);
            nodes += here.length;
            for (const n of here) {
              if (n.leaf) {
                leaves += n.triangleCount;
                expect(n.triangleCount).toBeLessThanOrEqual(2);
              }
              if (level === 0) continue;
              // The parent is the last node of the level above that precedes this one (depth-first order).
              const parent = bvh
                .nodeBounds(level - 1)
                .filter((p) => p.node < n.node)
                .pop()!;
              for (let k = 0; k < 3; k++) {
                expect(n.min[k]!).toBeGreaterThanOrEqual(parent.min[k]! - 1e-3);
                expect(n.max[k]!).toBeLessThanOrEqual(parent.max[k]! + 1e-3);
              }
            }
          }
          expect(leaves).toBe(tris.length);
          expect(nodes).toBe(bvh.nodeCount);
        },
      ),
      { seed: SEED, numRuns: 100 },
    );
  });

  it('counts node visits and triangle tests: far fewer tests than brute force on a large soup', () => {
    const positions = grid(1024);
    const bvh = buildBVH(positions);
    const hit: Hit = { t: 0, triangle: -1 };
    expect(bvh.stats).toEqual({ rays: 0, nodeVisits: 0, triangleTests: 0 });
    for (let i = 0; i < 100; i++) bvh.intersect(i * 10.25 + 0.1, 0.2, 5, 0, 0, -1, Infinity, hit);
    expect(bvh.stats.rays).toBe(100);
    expect(bvh.stats.nodeVisits).toBeGreaterThan(100);
    expect(bvh.stats.triangleTests).toBeGreaterThan(0);
    expect(bvh.stats.triangleTests / 100).toBeLessThan(20); // brute force: 1024 per ray
    expect(bvh.stats.nodeVisits / 100).toBeLessThan(60);
    bvh.resetStats();
    expect(bvh.stats).toEqual({ rays: 0, nodeVisits: 0, triangleTests: 0 });
  });

  it('a deep, thin soup (a long chain of slivers) still traverses with its stack', () => {
    const tris: Array<[number[], number[], number[]]> = [];
    for (let i = 0; i < 3000; i++)
      tris.push([
        [2 ** (i / 100), 0, 0],
        [2 ** (i / 100), 1, 0],
        [2 ** (i / 100), 0, 1],
      ]);
    const positions = soup(tris);
    const bvh = buildBVH(positions, { maxLeafSize: 1 });
    expect(bvh.depth).toBeGreaterThan(10);
    for (let i = 0; i < 50; i++)
      expectSame(bvh, positions, { o: [-1, 0.2, 0.2 + i / 100], d: [1, 0, 0], tMax: Infinity });
  });
});

describe('BVH input checks', () => {
  it('rejects a soup whose length is not a multiple of 9, non-finite coordinates and bad options', () => {
    expect(() => buildBVH(new Float32Array(10))).toThrow(/9 floats per triangle/);
    expect(() =>
      intersectBruteForce(new Float32Array(8), 0, 0, 0, 1, 0, 0, Infinity, { t: 0, triangle: 0 }),
    ).toThrow(/9 floats per triangle/);
    const p = new Float32Array(18);
    p[13] = NaN;
    expect(() => buildBVH(p)).toThrow(/positions\[13\] \(triangle 1\) must be finite/);
    p[13] = Infinity;
    expect(() => buildBVH(p)).toThrow(/positions\[13\]/);
    expect(() => buildBVH(new Float32Array(9), { maxLeafSize: 0 })).toThrow(/maxLeafSize/);
    expect(() => buildBVH(new Float32Array(9), { strategy: 'octree' as 'sah' })).toThrow(/strategy/);
    expect(() => buildBVH(new Float32Array(9)).nodeBounds(-1)).toThrow(/level/);
  });

  it('rejects non-finite rays and a zero direction', () => {
    const bvh = buildBVH(new Float32Array(9));
    const hit: Hit = { t: 0, triangle: 0 };
    expect(() => bvh.intersect(NaN, 0, 0, 1, 0, 0, Infinity, hit)).toThrow(RangeError);
    expect(() => bvh.intersect(0, 0, 0, 0, Infinity, 0, Infinity, hit)).toThrow(RangeError);
    expect(() => bvh.intersect(0, 0, 0, 0, 0, 0, Infinity, hit)).toThrow(/zero vector/);
    expect(() => bvh.intersect(0, 0, 0, 1, 0, 0, NaN, hit)).toThrow(/tMax/);
  });
});
