// Packet traversal against the single-ray BVH on random soups and packets (fast-check): the same triangle and the same t for every ray, whether the packet is walked as one or falls back to single rays.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildBVH, PACKET_MAX, type Hit } from '../../../src/core';

const coord = fc.oneof(
  fc.integer({ min: -3, max: 3 }),
  fc.integer({ min: -400_000, max: 400_000 }).map((i) => i / 100_000),
);
const point = fc.tuple(coord, coord, coord);
const soupArb = fc.array(fc.tuple(point, point, point), { minLength: 1, maxLength: 120 });
// Coherent packets (a jittered block of directions around one off every axis, like camera rays: one sign
// per axis, so the packet is walked as one) and incoherent ones (mostly the ray-by-ray fall-back).
const centre = fc.tuple(
  ...[0, 1, 2].map(() => fc.oneof(fc.integer({ min: -3, max: -1 }), fc.integer({ min: 1, max: 3 }))),
);
const coherent = fc
  .tuple(centre, fc.array(fc.tuple(coord, coord, coord), { minLength: 1, maxLength: PACKET_MAX }))
  .map(([c, js]) => js.map(([x, y, z]) => [c[0]! + x / 40, c[1]! + y / 40, c[2]! + z / 40] as const));
const anyDirs = fc.array(fc.tuple(coord, coord, coord), { minLength: 0, maxLength: PACKET_MAX });
const dirsArb = fc
  .oneof(coherent, anyDirs)
  .map((ds) => ds.filter(([x, y, z]) => x !== 0 || y !== 0 || z !== 0));
const tMaxArb = fc.oneof(
  fc.constant(Infinity),
  fc.integer({ min: 1, max: 80 }).map((i) => i / 10),
);

describe('BVH packet traversal', () => {
  it('gives every ray of a packet the single-ray hit (same triangle, same t), both strategies', () => {
    fc.assert(
      fc.property(
        soupArb,
        point,
        dirsArb,
        tMaxArb,
        fc.constantFrom('sah', 'median' as const),
        fc.integer({ min: 1, max: 6 }),
        (tris, o, ds, tMax, strategy, leaf) => {
          const p = new Float32Array(tris.length * 9);
          tris.forEach(([a, b, c], i) => p.set([...a, ...b, ...c], i * 9));
          const bvh = buildBVH(p, { strategy: strategy, maxLeafSize: leaf });
          const n = ds.length;
          const dirs = new Float64Array(3 * PACKET_MAX);
          ds.forEach((d, i) => dirs.set(d, 3 * i));
          const t = new Float64Array(PACKET_MAX).fill(tMax);
          const tri = new Int32Array(PACKET_MAX).fill(7);
          bvh.intersectPacket(o[0], o[1], o[2], dirs, n, t, tri);
          const hit: Hit = { t: -1, triangle: -1 };
          for (let r = 0; r < n; r++) {
            const [dx, dy, dz] = ds[r]!;
            const ok = bvh.intersect(o[0], o[1], o[2], dx, dy, dz, tMax, hit);
            expect(tri[r]).toBe(ok ? hit.triangle : -1);
            expect(t[r]).toBe(ok ? hit.t : tMax);
          }
        },
      ),
      { seed: 777, numRuns: 400 },
    );
  });

  it('walks a coherent packet once: fewer node visits than its rays one by one', () => {
    // A 4 × 4 block of rays at a dense grid of triangles: the packet shares the walk.
    const cells = 30;
    const p = new Float32Array(cells * cells * 9);
    let k = 0;
    for (let i = 0; i < cells; i++)
      for (let j = 0; j < cells; j++) {
        p.set([i, j, 0, i + 1, j, 0, i, j + 1, 0], k);
        k += 9;
      }
    const bvh = buildBVH(p);
    const dirs = new Float64Array(48);
    for (let r = 0; r < 16; r++)
      dirs.set([(r % 4) * 0.01 + 0.001, Math.floor(r / 4) * 0.01 + 0.001, -1], 3 * r);
    const t = new Float64Array(16).fill(Infinity);
    const tri = new Int32Array(16);
    bvh.intersectPacket(15.2, 15.3, 5, dirs, 16, t, tri);
    const packetVisits = bvh.stats.nodeVisits;
    bvh.resetStats();
    const hit: Hit = { t: 0, triangle: -1 };
    for (let r = 0; r < 16; r++)
      bvh.intersect(15.2, 15.3, 5, dirs[3 * r]!, dirs[3 * r + 1]!, -1, Infinity, hit);
    expect(tri.every((x) => x >= 0)).toBe(true);
    expect(packetVisits * 4).toBeLessThan(bvh.stats.nodeVisits);
  });

  it('rejects a packet larger than PACKET_MAX or arrays too short', () => {
    const bvh = buildBVH(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]));
    const big = PACKET_MAX + 1;
    expect(() =>
      bvh.intersectPacket(
        0,
        0,
        1,
        new Float64Array(3 * big),
        big,
        new Float64Array(big),
        new Int32Array(big),
      ),
    ).toThrow(RangeError);
    expect(() =>
      bvh.intersectPacket(0, 0, 1, new Float64Array(3), 2, new Float64Array(2), new Int32Array(2)),
    ).toThrow(RangeError);
  });
});
